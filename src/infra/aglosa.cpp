#include "coopdrive/infra/aglosa.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace coopdrive {
namespace infra {

v2x::SignalPhase signalPhase(char c) {
  if (c == 'G' || c == 'g') return v2x::SignalPhase::kGreen;
  if (c == 'y' || c == 'Y') return v2x::SignalPhase::kAmber;
  if (c == 'r' || c == 'R' || c == 's' || c == 'u') return v2x::SignalPhase::kRed;
  return v2x::SignalPhase::kUnknown;
}

namespace {
bool isGreen(char c) { return signalPhase(c) == v2x::SignalPhase::kGreen; }

void check(const SignalTiming& t, int link) {
  if (t.phases.empty()) throw std::invalid_argument("[infra::nextGreen] empty signal program");
  if (t.current_phase < 0 || t.current_phase >= static_cast<int>(t.phases.size()))
    throw std::invalid_argument("[infra::nextGreen] current phase out of the program");
  for (const auto& p : t.phases) {
    if (!(p.duration > 0.0)) throw std::invalid_argument("[infra::nextGreen] phase duration must be > 0");
    if (link < 0 || link >= static_cast<int>(p.state.size()))
      throw std::invalid_argument("[infra::nextGreen] link index " + std::to_string(link) + " beyond the state");
  }
}
}  // namespace

std::vector<std::pair<double, double>> greenWindows(const SignalTiming& t, int link, double horizon) {
  check(t, link);
  const int n = static_cast<int>(t.phases.size());
  int phase = t.current_phase;
  double start = t.now, end = std::max(t.now, t.next_switch);
  std::vector<std::pair<double, double>> out;
  std::optional<double> begin;
  // Walk the cycle: [start, end) is the rest of `phase`, then whole phases.
  for (int guard = 0; (start < t.now + horizon || begin) && guard < 100000; ++guard) {
    const bool green = isGreen(t.phases[phase].state[link]);
    if (green && !begin) begin = start;
    if (!green && begin) {
      out.emplace_back(*begin, start);
      begin.reset();
      if (start >= t.now + horizon) break;
    }
    if (begin && start > t.now + horizon + 3600.0) break;  // always green
    phase = (phase + 1) % n;
    start = end;
    end = start + t.phases[phase].duration;
  }
  if (begin) out.emplace_back(*begin, start);
  return out;
}

std::optional<std::pair<double, double>> nextGreen(const SignalTiming& t, int link, double horizon) {
  const auto w = greenWindows(t, link, horizon);
  if (w.empty()) return std::nullopt;
  return w.front();
}

v2x::SignalPhase linkPhase(const SignalTiming& t, int link) {
  check(t, link);
  return signalPhase(t.phases[t.current_phase].state[link]);
}

void AglosaParams::validate() const {
  if (zone_bounds.size() < 2 || zone_bounds.front() != 0.0)
    throw std::invalid_argument("[AglosaParams::validate] zone_bounds need >= 2 values starting at 0");
  for (std::size_t i = 1; i < zone_bounds.size(); ++i)
    if (!(zone_bounds[i] > zone_bounds[i - 1]))
      throw std::invalid_argument("[AglosaParams::validate] zone_bounds must increase");
  if (!(min_speed >= 0.0)) throw std::invalid_argument("[AglosaParams::validate] min_speed must be >= 0");
  if (!(horizon > 0.0)) throw std::invalid_argument("[AglosaParams::validate] horizon must be > 0");
  if (!(arrival_delay >= 0.0)) throw std::invalid_argument("[AglosaParams::validate] arrival_delay must be >= 0");
}

std::vector<v2x::GlosaZone> aglosaZones(const AglosaParams& p, const SignalTiming& t, int link, double limit) {
  p.validate();
  std::vector<v2x::GlosaZone> zones;
  const auto greens = greenWindows(t, link, p.horizon);
  for (std::size_t i = 0; i + 1 < p.zone_bounds.size(); ++i) {
    v2x::GlosaZone z{p.zone_bounds[i], p.zone_bounds[i + 1], 0.0};
    const double d = z.to;
    const double t_fast = d / limit;  // the earliest arrival, at the limit
    for (const auto& g : greens) {
      const double t_green = g.first - t.now, t_end = g.second - t.now;
      if (t_fast >= t_end) continue;  // this green is out of reach
      const double t_aim = std::min(t_green + p.arrival_delay, t_end);
      const double v = t_fast >= t_aim ? limit : d / t_aim;  // arrive as it starts (+ the delay)
      z.speed = v >= p.min_speed ? std::min(v, limit) : 0.0;
      break;
    }
    zones.push_back(z);
  }
  return zones;
}

}  // namespace infra
}  // namespace coopdrive
