#pragma once
// The HMETC Decision Making Module (D3.3 3.2.1, fig. 16-19): World Model
// Events -> rule-based state machine (T1..T19) -> the feasible manoeuvre,
// plus the LAM flow of 3.2.2.1 and the object threat list. ROS-free; the
// ROS node turns a Decision into msg/Manoeuvre.msg. See docs/dmm.md.

// STL
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "coopdrive/dmm/events.hpp"
#include "coopdrive/dmm/params.hpp"
#include "coopdrive/dmm/snapshot.hpp"
#include "coopdrive/dmm/state.hpp"

namespace coopdrive {
namespace dmm {

// ------------------------------------------------------------ threat list

/// Reason bits of a Threat (msg/Threat.msg REASON_*).
constexpr std::uint8_t kReasonTtc = 1;       ///< ttc < threat_ttc
constexpr std::uint8_t kReasonDistance = 2;  ///< distance < threat_distance + threat_time_gap * v_ego

/// One entry of the object threat list (msg/Threat.msg).
struct Threat {
  std::string id;
  double distance = 0.0;     ///< [m] bumper gap (ahead along the path; behind for a change's FV)
  double ttc = -1.0;         ///< [s] gap / closing speed; < 0 = not closing
  bool joining = false;      ///< on a lane that joins the path ahead
  std::uint8_t reasons = 0;  ///< kReason* bits
};

/// The threat list: every path object (and, in LEFT / RIGHT_LANE_CHANGE before
/// the boundary is crossed, the OLV and the target lane's LV / FV; ids already
/// listed are not repeated) whose TTC < threat_ttc or whose gap <
/// threat_distance + threat_time_gap * v_ego. Sorted by TTC (not closing
/// last), then distance. Empty for a stale snapshot.
std::vector<Threat> threatList(const Snapshot& s, const DmmParams& p, State current);

// ------------------------------------------------------------ state machine

/// A guard: one numbered condition of one transition, a pure function of the
/// cycle's World Model Events.
using Guard = bool (*)(const EventSet&);

/// One row of the transition table: Tn condition c, from -> to.
struct Transition {
  std::uint8_t number = 0;     ///< 1..19
  std::uint8_t condition = 0;  ///< 1..3
  State from = State::kLaneKeep;
  State to = State::kLaneKeep;
  Guard guard = nullptr;
  const char* text = "";       ///< the condition, in short (for logs / docs)
};

/// The guards, one per numbered condition of 3.2.1 (docs/dmm.md lists them).
/// Condition 3 of T16 / T17 is our extension (return after an overtake).
namespace guards {
bool t1_1(const EventSet& e);
bool t2_1(const EventSet& e);
bool t2_2(const EventSet& e);
bool t2_3(const EventSet& e);
bool t3_1(const EventSet& e);
bool t3_2(const EventSet& e);
bool t3_3(const EventSet& e);
bool t3_4(const EventSet& e);  ///< our extension: the followed obstacle stopped, no change feasible
bool t4_1(const EventSet& e);
bool t5_1(const EventSet& e);
bool t5_2(const EventSet& e);
bool t6_1(const EventSet& e);
bool t6_2(const EventSet& e);
bool t6_3(const EventSet& e);
bool t7_1(const EventSet& e);
bool t8_1(const EventSet& e);
bool t9_1(const EventSet& e);
bool t10_1(const EventSet& e);
bool t11_1(const EventSet& e);
bool t12_1(const EventSet& e);
bool t12_2(const EventSet& e);
bool t13_1(const EventSet& e);
bool t13_2(const EventSet& e);
bool t14_1(const EventSet& e);
bool t14_2(const EventSet& e);
bool t15_1(const EventSet& e);
bool t15_2(const EventSet& e);
bool t16_1(const EventSet& e);
bool t16_2(const EventSet& e);
bool t16_3(const EventSet& e);
bool t17_1(const EventSet& e);
bool t17_2(const EventSet& e);
bool t17_3(const EventSet& e);
bool t18_1(const EventSet& e);
bool t18_2(const EventSet& e);
bool t19_1(const EventSet& e);
bool t19_2(const EventSet& e);
}  // namespace guards

/// All rows, in priority order: for the current state the first row whose
/// guard holds fires (at most one transition per cycle).
const std::vector<Transition>& transitionTable();

/// One cycle's decision (msg/Manoeuvre.msg).
struct Decision {
  State state = State::kLaneKeep;
  State previous_state = State::kLaneKeep;  ///< the state at the start of this cycle
  std::uint8_t transition = 0;  ///< T1..T19 fired this cycle, 0 = none
  std::uint8_t condition = 0;   ///< its numbered condition (1..3), 0 = none
  bool stale = false;           ///< the snapshot was not fresh: nothing generated, nothing fired
  std::string route_lane;       ///< the lane the ego drives on / changes from
  std::string target_lane;      ///< LEFT / RIGHT_LANE_CHANGE: the lane changed to; empty otherwise
  bool abort = false;           ///< the change aborted this cycle (T15 / T19 condition 2)
  // DISTANCE_KEEP / STOP_AND_GO / DESTINATION: the OLV within obstacle_range (empty id = none)
  std::string obstacle_id;
  double obstacle_gap = -1.0;   ///< [m], -1 = none
  double obstacle_speed = 0.0;  ///< [m/s]
  double keep_distance = 0.0;   ///< [m] the distance-keep threshold at the ego speed
  /// [m] where the front bumper stops, from it now: STOP_AND_GO behind a static
  /// OLV: max(0, gap - stop_standoff); DESTINATION, and DISTANCE_KEEP once the
  /// destination is near (the car ahead still before it): max(0, destination_distance);
  /// else (and S&G for a red light) -1.
  double stop_distance = -1.0;
  LamStatus lam_status = LamStatus::kNone;
  std::string lam_target_lane;
  EventSet events;                    ///< SET this cycle
  std::vector<EventChange> changes;   ///< SET / RESET versus the previous fresh cycle
  std::vector<Threat> threats;
  std::string eventsString() const { return events.toString(); }
};

/// The rule-based state machine of fig. 19 with its memory: the route lane,
/// the running change, the LAM keys handled, the overtaken vehicle and the
/// time of the last abort. Starts in LANE_KEEP.
class DecisionMaker {
 public:
  /// @param route_lane the lane the ego starts on; empty: taken from the first snapshot's ego_lane.
  /// @throws std::invalid_argument from params.validate().
  explicit DecisionMaker(const DmmParams& params, const std::string& route_lane = "");

  /// Forgets everything and restarts in `state` on `route_lane`. For
  /// LEFT / RIGHT_LANE_CHANGE `target_lane` is the lane being changed to.
  void reset(const std::string& route_lane, State state = State::kLaneKeep, const std::string& target_lane = "");

  /// One cycle: events, at most one transition, the LAM flow, the threat list.
  Decision step(const Snapshot& s);

  State state() const { return state_; }
  const std::string& routeLane() const { return route_lane_; }
  const DmmParams& params() const { return p_; }

 private:
  DmmParams p_;
  State state_ = State::kLaneKeep;
  std::string route_lane_, target_lane_;
  std::string change_lam_key_;        ///< the running change is for this LAM; empty: not a LAM change
  bool change_overtake_ = false;      ///< the running change is an LLC for an obstacle (condition 2)
  std::string change_obstacle_id_;    ///< ... that OLV
  std::string overtaken_id_;          ///< after such an LLC completed: the vehicle to return in front of
  double abort_t_ = 0.0;
  double change_t0_ = 0.0;            ///< when the running change started [s]
  bool aborted_ = false;
  std::map<std::string, LamStatus> lam_;  ///< per LAM key: ACCEPTED / REFUSED / DONE / ABORTED
  EventSet prev_events_;
  Decision last_;
};

}  // namespace dmm
}  // namespace coopdrive
