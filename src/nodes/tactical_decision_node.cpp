// tactical_decision: the speed candidates of 3.1.3 and the lane change's
// gap analysis and execution (3.1.3.1) -> OcpRequest, following the DMM's
// manoeuvre (docs/dmm.md). On VehicleState, ObjectList and Manoeuvre of the
// same stamp. Read -> world::WorldModel + tactical::TacticalCore -> publish.
#include <memory>

#include <ros/ros.h>

#include "coopdrive/GlosaAdvice.h"
#include "coopdrive/Manoeuvre.h"
#include "coopdrive/ObjectList.h"
#include "coopdrive/OcpRequest.h"
#include "coopdrive/SignalState.h"
#include "coopdrive/VehicleState.h"
#include "coopdrive/model/vehicle_geometry.hpp"
#include "coopdrive/tactical/tactical_core.hpp"
#include "coopdrive/world/world_model.hpp"
#include "av_context.hpp"
#include "ros_params.hpp"
#include "stamp_sync.hpp"
#include "world_io.hpp"

namespace coopdrive {
namespace nodes {

class TacticalDecisionRos {
 public:
  TacticalDecisionRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : sync_([this](const coopdrive::VehicleState& s, const coopdrive::ObjectList& o, const coopdrive::Manoeuvre& m) {
          onCycle(s, o, m);
        }) {
    const std::string cfg = requireParam<std::string>(pnh, "tactical_config");
    const AvContext ctx = loadAvContext(pnh);
    const model::VehicleGeometry g = model::loadVehicleGeometry(requireParam<std::string>(pnh, "vehicle_urdf"));
    core_ = std::make_unique<tactical::TacticalCore>(tactical::loadSpeedParams(cfg), tactical::loadLaneChangeParams(cfg),
                                                     ctx.depart_lane_id, g.length, g.front_offset);
    world_ = std::make_unique<world::WorldModel>(ctx.variants, loadWorldParams(cfg, g));
    glosa_sub_ = nh.subscribe<coopdrive::GlosaAdvice>(
        "v2x/glosa", 100, [this](const coopdrive::GlosaAdvice::ConstPtr& m) { world_->receiveGlosa(toWorld(*m)); });
    signal_sub_ = nh.subscribe<coopdrive::SignalState>("/sumo/signals", 100, [this](const coopdrive::SignalState::ConstPtr& m) {
      world_->observeSignal(m->id, {m->state, m->header.stamp.toSec()});
    });
    pub_ = nh.advertise<coopdrive::OcpRequest>("ocp_request", 10);
    sync_.onRepeat([this] {
      if (last_) pub_.publish(*last_);
    });
    state_sub_ = nh.subscribe<coopdrive::VehicleState>(
        "vehicle_state", 10, [this](const coopdrive::VehicleState::ConstPtr& m) { sync_.on<0>(m); });
    obj_sub_ = nh.subscribe<coopdrive::ObjectList>("objects", 10,
                                                   [this](const coopdrive::ObjectList::ConstPtr& m) { sync_.on<1>(m); });
    man_sub_ = nh.subscribe<coopdrive::Manoeuvre>("manoeuvre", 10,
                                                  [this](const coopdrive::Manoeuvre::ConstPtr& m) { sync_.on<2>(m); });
  }

 private:
  void onCycle(const coopdrive::VehicleState& s, const coopdrive::ObjectList& objs, const coopdrive::Manoeuvre& m) {
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.speed)) {
      ROS_ERROR_THROTTLE(1.0, "tactical_decision: non-finite vehicle state ignored");
      return;
    }
    if (m.state > coopdrive::Manoeuvre::DESTINATION || m.lam_status > coopdrive::Manoeuvre::LAM_ABORTED) {
      ROS_ERROR_THROTTLE(1.0, "tactical_decision: a Manoeuvre with unknown state %d / LAM status %d ignored", m.state,
                         m.lam_status);
      return;
    }
    world_->update({s.header.stamp.toSec(), s.x, s.y, s.speed}, toWorld(objs));
    tactical::ManoeuvreInput in;
    in.state = static_cast<dmm::State>(m.state);
    in.route_lane = m.route_lane;
    in.target_lane = m.target_lane;
    in.lam_status = static_cast<dmm::LamStatus>(m.lam_status);
    in.lam_target_lane = m.lam_target_lane;
    in.stop_distance = m.stop_distance;
    const std::string before = core_->originLane();
    const tactical::Request q = core_->cycle(*world_, in);
    if (q.lane_change.state == tactical::LaneChangeState::kDone)
      ROS_INFO("tactical_decision: lane change %s -> %s done at t=%.1f", before.c_str(), q.route_lane.c_str(),
               s.header.stamp.toSec());
    const tactical::SpeedDecision& d = q.speed;
    const tactical::LaneChangeOutput& lc = q.lane_change;
    coopdrive::OcpRequest r;
    r.header = s.header;
    r.desired_speed = d.desired_speed;
    r.speed_source = tactical::toString(d.source);
    r.speed_limit = d.speed_limit;
    r.headway_speed = d.headway_speed;
    r.comfort_speed = d.comfort_speed;
    r.aglosa_speed = d.aglosa_speed;
    r.stop_speed = d.stop_speed > 0.0 || d.manoeuvre_speed <= 0.0 ? d.stop_speed : d.manoeuvre_speed;
    r.stop_s = d.stop_s;
    r.merge_speed = d.merge_speed;
    r.platoon_speed = d.platoon_speed;
    r.advice_rejected = d.advice_rejected;
    r.reference_lane = q.reference_lane;
    r.route_lane = q.route_lane;
    if (lc.transition) {
      r.transition_s = lc.transition_s;
      r.transition_offset = lc.transition_offset;
      r.transition_length = lc.transition_length;
    }
    r.lane_change_state = tactical::toString(lc.state);
    r.target_lane = q.target_lane;
    r.gap_index = lc.gap_index;
    r.gap_preceding = lc.gap.preceding;
    r.gap_following = lc.gap.following;
    r.gap_cost = std::isfinite(lc.gap.cost) ? lc.gap.cost : -1.0;
    last_ = boost::make_shared<coopdrive::OcpRequest>(r);
    pub_.publish(r);
  }

  StampSync<coopdrive::VehicleState, coopdrive::ObjectList, coopdrive::Manoeuvre> sync_;
  std::unique_ptr<tactical::TacticalCore> core_;
  std::unique_ptr<world::WorldModel> world_;
  boost::shared_ptr<coopdrive::OcpRequest> last_;
  ros::Publisher pub_;
  ros::Subscriber state_sub_, obj_sub_, man_sub_, glosa_sub_, signal_sub_;
};

}  // namespace nodes
}  // namespace coopdrive

int main(int argc, char** argv) {
  return coopdrive::nodes::runNode<coopdrive::nodes::TacticalDecisionRos>(argc, argv, "tactical_decision");
}
