#include "coopdrive/world/world_model.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coopdrive/infra/spat.hpp"

namespace coopdrive {
namespace world {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

RouteVariants::RouteVariants(std::shared_ptr<const map::HdMap> m, std::vector<std::string> edges, double resolution,
                             int smoothing)
    : map_(std::move(m)), edges_(std::move(edges)), resolution_(resolution), smoothing_(smoothing) {}

const map::Route& RouteVariants::lane(const std::string& lane_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = cache_.find(lane_id);
  if (it != cache_.end()) return it->second;
  if (const auto r = refused_.find(lane_id); r != refused_.end()) throw std::invalid_argument(r->second);
  map::Route route;
  try {
    route = map_->laneRoute(edges_, lane_id, resolution_, smoothing_);
  } catch (const std::invalid_argument& e) {
    refused_.emplace(lane_id, e.what());
    throw;
  }
  // The map's route leaves a lane with no connection on at once: it runs on the lane of its
  // next connection over the whole edge. Such a "variant" is another lane's path: the ego
  // projected on it is on its own lane, and a change to it would be completed at the start
  // (Bologna's 85_2 in its morning peak: the DMM went LK -> LLC -> LK every 0.1 s for 16 s).
  if (route.lanes.empty() || route.lanes.front().lane != lane_id) {
    const std::string why = "[RouteVariants::lane] the route does not go on from lane '" + lane_id +
                            "' (its path runs on '" + (route.lanes.empty() ? "" : route.lanes.front().lane) + "')";
    refused_.emplace(lane_id, why);
    throw std::invalid_argument(why);
  }
  return cache_.emplace(lane_id, std::move(route)).first->second;
}

bool RouteVariants::carries(const std::string& lane_id) {
  try {
    lane(lane_id);  // takes the lock
    return true;
  } catch (const std::invalid_argument&) {
    return false;
  }
}

const map::PathLanes& RouteVariants::pathLanes(const std::string& lane_id, double max_join_length) {
  const map::Route& route = lane(lane_id);  // before the lock: lane() takes it
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = paths_.find(lane_id);
  if (it == paths_.end()) it = paths_.emplace(lane_id, map::PathLanes(*map_, route, max_join_length)).first;
  return it->second;
}

Frenet project(const map::Route& r, double x, double y) {
  Frenet f;
  f.s = r.path->centreLine().project({x, y}, &f.d);
  return f;
}

std::string laneAt(const map::Route& r, double s) {
  for (const auto& l : r.lanes)
    if (s >= l.s_begin && s < l.s_end) return l.lane;
  return r.lanes.back().lane;
}

const map::StopLine* nextStopLine(const map::Route& r, double s) {
  for (const auto& sl : r.stop_lines)
    if (sl.s >= s) return &sl;
  return nullptr;
}

namespace {

bool sameEgo(const Ego& a, const Ego& b) { return a.t == b.t && a.x == b.x && a.y == b.y && a.speed == b.speed; }

bool sameObjects(const std::vector<Object>& a, const std::vector<Object>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Object& p = a[i];
    const Object& q = b[i];
    if (p.id != q.id || p.x != q.x || p.y != q.y || p.speed != q.speed || p.accel != q.accel || p.length != q.length ||
        p.lane != q.lane || p.width != q.width || p.turn_signal != q.turn_signal)
      return false;
  }
  return true;
}

}  // namespace

std::shared_ptr<ProjectionCache::Cycle> ProjectionCache::cycle(const Ego& ego, const std::vector<Object>& objects) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = recent_.rbegin(); it != recent_.rend(); ++it)
    if (sameEgo((*it)->ego, ego) && sameObjects((*it)->objects, objects)) {
      joined_++;
      return *it;
    }
  auto c = std::make_shared<Cycle>();
  c->ego = ego;
  c->objects = objects;
  recent_.push_back(c);
  while (recent_.size() > kKept) recent_.pop_front();
  started_++;
  return c;
}

WorldModel::WorldModel(std::shared_ptr<RouteVariants> variants, const WorldParams& params,
                       std::shared_ptr<ProjectionCache> shared)
    : variants_(std::move(variants)), p_(params), shared_(std::move(shared)),
      cycle_(std::make_shared<ProjectionCache::Cycle>()) {
  if (!variants_) throw std::invalid_argument("[WorldModel] no route variants");
  if (!(p_.advice_timeout > 0.0) || !(p_.lane_half_width > 0.0) || !(p_.max_join_length > 0.0))
    throw std::invalid_argument("[WorldModel] advice_timeout, lane_half_width and max_join_length must be > 0");
}

void WorldModel::update(const Ego& ego, std::vector<Object> objects) {
  ego_ = ego;
  objects_.clear();
  for (Object& o : objects)
    if (std::isfinite(o.x) && std::isfinite(o.y) && std::isfinite(o.speed)) {
      if (!std::isfinite(o.accel)) o.accel = 0.0;
      objects_.push_back(std::move(o));
    }
  if (shared_) {
    cycle_ = shared_->cycle(ego_, objects_);
  } else {
    cycle_ = std::make_shared<ProjectionCache::Cycle>();
    cycle_->ego = ego_;
  }
}

WorldModel::Projection& WorldModel::projection(const std::string& lane) {
  auto it = cycle_->proj.find(lane);
  if (it != cycle_->proj.end()) return it->second;
  Projection p;
  p.ego = project(route(lane), ego_.x, ego_.y);
  p.objects.resize(objects_.size());
  return cycle_->proj.emplace(lane, std::move(p)).first->second;
}

Frenet WorldModel::egoOn(const std::string& lane) {
  std::lock_guard<std::mutex> lock(cycle_->mutex);
  return projection(lane).ego;
}

Frenet WorldModel::objectOn(std::size_t i, const std::string& lane) {
  std::lock_guard<std::mutex> lock(cycle_->mutex);
  Projection& p = projection(lane);
  if (!p.objects.at(i)) p.objects[i] = project(route(lane), objects_[i].x, objects_[i].y);
  return *p.objects[i];
}

std::vector<RouteObject> WorldModel::pathObjects(const std::string& lane, const std::string& other_lane,
                                                           bool between, const LateralPlan* plan) {
  const Frenet ego = egoOn(lane);
  const map::PathLanes& path = variants_->pathLanes(lane, p_.max_join_length);
  std::vector<RouteObject> ro;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const Object& o = objects_[i];
    const Frenet f = objectOn(i, lane);
    double d = f.d;
    if (between && !other_lane.empty() && std::abs(objectOn(i, other_lane).d) <= p_.lane_half_width) {
      d = 0.0;
      if (plan != nullptr && plan->length > 0.0) {
        // Where the ego's front reaches its rear, the planned path is there:
        const double s_at = std::max(ego.s, f.s - 0.5 * o.length - p_.front_offset);
        const double d_plan = common::transitionOffset(s_at, plan->s_start, plan->d0, plan->length);
        if (std::abs(f.d - d_plan) - 0.5 * (p_.ego_width + o.width) >= p_.pass_clearance) d = f.d;  // beside it
      }
    }
    if (!between && std::abs(d) > p_.lane_half_width && !path.onPath(o.lane)) {
      if (const auto s_join = path.sInPath(o.lane, o.x, o.y)) {
        if (*s_join > ego.s) {
          ro.push_back({o.id, *s_join, 0.0, o.speed, o.length});
          continue;
        }
      } else if (const auto stop_at = path.yieldPoint(o.lane, o.x, o.y, o.speed, ego.s + p_.front_offset,
                                                      ego_.speed, p_.foe)) {
        // A crossing vehicle inside the junction, or one with the right of
        // way about to enter it: stand before the junction (a standing
        // obstacle at its entry) until it is through.
        ro.push_back({o.id, *stop_at + 0.5 * o.length, 0.0, 0.0, o.length});
        continue;
      }
    }
    ro.push_back({o.id, f.s, d, o.speed, o.length});
  }
  return ro;
}

LaneTraffic WorldModel::laneTraffic(const std::string& lane, double range) {
  const Frenet ego = egoOn(lane);
  LaneTraffic t;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    const Frenet f = objectOn(i, lane);
    if (std::abs(f.d) > p_.lane_half_width) continue;
    const Object& o = objects_[i];
    const double ahead = (f.s - 0.5 * o.length) - (ego.s + 0.5 * p_.ego_length);
    const double behind = (ego.s - 0.5 * p_.ego_length) - (f.s + 0.5 * o.length);
    if (f.s >= ego.s && ahead <= range && (!t.leader.object || ahead < t.leader.gap)) {
      t.leader = {&o, f.s, std::max(ahead, 0.0), kInf};
      if (ego_.speed > o.speed) t.leader.ttc = std::max(ahead, 0.0) / (ego_.speed - o.speed);
    } else if (f.s < ego.s && behind <= range && (!t.follower.object || behind < t.follower.gap)) {
      t.follower = {&o, f.s, std::max(behind, 0.0), kInf};
      if (o.speed > ego_.speed) t.follower.ttc = std::max(behind, 0.0) / (o.speed - ego_.speed);
    }
  }
  return t;
}

void WorldModel::observeSignal(const std::string& tl, const SignalObservation& s) {
  std::vector<double>& since = phase_since_[tl];
  auto old = signals_.find(tl);
  // Not seen for longer than advice_timeout: whatever it showed since is not known.
  if (old != signals_.end() && s.stamp - old->second.stamp > p_.advice_timeout) old = signals_.end();
  for (std::size_t i = 0; i < s.state.size(); ++i) {
    const bool same = old != signals_.end() && i < old->second.state.size() && i < since.size() &&
                      infra::signalPhase(old->second.state[i]) == infra::signalPhase(s.state[i]);
    if (i >= since.size()) since.resize(i + 1, s.stamp);
    if (!same) since[i] = s.stamp;
  }
  since.resize(s.state.size());
  signals_[tl] = s;
}

StopLineView WorldModel::nextSignal(const std::string& lane) {
  StopLineView v;
  const map::Route& r = route(lane);
  const double front = egoOn(lane).s + p_.front_offset;
  // Kept while the front is less than 2 front_offset over it (the centre of
  // gravity front_offset beyond): a front over the line still sees its light
  // (tactical::CrossingMemory decides whether it may go on).
  v.line = nextStopLine(r, front - 2.0 * p_.front_offset);
  if (v.line == nullptr) return v;
  v.to_front = v.line->s - front;
  const auto sig = signals_.find(v.line->tl);
  if (sig != signals_.end() && v.line->link_index >= 0 &&
      v.line->link_index < static_cast<int>(sig->second.state.size()) &&
      ego_.t - sig->second.stamp <= p_.advice_timeout && sig->second.stamp <= ego_.t + 1e-6) {
    v.seen = true;
    v.phase = infra::signalPhase(sig->second.state[v.line->link_index]);
  }
  const auto adv = glosa_.find(v.line->lane);
  if (adv == glosa_.end()) return v;
  // The light seen decides; an advice that says otherwise is not believed
  // (the two arrive on separate topics: a phase change seen one cycle before
  // its advice costs that cycle's advice only).
  const auto contradicts = [&](const GlosaAdvice& a) {
    return a.stamp > ego_.t + p_.advice_timeout || (v.seen && a.phase != v.phase) ||
           (v.seen && v.phase == v2x::SignalPhase::kRed && a.phase == v2x::SignalPhase::kRed &&
            a.max_end_time < ego_.t - p_.advice_timeout);
  };
  // The route's connection over the line: the advice of its signal group (an ingress lane's
  // connections can have groups of their own, e.g. a protected left turn).
  const std::string& egress = v.line->egress;
  const auto ours = [&](const GlosaAdvice& a) { return a.egress_lane.empty() || egress.empty() || a.egress_lane == egress; };
  // The newest by stamp (datagrams can come reordered) that is fresh, for this
  // line's signal and agrees with its light.
  auto& kept = adv->second;
  const GlosaAdvice* last = nullptr;
  for (const GlosaAdvice& a : kept)
    if (ours(a)) last = &a;
  if (last != nullptr && contradicts(*last)) inconsistent_advice_++;
  // Misbehaviour: a fresh advice for this light that contradicts it although the light has shown
  // its phase since advice_timeout before the advice was generated (so not a phase change that
  // crossed the advice on its way), reported once with its signer. Only an advice that names the
  // route's very connection over the line: one for the lane's other signal groups (a protected
  // left while the AV goes straight) may well say another phase.
  const auto names_ours = [&](const GlosaAdvice& a) {
    return !egress.empty() && std::find(a.egress_lanes.begin(), a.egress_lanes.end(), egress) != a.egress_lanes.end();
  };
  if (v.seen && v.phase != v2x::SignalPhase::kUnknown) {
    const std::vector<double>& since = phase_since_[v.line->tl];
    const double shown = static_cast<std::size_t>(v.line->link_index) < since.size() ? since[v.line->link_index] : ego_.t;
    for (GlosaAdvice& a : kept) {
      if (a.reported || a.intersection_id != v.line->tl || !names_ours(a) || a.phase == v2x::SignalPhase::kUnknown ||
          ego_.t - a.stamp > p_.advice_timeout)
        continue;
      if (a.stamp < shown + p_.advice_timeout || a.stamp > ego_.t + p_.advice_timeout) continue;
      const bool phase = a.phase != v.phase;
      const bool red_over = !phase && v.phase == v2x::SignalPhase::kRed && a.max_end_time < ego_.t - p_.advice_timeout;
      if (!phase && !red_over) continue;
      a.reported = true;
      misbehaviour_count_++;
      if (misbehaviour_.size() < kMisbehaviourKept)
        misbehaviour_.push_back({ego_.t, a.stamp, a.intersection_id, a.ingress_lane, a.signer, phase ? "phase" : "red_over",
                                 a.phase, v.phase});
    }
  }
  for (const GlosaAdvice& a : kept) {
    if (a.intersection_id != v.line->tl || ego_.t - a.stamp > p_.advice_timeout || contradicts(a)) continue;
    if (!ours(a)) continue;
    if (v.advice == nullptr || a.stamp >= v.advice->stamp) v.advice = &a;
  }
  return v;
}

std::optional<StopLineInput> WorldModel::stopLineInput(const StopLineView& v) const {
  if (v.line == nullptr) return std::nullopt;
  StopLineInput in;
  in.s = v.line->s;
  in.signal_known = true;  // a light not seen counts as red (safe without it)
  in.amber = v.seen && v.phase == v2x::SignalPhase::kAmber;
  in.red = !v.seen || in.amber || v.phase == v2x::SignalPhase::kRed;
  if (v.advice != nullptr) {
    const GlosaAdvice& a = *v.advice;
    in.advice = true;
    // Red: the red's end is the green's start, planned robustly against the
    // window the advice leaves (docs/aglosa.md). Amber ends in red, green:
    // nothing to wait for (+inf).
    in.green_start = a.phase == v2x::SignalPhase::kRed
                         ? infra::plannedGreenStart(a.min_end_time, a.likely_end_time, a.max_end_time, a.confidence) -
                               ego_.t
                         : kInf;
    // The red's latest end (behind now while the light is still seen red: the
    // advice runs ahead of the light seen, or it was wrong).
    if (a.phase == v2x::SignalPhase::kRed) in.red_until = a.max_end_time - ego_.t;
    in.zones = a.zones;
  }
  return in;
}

LamView WorldModel::laneAdvice(const std::string& lane) {
  LamView v;
  const map::Route& r = route(lane);
  const double s = egoOn(lane).s;
  const std::string here = laneAt(r, s);
  const auto it = lam_.find(here);
  if (it == lam_.end() || ego_.t - it->second.stamp > p_.advice_timeout) return v;
  const LaneAdvice& a = it->second;
  if (a.target_lane == here) return v;
  for (const auto& sl : r.stop_lines) {
    if (sl.lane != here || sl.tl != a.intersection_id || sl.s < s) continue;
    const double to_line = sl.s - s;
    if (to_line > a.trigger_distance) return v;  // not yet
    v.advice = &a;
    v.line = &sl;
    v.to_line = to_line;
    v.to_threshold = to_line - a.threshold_distance;
    const map::HdMap& m = variants_->hdMap();
    if (!m.hasLane(a.target_lane) || m.lane(a.target_lane).edge != m.lane(here).edge)
      v.invalid = "not on the ingress lane's edge";
    else if (std::abs(m.lane(a.target_lane).index - m.lane(here).index) != 1)
      v.invalid = "not a neighbour of the ingress lane (one lane change at a time)";
    else if (!variants_->carries(a.target_lane))
      v.invalid = "it does not carry the route on";
    return v;
  }
  return v;
}

std::optional<double> WorldModel::destinationDistance(const std::string& lane, double arrival_pos) {
  if (arrival_pos < 0.0) return std::nullopt;
  const map::Route& r = route(lane);
  const std::string& last = r.edges.back();
  for (const auto& rl : r.lanes) {
    if (variants_->hdMap().lane(rl.lane).edge != last) continue;
    const double s_arrival = rl.s_begin + std::min(arrival_pos, rl.s_end - rl.s_begin);
    return s_arrival - (egoOn(lane).s + p_.front_offset);
  }
  return std::nullopt;
}

}  // namespace world
}  // namespace coopdrive
