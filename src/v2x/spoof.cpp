#include "coopdrive/v2x/spoof.hpp"

// STL
#include <algorithm>
#include <stdexcept>
#include <utility>

namespace coopdrive {
namespace v2x {

namespace {
constexpr double kForgedSpeed = 13.89;  // [m/s] 50 km/h: "go on, it is green"
constexpr double kFuture = 1e6;         // [s] the future_stamp forgery's offset
}  // namespace

SpoofKind parseSpoofKind(const std::string& name) {
  for (SpoofKind k : {SpoofKind::kNone, SpoofKind::kGreenWhileRed, SpoofKind::kRedOver, SpoofKind::kLamBlocked,
                      SpoofKind::kFutureStamp})
    if (name == toString(k)) return k;
  throw std::invalid_argument("[parseSpoofKind] unknown spoof kind '" + name +
                              "' (none, green_while_red, red_over, lam_blocked, future_stamp)");
}

const char* toString(SpoofKind kind) {
  switch (kind) {
    case SpoofKind::kNone: return "none";
    case SpoofKind::kGreenWhileRed: return "green_while_red";
    case SpoofKind::kRedOver: return "red_over";
    case SpoofKind::kLamBlocked: return "lam_blocked";
    case SpoofKind::kFutureStamp: return "future_stamp";
  }
  return "?";
}

Spoofer::Spoofer(SpoofKind kind, std::function<std::string(const std::string&)> neighbour_lane)
    : kind_(kind), neighbour_(std::move(neighbour_lane)) {
  if (kind_ == SpoofKind::kLamBlocked && !neighbour_)
    throw std::invalid_argument("[Spoofer] lam_blocked needs a neighbour-lane function");
}

std::vector<std::vector<std::uint8_t>> Spoofer::forge(const std::vector<std::uint8_t>& genuine, double now) {
  std::vector<std::vector<std::uint8_t>> out;
  if (kind_ == SpoofKind::kNone) return out;
  const auto m = decoder_.decode(genuine.data(), genuine.size());
  const auto* g = m ? std::get_if<GlosaAdvice>(&*m) : nullptr;
  if (g == nullptr) return out;
  auto emit = [&](const Message& msg) {
    try {
      out.push_back(encode(msg));
      forged_++;
    } catch (const std::invalid_argument&) {  // a forgery out of range would not even decode: not sent
    }
  };
  GlosaAdvice f = *g;
  switch (kind_) {
    case SpoofKind::kGreenWhileRed:
      if (g->phase != SignalPhase::kRed) return out;
      f.phase = SignalPhase::kGreen;
      f.min_end_time = f.likely_end_time = f.max_end_time = now + 30.0;
      f.confidence = 1.0;
      for (GlosaZone& z : f.zones) z.speed = kForgedSpeed;
      emit(f);
      break;
    case SpoofKind::kRedOver:
    case SpoofKind::kFutureStamp:
      if (g->phase != SignalPhase::kRed) return out;
      f.min_end_time = f.likely_end_time = f.max_end_time = std::max(0.0, now - 1.0);
      f.confidence = 1.0;
      for (GlosaZone& z : f.zones) z.speed = kForgedSpeed;
      if (kind_ == SpoofKind::kFutureStamp) f.timestamp = now + kFuture;
      emit(f);
      break;
    case SpoofKind::kLamBlocked: {
      const std::string target = neighbour_(g->ingress_lane);
      if (target.empty()) return out;
      LaneAdvice l;
      l.timestamp = g->timestamp;
      l.intersection_id = g->intersection_id;
      l.ingress_lane = g->ingress_lane;
      l.target_lane = target;
      l.trigger_distance = 250.0;
      l.threshold_distance = 30.0;
      emit(l);
      break;
    }
    case SpoofKind::kNone:
      break;
  }
  return out;
}

}  // namespace v2x
}  // namespace coopdrive
