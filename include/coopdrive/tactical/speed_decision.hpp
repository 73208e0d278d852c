#pragma once

// STL
#include <limits>
#include <string>
#include <vector>

#include "coopdrive/common/reference_path.hpp"
#include "coopdrive/world/perception.hpp"

namespace coopdrive {
namespace tactical {

/// Parameters of the speed candidates (config/tactical.yaml), D3.3 3.1.3.
struct SpeedParams {
  double max_lateral_accel = 0.0;  ///< lateral comfort a_lat,max [m/s^2] (> 0), D3.3: 2
  double curvature_lookahead = 0.0;///< how far ahead curvature limits the speed [m] (>= 0)
  double curvature_step = 0.0;     ///< sampling of that look-ahead [m] (> 0)
  double comfort_decel = 0.0;      ///< a curve ahead at distance d allows sqrt(v_c^2 + 2 a d) [m/s^2] (> 0)
  double time_headway = 0.0;       ///< desired time headway to the vehicle ahead [s] (> 0)
  double standstill_gap = 0.0;     ///< gap kept at standstill [m] (>= 0)
  double headway_gain = 0.0;       ///< speed per metre of gap error [1/s] (> 0)
  double lane_half_width = 0.0;    ///< a vehicle counts as in the ego lane within this |d| [m] (> 0)
  double front_range = 0.0;        ///< vehicles farther ahead are ignored [m] (> 0)
  double stop_decel = 0.0;         ///< deceleration of the stop-point profile [m/s^2] (> 0)
  double max_stop_decel = 0.0;     ///< an amber light is run when stopping needs more [m/s^2] (>= stop_decel)
  /// ... with the braking built up at this jerk (the planner's ocp.max_jerk):
  /// stopping from v at a peak a takes v^2 / (2a) + v a / (2j) [m/s^3] (> 0)
  double stop_jerk = 0.0;
  double stop_margin = 0.0;        ///< the front bumper stops this far before the line [m] (>= 0)
  double advice_timeout = 0.0;     ///< advice older than this is absent [s] (> 0)
  double glosa_arrival_margin = 0.0; ///< inside a zone, aim at the line this long after green [s] (> 0)
  /// A red's stop point binds the plan until this long after its latest end
  /// from the advice [s] (>= 0, < advice_timeout): the light seen lags the
  /// SPaT by a step or two, and a plan that reached the stop point as the red
  /// ended braked hard when the green was seen a cycle late.
  double red_end_margin = 0.0;
  /// The safe distance to the vehicle ahead: were it to brake at leader_decel
  /// now, the ego must be able to stand standstill_gap behind it. When that
  /// needs more than follow_stop_decel (a close cut-in, a leader braking into
  /// a queue), the point becomes a hard stop point for the planner, which
  /// otherwise ramps a lower v_des down at its comfort rate only.
  double leader_decel = 0.0;       ///< [m/s^2] (> 0)
  double follow_stop_decel = 0.0;  ///< [m/s^2] (> 0)
  void validate() const;
};
SpeedParams loadSpeedParams(const std::string& path);


/// The perception types are the world model's (coopdrive/world/perception.hpp).
using RouteObject = world::RouteObject;
using StopLineInput = world::StopLineInput;

/// How the front bumper crossed the stop line it is at. The light is what
/// the car observed in the cycle its front first reached the line: at green
/// or amber the car may clear the junction; at red (it crept over, or the
/// plant overshot) it must not go on until an observed green.
class CrossingMemory {
 public:
  /// @param line_key identifies the stop line (signal + ingress lane); a new key forgets the old line
  /// @param line_s, front_s the line and the front bumper on the route [m]
  /// @param observed_red the light observed red (amber is not red here) this cycle
  /// @return true iff the front is over the line and crossed it at green or amber
  bool update(const std::string& line_key, double line_s, double front_s, bool observed_red);

 private:
  std::string key_;
  bool crossed_ = false, on_green_ = false;
};

/// Candidates that other tactical parts compute (0 = none): the merging speed
/// of a lane change (LaneChanger) and the platoon speed (the platoon issue).
struct CooperativeSpeeds {
  double merge = 0.0;    ///< [m/s]
  double platoon = 0.0;  ///< [m/s]
  /// In a platoon (CLOSE / GAP distance, fresh messages): the predecessor's
  /// id and the time headway to keep to it (platoon::Output::headway_target),
  /// which replaces time_headway in the headway candidate for that vehicle.
  std::string platoon_predecessor;
  double platoon_headway = 0.0;  ///< [s] (> 0 to apply)
};

/// A stop point the DMM's manoeuvre sets (docs/dmm.md): STOP_AND_GO behind
/// a static obstacle, DESTINATION at arrival_pos.
struct ManoeuvreStop {
  enum class Kind { kNone, kObstacle, kDestination };
  Kind kind = Kind::kNone;
  double front_s = 0.0;  ///< [m] on the route: where the front bumper stops
};

/// Which candidate is v_des.
enum class SpeedSource { kSpeedLimit, kAglosa, kLateralComfort, kHeadway, kMerging, kPlatoon, kStopPoint, kObstacleStop,
                         kDestination };
/// speed_limit | aglosa | lateral_comfort | headway | merging | platoon | stop_point | obstacle_stop | destination
const char* toString(SpeedSource s);

/// The candidates and the winner (the OcpRequest's content).
struct SpeedDecision {
  double desired_speed = 0.0;  ///< v_des [m/s], the minimum of the candidates
  SpeedSource source = SpeedSource::kSpeedLimit;  ///< the winner
  double speed_limit = 0.0;    ///< candidate [m/s]
  double headway_speed = 0.0;  ///< candidate [m/s], 0 = no vehicle ahead
  double comfort_speed = 0.0;  ///< candidate [m/s]
  std::string front_id;        ///< the vehicle ahead in the ego lane, empty if none
  double front_gap = 0.0;      ///< bumper-to-bumper gap to it [m]
  double aglosa_speed = 0.0;   ///< candidate [m/s], 0 = no advice for where the ego is
  double stop_speed = 0.0;     ///< candidate [m/s] of the stop-point profile
  double stop_s = -1.0;        ///< hard stop point for the planner [m] (CoG), < 0 = none
  /// [s] from now: stop_s binds the plan until then only (a red light's stop
  /// point with the red's latest end from the advice, StopLineInput::red_until,
  /// plus red_end_margin);
  /// +inf = throughout. The stop point itself stays until a green is seen.
  double stop_until = std::numeric_limits<double>::infinity();
  bool follow_stop = false;    ///< stop_s is the safe distance behind the vehicle ahead (SpeedParams::leader_decel)
  double manoeuvre_speed = 0.0;///< candidate [m/s] of the DMM's stop point (ManoeuvreStop), 0 = none
  double merge_speed = 0.0;    ///< candidate [m/s], 0 = none
  double platoon_speed = 0.0;  ///< candidate [m/s], 0 = none
  /// The AGLOSA speed was above the headway speed: the advice conflicts with
  /// the safe distance to the vehicle ahead and is not followed (3.2.2.1).
  bool advice_rejected = false;
};

/// The speed candidates of D3.3 3.1.3: the limit, the AGLOSA zone speed, the
/// lateral comfort speed from the curvature ahead, the front vehicle's
/// time-headway speed, the merging and platoon speeds, and on red a stop-point
/// profile; v_des is their minimum and `source` names the winner.
///
/// Safety invariant above the arbitration: while the light the car observes
/// for its lane is red, a stop point holds before the line. It is lifted only
/// by an observed green, by an amber at which stopping would need more than
/// max_stop_decel, or for a front that crossed the line at green or amber
/// (clear the junction). Advice never lifts it: it only shapes the approach.
class SpeedDecider {
 public:
  explicit SpeedDecider(const SpeedParams& params);
  /// @param ego_s, ego_speed, ego_length: the ego on its route [m], [m/s], [m]
  /// @param front_offset CoG to front bumper [m]; `stop` the next stop line, if any.
  SpeedDecision decide(const common::ReferencePath& path, double ego_s, double ego_speed, double ego_length,
                       const std::vector<RouteObject>& objects, double front_offset = 0.0,
                       const StopLineInput* stop = nullptr, const CooperativeSpeeds& coop = {},
                       const ManoeuvreStop& manoeuvre = {}) const;

 private:
  SpeedParams p_;
};

}  // namespace tactical
}  // namespace coopdrive
