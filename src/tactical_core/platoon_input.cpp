#include "coopdrive/tactical_core/platoon_input.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <limits>

namespace coopdrive {
namespace tactical {

std::string edgeOfLane(const std::string& lane) {
  const auto u = lane.rfind('_');
  return u == std::string::npos ? lane : lane.substr(0, u);
}

namespace {

/// [m] the end of `edge` along the route (the last lane of it), NaN if not on it.
double edgeEnd(const map::Route& r, const std::string& edge) {
  double end = std::numeric_limits<double>::quiet_NaN();
  for (const map::RouteLane& l : r.lanes)
    if (edgeOfLane(l.lane) == edge) end = std::isnan(end) ? l.s_end : std::max(end, l.s_end);
  return end;
}

/// Bumper-to-bumper gap along the route: > 0 the other ahead, < 0 behind.
double bumperGap(double ego_s, double front_offset, double ego_length, double other_s, double other_length) {
  const double ego_front = ego_s + front_offset, ego_rear = ego_s - (ego_length - front_offset);
  if (other_s >= ego_s) return (other_s - 0.5 * other_length) - ego_front;
  return -(ego_rear - (other_s + 0.5 * other_length));
}

bool finite(double a) { return std::isfinite(a); }

}  // namespace

double commonRoute(const map::Route& ego_route, double ego_s, double other_s,
                   const std::vector<std::string>& route_ahead) {
  std::vector<std::string> ahead;
  for (const std::string& e : route_ahead)
    if (!e.empty() && e[0] != ':') ahead.push_back(e);  // internal junction edges are not route edges
  if (ahead.empty()) return 0.0;
  const std::vector<std::string>& edges = ego_route.edges;
  const auto it = std::find(edges.begin(), edges.end(), ahead.front());
  if (it == edges.end()) return 0.0;
  std::size_t k = static_cast<std::size_t>(it - edges.begin()), j = 0;
  while (k + j < edges.size() && j < ahead.size() && edges[k + j] == ahead[j]) ++j;
  const double end = edgeEnd(ego_route, edges[k + j - 1]);
  if (!finite(end)) return 0.0;
  return std::max(0.0, std::min(end, ego_route.path->length()) - std::max(ego_s, other_s));
}

platoon::Input buildPlatoonInput(world::WorldModel& w, const std::string& route_lane, const PlatoonEgo& ego,
                                 const std::map<std::string, CamInfo>& cams,
                                 const std::map<std::string, PlatoonInfo>& messages,
                                 const std::string& predecessor) {
  const world::WorldParams& wp = w.params();
  const map::Route& route = w.route(route_lane);
  const world::Frenet me = w.egoOn(route_lane);
  platoon::Input in;
  in.now = w.ego().t;
  in.ego_id = ego.id;
  in.ego_speed = w.ego().speed;
  in.speed_limit = route.path->speedLimit(std::clamp(me.s, 0.0, route.path->length()));
  in.capable = ego.capable;
  in.desire = ego.desire;
  in.has_trajectory = ego.has_trajectory;
  const double on_route = 3.0 * wp.lane_half_width;  // beyond this |d| a vehicle is not on the ego's road
  // The objects the sensors see, on the ego's route.
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < w.objects().size(); ++i) index[w.objects()[i].id] = i;
  auto seen = [&](const std::string& id, world::Frenet* f) {
    const auto it = index.find(id);
    if (it == index.end()) return false;
    *f = w.objectOn(it->second, route_lane);
    return finite(f->s) && finite(f->d) && std::abs(f->d) <= on_route;
  };
  // The nearest vehicle ahead in the ego's lane (|d| <= lane_half_width): a peer farther than it has
  // others between.
  double nearest_ahead = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < w.objects().size(); ++i) {
    const world::Frenet f = w.objectOn(i, route_lane);
    if (w.objects()[i].id == ego.id || !finite(f.s) || !finite(f.d) || f.s <= me.s ||
        std::abs(f.d) > wp.lane_half_width)
      continue;
    nearest_ahead = std::min(nearest_ahead, f.s);
  }
  double predecessor_gap = std::numeric_limits<double>::quiet_NaN();
  for (const auto& [id, c] : cams) {
    if (id == ego.id) continue;
    platoon::Peer p;
    p.id = id;
    p.cam_age = in.now - c.stamp;
    p.capable = c.capable;
    p.desire = c.desire;
    p.speed = c.speed;
    p.accel = c.accel;
    world::Frenet f;
    double other_s = me.s;
    if (seen(id, &f)) {
      const double len = w.objects()[index.at(id)].length;
      p.same_lane = std::abs(f.d) <= wp.lane_half_width;
      p.gap = bumperGap(me.s, wp.front_offset, wp.ego_length, f.s, len);
      p.others_between = f.s > me.s && f.s > nearest_ahead + 1e-6;
      other_s = f.s;
    }
    p.common_route = commonRoute(route, me.s, other_s, c.route_ahead);
    const auto m = messages.find(id);
    if (m != messages.end()) {
      const PlatoonInfo& pm = m->second;
      p.platoon_age = in.now - pm.stamp;
      p.platoon_id = pm.platoon_id;
      p.role = pm.role;
      p.position = pm.position;
      p.predecessor = pm.predecessor;
      p.follower = pm.follower;
      p.distance = pm.distance;
      p.trajectory = pm.trajectory;
    }
    if (id == predecessor) predecessor_gap = p.gap;
    in.peers.push_back(std::move(p));
  }
  // Mergers: only a follower with its predecessor in sight has a gap to open.
  if (!predecessor.empty() && finite(predecessor_gap) && predecessor_gap > 0.0) {
    for (std::size_t i = 0; i < w.objects().size(); ++i) {
      const world::Object& o = w.objects()[i];
      if (o.id == ego.id || cams.count(o.id)) continue;  // cooperative vehicles speak for themselves
      const world::Frenet f = w.objectOn(i, route_lane);
      if (!finite(f.s) || !finite(f.d) || f.s <= me.s) continue;
      // Its front ahead of the ego's (beside the ego, blinking, it wants in ahead of it).
      const double gap = (f.s + 0.5 * o.length) - (me.s + wp.front_offset);
      if (gap <= 0.0 || gap > predecessor_gap + ego.merge_margin) continue;
      const bool in_lane = std::abs(f.d) <= wp.lane_half_width;
      const bool beside = !in_lane && std::abs(f.d) <= on_route;
      const bool towards = (f.d > 0.0 && o.turn_signal == world::Object::Signal::kRight) ||
                           (f.d < 0.0 && o.turn_signal == world::Object::Signal::kLeft);
      if (in_lane || (beside && towards)) in.mergers.push_back({o.id, gap, in_lane});
    }
    std::sort(in.mergers.begin(), in.mergers.end(),
              [](const platoon::Merger& a, const platoon::Merger& b) { return a.gap < b.gap; });
  }
  return in;
}

}  // namespace tactical
}  // namespace coopdrive
