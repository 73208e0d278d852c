// tactical_decision: the speed candidates of 3.1.3 -> OcpRequest. On
// VehicleState and ObjectList of the same stamp.
#include <memory>

#include <ros/ros.h>

#include "coopdrive/ObjectList.h"
#include "coopdrive/OcpRequest.h"
#include "coopdrive/VehicleState.h"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/model/vehicle_geometry.hpp"
#include "coopdrive/tactical/speed_decision.hpp"
#include "av_context.hpp"
#include "ros_params.hpp"
#include "stamp_sync.hpp"

namespace coopdrive {
namespace nodes {

class TacticalDecisionRos {
 public:
  TacticalDecisionRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : decider_(tactical::loadSpeedParams(requireParam<std::string>(pnh, "tactical_config"))),
        sync_([this](const coopdrive::VehicleState& s, const coopdrive::ObjectList& o) { onCycle(s, o); }) {
    route_ = loadAvContext(pnh).route;
    ego_length_ = model::loadVehicleGeometry(requireParam<std::string>(pnh, "vehicle_urdf")).length;
    pub_ = nh.advertise<coopdrive::OcpRequest>("ocp_request", 10);
    state_sub_ = nh.subscribe<coopdrive::VehicleState>("vehicle_state", 10,
                                                       [this](const coopdrive::VehicleState::ConstPtr& m) { sync_.onA(m); });
    obj_sub_ = nh.subscribe<coopdrive::ObjectList>("objects", 10,
                                                   [this](const coopdrive::ObjectList::ConstPtr& m) { sync_.onB(m); });
  }

 private:
  void onCycle(const coopdrive::VehicleState& s, const coopdrive::ObjectList& objs) {
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.speed)) {
      ROS_ERROR_THROTTLE(1.0, "tactical_decision: non-finite vehicle state ignored");
      return;
    }
    const double ego_s = route_.path->centreLine().project({s.x, s.y});
    std::vector<tactical::RouteObject> ro;
    for (const auto& o : objs.objects)
      if (std::isfinite(o.s) && std::isfinite(o.d) && std::isfinite(o.speed)) ro.push_back({o.id, o.s, o.d, o.speed, o.length});
    const tactical::SpeedDecision d = decider_.decide(*route_.path, ego_s, s.speed, ego_length_, ro);
    coopdrive::OcpRequest r;
    r.header = s.header;
    r.desired_speed = d.desired_speed;
    r.speed_source = d.source;
    r.speed_limit = d.speed_limit;
    r.headway_speed = d.headway_speed;
    r.comfort_speed = d.comfort_speed;
    for (const auto& l : route_.lanes)
      if (ego_s >= l.s_begin && ego_s < l.s_end) r.reference_lane = l.lane;
    pub_.publish(r);
  }

  tactical::SpeedDecider decider_;
  StampSync<coopdrive::VehicleState, coopdrive::ObjectList> sync_;
  map::Route route_;
  double ego_length_ = 0.0;
  ros::Publisher pub_;
  ros::Subscriber state_sub_, obj_sub_;
};

}  // namespace nodes
}  // namespace coopdrive

int main(int argc, char** argv) {
  ros::init(argc, argv, "tactical_decision");
  ros::NodeHandle nh, pnh("~");
  try {
    coopdrive::nodes::TacticalDecisionRos node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    return coopdrive::nodes::failAtStart("tactical_decision", e);
  }
  return 0;
}
