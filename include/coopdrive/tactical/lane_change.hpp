#pragma once

// STL
#include <string>
#include <vector>

namespace coopdrive {
namespace tactical {

/// Gap analysis and lane change (config/tactical.yaml `lane_change`), D3.3 3.1.3.1.
struct LaneChangeParams {
  double lane_half_width = 0.0;    ///< a vehicle is on the target lane within this |d| of its centre [m] (> 0)
  double range_ahead = 0.0;        ///< vehicles on the target lane this far ahead are considered [m] (> 0)
  double range_behind = 0.0;       ///< ... and this far behind [m] (> 0)
  double standstill_gap = 0.0;     ///< bumper gap kept on top of the headways [m] (>= 0)
  double start_headway_front = 0.0;///< time headway to the gap's preceding vehicle to start [s] (> 0)
  double start_headway_rear = 0.0; ///< time headway of the gap's following vehicle to start [s] (> 0)
  double w_distance = 0.0;         ///< gap cost per metre the ego must move to fit in [1/m] (>= 0)
  double w_speed = 0.0;            ///< gap cost per m/s of speed difference to the gap [s/m] (>= 0)
  double w_headway = 0.0;          ///< gap cost per 1/s of the inverse slack time of the gap [s] (>= 0)
  double switch_margin = 0.0;      ///< another gap must be this much cheaper (fraction) ... [-] (>= 0)
  double switch_time = 0.0;        ///< ... for this long before the choice changes [s] (>= 0)
  double merge_gain = 0.0;         ///< merging speed per metre to the gap's fitting position [1/s] (> 0)
  double fit_margin = 0.0;         ///< the fitting position lies this far inside the window [m] (>= 0)
                                   ///< (at most half its length): merging ends inside it, not at its edge
  double duration = 0.0;           ///< lateral transition time [s] (> 0)
  double min_transition_speed = 0.0; ///< transition length = max(v, this) * duration [m/s] (> 0)
  double transition_lat_accel = 0.0; ///< the speed along a transition keeps its peak a_lat below this [m/s^2] (> 0)
  double done_offset = 0.0;        ///< done when the ego is this close to the lane centre [m] (> 0)
  void validate() const;
};
LaneChangeParams loadLaneChangeParams(const std::string& path);

/// A vehicle on the target lane, along the target lane's route.
struct LaneObject {
  std::string id;
  double s = 0.0;       ///< centre [m]
  double speed = 0.0;   ///< [m/s]
  double length = 0.0;  ///< [m]
};

/// One gap of fig. 10: between a preceding (ahead) and a following vehicle on
/// the target lane; an empty id is an open end.
struct Gap {
  std::string preceding, following;
  double v_preceding = 0.0, v_following = 0.0;  ///< [m/s]
  /// Ego centre positions on the target lane that keep the start headways to
  /// both vehicles, at their speeds: [s_min, s_max] (empty if s_min > s_max).
  double s_min = 0.0, s_max = 0.0;
  double fit_s = 0.0;       ///< the nearest such position to the ego, fit_margin inside the window [m]
  bool feasible = false;    ///< the gap is long enough for the ego with the start headways
  double cost = 0.0;        ///< distance, speed and headway terms; +inf if not feasible
  bool sameAs(const Gap& o) const { return preceding == o.preceding && following == o.following; }
};

/// The gaps on the target lane around the ego, front to back, with their cost:
/// w_distance |fit_s - ego_s| + w_speed |v_gap - v_ego| + w_headway / slack,
/// v_gap the following vehicle's speed (else the preceding's, else v_ego),
/// slack the gap's spare time (s_max - s_min) / max(v_ego, 1).
std::vector<Gap> analyseGaps(const LaneChangeParams& p, double ego_s, double ego_speed, double ego_length,
                             std::vector<LaneObject> objects);

/// The lane change's phases: idle (none requested), merging (a gap is chosen,
/// the speed adapts, until the DMM says go), changing (following the
/// transition onto the target lane), aborting (back to the origin lane, on
/// the DMM's abort), done (on the target lane). Whether a change is feasible
/// and safe, and when it is refused, is the DMM's decision (docs/dmm.md).
enum class LaneChangeState { kIdle, kMerging, kChanging, kAborting, kDone };
const char* toString(LaneChangeState s);

/// What the OCP should follow (D3.3 3.1.3.1: the lane change reformulates it).
struct LaneChangeOutput {
  LaneChangeState state = LaneChangeState::kIdle;
  bool follow_target = false;     ///< the reference is the target lane's route (else the origin's)
  bool transition = false;        ///< a lateral transition is active on that route:
  double transition_s = 0.0;      ///< its start [m] on the followed route
  double transition_offset = 0.0; ///< the ego's offset there [m] (left > 0)
  double transition_length = 0.0; ///< [m]
  double merge_speed = 0.0;       ///< merging speed candidate [m/s], 0 = none
  double transition_speed = 0.0;  ///< [m/s] along the transition: sqrt(transition_lat_accel / peak curvature), 0 = none
  Gap gap;                        ///< the chosen gap (empty ids and cost 0 if none)
  int gap_index = -1;             ///< its place among `gaps` (0 = the frontmost)
  std::vector<Gap> gaps;          ///< this cycle's analysis
};

/// Gap choice with consistency and the lane change state machine of 3.1.3.1.
class LaneChanger {
 public:
  explicit LaneChanger(const LaneChangeParams& params);

  /// One cycle's view: the ego on the origin and on the target lane's route.
  struct Input {
    double t = 0.0;                      ///< [s]
    double speed = 0.0, ego_length = 0.0;///< [m/s], [m]
    double s_origin = 0.0, d_origin = 0.0;  ///< [m] on the origin lane's route
    double s_target = 0.0, d_target = 0.0;  ///< [m] on the target lane's route
    bool go = false;                     ///< the DMM decided the change (LEFT/RIGHT_LANE_CHANGE): start it now
    bool abort = false;                  ///< the DMM aborted it (T15/T19 condition 2)
    std::vector<LaneObject> target_objects;  ///< vehicles on the target lane (target route s)
  };

  /// Starts a change to another lane (ignored while one is running or done).
  void request(double t);
  /// Forgets the request (back to idle).
  void reset();
  LaneChangeState state() const { return state_; }
  LaneChangeOutput update(const Input& in);

 private:
  Gap choose(const Input& in, const std::vector<Gap>& gaps, int* index);
  double mergeSpeed(const Input& in, const Gap& g) const;

  LaneChangeParams p_;
  LaneChangeState state_ = LaneChangeState::kIdle;
  Gap chosen_;
  bool has_choice_ = false;
  double challenger_since_ = -1.0;
  Gap challenger_;
  double tr_s_ = 0.0, tr_d_ = 0.0, tr_len_ = 0.0;
};

}  // namespace tactical
}  // namespace coopdrive
