#include "coopdrive/tactical_core/tactical_core.hpp"

// STL
#include <cmath>
#include <optional>

namespace coopdrive {
namespace tactical {

TacticalCore::TacticalCore(const SpeedParams& sp, const LaneChangeParams& lp, std::string depart_lane,
                           double ego_length, double front_offset)
    : sp_(sp),
      decider_(sp),
      lc_params_(lp),
      changer_(lp),
      origin_lane_(depart_lane),
      route_lane_(std::move(depart_lane)),
      ego_length_(ego_length),
      front_offset_(front_offset) {}

LaneChangeOutput TacticalCore::laneChange(world::WorldModel& w, const ManoeuvreInput& m) {
  const bool changing = m.state == dmm::State::kLeftLaneChange || m.state == dmm::State::kRightLaneChange;
  const bool completed = changer_.state() != LaneChangeState::kIdle && m.route_lane == target_lane_;
  const std::string want = completed ? target_lane_
                           : changing ? m.target_lane
                                      : (m.lam_status == dmm::LamStatus::kPending ? m.lam_target_lane : "");
  if (changer_.state() == LaneChangeState::kIdle) {
    if (w.variants().carries(m.route_lane)) origin_lane_ = m.route_lane;
    if (!want.empty() && want != origin_lane_ && w.variants().carries(want)) {
      target_lane_ = want;
      changer_.request(w.ego().t);
    }
  } else if (changer_.state() == LaneChangeState::kMerging && want != target_lane_) {
    changer_.reset();  // refused, or the request is gone
  }
  LaneChangeOutput lc;
  if (changer_.state() == LaneChangeState::kIdle) return lc;
  const world::Frenet eo = w.egoOn(origin_lane_), et = w.egoOn(target_lane_);
  LaneChanger::Input in;
  in.t = w.ego().t;
  in.speed = w.ego().speed;
  in.ego_length = ego_length_;
  in.s_origin = eo.s;
  in.d_origin = eo.d;
  in.s_target = et.s;
  in.d_target = et.d;
  in.go = (changing && m.target_lane == target_lane_) || completed;
  in.abort = !changing && !completed && changer_.state() == LaneChangeState::kChanging;
  for (std::size_t i = 0; i < w.objects().size(); ++i) {
    const world::Frenet f = w.objectOn(i, target_lane_);
    const world::Object& o = w.objects()[i];
    if (std::abs(f.d) <= lc_params_.lane_half_width) in.target_objects.push_back({o.id, f.s, o.speed, o.length});
  }
  lc = changer_.update(in);
  if (lc.state == LaneChangeState::kDone) {
    changer_.reset();
    origin_lane_ = target_lane_;  // the DMM's route lane already
    lc.follow_target = false;     // reported once as done, on the new lane
  } else if (lc.state == LaneChangeState::kMerging && want.empty()) {
    changer_.reset();  // back from an abort with nothing pending
    lc = LaneChangeOutput{};
  }
  return lc;
}

Request TacticalCore::cycle(world::WorldModel& w, const ManoeuvreInput& m, const PlatoonCommand& platoon) {
  Request r;
  r.lane_change = laneChange(w, m);
  const LaneChangeOutput& lc = r.lane_change;
  const bool on_target = lc.follow_target;
  r.route_lane = on_target ? target_lane_ : origin_lane_;
  r.target_lane = lc.state == LaneChangeState::kIdle ? "" : target_lane_;
  const map::Route& route = w.route(r.route_lane);
  const world::Frenet ego = w.egoOn(r.route_lane);
  r.reference_lane = world::laneAt(route, ego.s);
  const bool between = lc.state == LaneChangeState::kChanging || lc.state == LaneChangeState::kAborting;
  const world::LateralPlan plan{lc.transition_s, lc.transition_offset, lc.transition_length};
  const std::vector<RouteObject> ro = w.pathObjects(r.route_lane, between ? (on_target ? origin_lane_ : target_lane_) : "",
                                                    between, lc.transition ? &plan : nullptr);
  const world::StopLineView v = w.nextSignal(r.route_lane);
  std::optional<StopLineInput> stop = w.stopLineInput(v);
  if (stop) {
    stop->front_crossed_on_green =
        crossing_.update(v.line->tl + "|" + v.line->lane, stop->s, ego.s + front_offset_, stop->red && !stop->amber);
  }
  CooperativeSpeeds coop;
  coop.merge = lc.merge_speed;
  if (lc.transition_speed > 0.0 && (coop.merge <= 0.0 || lc.transition_speed < coop.merge)) coop.merge = lc.transition_speed;
  coop.platoon = platoon.speed;
  coop.platoon_predecessor = platoon.predecessor;
  coop.platoon_headway = platoon.headway;
  // The DMM's stop point (dmm::Decision::stop_distance, -1 = none; which states have
  // one is the DMM's rule): behind a static obstacle in STOP_AND_GO, else at the destination.
  ManoeuvreStop ms;
  if (m.stop_distance >= 0.0 && !between) {
    ms.kind = m.state == dmm::State::kStopAndGo ? ManoeuvreStop::Kind::kObstacle : ManoeuvreStop::Kind::kDestination;
    // Never nearer than the ego can stop at max_stop_decel (a stop point at
    // the ego's own position while it moves would be a step in the bound).
    const double v = w.ego().speed;
    ms.front_s = ego.s + front_offset_ + std::max(m.stop_distance, v * v / (2.0 * sp_.max_stop_decel));
  }
  r.speed = decider_.decide(*route.path, ego.s, w.ego().speed, ego_length_, ro, front_offset_, stop ? &*stop : nullptr,
                            coop, ms);
  route_lane_ = r.route_lane;
  return r;
}

}  // namespace tactical
}  // namespace coopdrive
