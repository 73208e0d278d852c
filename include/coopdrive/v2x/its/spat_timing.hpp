#pragma once
// A signal group's state and timing as a SPATEM MovementEvent, and back (issue 20): the
// stack's SPaT (v2x::SignalPhase, min / likely / max end and confidence in simulation time,
// the AGLOSA zones) <-> MovementPhaseState, TimeChangeDetails in TimeMark and AdvisorySpeed.
//
// TimeMark is tenths of a second in the current UTC hour (0..35999; 36000 a leap second;
// 36001 unknown), so it wraps every hour. The simulation is put on UTC by SpatClock (the UTC
// second in the hour at simulation time 0). A receiver reads a TimeMark as the occurrence
// nearest its own clock, within half an hour either way. Rounded to 0.1 s so that nothing is
// promised that may not hold: minEndTime down, maxEndTime up, likelyTime to the nearest.
//
// AGLOSA zones (MAVEN) are AdvisorySpeed entries of type greenwave, one per zone, in
// increasing distance: an entry's `distance` [m] is its zone's upstream end, the zone starting
// where the entry before it ends (the stop line for the first). A gap between zones is an
// entry of type none without a speed. SpeedAdvice is 0.1 m/s (0..49.9 m/s).

// STL
#include <vector>

#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/messages.hpp"

namespace coopdrive {
namespace v2x {
namespace its {

/// The simulation on UTC: simulation time 0 is second `utc_second_of_hour_at_zero` of the first
/// hour of a UTC year (config/v2x.yaml `utc_second_of_hour_at_zero`). A TimeMark needs only the
/// second in the hour; a message's stamp (MinuteOfTheYear + DSecond) the minute of the year too.
struct SpatClock {
  double utc_second_of_hour_at_zero = 0.0;  ///< [s] 0..3600
};

/// A message's generation time as the DSRC messages state it: MinuteOfTheYear and DSecond (ms in
/// the minute). Simulation time is at most 1e7 s (115 days), so a stamp is read without wrap.
struct ItsStamp {
  int minute_of_year = 0;  ///< 0..527039
  int dsecond = 0;         ///< [ms] 0..59999
};
/// @throws std::invalid_argument for a time before the year or beyond it
ItsStamp toItsStamp(double t, const SpatClock& clock);
/// nullopt: 527040 (unknown) or a DSecond of 60000.. (leap second, reserved, unknown)
std::optional<double> fromItsStamp(int minute_of_year, int dsecond, const SpatClock& clock);

enum class Rounding { kDown, kNearest, kUp };

/// The TimeMark of simulation time `t` [s].
int toTimeMark(double t, const SpatClock& clock, Rounding rounding);
/// The simulation time of `mark` nearest `now` (within half an hour); nullopt for 36001 (unknown).
std::optional<double> fromTimeMark(int mark, double now, const SpatClock& clock);

/// The stack's timing of one signal group's current state.
struct GroupTiming {
  SignalPhase phase = SignalPhase::kUnknown;
  double min_end = 0.0, likely_end = 0.0, max_end = 0.0;  ///< [s] simulation time
  double confidence = 1.0;                                ///< [0, 1] of likely_end
  std::vector<GlosaZone> zones;                           ///< AGLOSA zones, by distance
};

/// MovementPhaseState of a phase: green protected-Movement-Allowed, amber protected-clearance,
/// red stop-And-Remain, unknown unavailable.
int phaseState(SignalPhase phase);
/// The stack's phase of a MovementPhaseState (permissive and protected alike; pre-movement red).
SignalPhase signalPhase(int movement_phase_state);

/// TimeIntervalConfidence (0..15, SAE J2735's table: 21 % .. 100 %) of a probability: the
/// largest index not above it (0 below 21 %); and the probability of an index (0 for index 0,
/// "21 % or less"), so that a receiver is never more confident than the sender.
int confidenceIndex(double probability);
double confidenceOf(int index);

/// The MovementEvent of `timing` at `now` (the time it is sent).
/// @throws std::invalid_argument for min > likely > max, a zone that overlaps the one before,
///         more than 16 AdvisorySpeed entries, or a non-finite value.
MovementEvent movementEvent(const GroupTiming& timing, double now, const SpatClock& clock);
/// The timing a MovementEvent states, read at `now`. Missing TimeMarks (unknown): max_end and
/// likely_end are then infinite, min_end `now`.
GroupTiming groupTiming(const MovementEvent& event, double now, const SpatClock& clock);

}  // namespace its
}  // namespace v2x
}  // namespace coopdrive
