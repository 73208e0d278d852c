#pragma once
// World Model Event generation (D3.3 3.2.1, fig. 16 / 17): the Data
// Extraction's Snapshot turned into typed events, SET or RESET each cycle.
// ROS-free. Definitions and thresholds: docs/dmm.md, config/dmm.yaml.

// STL
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "coopdrive/dmm/params.hpp"
#include "coopdrive/dmm/snapshot.hpp"
#include "coopdrive/dmm/state.hpp"

namespace coopdrive {
namespace dmm {

/// The World Model Events, grouped as in fig. 17. The value an EventSet
/// carries with each SET event is given per event.
enum class Event : std::uint8_t {
  // --- lane-related
  kLeftBoundaryCrossable,          ///< a left lane exists and its boundary may be crossed (value 0)
  kRightBoundaryCrossable,         ///< the same on the right (value 0)
  // --- obstacle-related (the OLV within obstacle_range)
  kObstacleAhead,                  ///< an OLV within obstacle_range (value: its gap [m])
  kStaticObstacle,                 ///< ... with v_olv < static_speed (value: its speed [m/s])
  kSlowerObstacle,                 ///< ... with v_olv < v_set - slower_margin, or static (value: speed [m/s])
  kFasterObstacle,                 ///< ... with v_olv >= v_set - faster_margin, not slower (value: speed [m/s])
  kObstacleWithinKeepDistance,     ///< ... with gap < keep_distance(v_ego) (value: keep_distance [m])
  kObstacleStoppedBeforeStopLine,  ///< a static OLV before an approached signalised line (value: its gap [m])
  kObstacleCrossedStopLineOnRed,   ///< the OLV is over an approached line that shows RED (value: line distance [m])
  kOvertakenObstacleBehind,        ///< (extension) the vehicle the DMM's own LLC overtook is the right FV, >= return_margin behind (value: its gap [m])
  // --- route-related
  kDestinationNear,                ///< destination_distance < destinationThreshold(v_ego) (value: distance [m])
  kDestinationBeyondSlowerObstacle,///< a moving slower OLV within keep_distance before the destination (value: OLV gap [m])
  kDestinationBeyondStaticObstacle,///< a static OLV before the destination (value: OLV gap [m])
  // --- V2X-related
  kLaneChangeRequest,              ///< an open (not yet handled) LAM request (value: its side, +1 left / -1 right)
  kApproachingStopLine,            ///< a signalised line 0 <= d <= stop_line_range ahead (value: d [m])
  kSignalRed,                      ///< the approached line's signal is RED (value: d [m])
  kSignalGreen,                    ///< the approached line's signal is GREEN (value: d [m])
  // --- gap-related (fig. 20)
  kLeftGapSafe,                    ///< gapSafe() on the left (value 0)
  kRightGapSafe,                   ///< gapSafe() on the right (value 0)
  // --- lane-change progress (only in LEFT / RIGHT_LANE_CHANGE)
  kLaneChangeCompleted,            ///< |target_offset| < done_offset (value: |target_offset| [m])
  kLaneChangeAbortCondition,       ///< abortCondition() on the change's side (value 0)
  kLaneChangeInhibited,            ///< (DMM memory) within retry_after_abort of an abort (value: seconds left [s])
  kCount                           ///< not an event: the number of events
};

constexpr std::size_t kEventCount = static_cast<std::size_t>(Event::kCount);

/// UPPER_SNAKE name ("LEFT_BOUNDARY_CROSSABLE", ...), used in logs.
const char* toString(Event e);

/// The classification of fig. 17 (plus the two groups 3.2.1 implies).
enum class EventGroup : std::uint8_t { kLane, kObstacle, kRoute, kV2x, kGap, kLaneChange };
EventGroup groupOf(Event e);
const char* toString(EventGroup g);

/// The events SET in one cycle, each with its value (see Event).
class EventSet {
 public:
  void set(Event e, double value = 0.0);
  void reset(Event e);
  bool has(Event e) const;
  /// The value of a SET event; 0 if it is RESET.
  double value(Event e) const;
  /// The SET events in enum order.
  std::vector<Event> events() const;
  std::size_t size() const;
  bool empty() const { return size() == 0; }
  /// The SET events' names joined with '|' ("" if none).
  std::string toString() const;

 private:
  std::array<bool, kEventCount> set_{};
  std::array<double, kEventCount> value_{};
};

/// One event that changed versus the previous cycle.
struct EventChange {
  Event event = Event::kCount;
  bool set = false;    ///< true: SET this cycle (was RESET); false: RESET this cycle (was SET)
  double value = 0.0;  ///< the new value when SET, the last value when RESET
};

/// The SET / RESET changes from `previous` to `current`, in enum order.
std::vector<EventChange> diffEvents(const EventSet& previous, const EventSet& current);

/// What the events need from the DMM's own memory (not from the world).
struct EventContext {
  bool lam_open = true;          ///< the LAM's key is not handled yet (not ACCEPTED / REFUSED / DONE / waiting after an abort)
  std::string overtaken_id;      ///< the vehicle the DMM's own completed LLC (condition 2) overtook; empty = none
  double inhibited_for = 0.0;    ///< [s] left of retry_after_abort (> 0: kLaneChangeInhibited)
};

// --- the definitions the events use (exposed for the tests and the docs)

/// The ego's set speed the OLV is compared with: min(speed_limit, cruise_speed);
/// cruise_speed alone if speed_limit <= 0 (unknown) [m/s].
double setSpeed(const Snapshot& s, const DmmParams& p);
/// keep_standstill + keep_time_gap * max(0, v_ego) [m].
double keepDistance(double ego_speed, const DmmParams& p);
/// max(destination_min, v^2 / (2 destination_decel)) + destination_margin [m].
double destinationThreshold(double ego_speed, const DmmParams& p);
/// The fig. 20 check to start a change to `side`: the lane exists and is
/// crossable; OLV gap >= olv_gap_min; LV gap >= gap_min + gap_time_front v_ego
/// and, if closing, gap / (v_ego - v_LV) >= gap_ttc_min; FV gap >= gap_min +
/// gap_time_rear v_FV and, if closing, gap / (v_FV - v_ego) >= gap_ttc_min.
/// An absent OLV / LV / FV satisfies its part.
bool gapSafe(const SideLane& side, const Neighbour& olv, double ego_speed, const DmmParams& p);
/// T15 / T19 condition 2, before the ego crossed the boundary: the target lane
/// is gone or not crossable, or its LV brakes with accel <= -abort_decel, or
/// LV gap < abort_gap_min + abort_gap_time v_ego, or FV gap < abort_gap_min +
/// abort_gap_time v_FV. After the boundary: never (finishing is safer).
bool abortCondition(const SideLane& target, bool crossed_boundary, double ego_speed, const DmmParams& p);

/// World Model Event generation for one cycle. `current` selects the
/// lane-change progress events (only in LEFT / RIGHT_LANE_CHANGE, for that
/// side). A stale snapshot (fresh == false) generates nothing.
EventSet generateEvents(const Snapshot& s, const DmmParams& p, State current, const EventContext& ctx = EventContext{});

}  // namespace dmm
}  // namespace coopdrive
