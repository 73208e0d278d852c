#include "coopdrive/map/hd_map.hpp"

// STL
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

// POSIX (flock: one parse per cache folder among concurrent processes)
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

// pugixml
#include <pugixml.hpp>
#include <zlib.h>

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

/// The whole file into `bytes`; false (errno set) if it cannot be read.
bool readFile(const std::string& path, std::string* bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) return false;
  bytes->resize(static_cast<std::size_t>(size));
  in.seekg(0);
  in.read(bytes->data(), size);
  return static_cast<bool>(in) || (size == 0 && in.eof());
}

bool isGzip(const std::string& bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f && static_cast<unsigned char>(bytes[1]) == 0x8b;
}

/// A gzip file's content (SUMO reads and writes .net.xml.gz).
/// @throws std::runtime_error naming `path` for a broken gzip stream.
std::string gunzipped(const std::string& bytes, const std::string& path) {
  z_stream zs{};
  if (inflateInit2(&zs, 16 + MAX_WBITS) != Z_OK) throw std::runtime_error("[HdMap::fromNetFile] zlib: inflateInit2 failed");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  zs.avail_in = static_cast<uInt>(bytes.size());
  std::string out;
  char buf[1 << 16];
  int rc = Z_OK;
  for (;;) {
    zs.next_out = reinterpret_cast<Bytef*>(buf);
    zs.avail_out = sizeof buf;
    rc = inflate(&zs, Z_NO_FLUSH);
    out.append(buf, sizeof buf - zs.avail_out);
    // A file of several gzip members (SUMO writes its nets so) goes on with the next one.
    if (rc == Z_STREAM_END && zs.avail_in > 0 && inflateReset(&zs) == Z_OK) continue;
    if (rc != Z_OK) break;
    if (zs.avail_in == 0 && zs.avail_out != 0) {  // all read, the stream not ended: truncated
      rc = Z_BUF_ERROR;
      break;
    }
  }
  inflateEnd(&zs);
  if (rc != Z_STREAM_END)
    throw std::runtime_error("[HdMap::fromNetFile] '" + path + "' is a broken gzip file (zlib: " +
                             (zs.msg != nullptr ? zs.msg : "truncated") + ")");
  return out;
}

}  // namespace

HdMap HdMap::fromNetFile(const std::string& path) {
  std::string bytes;
  if (!readFile(path, &bytes))
    throw std::runtime_error("[HdMap::fromNetFile] cannot read '" + path + "': " + std::strerror(errno));
  return fromNetBytes(bytes, path);
}

HdMap HdMap::fromNetBytes(const std::string& raw, const std::string& path) {
  std::string inflated;
  if (isGzip(raw)) inflated = gunzipped(raw, path);
  const std::string& bytes = isGzip(raw) ? inflated : raw;  // a plain net is not copied
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_buffer(bytes.data(), bytes.size());
  if (!res) {  // where, as an editor shows it: line and column
    const std::size_t at = std::min(bytes.size(), static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, res.offset)));
    const std::size_t line = 1 + static_cast<std::size_t>(std::count(bytes.begin(), bytes.begin() + at, '\n'));
    const std::size_t bol = at == 0 ? std::string::npos : bytes.rfind('\n', at - 1);
    const std::size_t column = bol == std::string::npos ? at + 1 : at - bol;
    throw std::runtime_error("[HdMap::fromNetFile] '" + path + "' is not XML: line " + std::to_string(line) +
                             ", column " + std::to_string(column) + ": " + res.description());
  }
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

std::vector<const Connection*> HdMap::routeConnections(const std::vector<std::string>& edges, int depart_lane) const {
  std::vector<const Connection*> out;
  int current = depart_lane;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const Connection* best = nullptr;
    for (const Connection& c : connections_) {
      if (c.from_edge != edges[i] || c.to_edge != edges[i + 1]) continue;
      // Prefer the driven lane, then the nearest lane index, then straight on.
      auto rank = [&](const Connection* k) {
        return std::abs(k->from_lane - current) * 100 + std::abs(k->to_lane - current);
      };
      if (best == nullptr || rank(&c) < rank(best)) best = &c;
    }
    if (best == nullptr)
      throw std::invalid_argument("[HdMap::route] no connection from edge '" + edges[i] + "' to '" +
                                  edges[i + 1] + "'");
    out.push_back(best);
    current = best->to_lane;
  }
  return out;
}

int HdMap::bestDepartLane(const std::vector<std::string>& edges) const {
  if (edges.empty() || !hasEdge(edges.front())) throw std::invalid_argument("[HdMap::bestDepartLane] unknown first edge");
  const Edge& first = edge(edges.front());
  int best = -1, best_changes = 0;
  for (const std::string& id : first.lanes) {
    const Lane& l = lane(id);
    if (!l.allows("passenger")) continue;
    int changes = 0, current = l.index;
    for (const Connection* c : routeConnections(edges, l.index)) {
      changes += std::abs(c->from_lane - current);
      current = c->to_lane;
    }
    if (best < 0 || changes < best_changes) {
      best = l.index;
      best_changes = changes;
    }
  }
  if (best < 0)
    throw std::invalid_argument("[HdMap::bestDepartLane] no lane of edge '" + first.id + "' allows passenger cars");
  return best;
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
  const std::vector<const Connection*> chain = routeConnections(edges, depart_lane);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const Connection* best = chain[i];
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
  // by about resolution^2 / (4 R) (config/route.yaml: 1 m, 8 passes, 5 cm in
  // all on R = 40 m). They also round the joins of a junction's internal
  // lanes, whose polylines meet the lanes before and after at a kink: the
  // smoothing spans about resolution * sqrt(2 passes) = 4 m, so heading and
  // curvature run continuously across the join (maps/lane_add_junction: the
  // centre of gravity within 0.3 m of SUMO's lanes, 2 m with 3 passes gave 0.32 m).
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
    if (c != nullptr && !c->tl.empty())
      r.stop_lines.push_back({s1, l.id, c->tl, c->link_index, edge(c->to_edge).lanes.at(static_cast<std::size_t>(c->to_lane))});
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


// ---------------------------------------------------------------- the map cache
//
// Cache file layout, host byte order (the file never leaves the machine that
// wrote it; one of the other byte order fails the version check):
//   offset  0  char[8] magic "CDHDMAP\n"
//           8  u32     kCacheFormatVersion
//          12  u32     0 (reserved)
//          16  u64     build stamp of this file (buildStamp())
//          24  u64     size of the .net.xml [bytes]
//          32  u64     hashBytes of the .net.xml
//          40  u64     payload size [bytes]
//          48  u64     hashBytes of the payload
//          56  payload: lanes, edges, connections, signal programs, junctions
//              (std::map entries as key + value, in key order)
// Strings are a u32 length and their bytes, counts u32, ints i32, bools and
// chars one byte, doubles their 8 bytes (bit-exact: the cached map equals the
// parsed one).

namespace {

constexpr char kCacheMagic[8] = {'C', 'D', 'H', 'D', 'M', 'A', 'P', '\n'};
constexpr std::size_t kCacheHeaderSize = 56;

// Every field fromNetFile fills is serialized below: a new field changes the
// size, and this reminds whoever adds it to write / read it and to bump
// kCacheFormatVersion (a forgotten field would silently read back as its
// default). Sizes of x86-64 libstdc++, the only platform we build on.
static_assert(sizeof(Lane) == 232, "Lane changed: update HdMapCodec and bump HdMap::kCacheFormatVersion");
static_assert(sizeof(Connection) == 144, "Connection changed: update HdMapCodec and bump kCacheFormatVersion");
static_assert(sizeof(Edge) == 128, "Edge changed: update HdMapCodec and bump HdMap::kCacheFormatVersion");
static_assert(sizeof(SignalPhase) == 56, "SignalPhase changed: update HdMapCodec and bump kCacheFormatVersion");
static_assert(sizeof(SignalProgram) == 128, "SignalProgram changed: update HdMapCodec and bump kCacheFormatVersion");
static_assert(sizeof(JunctionLinks) == 104, "JunctionLinks changed: update HdMapCodec and bump kCacheFormatVersion");

/// splitmix64's finaliser: a bijective mix of 64 bits.
std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// A fast 64-bit hash of bytes, 8 at a time (not cryptographic: it tells one
/// net, or one intact payload, from another; ~0.1 ms for Bologna's 257 kB).
std::uint64_t hashBytes(const char* p, std::size_t n) {
  std::uint64_t h = mix64(0x9e3779b97f4a7c15ULL ^ n);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    std::uint64_t w;
    std::memcpy(&w, p + i, 8);
    h = mix64(h ^ w);
  }
  std::uint64_t w = 0;
  std::memcpy(&w, p + i, n - i);
  return mix64(h ^ w ^ (static_cast<std::uint64_t>(n - i) << 56));
}

/// Changes with every compilation of this file: a rebuilt parser does not
/// trust the files of an older one (whose fromNetFile may have built another map).
std::uint64_t buildStamp() {
  static const char stamp[] = __DATE__ " " __TIME__;
  return hashBytes(stamp, sizeof(stamp) - 1);
}

/// What identifies a net's content.
struct NetKey {
  std::uint64_t size = 0, hash = 0;
  bool operator<(const NetKey& o) const { return size != o.size ? size < o.size : hash < o.hash; }
};

NetKey netKey(const std::string& bytes) { return {bytes.size(), hashBytes(bytes.data(), bytes.size())}; }

class Writer {
 public:
  template <class T>
  void pod(T v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void count(std::size_t n) {
    if (n > 0xffffffffULL) throw std::length_error("[HdMapCodec] more than 2^32 - 1 elements");
    pod<std::uint32_t>(static_cast<std::uint32_t>(n));
  }
  void boolean(bool b) { pod<std::uint8_t>(b ? 1 : 0); }
  void str(const std::string& s) {
    count(s.size());
    out.append(s);
  }
  void strs(const std::vector<std::string>& v) {
    count(v.size());
    for (const std::string& s : v) str(s);
  }
  void bits(const std::vector<std::vector<bool>>& m) {
    count(m.size());
    for (const auto& row : m) {
      count(row.size());
      for (const bool b : row) boolean(b);
    }
  }
  std::string out;
};

/// Reads what Writer wrote; every read is bounds-checked (throws runtime_error),
/// so a payload that passed its checksum but is malformed still cannot crash.
class Reader {
 public:
  Reader(const char* data, std::size_t size) : p_(data), n_(size) {}
  template <class T>
  T pod() {
    if (n_ - pos_ < sizeof(T)) throw std::runtime_error("payload ends early");
    T v;
    std::memcpy(&v, p_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  /// A count of elements of at least `min_bytes` each: no more than the rest holds.
  std::size_t count(std::size_t min_bytes) {
    const std::size_t c = pod<std::uint32_t>();
    if (c > (n_ - pos_) / min_bytes) throw std::runtime_error("count " + std::to_string(c) + " beyond the payload");
    return c;
  }
  bool boolean() {
    const std::uint8_t b = pod<std::uint8_t>();
    if (b > 1) throw std::runtime_error("bad bool " + std::to_string(b));
    return b == 1;
  }
  std::string str() {
    const std::size_t len = count(1);
    std::string s(p_ + pos_, len);
    pos_ += len;
    return s;
  }
  std::vector<std::string> strs() {
    std::vector<std::string> v(count(4));
    for (std::string& s : v) s = str();
    return v;
  }
  std::vector<std::vector<bool>> bits() {
    std::vector<std::vector<bool>> m(count(4));
    for (auto& row : m) {
      row.resize(count(1));
      for (std::size_t k = 0; k < row.size(); ++k) row[k] = boolean();
    }
    return m;
  }
  bool atEnd() const { return pos_ == n_; }

 private:
  const char* p_;
  std::size_t n_;
  std::size_t pos_ = 0;
};

/// An exclusive flock on `path` for the scope (released by close, and by the
/// kernel if the process dies). Without one (the file cannot be opened or
/// the file system does not lock) loading still works: the cache file is
/// written atomically, so the worst case is a parse per concurrent starter.
class FileLock {
 public:
  explicit FileLock(const std::string& path) : fd_(::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644)) {
    if (fd_ < 0) return;
    while (::flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
    }
  }
  ~FileLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

/// `<net stem>-<hash>-<size>.v<format>.hdmap`: one file per net content and format.
std::string cacheFileName(const std::string& net_path, const NetKey& key) {
  std::string stem = std::filesystem::path(net_path).filename().string();
  const std::string ext = ".net.xml";
  if (stem.size() > ext.size() && stem.compare(stem.size() - ext.size(), ext.size(), ext) == 0)
    stem.resize(stem.size() - ext.size());
  return stem + "-" + hex64(key.hash) + "-" + std::to_string(key.size) + ".v" +
         std::to_string(HdMap::kCacheFormatVersion) + ".hdmap";
}

std::string joined(const std::string& a, const std::string& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return a + "; " + b;
}

}  // namespace

/// The cache file's (de)serialization: a friend of HdMap.
struct HdMapCodec {
  static std::string payload(const HdMap& m) {
    Writer w;
    w.count(m.lanes_.size());
    for (const auto& [key, l] : m.lanes_) {
      w.str(key);
      w.str(l.id);
      w.str(l.edge);
      w.pod<std::int32_t>(l.index);
      w.pod<double>(l.speed);
      w.pod<double>(l.length);
      w.pod<double>(l.width);
      w.boolean(l.internal);
      w.count(l.shape.size());
      for (const Eigen::Vector2d& q : l.shape) {
        w.pod<double>(q.x());
        w.pod<double>(q.y());
      }
      w.strs(l.allow);
      w.strs(l.disallow);
      w.strs(l.change_left);
      w.strs(l.change_right);
      w.boolean(l.change_left_set);
      w.boolean(l.change_right_set);
    }
    w.count(m.edges_.size());
    for (const auto& [key, e] : m.edges_) {
      w.str(key);
      w.str(e.id);
      w.str(e.from);
      w.str(e.to);
      w.boolean(e.internal);
      w.strs(e.lanes);
    }
    w.count(m.connections_.size());
    for (const Connection& c : m.connections_) {
      w.str(c.from_edge);
      w.str(c.to_edge);
      w.pod<std::int32_t>(c.from_lane);
      w.pod<std::int32_t>(c.to_lane);
      w.str(c.via);
      w.str(c.tl);
      w.pod<std::int32_t>(c.link_index);
      w.pod<char>(c.dir);
    }
    w.count(m.programs_.size());
    for (const auto& [key, p] : m.programs_) {
      w.str(key);
      w.str(p.id);
      w.str(p.program_id);
      w.str(p.type);
      w.pod<double>(p.offset);
      w.count(p.phases.size());
      for (const SignalPhase& ph : p.phases) {
        w.pod<double>(ph.duration);
        w.str(ph.state);
        w.pod<double>(ph.min_dur);
        w.pod<double>(ph.max_dur);
      }
    }
    w.count(m.junctions_.size());
    for (const auto& [key, j] : m.junctions_) {
      w.str(key);
      w.str(j.id);
      w.strs(j.int_lanes);
      w.bits(j.foes);
      w.bits(j.response);
    }
    return std::move(w.out);
  }

  /// @throws std::runtime_error for a malformed payload.
  static HdMap fromPayload(const char* data, std::size_t size) {
    Reader r(data, size);
    HdMap m;
    // Minimum bytes of an element: its counts and fixed fields (bounds the counts).
    for (std::size_t n = r.count(8); n > 0; --n) {
      std::string key = r.str();
      Lane l;
      l.id = r.str();
      l.edge = r.str();
      l.index = r.pod<std::int32_t>();
      l.speed = r.pod<double>();
      l.length = r.pod<double>();
      l.width = r.pod<double>();
      l.internal = r.boolean();
      l.shape.resize(r.count(16));
      for (Eigen::Vector2d& q : l.shape) {
        q.x() = r.pod<double>();
        q.y() = r.pod<double>();
      }
      l.allow = r.strs();
      l.disallow = r.strs();
      l.change_left = r.strs();
      l.change_right = r.strs();
      l.change_left_set = r.boolean();
      l.change_right_set = r.boolean();
      m.lanes_.emplace_hint(m.lanes_.end(), std::move(key), std::move(l));
    }
    for (std::size_t n = r.count(8); n > 0; --n) {
      std::string key = r.str();
      Edge e;
      e.id = r.str();
      e.from = r.str();
      e.to = r.str();
      e.internal = r.boolean();
      e.lanes = r.strs();
      m.edges_.emplace_hint(m.edges_.end(), std::move(key), std::move(e));
    }
    m.connections_.resize(r.count(8));
    for (Connection& c : m.connections_) {
      c.from_edge = r.str();
      c.to_edge = r.str();
      c.from_lane = r.pod<std::int32_t>();
      c.to_lane = r.pod<std::int32_t>();
      c.via = r.str();
      c.tl = r.str();
      c.link_index = r.pod<std::int32_t>();
      c.dir = r.pod<char>();
    }
    for (std::size_t n = r.count(8); n > 0; --n) {
      std::string key = r.str();
      SignalProgram p;
      p.id = r.str();
      p.program_id = r.str();
      p.type = r.str();
      p.offset = r.pod<double>();
      p.phases.resize(r.count(28));
      for (SignalPhase& ph : p.phases) {
        ph.duration = r.pod<double>();
        ph.state = r.str();
        ph.min_dur = r.pod<double>();
        ph.max_dur = r.pod<double>();
      }
      m.programs_.emplace_hint(m.programs_.end(), std::move(key), std::move(p));
    }
    for (std::size_t n = r.count(8); n > 0; --n) {
      std::string key = r.str();
      JunctionLinks j;
      j.id = r.str();
      j.int_lanes = r.strs();
      j.foes = r.bits();
      j.response = r.bits();
      m.junctions_.emplace_hint(m.junctions_.end(), std::move(key), std::move(j));
    }
    if (!r.atEnd()) throw std::runtime_error("bytes after the last junction");
    if (m.lanes_.empty()) throw std::runtime_error("no lanes");  // fromNetFile never returns such a map
    return m;
  }

  /// The map in cache file `file` if it is intact and for `key`'s net; else
  /// nothing, with `why` ("" when the file simply does not exist). Never throws.
  static std::optional<HdMap> readCacheFile(const std::string& file, const NetKey& key, std::string* why) {
    try {
      return tryReadCacheFile(file, key, why);
    } catch (const std::exception& e) {
      *why = std::string("cannot read it: ") + e.what();
      return std::nullopt;
    }
  }

  static std::optional<HdMap> tryReadCacheFile(const std::string& file, const NetKey& key, std::string* why) {
    why->clear();
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return std::nullopt;
    std::string bytes;
    if (!readFile(file, &bytes)) {
      *why = std::string("cannot read it: ") + std::strerror(errno);
      return std::nullopt;
    }
    if (bytes.size() < kCacheHeaderSize) {
      *why = "truncated (" + std::to_string(bytes.size()) + " bytes, shorter than its header)";
      return std::nullopt;
    }
    const char* h = bytes.data();
    auto u32At = [h](std::size_t off) {
      std::uint32_t v;
      std::memcpy(&v, h + off, 4);
      return v;
    };
    auto u64At = [h](std::size_t off) {
      std::uint64_t v;
      std::memcpy(&v, h + off, 8);
      return v;
    };
    if (std::memcmp(h, kCacheMagic, sizeof(kCacheMagic)) != 0) {
      *why = "not a coopdrive map cache file";
      return std::nullopt;
    }
    if (u32At(8) != HdMap::kCacheFormatVersion) {
      *why = "format version " + std::to_string(u32At(8)) + ", this build reads " +
             std::to_string(HdMap::kCacheFormatVersion);
      return std::nullopt;
    }
    if (u64At(16) != buildStamp()) {
      *why = "written by another build of the map parser";
      return std::nullopt;
    }
    if (u64At(24) != key.size || u64At(32) != key.hash) {
      *why = "of another net (size " + std::to_string(u64At(24)) + " bytes, this one " + std::to_string(key.size) +
             ", or another hash)";
      return std::nullopt;
    }
    const std::uint64_t payload_size = u64At(40);
    if (payload_size != bytes.size() - kCacheHeaderSize) {
      *why = "truncated or overlong (payload " + std::to_string(bytes.size() - kCacheHeaderSize) + " bytes, header says " +
             std::to_string(payload_size) + ")";
      return std::nullopt;
    }
    if (u64At(48) != hashBytes(h + kCacheHeaderSize, payload_size)) {
      *why = "corrupt (payload checksum mismatch)";
      return std::nullopt;
    }
    try {
      return fromPayload(h + kCacheHeaderSize, payload_size);
    } catch (const std::exception& e) {
      *why = std::string("malformed payload: ") + e.what();
      return std::nullopt;
    }
  }

  /// Writes `m` to `file` atomically; "" or what went wrong (never throws).
  static std::string writeCacheFile(const std::string& file, const NetKey& key, const HdMap& m) {
    try {
      return tryWriteCacheFile(file, key, m);
    } catch (const std::exception& e) {
      return "cannot write cache file '" + file + "': " + e.what();
    }
  }

  static std::string tryWriteCacheFile(const std::string& file, const NetKey& key, const HdMap& m) {
    static std::atomic<unsigned> counter{0};
    const std::string payload_bytes = payload(m);
    std::string header(kCacheHeaderSize, '\0');
    auto put = [&header](std::size_t off, auto v) { std::memcpy(header.data() + off, &v, sizeof(v)); };
    std::memcpy(header.data(), kCacheMagic, sizeof(kCacheMagic));
    put(8, HdMap::kCacheFormatVersion);
    put(12, std::uint32_t{0});
    put(16, buildStamp());
    put(24, key.size);
    put(32, key.hash);
    put(40, static_cast<std::uint64_t>(payload_bytes.size()));
    put(48, hashBytes(payload_bytes.data(), payload_bytes.size()));
    // A name no other writer (process or thread) uses: rename() makes it the
    // cache file in one step, so a reader sees the old file or the whole new one.
    const std::string tmp = file + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out.write(header.data(), static_cast<std::streamsize>(header.size()));
      out.write(payload_bytes.data(), static_cast<std::streamsize>(payload_bytes.size()));
      out.close();
      if (!out) {
        const std::string err = std::strerror(errno);
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        return "cannot write cache file '" + tmp + "': " + err;
      }
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      return "cannot rename '" + tmp + "' to '" + file + "': " + ec.message();
    }
    return "";
  }

  static HdMap throughCacheDir(const std::string& bytes, const std::string& net_path, const std::string& cache_dir,
                               MapLoadInfo& info) {
    info = MapLoadInfo{};
    if (cache_dir.empty()) return HdMap::fromNetBytes(bytes, net_path);
    const NetKey key = netKey(bytes);
    std::error_code ec;
    std::filesystem::create_directories(cache_dir, ec);
    if (ec) {
      info.warning = "cannot create map cache folder '" + cache_dir + "': " + ec.message() + " (parsed the net)";
      return HdMap::fromNetBytes(bytes, net_path);
    }
    info.cache_file = (std::filesystem::path(cache_dir) / cacheFileName(net_path, key)).string();
    std::string why;
    if (std::optional<HdMap> m = readCacheFile(info.cache_file, key, &why)) {
      info.source = MapLoadInfo::Source::kCacheFile;
      return std::move(*m);
    }
    // Absent or unusable: the first of the concurrent starters parses, the
    // others wait here and then read its file.
    const FileLock lock(info.cache_file + ".lock");
    const std::string first_why = why;
    if (std::optional<HdMap> m = readCacheFile(info.cache_file, key, &why)) {
      info.source = MapLoadInfo::Source::kCacheFile;
      return std::move(*m);
    }
    if (why.empty()) why = first_why;
    HdMap m = HdMap::fromNetBytes(bytes, net_path);
    info.source = MapLoadInfo::Source::kParsed;
    const std::string ignored = why.empty() ? "" : "ignored map cache file '" + info.cache_file + "': " + why;
    info.warning = joined(ignored, writeCacheFile(info.cache_file, key, m));
    return m;
  }
};

HdMap HdMap::loadThroughCacheDir(const std::string& net_path, const std::string& cache_dir, MapLoadInfo* info) {
  std::string bytes;
  if (!readFile(net_path, &bytes)) return fromNetFile(net_path);  // throws, naming the file
  MapLoadInfo local;
  return HdMapCodec::throughCacheDir(bytes, net_path, cache_dir, info != nullptr ? *info : local);
}

namespace {
using MapPtr = std::shared_ptr<const HdMap>;
/// load()'s process cache: a map per net content, or the future of one in flight.
struct ProcessCache {
  std::mutex mutex;
  std::map<NetKey, std::shared_future<MapPtr>> maps;
};
ProcessCache& processCache() {
  static ProcessCache cache;
  return cache;
}
}  // namespace

std::shared_ptr<const HdMap> HdMap::load(const std::string& net_path, const std::string& cache_dir,
                                         MapLoadInfo* info) {
  std::string bytes;
  if (!readFile(net_path, &bytes)) return std::make_shared<const HdMap>(fromNetFile(net_path));  // throws, naming it
  const NetKey key = netKey(bytes);
  ProcessCache& cache = processCache();
  std::promise<MapPtr> promise;
  std::shared_future<MapPtr> shared;
  {
    const std::lock_guard<std::mutex> lock(cache.mutex);
    const auto it = cache.maps.find(key);
    if (it != cache.maps.end()) {
      shared = it->second;
    } else {
      cache.maps.emplace(key, promise.get_future().share());
    }
  }
  if (shared.valid()) {  // another call has it, or is loading it: wait for that one
    MapPtr m = shared.get();
    if (info != nullptr) *info = MapLoadInfo{MapLoadInfo::Source::kProcess, "", ""};
    return m;
  }
  try {
    MapLoadInfo local;
    auto m = std::make_shared<const HdMap>(
        HdMapCodec::throughCacheDir(bytes, net_path, cache_dir, info != nullptr ? *info : local));
    promise.set_value(m);
    return m;
  } catch (...) {
    {
      const std::lock_guard<std::mutex> lock(cache.mutex);
      cache.maps.erase(key);  // a later call tries again
    }
    promise.set_exception(std::current_exception());
    throw;
  }
}

void HdMap::clearProcessCache() {
  ProcessCache& cache = processCache();
  const std::lock_guard<std::mutex> lock(cache.mutex);
  cache.maps.clear();
}

}  // namespace map
}  // namespace coopdrive
