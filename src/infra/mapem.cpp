#include "coopdrive/infra/mapem.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace coopdrive {
namespace infra {

namespace its = v2x::its;

namespace {

/// `shape` from its start, cut at `max_length` [m] and densified to `spacing` (0: as it is).
std::vector<Eigen::Vector2d> cut(const std::vector<Eigen::Vector2d>& shape, double max_length, double spacing) {
  std::vector<Eigen::Vector2d> out;
  if (shape.empty()) return out;
  out.push_back(shape.front());
  double run = 0.0;
  for (std::size_t i = 1; i < shape.size() && run < max_length; ++i) {
    Eigen::Vector2d a = shape[i - 1], b = shape[i];
    double len = (b - a).norm();
    if (run + len > max_length) {
      b = a + (b - a) * ((max_length - run) / len);
      len = max_length - run;
    }
    const int pieces = spacing > 0.0 ? std::max(1, static_cast<int>(std::ceil(len / spacing))) : 1;
    for (int k = 1; k <= pieces; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
    run += len;
  }
  // At most 63 nodes (NodeSetXY): every k-th, the last kept.
  if (out.size() > 63) {
    std::vector<Eigen::Vector2d> thin;
    const double step = static_cast<double>(out.size() - 1) / 62.0;
    for (int k = 0; k <= 62; ++k) thin.push_back(out[static_cast<std::size_t>(std::lround(k * step))]);
    out = thin;
  }
  return out;
}

/// A node offset of dx, dy [cm] in the smallest Node-XY that holds it (node-XY1 .. node-XY6).
its::NodeOffsetPointXY offset(long dx, long dy) {
  its::NodeOffsetPointXY p;
  const long m = std::max(std::abs(dx), std::abs(dy));
  if (m <= 511) p.value = its::NodeXYOffset<-512, 511>{dx, dy};
  else if (m <= 1023) p.value = its::NodeXYOffset<-1024, 1023>{dx, dy};
  else if (m <= 2047) p.value = its::NodeXYOffset<-2048, 2047>{dx, dy};
  else if (m <= 4095) p.value = its::NodeXYOffset<-4096, 4095>{dx, dy};
  else if (m <= 8191) p.value = its::NodeXYOffset<-8192, 8191>{dx, dy};
  else p.value = its::NodeXYOffset<-32768, 32767>{dx, dy};  // > 327 m: the encoder names it
  return p;
}

/// DSRC AllowedManeuvers of a SUMO link direction: bit 0 straight, 1 left, 2 right, 3 U-turn.
v2x::uper::Bits<12, 12> maneuver(char dir) {
  v2x::uper::Bits<12, 12> b;
  const int bit = dir == 's' ? 0 : (dir == 'l' || dir == 'L') ? 1 : (dir == 'r' || dir == 'R') ? 2 : dir == 't' ? 3 : 0;
  b.bits[static_cast<std::size_t>(bit)] = true;
  return b;
}
}  // namespace

MapemLayout buildMapem(const map::HdMap& net, const RsuSignal& signal, const map::Projection& projection,
                       const MapemParams& params) {
  const std::string ctx = "[buildMapem] signal '" + signal.id + "': ";
  if (!signal.site) throw std::invalid_argument(ctx + "has no links from a normal lane");
  MapemLayout out;
  out.reference = *signal.site;
  // Signal groups: one per distinct column of the program's states.
  std::map<std::string, int> group_of_column;
  const std::size_t links = signal.phases.empty() ? 0 : signal.phases.front().state.size();
  for (std::size_t i = 0; i < links; ++i) {
    std::string col;
    for (const PhaseBounds& p : signal.phases) col += i < p.state.size() ? p.state[i] : '?';
    auto it = group_of_column.find(col);
    if (it == group_of_column.end()) it = group_of_column.emplace(col, static_cast<int>(group_of_column.size()) + 1).first;
    out.signal_group_of_link[static_cast<int>(i)] = it->second;
  }
  // The signal's links from normal lanes: ingress and egress lanes.
  std::vector<const map::Connection*> conns;
  std::set<std::string> ingress, egress;
  std::map<std::string, int> approach_of_edge;
  for (const map::Connection& c : net.connections()) {
    if (c.tl != signal.id || net.edge(c.from_edge).internal) continue;
    conns.push_back(&c);
    ingress.insert(net.edge(c.from_edge).lanes.at(static_cast<std::size_t>(c.from_lane)));
    egress.insert(net.edge(c.to_edge).lanes.at(static_cast<std::size_t>(c.to_lane)));
  }
  int next = 1;
  for (const std::string& l : ingress) out.lane_id[l] = next++;
  for (const std::string& l : egress)
    if (!out.lane_id.count(l)) out.lane_id[l] = next++;
  if (next - 1 > 255) throw std::invalid_argument(ctx + std::to_string(next - 1) + " lanes: a MAPEM holds 255");
  auto approachOf = [&](const std::string& edge) {
    auto it = approach_of_edge.find(edge);
    if (it == approach_of_edge.end()) it = approach_of_edge.emplace(edge, static_cast<int>(approach_of_edge.size()) % 15 + 1).first;
    return it->second;
  };

  its::IntersectionGeometry& g = out.intersection;
  g.id.id = params.intersection_id;
  g.revision = 1;
  const map::GeoPoint ref = projection.toGeo(out.reference);
  g.refPoint.lat = map::toTenthMicroDegree(ref.latitude);
  g.refPoint.long_ = map::toTenthMicroDegree(ref.longitude);
  // The node offsets: east / north of the reference point (its own tangent plane).
  const map::LocalTangentPlane enu(ref);
  double width_sum = 0.0;
  g.laneSet.items.clear();
  for (const auto& [sumo_lane, id] : out.lane_id) {
    const map::Lane& lane = net.lane(sumo_lane);
    width_sum += lane.width;
    its::GenericLane gl;
    gl.laneID = id;
    const bool in = ingress.count(sumo_lane) > 0;
    std::vector<Eigen::Vector2d> shape = lane.shape;
    if (in) std::reverse(shape.begin(), shape.end());  // from the stop line upstream
    const std::vector<Eigen::Vector2d> pts = cut(shape, params.max_lane_length, params.node_spacing);
    if (pts.size() < 2) throw std::invalid_argument(ctx + "lane '" + sumo_lane + "' has fewer than 2 points");
    its::NodeSetXY nodes;
    nodes.items.clear();
    long px = 0, py = 0;
    for (const Eigen::Vector2d& p : pts) {
      const Eigen::Vector2d e = enu.toXY(projection.toGeo(p));
      const long x = std::lround(e.x() * 100.0), y = std::lround(e.y() * 100.0);
      its::NodeXY n;
      n.delta = offset(x - px, y - py);
      nodes.items.push_back(n);
      px = x;
      py = y;
    }
    gl.nodeList.value = nodes;
    gl.laneAttributes.directionalUse.bits = {in, !in};  // ingressPath / egressPath
    if (in) {
      gl.ingressApproach = approachOf(lane.edge);
      its::SeqOf<its::Connection, 1, 16> to;
      to.items.clear();
      for (const map::Connection* c : conns) {
        if (net.edge(c->from_edge).lanes.at(static_cast<std::size_t>(c->from_lane)) != sumo_lane) continue;
        its::Connection k;
        k.connectingLane.lane = out.lane_id.at(net.edge(c->to_edge).lanes.at(static_cast<std::size_t>(c->to_lane)));
        k.connectingLane.maneuver = maneuver(c->dir);
        if (out.signal_group_of_link.count(c->link_index)) k.signalGroup = out.signal_group_of_link.at(c->link_index);
        if (to.items.size() < 16) to.items.push_back(k);
      }
      if (!to.items.empty()) gl.connectsTo = to;
    } else {
      gl.egressApproach = approachOf(lane.edge);
    }
    g.laneSet.items.push_back(gl);
  }
  g.laneWidth = std::lround(width_sum / static_cast<double>(out.lane_id.size()) * 100.0);
  return out;
}

std::vector<Eigen::Vector2d> lanePoints(const its::GenericLane& lane, const its::Position3D& reference,
                                        const map::Projection& projection) {
  std::vector<Eigen::Vector2d> out;
  const auto* nodes = std::get_if<its::NodeSetXY>(&lane.nodeList.value);
  if (!nodes) return out;  // a computed lane: not described by nodes
  const map::LocalTangentPlane enu(
      {map::fromTenthMicroDegree(reference.lat), map::fromTenthMicroDegree(reference.long_)});
  double x = 0.0, y = 0.0;
  for (const its::NodeXY& n : nodes->items) {
    bool absolute = false;
    std::visit(
        [&](const auto& d) {
          using D = std::decay_t<decltype(d)>;
          if constexpr (std::is_same_v<D, its::NodeLLmD64b>) {
            out.push_back(projection.toXY({map::fromTenthMicroDegree(d.lat), map::fromTenthMicroDegree(d.lon)}));
            absolute = true;
          } else if constexpr (std::is_same_v<D, its::RegionalExtension>) {
            absolute = true;  // a region's node: not ours to place
          } else {
            x += static_cast<double>(d.x.value) / 100.0;
            y += static_cast<double>(d.y.value) / 100.0;
          }
        },
        n.delta.value);
    if (!absolute) out.push_back(projection.toXY(enu.toGeo(Eigen::Vector2d(x, y))));
  }
  return out;
}

}  // namespace infra
}  // namespace coopdrive
