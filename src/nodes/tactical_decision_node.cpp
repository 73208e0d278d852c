// tactical_decision: the speed candidates of 3.1.3 and the lane change's
// gap analysis and execution (3.1.3.1) -> OcpRequest, following the DMM's
// manoeuvre (docs/dmm.md). On VehicleState, ObjectList and Manoeuvre of the
// same stamp. Read -> world::WorldModel + tactical cores -> publish.
#include <memory>

#include <ros/ros.h>

#include "coopdrive/GlosaAdvice.h"
#include "coopdrive/Manoeuvre.h"
#include "coopdrive/ObjectList.h"
#include "coopdrive/OcpRequest.h"
#include "coopdrive/SignalState.h"
#include "coopdrive/VehicleState.h"
#include "coopdrive/common/yaml.hpp"
#include "coopdrive/model/vehicle_geometry.hpp"
#include "coopdrive/tactical/lane_change.hpp"
#include "coopdrive/tactical/speed_decision.hpp"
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
      : cfg_(requireParam<std::string>(pnh, "tactical_config")),
        decider_(tactical::loadSpeedParams(cfg_)),
        lc_params_(tactical::loadLaneChangeParams(cfg_)),
        changer_(lc_params_),
        sync_([this](const coopdrive::VehicleState& s, const coopdrive::ObjectList& o, const coopdrive::Manoeuvre& m) {
          onCycle(s, o, m);
        }) {
    const AvContext ctx = loadAvContext(pnh);
    origin_lane_ = ctx.depart_lane_id;
    const model::VehicleGeometry g = model::loadVehicleGeometry(requireParam<std::string>(pnh, "vehicle_urdf"));
    ego_length_ = g.length;
    front_offset_ = g.front_offset;
    world_ = std::make_unique<world::WorldModel>(ctx.variants, loadWorldParams(cfg_, g));
    glosa_sub_ = nh.subscribe<coopdrive::GlosaAdvice>(
        "v2x/glosa", 100, [this](const coopdrive::GlosaAdvice::ConstPtr& m) { world_->receiveGlosa(toWorld(*m)); });
    signal_sub_ = nh.subscribe<coopdrive::SignalState>("/sumo/signals", 100, [this](const coopdrive::SignalState::ConstPtr& m) {
      world_->observeSignal(m->id, {m->state, m->header.stamp.toSec()});
    });
    pub_ = nh.advertise<coopdrive::OcpRequest>("ocp_request", 10);
    state_sub_ = nh.subscribe<coopdrive::VehicleState>(
        "vehicle_state", 10, [this](const coopdrive::VehicleState::ConstPtr& m) { sync_.on<0>(m); });
    obj_sub_ = nh.subscribe<coopdrive::ObjectList>("objects", 10,
                                                   [this](const coopdrive::ObjectList::ConstPtr& m) { sync_.on<1>(m); });
    man_sub_ = nh.subscribe<coopdrive::Manoeuvre>("manoeuvre", 10,
                                                  [this](const coopdrive::Manoeuvre::ConstPtr& m) { sync_.on<2>(m); });
  }

 private:
  using M = coopdrive::Manoeuvre;

  /// The lane change as the DMM has it: a pending LAM lets the changer merge
  /// (adapt the speed to the chosen gap); LEFT/RIGHT_LANE_CHANGE is its go;
  /// leaving that state without completing it is an abort; the DMM's
  /// route_lane becoming the target lane is its completion.
  tactical::LaneChangeOutput laneChange(double t, const coopdrive::VehicleState& s, const M& m) {
    const bool changing = m.state == M::LEFT_LANE_CHANGE || m.state == M::RIGHT_LANE_CHANGE;
    // The DMM completed the change (T15 / T19 condition 1: the ego is near
    // the target lane's centre): the transition is still followed to its end
    // (a switch of the reference mid-transition is a lateral jerk), then the
    // target lane is ours; a new request waits until then.
    const bool completed = changer_.state() != tactical::LaneChangeState::kIdle && m.route_lane == target_lane_;
    const std::string want =
        completed ? target_lane_
                  : changing ? m.target_lane : (m.lam_status == M::LAM_PENDING ? m.lam_target_lane : "");
    if (changer_.state() == tactical::LaneChangeState::kIdle) {
      if (world_->variants().carries(m.route_lane)) origin_lane_ = m.route_lane;
      if (!want.empty() && want != origin_lane_ && world_->variants().carries(want)) {
        target_lane_ = want;
        changer_.request(t);
      }
    } else if (changer_.state() == tactical::LaneChangeState::kMerging && want != target_lane_) {
      changer_.reset();  // refused, or the request is gone
    }
    tactical::LaneChangeOutput lc;
    if (changer_.state() == tactical::LaneChangeState::kIdle) return lc;
    const world::Frenet eo = world_->egoOn(origin_lane_), et = world_->egoOn(target_lane_);
    tactical::LaneChanger::Input in;
    in.t = t;
    in.speed = s.speed;
    in.ego_length = ego_length_;
    in.s_origin = eo.s;
    in.d_origin = eo.d;
    in.s_target = et.s;
    in.d_target = et.d;
    in.go = (changing && m.target_lane == target_lane_) || completed;
    in.abort = !changing && !completed && changer_.state() == tactical::LaneChangeState::kChanging;
    for (std::size_t i = 0; i < world_->objects().size(); ++i) {
      const world::Frenet f = world_->objectOn(i, target_lane_);
      const world::Object& o = world_->objects()[i];
      if (std::abs(f.d) <= lc_params_.lane_half_width) in.target_objects.push_back({o.id, f.s, o.speed, o.length});
    }
    lc = changer_.update(in);
    if (lc.state == tactical::LaneChangeState::kDone) {
      ROS_INFO("tactical_decision: lane change to %s done at t=%.1f", target_lane_.c_str(), t);
      changer_.reset();
      origin_lane_ = target_lane_;  // the DMM's route lane already
      lc.follow_target = false;     // reported once as done (kpi.json lane_change), on the new lane
    } else if (lc.state == tactical::LaneChangeState::kMerging && want.empty()) {
      changer_.reset();  // back from an abort with nothing pending
    }
    return lc;
  }

  void onCycle(const coopdrive::VehicleState& s, const coopdrive::ObjectList& objs, const M& m) {
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.speed)) {
      ROS_ERROR_THROTTLE(1.0, "tactical_decision: non-finite vehicle state ignored");
      return;
    }
    const double t = s.header.stamp.toSec();
    world_->update({t, s.x, s.y, s.speed}, toWorld(objs));
    const tactical::LaneChangeOutput lc = laneChange(t, s, m);
    const bool on_target = lc.follow_target;
    const std::string& lane = on_target ? target_lane_ : origin_lane_;
    const map::Route& route = world_->route(lane);
    const world::Frenet ego = world_->egoOn(lane);
    const bool between = lc.state == tactical::LaneChangeState::kChanging || lc.state == tactical::LaneChangeState::kAborting;

    const world::LateralPlan plan{lc.transition_s, lc.transition_offset, lc.transition_length};
    const std::vector<tactical::RouteObject> ro = world_->pathObjects(
        lane, between ? (on_target ? origin_lane_ : target_lane_) : "", between, lc.transition ? &plan : nullptr);
    std::optional<tactical::StopLineInput> stop = world_->stopLineInput(lane);
    if (stop) {
      const world::StopLineView v = world_->nextSignal(lane);
      stop->front_crossed_on_green =
          crossing_.update(v.line->tl + "|" + v.line->lane, stop->s, ego.s + front_offset_, stop->red && !stop->amber);
    }
    tactical::CooperativeSpeeds coop;
    coop.merge = lc.merge_speed;
    if (lc.transition_speed > 0.0 && (coop.merge <= 0.0 || lc.transition_speed < coop.merge)) coop.merge = lc.transition_speed;
    // The DMM's stop point: behind a static obstacle (STOP_AND_GO) or at the destination.
    tactical::ManoeuvreStop ms;
    if (m.stop_distance >= 0.0 && (m.state == M::STOP_AND_GO || m.state == M::DESTINATION) && !between) {
      ms.kind = m.state == M::DESTINATION ? tactical::ManoeuvreStop::Kind::kDestination
                                          : tactical::ManoeuvreStop::Kind::kObstacle;
      ms.front_s = ego.s + front_offset_ + m.stop_distance;
    }
    const tactical::SpeedDecision d =
        decider_.decide(*route.path, ego.s, s.speed, ego_length_, ro, front_offset_, stop ? &*stop : nullptr, coop, ms);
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
    r.reference_lane = world::laneAt(route, ego.s);
    r.route_lane = lane;
    if (lc.transition) {
      r.transition_s = lc.transition_s;
      r.transition_offset = lc.transition_offset;
      r.transition_length = lc.transition_length;
    }
    r.lane_change_state = tactical::toString(lc.state);
    r.target_lane = lc.state == tactical::LaneChangeState::kIdle ? "" : target_lane_;
    r.gap_index = lc.gap_index;
    r.gap_preceding = lc.gap.preceding;
    r.gap_following = lc.gap.following;
    r.gap_cost = std::isfinite(lc.gap.cost) ? lc.gap.cost : -1.0;
    pub_.publish(r);
  }

  std::string cfg_;
  tactical::SpeedDecider decider_;
  tactical::LaneChangeParams lc_params_;
  tactical::LaneChanger changer_;
  tactical::CrossingMemory crossing_;
  StampSync<coopdrive::VehicleState, coopdrive::ObjectList, coopdrive::Manoeuvre> sync_;
  std::unique_ptr<world::WorldModel> world_;
  std::string origin_lane_, target_lane_;
  double ego_length_ = 0.0, front_offset_ = 0.0;
  ros::Publisher pub_;
  ros::Subscriber state_sub_, obj_sub_, man_sub_, glosa_sub_, signal_sub_;
};

}  // namespace nodes
}  // namespace coopdrive

int main(int argc, char** argv) {
  return coopdrive::nodes::runNode<coopdrive::nodes::TacticalDecisionRos>(argc, argv, "tactical_decision");
}
