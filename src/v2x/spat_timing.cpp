#include "coopdrive/v2x/its/spat_timing.hpp"

// STL
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace coopdrive {
namespace v2x {
namespace its {

namespace {
constexpr int kUnknownMark = 36001;
// SAE J2735 TimeIntervalConfidence: the probability of each index.
constexpr std::array<double, 16> kConfidence = {0.21, 0.36, 0.47, 0.56, 0.62, 0.68, 0.73, 0.77,
                                                0.81, 0.85, 0.88, 0.91, 0.94, 0.96, 0.98, 1.00};
}  // namespace

int toTimeMark(double t, const SpatClock& clock, Rounding rounding) {
  if (!std::isfinite(t)) return kUnknownMark;
  const double tenths = (clock.utc_second_of_hour_at_zero + t) * 10.0;
  const double r = rounding == Rounding::kDown ? std::floor(tenths + 1e-6)
                   : rounding == Rounding::kUp ? std::ceil(tenths - 1e-6)
                                               : std::round(tenths);
  const long m = static_cast<long>(r) % 36000;
  return static_cast<int>(m < 0 ? m + 36000 : m);
}

std::optional<double> fromTimeMark(int mark, double now, const SpatClock& clock) {
  if (mark == kUnknownMark || mark < 0 || mark > 36000) return std::nullopt;
  const double now_in_hour = std::fmod(clock.utc_second_of_hour_at_zero + now, 3600.0);
  double d = static_cast<double>(std::min(mark, 35999)) / 10.0 - (now_in_hour < 0 ? now_in_hour + 3600.0 : now_in_hour);
  if (d >= 1800.0) d -= 3600.0;
  if (d < -1800.0) d += 3600.0;
  return now + d;
}

ItsStamp toItsStamp(double t, const SpatClock& clock) {
  const double utc = clock.utc_second_of_hour_at_zero + t;  // [s] into the year
  if (!std::isfinite(utc) || utc < 0.0 || utc >= 527040.0 * 60.0)
    throw std::invalid_argument("[its::toItsStamp] " + std::to_string(t) + " s is not within the UTC year");
  const long ms = static_cast<long>(std::floor(utc * 1000.0 + 1e-6));
  return {static_cast<int>(ms / 60000), static_cast<int>(ms % 60000)};
}

std::optional<double> fromItsStamp(int minute_of_year, int dsecond, const SpatClock& clock) {
  if (minute_of_year < 0 || minute_of_year >= 527040 || dsecond < 0 || dsecond >= 60000) return std::nullopt;
  return static_cast<double>(minute_of_year) * 60.0 + static_cast<double>(dsecond) / 1000.0 -
         clock.utc_second_of_hour_at_zero;
}

int phaseState(SignalPhase phase) {
  switch (phase) {
    case SignalPhase::kGreen: return PhaseState::kProtectedAllowed;
    case SignalPhase::kAmber: return PhaseState::kProtectedClearance;
    case SignalPhase::kRed: return PhaseState::kStopAndRemain;
    default: return PhaseState::kUnavailable;
  }
}

SignalPhase signalPhase(int s) {
  switch (s) {
    case PhaseState::kPermissiveAllowed:
    case PhaseState::kProtectedAllowed:
    case PhaseState::kCautionConflicting: return SignalPhase::kGreen;
    case PhaseState::kPermissiveClearance:
    case PhaseState::kProtectedClearance: return SignalPhase::kAmber;
    case PhaseState::kStopThenProceed:
    case PhaseState::kStopAndRemain:
    case PhaseState::kPreMovement: return SignalPhase::kRed;
    default: return SignalPhase::kUnknown;
  }
}

int confidenceIndex(double p) {
  int best = 0;
  for (int i = 0; i < 16; ++i)
    if (kConfidence[static_cast<std::size_t>(i)] <= p + 1e-9) best = i;
  return best;
}

// Index 0 is "21 % or less": read as 0, never as more than was meant.
double confidenceOf(int index) { return index <= 0 ? 0.0 : kConfidence.at(static_cast<std::size_t>(std::min(index, 15))); }

MovementEvent movementEvent(const GroupTiming& g, double now, const SpatClock& clock) {
  auto bad = [](const std::string& what) { throw std::invalid_argument("[its::movementEvent] " + what); };
  if (!std::isfinite(g.min_end) || !(g.min_end <= g.likely_end) || !(g.likely_end <= g.max_end))
    bad("needs finite min <= likely <= max end times");
  MovementEvent e;
  e.eventState = phaseState(g.phase);
  TimeChangeDetails t;
  t.minEndTime = toTimeMark(std::max(g.min_end, now), clock, Rounding::kDown);
  if (std::isfinite(g.max_end)) t.maxEndTime = toTimeMark(g.max_end, clock, Rounding::kUp);
  if (std::isfinite(g.likely_end)) t.likelyTime = toTimeMark(g.likely_end, clock, Rounding::kNearest);
  t.confidence = confidenceIndex(g.confidence);
  e.timing = t;
  if (!g.zones.empty()) {
    SeqOf<AdvisorySpeed, 1, 16> speeds;
    speeds.items.clear();
    double end = 0.0;
    for (const GlosaZone& z : g.zones) {
      if (!(z.from >= end - 0.5) || !(z.to > z.from) || !std::isfinite(z.to)) bad("zones must follow each other upstream");
      if (z.from > end + 0.5) {  // a gap: no advice up to the zone
        AdvisorySpeed none;
        none.type = 0;
        none.distance = std::lround(z.from);
        speeds.items.push_back(none);
      }
      AdvisorySpeed a;
      a.type = z.speed > 0.0 ? 1 : 0;  // greenwave, or none for a zone without advice
      if (z.speed > 0.0) a.speed = std::min(499L, std::lround(z.speed * 10.0));
      a.distance = std::min(10000L, std::lround(z.to));
      speeds.items.push_back(a);
      end = z.to;
    }
    if (speeds.items.size() > 16) bad(std::to_string(speeds.items.size()) + " AdvisorySpeed entries: a MovementEvent holds 16");
    e.speeds = speeds;
  }
  return e;
}

GroupTiming groupTiming(const MovementEvent& e, double now, const SpatClock& clock) {
  GroupTiming g;
  g.phase = signalPhase(e.eventState);
  const double inf = std::numeric_limits<double>::infinity();
  g.min_end = now;
  g.likely_end = g.max_end = inf;
  g.confidence = 0.0;
  if (e.timing) {
    if (const auto m = fromTimeMark(static_cast<int>(e.timing->minEndTime), now, clock)) g.min_end = *m;
    if (e.timing->maxEndTime)
      if (const auto m = fromTimeMark(static_cast<int>(e.timing->maxEndTime->value), now, clock)) g.max_end = std::max(*m, g.min_end);
    if (e.timing->likelyTime)
      if (const auto m = fromTimeMark(static_cast<int>(e.timing->likelyTime->value), now, clock))
        g.likely_end = std::clamp(*m, g.min_end, g.max_end);
    if (e.timing->confidence) g.confidence = confidenceOf(static_cast<int>(e.timing->confidence->value));
    g.likely_end = std::clamp(g.likely_end, g.min_end, g.max_end);  // without likelyTime: the latest end
  }
  if (e.speeds) {
    double from = 0.0;
    for (const AdvisorySpeed& a : e.speeds->items) {
      if (!a.distance) continue;  // no extent: nothing to place
      const double to = static_cast<double>(a.distance->value);
      if (to <= from) continue;
      if (a.type == 1 && a.speed && a.speed->value > 0 && a.speed->value < 500)  // 0: no advice, 500: unavailable
        g.zones.push_back({from, to, static_cast<double>(a.speed->value) / 10.0});
      from = to;
    }
  }
  return g;
}

}  // namespace its
}  // namespace v2x
}  // namespace coopdrive
