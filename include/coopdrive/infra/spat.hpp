#pragma once

// STL
#include <map>
#include <vector>

#include "coopdrive/infra/aglosa.hpp"
#include "coopdrive/v2x/messages.hpp"

#include "coopdrive/map/hd_map.hpp"

namespace coopdrive {
namespace infra {

/// One phase of a program with the bounds its controller may give it.
struct PhaseBounds {
  double duration = 0.0;  ///< [s] nominal (SUMO's `duration`: an actuated phase's initial one)
  double min_dur = 0.0;   ///< [s] (= duration when fixed)
  double max_dur = 0.0;   ///< [s] (>= min_dur)
  std::string state;      ///< one char per link index
};

/// SPaT timing of one link's current state (ETSI TS 103 301 / SAE J2735
/// MovementEvent: minEndTime, likelyTime, maxEndTime, timeConfidence), in
/// simulation time.
struct LinkTiming {
  v2x::SignalPhase phase = v2x::SignalPhase::kUnknown;
  double min_end = 0.0, likely_end = 0.0, max_end = 0.0;  ///< [s]
  double confidence = 1.0;                                ///< [0, 1] of likely_end
};

/// Predicts when a signal's states end, for fixed-time and traffic-actuated
/// programs alike (docs/aglosa.md). Fed every simulation step with the phase
/// SUMO runs; it learns each phase's durations in this run.
///  - fixed-time (`fixed_time`): the phase ends at SUMO's next switch; min =
///    likely = max, confidence 1.
///  - actuated / delay_based / NEMA: the current phase ends in
///    [start + minDur, start + maxDur]; likely = the median of the durations
///    this phase had so far in the run (its nominal duration before any),
///    never before now; confidence = the share of those durations within
///    `tolerance` of it, shrunk by n / (n + 2) for n observations (0 before
///    any). Later phases add their own bounds. Phases follow in program order
///    (SUMO's `next` is not modelled).
class SignalPredictor {
 public:
  /// @throws std::invalid_argument on an empty program, a duration <= 0 or min > max.
  SignalPredictor(std::vector<PhaseBounds> phases, bool fixed_time, double tolerance);
  /// One simulation step: SUMO runs `phase` at time `t`, next switch `next_switch`.
  /// @throws std::invalid_argument if `phase` is outside the program.
  void observe(double t, int phase, double next_switch);
  /// The timing of `link`'s current state (green, amber or red): when the run
  /// of phases that keep it ends. @throws std::invalid_argument before observe() or for a bad link.
  LinkTiming linkTiming(int link) const;
  /// The link's current state and the `count` - 1 states after it (each ends when the run of
  /// phases that keep it ends; a later state's bounds add up the ones before it). The first is
  /// linkTiming(link). @throws as linkTiming, or for count < 1.
  std::vector<LinkTiming> linkTimings(int link, int count) const;
  /// The program as AGLOSA should plan with it for `link` (SignalTiming for
  /// greenWindows / aglosaZones): each phase at its likely duration, moved by
  /// the spread its confidence c leaves toward the end that lets the car on
  /// sooner:
  ///   green for the link: d = likely + (1 - c) (max - likely)  (an actuated green is extended for approaching cars)
  ///   otherwise:          d = likely - (1 - c) (likely - min)  (a red may end at its minimum)
  /// Every error of this plan makes the car arrive too early, never too
  /// late; arriving early at a red it stops like a car without advice (the
  /// safety invariant of tactical::SpeedDecider), so advice on an uncertain
  /// signal is never slower than none (docs/aglosa.md).
  SignalTiming robustTiming(int link) const;
  /// Observed durations of phase `i` so far [s].
  const std::vector<double>& history(int i) const;
  bool fixedTime() const { return fixed_; }

 private:
  struct Estimate {
    double min_rem, likely_rem, max_rem, confidence;  ///< remaining [s] from now
  };
  Estimate estimate(int phase, bool current) const;
  std::vector<PhaseBounds> phases_;
  bool fixed_;
  double tolerance_;
  std::vector<std::vector<double>> history_;
  int phase_ = -1;
  double now_ = 0.0, start_ = 0.0, next_switch_ = 0.0;
  bool start_known_ = false;  ///< the current phase's start was seen (not the first one of the run)
};

/// The green start a vehicle plans with from an advice's timing while red:
/// A fixed-time program as SUMO runs it and the bridge reports it, for the tools and tests that
/// run the RSU without SUMO: the phase index at step t and its next switch, the phase still
/// shown at its switch time and the next one a step later (G at 39.8 with next switch 39.8, y
/// at 39.9). @throws std::invalid_argument for a program without phases or a cycle <= 0.
std::pair<int, double> fixedTimePhaseAt(const map::SignalProgram& program, double t);

/// likely - (1 - c) (likely - min) [s] (simulation time); the same rule as robustTiming.
double plannedGreenStart(double min_end, double likely_end, double max_end, double confidence);

}  // namespace infra
}  // namespace coopdrive
