// tactical_decision: the speed candidates of 3.1.3 and the LAM lane change
// (gap analysis, 3.1.3.1) -> OcpRequest. On VehicleState and ObjectList of
// the same stamp.
#include <limits>
#include <map>
#include <memory>
#include <set>

#include <ros/ros.h>

#include "coopdrive/GlosaAdvice.h"
#include "coopdrive/LaneAdvice.h"
#include "coopdrive/ObjectList.h"
#include "coopdrive/SignalState.h"
#include "coopdrive/OcpRequest.h"
#include "coopdrive/VehicleState.h"
#include "coopdrive/common/yaml.hpp"
#include "coopdrive/infra/aglosa.hpp"
#include "coopdrive/infra/spat.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/model/vehicle_geometry.hpp"
#include "coopdrive/tactical/lane_change.hpp"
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
        lc_params_(tactical::loadLaneChangeParams(requireParam<std::string>(pnh, "tactical_config"))),
        changer_(lc_params_),
        sync_([this](const coopdrive::VehicleState& s, const coopdrive::ObjectList& o) { onCycle(s, o); }) {
    const AvContext ctx = loadAvContext(pnh);
    variants_ = ctx.variants;
    origin_lane_ = ctx.depart_lane_id;
    const model::VehicleGeometry g = model::loadVehicleGeometry(requireParam<std::string>(pnh, "vehicle_urdf"));
    ego_length_ = g.length;
    front_offset_ = g.front_offset;
    const tactical::SpeedParams sp = tactical::loadSpeedParams(requireParam<std::string>(pnh, "tactical_config"));
    advice_timeout_ = sp.advice_timeout;
    lane_half_width_ = sp.lane_half_width;
    {
      const std::string f = requireParam<std::string>(pnh, "tactical_config");
      const YAML::Node pn = common::requireNode(common::loadYamlFile(f), "path", f);
      max_join_length_ = common::requireValue<double>(pn, "max_join_length", f + ":path");
      foe_.min_speed = common::requireValue<double>(pn, "foe_min_speed", f + ":path");
      foe_.range = common::requireValue<double>(pn, "foe_range", f + ":path");
      foe_.yield_time = common::requireValue<double>(pn, "foe_yield_time", f + ":path");
      foe_.max_stop_decel = sp.max_stop_decel;
    }
    glosa_sub_ = nh.subscribe<coopdrive::GlosaAdvice>("v2x/glosa", 100, [this](const coopdrive::GlosaAdvice::ConstPtr& m) {
      advice_[m->ingress_lane] = m;
    });
    lam_sub_ = nh.subscribe<coopdrive::LaneAdvice>("v2x/lam", 100, [this](const coopdrive::LaneAdvice::ConstPtr& m) {
      lam_[m->ingress_lane] = m;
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
  struct Projected {
    double s = 0.0, d = 0.0;
  };
  static Projected project(const map::Route& r, double x, double y) {
    Projected p;
    p.s = r.path->centreLine().project({x, y}, &p.d);
    return p;
  }
  static std::string laneAt(const map::Route& r, double s) {
    for (const auto& l : r.lanes)
      if (s >= l.s_begin && s < l.s_end) return l.lane;
    return r.lanes.back().lane;
  }

  /// 3.2.2.1: a LAM for the ego's ingress lane on its route, for the signal
  /// whose stop line is next, starts the lane change at its trigger distance.
  void checkLaneAdvice(double t, const map::Route& origin, double s_o) {
    if (changer_.state() != tactical::LaneChangeState::kIdle) return;
    const std::string lane = laneAt(origin, s_o);
    const auto it = lam_.find(lane);
    if (it == lam_.end() || t - it->second->header.stamp.toSec() > advice_timeout_) return;
    const coopdrive::LaneAdvice& a = *it->second;
    if (handled_.count(a.ingress_lane + ">" + a.target_lane) > 0 || a.target_lane == lane) return;
    for (const auto& sl : origin.stop_lines) {
      if (sl.lane != lane || sl.tl != a.intersection_id || sl.s < s_o) continue;
      const double to_line = sl.s - s_o;
      if (to_line > a.trigger_distance) return;  // not yet
      try {
        const map::Lane& tl = variants_->hdMap().lane(a.target_lane);
        if (tl.edge != variants_->hdMap().lane(lane).edge) throw std::invalid_argument("not on the ingress lane's edge");
        variants_->lane(a.target_lane);  // the target lane must carry the route on
      } catch (const std::exception& e) {
        ROS_WARN("tactical_decision: LAM to '%s' rejected: %s", a.target_lane.c_str(), e.what());
        handled_.insert(a.ingress_lane + ">" + a.target_lane);
        return;
      }
      lam_active_ = it->second;
      target_lane_ = a.target_lane;
      lam_stop_s_ = sl.s;
      changer_.request(t);
      ROS_INFO("tactical_decision: LAM %s -> %s at %.0f m before %s: gap analysis", lane.c_str(), a.target_lane.c_str(),
               to_line, a.intersection_id.c_str());
      return;
    }
  }

  void onCycle(const coopdrive::VehicleState& s, const coopdrive::ObjectList& objs) {
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.speed)) {
      ROS_ERROR_THROTTLE(1.0, "tactical_decision: non-finite vehicle state ignored");
      return;
    }
    const double t = s.header.stamp.toSec();
    const map::Route& origin = variants_->lane(origin_lane_);
    const Projected eo = project(origin, s.x, s.y);
    checkLaneAdvice(t, origin, eo.s);
    // Each vehicle on the origin lane's route and, during a lane change, on the
    // target lane's: projected once per cycle.
    struct Seen {
      const coopdrive::Object* o;
      Projected on_origin, on_target;
    };
    std::vector<Seen> seen;
    for (const auto& o : objs.objects)
      if (std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.speed))
        seen.push_back({&o, project(origin, o.x, o.y), {}});

    // The lane change (3.1.3.1): gaps on the target lane, its state machine.
    tactical::LaneChangeOutput lc;
    const map::Route* target = nullptr;
    Projected et;
    if (changer_.state() != tactical::LaneChangeState::kIdle) {
      target = &variants_->lane(target_lane_);
      et = project(*target, s.x, s.y);
      tactical::LaneChanger::Input in;
      in.t = t;
      in.speed = s.speed;
      in.ego_length = ego_length_;
      in.s_origin = eo.s;
      in.d_origin = eo.d;
      in.s_target = et.s;
      in.d_target = et.d;
      in.to_threshold = lam_stop_s_ - eo.s - lam_active_->threshold_distance;
      for (Seen& v : seen) {
        v.on_target = project(*target, v.o->x, v.o->y);
        if (std::abs(v.on_target.d) <= lc_params_.lane_half_width)
          in.target_objects.push_back({v.o->id, v.on_target.s, v.o->speed, v.o->length});
      }
      lc = changer_.update(in);
      lc_target_ = target_lane_;
      if (lc.state == tactical::LaneChangeState::kDone || lc.state == tactical::LaneChangeState::kFailed) {
        ROS_INFO("tactical_decision: lane change to %s %s at t=%.1f", target_lane_.c_str(), tactical::toString(lc.state), t);
        handled_.insert(lam_active_->ingress_lane + ">" + lam_active_->target_lane);
        if (lc.state == tactical::LaneChangeState::kDone) origin_lane_ = target_lane_;
        changer_.reset();
      }
    }
    const bool on_target = lc.follow_target && target != nullptr;
    const map::Route& route = on_target ? *target : origin;
    const Projected ego = on_target ? et : eo;
    const bool between = lc.state == tactical::LaneChangeState::kChanging || lc.state == tactical::LaneChangeState::kAborting;

    // Objects along the followed route; between two lanes both lanes count as
    // ours. A vehicle on a lane that joins the path ahead (a merging lane, an
    // internal junction lane ending on it: map::PathLanes) is in the path at
    // the join, less its straight distance to it (never farther than it is).
    const map::PathLanes& path = variants_->pathLanes(on_target ? lc_target_ : origin_lane_, max_join_length_);
    std::vector<tactical::RouteObject> ro;
    for (const Seen& v : seen) {
      const Projected& p = on_target ? v.on_target : v.on_origin;
      const Projected& other = on_target ? v.on_origin : v.on_target;
      const double d = between && std::abs(other.d) <= lc_params_.lane_half_width ? 0.0 : p.d;
      if (!between && std::abs(d) > lane_half_width_ && !path.onPath(v.o->lane_id)) {
        if (const auto s_join = path.sInPath(v.o->lane_id, v.o->x, v.o->y)) {
          if (*s_join > ego.s) {
            ro.push_back({v.o->id, *s_join, 0.0, v.o->speed, v.o->length});
            continue;
          }
        } else if (const auto stop_at = path.yieldPoint(v.o->lane_id, v.o->x, v.o->y, v.o->speed,
                                                        ego.s + front_offset_, s.speed, foe_)) {
          // A crossing vehicle inside the junction, or one with the right of
          // way about to enter it: stand before the junction (a standing
          // obstacle at its entry) until it is through.
          ro.push_back({v.o->id, *stop_at + 0.5 * v.o->length, 0.0, 0.0, v.o->length});
          continue;
        }
      }
      ro.push_back({v.o->id, p.s, d, v.o->speed, v.o->length});
    }
    // The next signalised stop line on the route: the light as seen, the advice as received.
    tactical::StopLineInput stop;
    const tactical::StopLineInput* stop_ptr = nullptr;
    for (const auto& sl : route.stop_lines) {
      if (sl.s + front_offset_ < ego.s) continue;  // passed (the front is beyond it)
      stop.s = sl.s;
      const auto sig = signals_.find(sl.tl);
      if (sig != signals_.end() && sl.link_index >= 0 &&
          sl.link_index < static_cast<int>(sig->second->state.size()) &&
          t - sig->second->header.stamp.toSec() <= advice_timeout_) {
        const v2x::SignalPhase ph = infra::signalPhase(sig->second->state[sl.link_index]);
        stop.signal_known = true;
        stop.amber = ph == v2x::SignalPhase::kAmber;
        stop.red = stop.amber || ph == v2x::SignalPhase::kRed;
      } else {
        stop.signal_known = true;  // unseen light: treated as red (safe without it)
        stop.red = true;
      }
      stop.front_crossed_on_green =
          crossing_.update(sl.tl + "|" + sl.lane, sl.s, ego.s + front_offset_, stop.red && !stop.amber);
      const auto adv = advice_.find(sl.lane);
      if (adv != advice_.end() && adv->second->intersection_id == sl.tl &&
          t - adv->second->header.stamp.toSec() <= advice_timeout_) {
        const auto& a = *adv->second;
        stop.advice = true;
        // Red: the red's end is the green's start, planned robustly against the
        // window the advice leaves (infra::plannedGreenStart, docs/aglosa.md).
        // Amber ends in red, green: nothing to wait for (+inf).
        stop.green_start = a.phase == coopdrive::GlosaAdvice::PHASE_RED
                               ? infra::plannedGreenStart(a.min_end_time, a.likely_end_time, a.max_end_time, a.confidence) - t
                               : std::numeric_limits<double>::infinity();
        for (const auto& z : a.zones) stop.zones.push_back({{z.from, z.to}, z.speed});
      }
      stop_ptr = &stop;
      break;
    }
    tactical::CooperativeSpeeds coop;
    coop.merge = lc.merge_speed;
    const tactical::SpeedDecision d =
        decider_.decide(*route.path, ego.s, s.speed, ego_length_, ro, front_offset_, stop_ptr, coop);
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
    r.merge_speed = d.merge_speed;
    r.platoon_speed = d.platoon_speed;
    r.advice_rejected = d.advice_rejected;
    r.reference_lane = laneAt(route, ego.s);
    r.route_lane = on_target ? lc_target_ : origin_lane_;
    if (lc.transition) {
      r.transition_s = lc.transition_s;
      r.transition_offset = lc.transition_offset;
      r.transition_length = lc.transition_length;
    }
    r.lane_change_state = tactical::toString(lc.state);
    r.target_lane = lc.state == tactical::LaneChangeState::kIdle ? "" : lc_target_;
    r.gap_index = lc.gap_index;
    r.gap_preceding = lc.gap.preceding;
    r.gap_following = lc.gap.following;
    r.gap_cost = std::isfinite(lc.gap.cost) ? lc.gap.cost : -1.0;
    pub_.publish(r);
  }

  tactical::SpeedDecider decider_;
  tactical::LaneChangeParams lc_params_;
  tactical::LaneChanger changer_;
  tactical::CrossingMemory crossing_;
  StampSync<coopdrive::VehicleState, coopdrive::ObjectList> sync_;
  std::shared_ptr<RouteVariants> variants_;
  std::string origin_lane_, target_lane_, lc_target_;
  std::map<std::string, coopdrive::LaneAdvice::ConstPtr> lam_;
  coopdrive::LaneAdvice::ConstPtr lam_active_;
  double lam_stop_s_ = 0.0;
  std::set<std::string> handled_;
  double ego_length_ = 0.0, front_offset_ = 0.0, advice_timeout_ = 0.0, max_join_length_ = 0.0, lane_half_width_ = 0.0;
  map::FoeParams foe_;
  std::map<std::string, coopdrive::GlosaAdvice::ConstPtr> advice_;
  std::map<std::string, coopdrive::SignalState::ConstPtr> signals_;
  ros::Publisher pub_;
  ros::Subscriber state_sub_, obj_sub_, glosa_sub_, signal_sub_, lam_sub_;
};

}  // namespace nodes
}  // namespace coopdrive

int main(int argc, char** argv) {
  return coopdrive::nodes::runNode<coopdrive::nodes::TacticalDecisionRos>(argc, argv, "tactical_decision");
}
