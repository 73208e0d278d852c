#include "coopdrive/dmm/extract.hpp"

// STL
#include <cmath>

namespace coopdrive {
namespace dmm {

namespace {
Neighbour toNeighbour(const world::LaneNeighbour& n) {
  Neighbour v;
  if (n.object == nullptr) return v;
  v.present = true;
  v.id = n.object->id;
  v.gap = n.gap;
  v.speed = n.object->speed;
  v.accel = n.object->accel;
  return v;
}

SideLane side(world::WorldModel& w, const std::string& lane, int dir, const ExtractParams& p) {
  SideLane sl;
  const map::HdMap& m = w.variants().hdMap();
  const map::Lane* n = dir > 0 ? m.leftNeighbour(lane) : m.rightNeighbour(lane);
  if (n == nullptr || !w.variants().carries(n->id)) return sl;
  sl.exists = true;
  sl.lane = n->id;
  sl.crossable = m.canChange(lane, dir, p.vclass);
  const world::LaneTraffic t = w.laneTraffic(n->id, p.range);
  sl.lv = toNeighbour(t.leader);
  sl.fv = toNeighbour(t.follower);
  return sl;
}
}  // namespace

Snapshot extract(world::WorldModel& w, const std::string& route_lane, const std::string& target_lane,
                 const ExtractParams& p) {
  Snapshot s;
  const world::Ego& ego = w.ego();
  const world::WorldParams& wp = w.params();
  const map::Route& route = w.route(route_lane);
  const world::Frenet e = w.egoOn(route_lane);
  s.t = ego.t;
  s.ego_speed = ego.speed;
  s.speed_limit = route.path->speedLimit(e.s);
  s.ego_lane = world::laneAt(route, e.s);
  s.ego_offset = e.d;
  const world::LaneTraffic own = w.laneTraffic(route_lane, p.range);
  s.olv = toNeighbour(own.leader);
  // Side lanes of the SUMO lane the ego is on (a normal lane: inside a
  // junction there is none).
  if (!w.variants().hdMap().lane(s.ego_lane).internal) {
    s.left = side(w, s.ego_lane, +1, p);
    s.right = side(w, s.ego_lane, -1, p);
  }
  const world::StopLineView v = w.nextSignal(route_lane);
  if (v.line != nullptr) {
    s.stop.present = true;
    s.stop.tl = v.line->tl;
    s.stop.lane = v.line->lane;
    s.stop.distance = v.to_front;
    if (v.seen) {
      switch (v.phase) {
        case v2x::SignalPhase::kRed: s.stop.signal = Signal::kRed; break;
        case v2x::SignalPhase::kAmber: s.stop.signal = Signal::kAmber; break;
        case v2x::SignalPhase::kGreen: s.stop.signal = Signal::kGreen; break;
        default: s.stop.signal = Signal::kUnknown; break;
      }
    }
    if (own.leader.object != nullptr)
      s.stop.olv_crossed = own.leader.s + 0.5 * own.leader.object->length > v.line->s;
  }
  if (const auto dd = w.destinationDistance(route_lane, p.arrival_pos)) s.destination_distance = *dd;
  const world::LamView lam = w.laneAdvice(route_lane);
  if (lam.advice != nullptr && !lam.invalid.empty())
    s.lam.ignored = lam.advice->ingress_lane + " -> " + lam.advice->target_lane + ": " + lam.invalid;
  if (lam.advice != nullptr && lam.invalid.empty()) {
    const map::HdMap& m = w.variants().hdMap();
    const int di = m.lane(lam.advice->target_lane).index - m.lane(s.ego_lane).index;
    s.lam.present = di != 0;
    s.lam.key = lam.advice->ingress_lane + ">" + lam.advice->target_lane + "@" + lam.advice->intersection_id;
    s.lam.target_lane = lam.advice->target_lane;
    s.lam.side = di > 0 ? +1 : -1;
    s.lam.to_threshold = lam.to_threshold;
  }
  // The path's objects: on the route lane's path and, during a change, on
  // the target lane's too (each vehicle once, the nearer gap).
  for (const std::string& lane : {route_lane, target_lane}) {
    if (lane.empty() || !w.variants().carries(lane)) continue;
    const map::PathLanes& path = w.variants().pathLanes(lane, wp.max_join_length);
    const double es = w.egoOn(lane).s;
    const auto ro = w.pathObjects(lane);  // ro[i] is w.objects()[i]
    for (std::size_t i = 0; i < ro.size(); ++i) {
      const auto& o = ro[i];
      if (std::abs(o.d) > wp.lane_half_width || o.s < es) continue;
      PathObject po;
      po.id = o.id;
      po.gap = (o.s - 0.5 * o.length) - (es + 0.5 * wp.ego_length);
      if (po.gap > p.range) continue;
      po.closing_speed = ego.speed - o.speed;
      po.joining = !path.onPath(w.objects()[i].lane);
      bool seen = false;
      for (PathObject& q : s.path_objects)
        if (q.id == po.id) {
          seen = true;
          if (po.gap < q.gap) q = po;
        }
      if (!seen) s.path_objects.push_back(po);
    }
  }
  if (!target_lane.empty() && w.variants().carries(target_lane)) {
    const world::Frenet t = w.egoOn(target_lane);
    s.target_offset = t.d;
    s.crossed_boundary = std::abs(t.d) < std::abs(e.d);
  }
  return s;
}

}  // namespace dmm
}  // namespace coopdrive
