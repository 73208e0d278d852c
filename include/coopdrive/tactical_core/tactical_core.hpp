#pragma once
// The tactical decision of one cycle (D3.3 3.1.3), ROS-free: it follows the
// DMM's manoeuvre (docs/dmm.md) over the world model. The node reads its
// messages into world::WorldModel and a ManoeuvreInput, calls cycle(), and
// publishes the Request as an OcpRequest.

// STL
#include <cstdint>
#include <string>

#include "coopdrive/dmm/state.hpp"
#include "coopdrive/tactical/lane_change.hpp"
#include "coopdrive/tactical/speed_decision.hpp"
#include "coopdrive/world/world_model.hpp"

namespace coopdrive {
namespace tactical {

/// What the tactical takes from the DMM's Manoeuvre (msg/Manoeuvre.msg).
struct ManoeuvreInput {
  dmm::State state = dmm::State::kLaneKeep;
  std::string route_lane;     ///< the lane the DMM has the ego on (the origin during a change)
  std::string target_lane;    ///< LEFT / RIGHT_LANE_CHANGE: the lane changed to
  dmm::LamStatus lam_status = dmm::LamStatus::kNone;
  std::string lam_target_lane;
  double stop_distance = -1.0;  ///< [m] the DMM's front-bumper stop, from it now (dmm::Decision::stop_distance), -1 = none
};

/// The platoon logic's word for this cycle (platoon::Output): its speed
/// candidate and, in CLOSE / GAP, the time headway to keep to the predecessor.
struct PlatoonCommand {
  double speed = 0.0;        ///< [m/s] 0 = none
  std::string predecessor;   ///< empty = not following in a platoon
  double headway = 0.0;      ///< [s] 0 = the usual time headway
};

/// One cycle's reformulation of the OCP (msg/OcpRequest.msg).
struct Request {
  SpeedDecision speed;
  LaneChangeOutput lane_change;
  std::string route_lane;      ///< the route variant the OCP follows
  std::string reference_lane;  ///< the SUMO lane the ego is on along it
  std::string target_lane;     ///< the lane change's target, empty if none
};

/// Gap selection, merging and the transition of a lane change the DMM
/// decided; the speed arbitration with the DMM's stop points.
/// - a pending LAM (lam_status PENDING): the changer merges (picks the gap,
///   adapts the speed);
/// - LEFT / RIGHT_LANE_CHANGE: the transition starts (the DMM's go);
/// - leaving that state before completing, while not across the boundary: abort;
/// - the DMM's route_lane becoming the target lane (T15 / T19 condition 1):
///   the transition is followed to its end, then the target lane is the
///   ego's; a new request waits until then;
/// - STOP_AND_GO / DESTINATION with a stop distance: a stop point there.
class TacticalCore {
 public:
  TacticalCore(const SpeedParams& sp, const LaneChangeParams& lp, std::string depart_lane, double ego_length,
               double front_offset);
  /// One cycle on the world's current update (world::WorldModel::update done).
  Request cycle(world::WorldModel& w, const ManoeuvreInput& m, const PlatoonCommand& platoon = {});
  const std::string& originLane() const { return origin_lane_; }
  /// The route variant the last cycle's request followed (the depart lane's before the first).
  const std::string& routeLane() const { return route_lane_; }

 private:
  LaneChangeOutput laneChange(world::WorldModel& w, const ManoeuvreInput& m);

  SpeedParams sp_;
  SpeedDecider decider_;
  LaneChangeParams lc_params_;
  LaneChanger changer_;
  CrossingMemory crossing_;
  std::string origin_lane_, target_lane_, route_lane_;
  double ego_length_ = 0.0, front_offset_ = 0.0;
};

}  // namespace tactical
}  // namespace coopdrive
