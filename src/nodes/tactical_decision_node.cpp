// tactical_decision: the speed candidates of 3.1.3 -> OcpRequest. On
// VehicleState and ObjectList of the same stamp.
#include <map>
#include <memory>

#include <ros/ros.h>

#include "coopdrive/GlosaAdvice.h"
#include "coopdrive/ObjectList.h"
#include "coopdrive/SignalState.h"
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
    const model::VehicleGeometry g = model::loadVehicleGeometry(requireParam<std::string>(pnh, "vehicle_urdf"));
    ego_length_ = g.length;
    front_offset_ = g.front_offset;
    advice_timeout_ = tactical::loadSpeedParams(requireParam<std::string>(pnh, "tactical_config")).advice_timeout;
    glosa_sub_ = nh.subscribe<coopdrive::GlosaAdvice>("v2x/glosa", 100, [this](const coopdrive::GlosaAdvice::ConstPtr& m) {
      advice_[m->ingress_lane] = m;
    });
    signal_sub_ = nh.subscribe<coopdrive::SignalState>("/sumo/signals", 100, [this](const coopdrive::SignalState::ConstPtr& m) {
      signals_[m->id] = m;
    });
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
    // The next signalised stop line on the route: the light as seen, the advice as received.
    tactical::StopLineInput stop;
    const tactical::StopLineInput* stop_ptr = nullptr;
    const double t = s.header.stamp.toSec();
    for (const auto& sl : route_.stop_lines) {
      if (sl.s + front_offset_ < ego_s) continue;  // passed (the front is beyond it)
      stop.s = sl.s;
      const auto sig = signals_.find(sl.tl);
      if (sig != signals_.end() && sl.link_index >= 0 &&
          sl.link_index < static_cast<int>(sig->second->state.size()) &&
          t - sig->second->header.stamp.toSec() <= advice_timeout_) {
        const char c = sig->second->state[sl.link_index];
        stop.signal_known = true;
        stop.amber = c == 'y' || c == 'Y';
        stop.red = stop.amber || c == 'r' || c == 'R' || c == 's';
      } else {
        stop.signal_known = true;  // unseen light: treated as red (safe without it)
        stop.red = true;
      }
      const auto adv = advice_.find(sl.lane);
      if (adv != advice_.end() && adv->second->intersection_id == sl.tl &&
          t - adv->second->header.stamp.toSec() <= advice_timeout_) {
        const auto& a = *adv->second;
        stop.advice = true;
        stop.green_start = a.phase == coopdrive::GlosaAdvice::PHASE_RED ? a.likely_end_time - t : 1e9;
        for (const auto& z : a.zones) stop.zones.push_back({{z.from, z.to}, z.speed});
      }
      stop_ptr = &stop;
      break;
    }
    const tactical::SpeedDecision d = decider_.decide(*route_.path, ego_s, s.speed, ego_length_, ro, front_offset_, stop_ptr);
    coopdrive::OcpRequest r;
    r.header = s.header;
    r.desired_speed = d.desired_speed;
    r.speed_source = d.source;
    r.speed_limit = d.speed_limit;
    r.headway_speed = d.headway_speed;
    r.comfort_speed = d.comfort_speed;
    r.aglosa_speed = d.aglosa_speed;
    r.stop_speed = d.stop_speed;
    r.stop_s = d.stop_s;
    for (const auto& l : route_.lanes)
      if (ego_s >= l.s_begin && ego_s < l.s_end) r.reference_lane = l.lane;
    pub_.publish(r);
  }

  tactical::SpeedDecider decider_;
  StampSync<coopdrive::VehicleState, coopdrive::ObjectList> sync_;
  map::Route route_;
  double ego_length_ = 0.0, front_offset_ = 0.0, advice_timeout_ = 0.0;
  std::map<std::string, coopdrive::GlosaAdvice::ConstPtr> advice_;
  std::map<std::string, coopdrive::SignalState::ConstPtr> signals_;
  ros::Publisher pub_;
  ros::Subscriber state_sub_, obj_sub_, glosa_sub_, signal_sub_;
};

}  // namespace nodes
}  // namespace coopdrive

int main(int argc, char** argv) {
  return coopdrive::nodes::runNode<coopdrive::nodes::TacticalDecisionRos>(argc, argv, "tactical_decision");
}
