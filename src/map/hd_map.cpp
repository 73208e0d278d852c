#include "coopdrive/map/hd_map.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

// pugixml
#include <pugixml.hpp>

namespace coopdrive {
namespace map {

namespace {
SignalProgram readProgram(const pugi::xml_node t) {
  SignalProgram p;
  p.id = t.attribute("id").as_string();
  p.program_id = t.attribute("programID").as_string();
  p.type = t.attribute("type").as_string("static");
  p.offset = t.attribute("offset").as_double(0.0);
  for (const pugi::xml_node ph : t.children("phase")) {
    SignalPhase f;
    f.duration = ph.attribute("duration").as_double(0.0);
    f.state = ph.attribute("state").as_string();
    f.min_dur = ph.attribute("minDur").as_double(f.duration);
    f.max_dur = ph.attribute("maxDur").as_double(f.duration);
    if (f.max_dur < f.min_dur) f.max_dur = f.min_dur;
    p.phases.push_back(std::move(f));
  }
  return p;
}


constexpr double kDefaultLaneWidth = 3.2;  // [m] SUMO's default when a lane has no width

std::vector<Eigen::Vector2d> parseShape(const std::string& text, const std::string& where) {
  std::vector<Eigen::Vector2d> pts;
  std::istringstream is(text);
  std::string tok;
  while (is >> tok) {
    const auto comma = tok.find(',');
    if (comma == std::string::npos)
      throw std::invalid_argument("[HdMap::fromNetFile] bad shape point '" + tok + "' in " + where);
    try {
      pts.emplace_back(std::stod(tok.substr(0, comma)), std::stod(tok.substr(comma + 1)));
    } catch (const std::exception&) {
      throw std::invalid_argument("[HdMap::fromNetFile] bad shape point '" + tok + "' in " + where);
    }
    if (!pts.back().allFinite())
      throw std::invalid_argument("[HdMap::fromNetFile] non-finite shape point in " + where);
  }
  if (pts.size() < 2) throw std::invalid_argument("[HdMap::fromNetFile] shape with < 2 points in " + where);
  return pts;
}

std::vector<std::string> classList(const pugi::xml_node l, const char* attr) {
  std::vector<std::string> out;
  std::istringstream is(l.attribute(attr).as_string());
  for (std::string c; is >> c;) out.push_back(c);
  return out;
}

bool listed(const std::vector<std::string>& list, const std::string& vclass) {
  return std::find(list.begin(), list.end(), vclass) != list.end() ||
         std::find(list.begin(), list.end(), "all") != list.end();
}

double polylineLength(const std::vector<Eigen::Vector2d>& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

}  // namespace

HdMap HdMap::fromNetFile(const std::string& path) {
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_file(path.c_str());
  if (!res)
    throw std::runtime_error("[HdMap::fromNetFile] cannot parse '" + path + "': " + res.description() +
                             " at offset " + std::to_string(res.offset));
  const pugi::xml_node net = doc.child("net");
  if (!net) throw std::runtime_error("[HdMap::fromNetFile] '" + path + "' is not a SUMO network (no <net>)");
  HdMap m;
  for (const pugi::xml_node e : net.children("edge")) {
    Edge edge;
    edge.id = e.attribute("id").as_string();
    edge.internal = std::string(e.attribute("function").as_string()) == "internal";
    edge.from = e.attribute("from").as_string();
    edge.to = e.attribute("to").as_string();
    for (const pugi::xml_node l : e.children("lane")) {
      Lane lane;
      lane.id = l.attribute("id").as_string();
      lane.edge = edge.id;
      lane.index = l.attribute("index").as_int(-1);
      lane.speed = l.attribute("speed").as_double(-1.0);
      lane.length = l.attribute("length").as_double(-1.0);
      lane.width = l.attribute("width").as_double(kDefaultLaneWidth);
      lane.internal = edge.internal;
      const std::string where = "'" + path + "' lane '" + lane.id + "'";
      if (lane.id.empty() || lane.index < 0 || !(lane.speed > 0.0) || !(lane.length >= 0.0) || !(lane.width > 0.0))
        throw std::invalid_argument("[HdMap::fromNetFile] lane with missing or bad id/index/speed/length/width in " + where);
      lane.shape = parseShape(l.attribute("shape").as_string(), where);
      lane.allow = classList(l, "allow");
      lane.disallow = classList(l, "disallow");
      lane.change_left_set = !l.attribute("changeLeft").empty();
      lane.change_right_set = !l.attribute("changeRight").empty();
      lane.change_left = classList(l, "changeLeft");
      lane.change_right = classList(l, "changeRight");
      if (static_cast<int>(edge.lanes.size()) <= lane.index) edge.lanes.resize(lane.index + 1);
      edge.lanes[lane.index] = lane.id;
      m.lanes_[lane.id] = std::move(lane);
    }
    m.edges_[edge.id] = std::move(edge);
  }
  for (const pugi::xml_node c : net.children("connection")) {
    Connection con;
    con.from_edge = c.attribute("from").as_string();
    con.to_edge = c.attribute("to").as_string();
    con.from_lane = c.attribute("fromLane").as_int(-1);
    con.to_lane = c.attribute("toLane").as_int(-1);
    con.via = c.attribute("via").as_string();
    con.tl = c.attribute("tl").as_string();
    con.link_index = c.attribute("linkIndex").as_int(-1);
    const std::string dir = c.attribute("dir").as_string("s");
    con.dir = dir.empty() ? 's' : dir[0];
    m.connections_.push_back(std::move(con));
  }
  for (const pugi::xml_node j : net.children("junction")) {
    JunctionLinks jl;
    jl.id = j.attribute("id").as_string();
    std::istringstream lanes(j.attribute("intLanes").as_string());
    for (std::string l; lanes >> l;) jl.int_lanes.push_back(l);
    if (jl.int_lanes.empty()) continue;
    const std::size_t n = jl.int_lanes.size();
    jl.foes.assign(n, std::vector<bool>(n, false));
    jl.response.assign(n, std::vector<bool>(n, false));
    for (const pugi::xml_node r : j.children("request")) {
      const int i = r.attribute("index").as_int(-1);
      if (i < 0 || i >= static_cast<int>(n)) continue;
      // The bit strings are read from the right: character j from the end is link j.
      const std::string foes = r.attribute("foes").as_string(), resp = r.attribute("response").as_string();
      for (std::size_t k = 0; k < n; ++k) {
        if (k < foes.size()) jl.foes[i][k] = foes[foes.size() - 1 - k] == '1';
        if (k < resp.size()) jl.response[i][k] = resp[resp.size() - 1 - k] == '1';
      }
    }
    m.junctions_[jl.id] = std::move(jl);
  }
  for (const pugi::xml_node t : net.children("tlLogic")) {
    SignalProgram p = readProgram(t);
    m.programs_[p.id] = std::move(p);
  }
  if (m.lanes_.empty()) throw std::runtime_error("[HdMap::fromNetFile] '" + path + "' has no lanes");
  return m;
}

bool SignalProgram::fixedTime() const {
  if (type == "static") return true;
  for (const SignalPhase& ph : phases)
    if (ph.max_dur > ph.min_dur) return false;
  return true;
}

void HdMap::loadSignalPrograms(const std::string& path) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_file(path.c_str());
  if (!r) throw std::invalid_argument("[HdMap::loadSignalPrograms] cannot parse '" + path + "': " + r.description());
  for (const pugi::xml_node t : doc.document_element().children("tlLogic")) {
    SignalProgram p = readProgram(t);
    if (!programs_.count(p.id))
      throw std::invalid_argument("[HdMap::loadSignalPrograms] '" + path + "' has a program for traffic light '" + p.id +
                                  "', which the network does not have");
    programs_[p.id] = std::move(p);
  }
}

const Lane& HdMap::lane(const std::string& id) const {
  const auto it = lanes_.find(id);
  if (it == lanes_.end()) throw std::invalid_argument("[HdMap::lane] unknown lane '" + id + "'");
  return it->second;
}

const Edge& HdMap::edge(const std::string& id) const {
  const auto it = edges_.find(id);
  if (it == edges_.end()) throw std::invalid_argument("[HdMap::edge] unknown edge '" + id + "'");
  return it->second;
}

const Lane* HdMap::leftNeighbour(const std::string& id) const {
  const Lane& l = lane(id);
  const Edge& e = edge(l.edge);
  if (l.index + 1 >= static_cast<int>(e.lanes.size())) return nullptr;
  return &lane(e.lanes[l.index + 1]);
}

const Lane* HdMap::rightNeighbour(const std::string& id) const {
  const Lane& l = lane(id);
  if (l.index == 0) return nullptr;
  return &lane(edge(l.edge).lanes[l.index - 1]);
}

bool Lane::allows(const std::string& vclass) const {
  if (listed(disallow, vclass)) return false;
  return allow.empty() || listed(allow, vclass);
}

bool Lane::changePermitted(int side, const std::string& vclass) const {
  if (side != 1 && side != -1) throw std::invalid_argument("[Lane::changePermitted] side must be +1 (left) or -1 (right)");
  if (side == 1) return !change_left_set || listed(change_left, vclass);
  return !change_right_set || listed(change_right, vclass);
}

std::string HdMap::neighbourLane(const std::string& lane_id, int side) const {
  if (side != 1 && side != -1)
    throw std::invalid_argument("[HdMap::neighbourLane] side must be +1 (left) or -1 (right), not " + std::to_string(side));
  const Lane* n = side == 1 ? leftNeighbour(lane_id) : rightNeighbour(lane_id);
  return n == nullptr ? std::string() : n->id;
}

bool HdMap::canChange(const std::string& lane_id, int side, const std::string& vclass) const {
  const std::string n = neighbourLane(lane_id, side);
  if (n.empty()) return false;
  return lane(n).allows(vclass) && lane(lane_id).changePermitted(side, vclass);
}

std::vector<const Connection*> HdMap::connectionsFrom(const std::string& lane_id) const {
  const Lane& l = lane(lane_id);
  std::vector<const Connection*> out;
  for (const Connection& c : connections_)
    if (c.from_edge == l.edge && c.from_lane == l.index) out.push_back(&c);
  return out;
}

Route HdMap::route(const std::vector<std::string>& edges, int depart_lane, double resolution,
                   int smoothing_passes) const {
  if (edges.empty()) throw std::invalid_argument("[HdMap::route] empty route");
  if (!(resolution > 0.0)) throw std::invalid_argument("[HdMap::route] resolution must be > 0");
  if (smoothing_passes < 0) throw std::invalid_argument("[HdMap::route] smoothing_passes must be >= 0");
  for (const std::string& e : edges) {
    if (!hasEdge(e)) throw std::invalid_argument("[HdMap::route] unknown route edge '" + e + "'");
    if (edge(e).internal) throw std::invalid_argument("[HdMap::route] route edge '" + e + "' is internal");
  }
  const Edge& first = edge(edges.front());
  if (depart_lane < 0 || depart_lane >= static_cast<int>(first.lanes.size()))
    throw std::invalid_argument("[HdMap::route] depart_lane " + std::to_string(depart_lane) + " not on edge '" +
                                first.id + "' (" + std::to_string(first.lanes.size()) + " lanes)");
  // 1. The lane sequence: per edge the driven lane, then the internal lanes.
  struct Piece {
    const Lane* lane;
    const Connection* into_junction;  // the connection leaving this lane (normal lanes), or null
  };
  std::vector<Piece> pieces;
  const Lane* current = &lane(first.lanes[depart_lane]);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const Connection* best = nullptr;
    for (const Connection& c : connections_) {
      if (c.from_edge != edges[i] || c.to_edge != edges[i + 1]) continue;
      // Prefer the driven lane, then the nearest lane index, then straight on.
      auto rank = [&](const Connection* k) {
        return std::abs(k->from_lane - current->index) * 100 + std::abs(k->to_lane - current->index);
      };
      if (best == nullptr || rank(&c) < rank(best)) best = &c;
    }
    if (best == nullptr)
      throw std::invalid_argument("[HdMap::route] no connection from edge '" + edges[i] + "' to '" +
                                  edges[i + 1] + "'");
    // The route changes lanes only where it must; on this reference path the
    // change happens over the whole edge (the tactical layer refines it).
    current = &lane(edge(edges[i]).lanes.at(best->from_lane));
    pieces.push_back({current, best});
    std::string via = best->via;
    while (!via.empty()) {
      const Lane* internal = &lane(via);
      pieces.push_back({internal, nullptr});
      via.clear();
      for (const Connection& c : connections_)
        if (c.from_edge == internal->edge && c.from_lane == internal->index && !c.via.empty()) via = c.via;
    }
    current = &lane(edge(edges[i + 1]).lanes.at(best->to_lane));
  }
  pieces.push_back({current, nullptr});

  // 2. One polyline, points closer than 0.1 m merged, then resampled.
  std::vector<Eigen::Vector2d> poly;
  std::vector<double> piece_end;  // polyline length at the end of each piece
  for (const Piece& p : pieces) {
    for (const Eigen::Vector2d& q : p.lane->shape)
      if (poly.empty() || (q - poly.back()).norm() > 0.1) poly.push_back(q);
    piece_end.push_back(polylineLength(poly));
  }
  const double total = polylineLength(poly);
  if (total < 3.0 * resolution)
    throw std::invalid_argument("[HdMap::route] route is too short (" + std::to_string(total) + " m)");
  const int n = static_cast<int>(std::ceil(total / resolution));
  std::vector<double> xs, ys;
  std::size_t seg = 1;
  double seg_start = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double d = total * k / n;
    while (seg + 1 < poly.size() && seg_start + (poly[seg] - poly[seg - 1]).norm() < d) {
      seg_start += (poly[seg] - poly[seg - 1]).norm();
      ++seg;
    }
    const double len = (poly[seg] - poly[seg - 1]).norm();
    const double w = len > 0.0 ? std::clamp((d - seg_start) / len, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = poly[seg - 1] + w * (poly[seg] - poly[seg - 1]);
    xs.push_back(q.x());
    ys.push_back(q.y());
  }
  // SUMO lane shapes are polylines: resampled points on their chords make a
  // spline's curvature ring between the vertices. [1 2 1] / 4 passes (ends
  // fixed) remove that; each pass moves a point on a curve of radius R inward
  // by about resolution^2 / (4 R) (2.5 cm at 2 m on R = 40 m).
  for (int pass = 0; pass < smoothing_passes; ++pass) {
    std::vector<double> sx = xs, sy = ys;
    for (std::size_t k = 1; k + 1 < xs.size(); ++k) {
      sx[k] = 0.25 * (xs[k - 1] + 2.0 * xs[k] + xs[k + 1]);
      sy[k] = 0.25 * (ys[k - 1] + 2.0 * ys[k] + ys[k + 1]);
    }
    xs.swap(sx);
    ys.swap(sy);
  }
  common::ArcLengthSpline spline(xs, ys);
  const double scale = spline.length() / total;  // polyline -> spline arc length

  // 3. Lanes, boundaries and limits by s (steps at piece boundaries).
  Route r;
  r.edges = edges;
  std::vector<double> st, left, right, limit;
  double s0 = 0.0;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const Lane& l = *pieces[i].lane;
    const double s1 = piece_end[i] * scale;
    r.lanes.push_back({l.id, s0, s1});
    if (s1 - s0 > 2e-3) {
      for (double s : {s0 + 1e-3, s1}) {
        if (!st.empty() && s <= st.back()) continue;
        st.push_back(s);
        left.push_back(0.5 * l.width);
        right.push_back(0.5 * l.width);
        limit.push_back(l.speed);
      }
    }
    const Connection* c = pieces[i].into_junction;
    if (c != nullptr && !c->tl.empty()) r.stop_lines.push_back({s1, l.id, c->tl, c->link_index});
    s0 = s1;
  }
  r.path = std::make_shared<const common::ReferencePath>(std::move(spline), st, left, right, limit);
  return r;
}

Route HdMap::laneRoute(const std::vector<std::string>& edges, const std::string& lane_id, double resolution,
                       int smoothing_passes) const {
  if (!hasLane(lane_id)) throw std::invalid_argument("[HdMap::laneRoute] unknown lane '" + lane_id + "'");
  const Lane& l = lane(lane_id);
  const auto it = std::find(edges.begin(), edges.end(), l.edge);
  if (it == edges.end())
    throw std::invalid_argument("[HdMap::laneRoute] lane '" + lane_id + "' is not on an edge of the route");
  return route(std::vector<std::string>(it, edges.end()), l.index, resolution, smoothing_passes);
}

}  // namespace map
}  // namespace coopdrive
