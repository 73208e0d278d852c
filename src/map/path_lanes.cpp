#include "coopdrive/map/path_lanes.hpp"

// STL
#include <algorithm>
#include <deque>
#include <stdexcept>
#include <vector>

namespace coopdrive {
namespace map {

PathLanes::PathLanes(const HdMap& m, const Route& r, double max_join_length) {
  if (!(max_join_length > 0.0)) throw std::invalid_argument("[PathLanes] max_join_length must be > 0");
  for (const RouteLane& l : r.lanes) path_.emplace(l.lane, l.s_begin);
  // Successors of every lane: through a connection's internal lane, or directly.
  std::map<std::string, std::vector<std::string>> next;
  for (const Connection& c : m.connections()) {
    if (!m.hasEdge(c.from_edge) || !m.hasEdge(c.to_edge)) continue;
    const Edge& fe = m.edge(c.from_edge);
    const Edge& te = m.edge(c.to_edge);
    if (c.from_lane < 0 || c.from_lane >= static_cast<int>(fe.lanes.size()) || c.to_lane < 0 ||
        c.to_lane >= static_cast<int>(te.lanes.size()))
      continue;
    const std::string& from = fe.lanes[static_cast<std::size_t>(c.from_lane)];
    next[from].push_back(!c.via.empty() && m.hasLane(c.via) ? c.via : te.lanes[static_cast<std::size_t>(c.to_lane)]);
  }
  std::set<std::string> route_edges(r.edges.begin(), r.edges.end());
  auto candidate = [&](const Lane& l) { return l.internal || route_edges.count(l.edge) > 0; };
  for (const auto& [id, lane] : m.lanes()) {
    if (onPath(id) || !candidate(lane)) continue;
    // Breadth first along the successors, at most max_join_length of lane.
    std::deque<std::pair<std::string, double>> open{{id, 0.0}};
    std::set<std::string> seen{id};
    std::optional<PathJoin> best;
    while (!open.empty()) {
      const auto [cur, dist] = open.front();
      open.pop_front();
      const auto it = next.find(cur);
      if (it == next.end()) continue;
      const double along = cur == id ? 0.0 : dist + m.lane(cur).length;  // the vehicle may be anywhere on its own lane
      for (const std::string& n : it->second) {
        if (!seen.insert(n).second) continue;
        const auto p = path_.find(n);
        if (p != path_.end()) {
          if (!best || p->second < best->s) best = PathJoin{p->second, r.path->centreLine().position(p->second), n};
          continue;
        }
        if (along < max_join_length) open.emplace_back(n, along);
      }
    }
    if (best) joins_.emplace(id, *best);
  }
  // Foes inside the junctions the path crosses: for the path's link i of a
  // junction, every link k with foes[i][k]; the junction is entered where the
  // path's first internal lane of it begins.
  for (const auto& [jid, j] : m.junctions()) {
    double entry = -1.0;
    std::vector<std::size_t> mine;
    for (std::size_t i = 0; i < j.int_lanes.size(); ++i) {
      const auto p = path_.find(j.int_lanes[i]);
      if (p == path_.end()) continue;
      mine.push_back(i);
      if (entry < 0.0 || p->second < entry) entry = p->second;
    }
    for (const std::size_t i : mine)
      for (std::size_t k = 0; k < j.int_lanes.size(); ++k) {
        if (!j.foes[i][k] || onPath(j.int_lanes[k])) continue;
        PathFoe& f = foes_[j.int_lanes[k]];
        f.s_entry = entry;
        f.must_yield = f.must_yield || j.response[i][k];
      }
  }
  // Unsignalised approaches into a link the path yields to.
  for (const Connection& c : m.connections()) {
    if (c.via.empty() || !c.tl.empty() || !m.hasEdge(c.from_edge)) continue;
    const auto f = foes_.find(c.via);
    if (f == foes_.end() || !f->second.must_yield) continue;
    const Edge& fe = m.edge(c.from_edge);
    if (fe.internal || c.from_lane < 0 || c.from_lane >= static_cast<int>(fe.lanes.size())) continue;
    const std::string& from = fe.lanes[static_cast<std::size_t>(c.from_lane)];
    if (onPath(from)) continue;
    PathFoe a = f->second;
    a.lane_end = m.lane(from).shape.back();
    approaches_.emplace(from, a);
  }
}

std::optional<PathFoe> PathLanes::foe(const std::string& lane) const {
  const auto it = foes_.find(lane);
  if (it == foes_.end()) return std::nullopt;
  return it->second;
}

std::optional<PathFoe> PathLanes::priorityApproach(const std::string& lane) const {
  const auto it = approaches_.find(lane);
  if (it == approaches_.end()) return std::nullopt;
  return it->second;
}

std::optional<double> PathLanes::yieldPoint(const std::string& lane, double x, double y, double speed,
                                            double ego_front_s, double ego_v, const FoeParams& p) const {
  std::optional<PathFoe> f = foe(lane);
  const bool inside = f.has_value();
  if (!inside) f = priorityApproach(lane);
  if (!f || speed < p.min_speed) return std::nullopt;
  const double to_entry = f->s_entry - ego_front_s;
  if (to_entry <= 0.0 || to_entry > p.range || to_entry < ego_v * ego_v / (2.0 * p.max_stop_decel)) return std::nullopt;
  if (!inside) {
    const double t_foe = (f->lane_end - Eigen::Vector2d(x, y)).norm() / std::max(speed, 0.1);
    if (t_foe > to_entry / std::max(ego_v, 0.5) + p.yield_time) return std::nullopt;
  }
  return f->s_entry;
}

std::optional<PathJoin> PathLanes::join(const std::string& lane) const {
  const auto it = joins_.find(lane);
  if (it == joins_.end()) return std::nullopt;
  return it->second;
}

std::optional<double> PathLanes::sInPath(const std::string& lane, double x, double y) const {
  const auto j = join(lane);
  if (!j) return std::nullopt;
  return j->s - (j->point - Eigen::Vector2d(x, y)).norm();
}

}  // namespace map
}  // namespace coopdrive
