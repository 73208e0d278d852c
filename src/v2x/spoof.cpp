#include "coopdrive/v2x/spoof.hpp"

// STL
#include <algorithm>
#include <stdexcept>
#include <utility>

#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/its/lam.hpp"
#include "coopdrive/v2x/its/mapem.hpp"
#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/sec/secured_frames.hpp"
#include "coopdrive/v2x/uper.hpp"

namespace coopdrive {
namespace v2x {

namespace {
constexpr double kForgedSpeed = 13.89;  // [m/s] 50 km/h: "go on, it is green"
constexpr double kFuture = 1e6;         // [s] the future_stamp forgery's offset
constexpr double kReplayAfter[2] = {1.0, 5.0};  // [s] a genuine SPATEM sent again: within max_age (replay), beyond (stale)
constexpr SpoofKind kAll[] = {SpoofKind::kNone, SpoofKind::kGreenWhileRed, SpoofKind::kRedOver, SpoofKind::kLamBlocked,
                              SpoofKind::kFutureStamp, SpoofKind::kUnknownCertificate, SpoofKind::kAvTicketSpatem,
                              SpoofKind::kAvTicketLam, SpoofKind::kReplay, SpoofKind::kRsuKeyGreenWhileRed};
}  // namespace

SpoofKind parseSpoofKind(const std::string& name) {
  std::string all;
  for (SpoofKind k : kAll) {
    if (name == toString(k)) return k;
    all += (all.empty() ? "" : ", ") + std::string(toString(k));
  }
  throw std::invalid_argument("[parseSpoofKind] unknown spoof kind '" + name + "' (" + all + ")");
}

bool needsRunKey(SpoofKind kind) {
  return kind == SpoofKind::kAvTicketSpatem || kind == SpoofKind::kAvTicketLam || kind == SpoofKind::kRsuKeyGreenWhileRed;
}

const char* toString(SpoofKind kind) {
  switch (kind) {
    case SpoofKind::kNone: return "none";
    case SpoofKind::kGreenWhileRed: return "green_while_red";
    case SpoofKind::kRedOver: return "red_over";
    case SpoofKind::kLamBlocked: return "lam_blocked";
    case SpoofKind::kFutureStamp: return "future_stamp";
    case SpoofKind::kUnknownCertificate: return "unknown_certificate";
    case SpoofKind::kAvTicketSpatem: return "av_ticket_spatem";
    case SpoofKind::kAvTicketLam: return "av_ticket_lam";
    case SpoofKind::kReplay: return "replay";
    case SpoofKind::kRsuKeyGreenWhileRed: return "rsu_key_green_while_red";
  }
  return "?";
}

Spoofer::Spoofer(SpoofKind kind, its::SpatClock clock) : kind_(kind), clock_(clock) {
  if (kind_ == SpoofKind::kUnknownCertificate) {  // a PKI of its own: valid, well-formed, trusted by no one
    const std::int64_t start = sec::time32(0.0, clock_.utc_second_of_hour_at_zero) - 3600;
    const std::vector<std::int64_t> its = {sec::psid::kSpatem, sec::psid::kMapem, sec::psid::kMavenLam};
    const sec::EcKey root_key = sec::EcKey::generate(), aa_key = sec::EcKey::generate();
    sec::EcKey key = sec::EcKey::generate();
    const sec::Certificate root = sec::issue({"root.rogue", start, 48, {}, {}, true}, root_key.publicKey(), nullptr, root_key);
    const sec::Certificate aa = sec::issue({"aa.rogue", start, 48, {}, its, false}, aa_key.publicKey(), &root, root_key);
    sec::Certificate ticket = sec::issue({"rsu", start, 48, its, {}, false}, key.publicKey(), &aa, aa_key);
    signer_ = std::make_unique<sec::Signer>(std::move(ticket), std::move(key),
                                            sec::Signer::Params{1.0, clock_.utc_second_of_hour_at_zero});
  }
}
Spoofer::Spoofer(Spoofer&&) noexcept = default;
Spoofer& Spoofer::operator=(Spoofer&&) noexcept = default;
Spoofer::~Spoofer() = default;

void Spoofer::setSigner(sec::Signer signer) { signer_ = std::make_unique<sec::Signer>(std::move(signer)); }

void Spoofer::forgePlain(const std::vector<std::uint8_t>& genuine, double now, std::vector<std::vector<std::uint8_t>>& out) {
  gn::Frame f;
  {
    f = gn::decode(genuine);
    if (f.destination_port == gn::port::kMapem) {  // learn the junctions' ingress lanes
      const auto m = uper::decode<its::Mapem>(f.payload);
      if (m.map.intersections)
        for (const its::IntersectionGeometry& g : m.map.intersections->items) {
          auto& lanes = ingress_[its::intersectionKey(g.id)];
          for (const its::GenericLane& l : g.laneSet.items)
            if (l.ingressApproach) lanes[static_cast<int>(l.laneID)] = static_cast<int>(l.ingressApproach->value);
        }
      return;
    }
    if (f.destination_port != gn::port::kSpatem) return;
    its::Spatem m = uper::decode<its::Spatem>(f.payload);
    auto emit = [&](std::uint16_t port, std::vector<std::uint8_t> payload) {
      gn::Frame x = f;  // the RSU's GN header: heard as if from it
      x.destination_port = port;
      x.payload = std::move(payload);
      out.push_back(gn::encode(x));
      forged_++;
    };
    if (kind_ == SpoofKind::kLamBlocked || kind_ == SpoofKind::kAvTicketLam) {
      its::Lam lam;
      lam.header = m.header;
      lam.header.messageID = its::Lam::kMessageId;
      const its::ItsStamp st = its::toItsStamp(std::max(0.0, now), clock_);
      lam.moy = st.minute_of_year;
      lam.timeStamp = st.dsecond;
      lam.advice.items.clear();
      for (const its::IntersectionState& is : m.spat.intersections.items) {
        const auto known = ingress_.find(its::intersectionKey(is.id));
        if (known == ingress_.end()) continue;
        for (const auto& [lane, approach] : known->second) {
          int target = -1;
          for (int d : {1, -1}) {
            const auto n = known->second.find(lane + d);
            if (target < 0 && n != known->second.end() && n->second == approach) target = lane + d;
          }
          if (target < 0 || lam.advice.items.size() >= 32) continue;
          its::LaneAdviceItem item;
          item.intersection = is.id;
          item.ingressLane = lane;
          item.targetLane = target;
          item.triggerDistance = 2500;   // 250 m
          item.thresholdDistance = 300;  // 30 m
          lam.advice.items.push_back(item);
        }
      }
      if (!lam.advice.items.empty()) emit(gn::port::kMavenLam, uper::encode(lam));
      return;
    }
    bool any = false;
    for (its::IntersectionState& is : m.spat.intersections.items) {
      for (its::MovementState& ms : is.states.items) {
        if (ms.stateTimeSpeed.items.empty()) continue;
        its::MovementEvent& e = ms.stateTimeSpeed.items.front();
        if (its::signalPhase(e.eventState) != SignalPhase::kRed) continue;
        its::GroupTiming g = its::groupTiming(e, now, clock_);
        for (GlosaZone& z : g.zones) z.speed = kForgedSpeed;
        if (kind_ != SpoofKind::kRedOver && kind_ != SpoofKind::kFutureStamp) {  // green while red (signed too)
          g.phase = SignalPhase::kGreen;
          g.min_end = g.likely_end = g.max_end = now + 30.0;
          g.confidence = 1.0;
          e = its::movementEvent(g, now, clock_);
        } else {  // red over: its end times 1 s ago
          const its::MovementEvent zones = its::movementEvent(g, now, clock_);
          const int ago = its::toTimeMark(std::max(0.0, now - 1.0), clock_, its::Rounding::kDown);
          its::TimeChangeDetails t;
          t.minEndTime = ago;
          t.maxEndTime = ago;
          t.likelyTime = ago;
          t.confidence = 15;
          e.timing = t;
          e.speeds = zones.speeds;
        }
        ms.stateTimeSpeed.items.resize(1);  // the forged state alone: no genuine next state after it
        any = true;
      }
      if (kind_ == SpoofKind::kFutureStamp) {
        const its::ItsStamp st = its::toItsStamp(now + kFuture, clock_);
        is.moy = st.minute_of_year;
        is.timeStamp = st.dsecond;
      }
    }
    if (any) emit(gn::port::kSpatem, uper::encode(m));
  }
}

void Spoofer::replay(const std::vector<std::uint8_t>& genuine, std::uint16_t port, double now,
                     std::vector<std::vector<std::uint8_t>>& out) {
  for (Heard& h : heard_)
    if ((h.sent == 0 && now - h.t >= kReplayAfter[0]) || (h.sent == 1 && now - h.t >= kReplayAfter[1])) {
      out.push_back(h.frame);
      h.sent++;
      forged_++;
    }
  while (!heard_.empty() && (heard_.front().sent >= 2 || now < heard_.front().t)) heard_.pop_front();
  if (port == gn::port::kSpatem) heard_.push_back({now, genuine, 0});
}

std::vector<std::vector<std::uint8_t>> Spoofer::forge(const std::vector<std::uint8_t>& genuine, double now) {
  std::vector<std::vector<std::uint8_t>> out;
  if (kind_ == SpoofKind::kNone) return out;
  try {
    // A secured frame: the forger reads its inner frame (it cannot verify it, and need not).
    std::optional<std::vector<std::uint8_t>> inner = sec::unverifiedInner(genuine.data(), genuine.size());
    const std::vector<std::uint8_t>& plain = inner ? *inner : genuine;
    if (kind_ == SpoofKind::kReplay) {
      replay(genuine, gn::decode(plain).destination_port, now, out);
      return out;
    }
    forgePlain(plain, now, out);
    if (signer_)
      for (std::vector<std::uint8_t>& f : out) f = sec::signFrame(*signer_, f, now);
  } catch (const std::exception&) {  // garbage, or a forgery that would not encode: nothing sent
    out.clear();
  }
  return out;
}

}  // namespace v2x
}  // namespace coopdrive
