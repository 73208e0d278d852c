#pragma once

// STL
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

// Eigen
#include <Eigen/Core>

#include "coopdrive/common/reference_path.hpp"

namespace coopdrive {
namespace map {

/// A lane of a SUMO network (normal or internal junction lane).
struct Lane {
  std::string id;                       ///< SUMO lane id, e.g. "E1_0" or ":J1_0_0"
  std::string edge;                     ///< its edge id
  int index = 0;                        ///< 0 = rightmost
  double speed = 0.0;                   ///< speed limit [m/s]
  double length = 0.0;                  ///< [m]
  double width = 0.0;                   ///< [m]
  bool internal = false;                ///< inside a junction
  std::vector<Eigen::Vector2d> shape;   ///< centre line [m], map frame
  /// Vehicle classes (SUMO's allow / disallow): empty allow = every class not disallowed.
  std::vector<std::string> allow, disallow;
  /// Lane change permissions (D3.3 3.2.1 "Lane Boundary Crossable"; SUMO's
  /// changeLeft / changeRight): the classes that may change from this lane to
  /// its left / right neighbour. Only meaningful when *_set: absent = all may.
  /// SUMO writes a prohibition as a list without the class (e.g.
  /// changeLeft="authority": only authority vehicles may cross); it rejects an
  /// empty list, and netconvert drops "all" (and "ignoring").
  std::vector<std::string> change_left, change_right;
  bool change_left_set = false, change_right_set = false;
  /// Whether vehicles of class `vclass` may drive on it (allow / disallow; "all" = every class).
  bool allows(const std::string& vclass) const;
  /// Whether `vclass` may cross its left (side +1) / right (side -1) boundary
  /// by its own permission list (not whether a neighbour exists).
  bool changePermitted(int side, const std::string& vclass) const;
};

/// A connection between lanes, with its signal link (tl empty = none).
struct Connection {
  std::string from_edge, to_edge;
  int from_lane = 0, to_lane = 0;
  std::string via;        ///< first internal lane, empty if none
  std::string tl;         ///< traffic light id, empty if unsignalised
  int link_index = -1;    ///< index into the tlLogic state string
  char dir = 's';         ///< s, l, r, t, L, R
};

/// A SUMO edge (function "internal" for junction edges).
struct Edge {
  std::string id;
  std::string from, to;   ///< junction ids (empty for internal edges)
  bool internal = false;
  std::vector<std::string> lanes;  ///< lane ids by index
};

/// One phase of a signal program.
struct SignalPhase {
  double duration = 0.0;  ///< [s] (an actuated program's initial duration)
  std::string state;      ///< one char per link index (G, g, y, r, ...)
  double min_dur = 0.0;   ///< [s] shortest an actuated controller makes it (= duration if fixed)
  double max_dur = 0.0;   ///< [s] longest (= duration if fixed)
};

/// A tlLogic of the network (or of an additional file, which overrides it).
struct SignalProgram {
  std::string id;
  std::string program_id;
  std::string type = "static";  ///< SUMO's type: static, actuated, delay_based, NEMA, ...
  double offset = 0.0;    ///< [s]
  std::vector<SignalPhase> phases;
  /// Fixed-time: SUMO's next switch is the phase's end (static, or every phase min = max).
  bool fixedTime() const;
};

/// Right of way inside a junction (SUMO's <junction intLanes> and <request>):
/// link i runs on internal lane int_lanes[i]; foes[i][j] / response[i][j]
/// say whether link j crosses or merges with link i, and whether i must yield to j.
struct JunctionLinks {
  std::string id;
  std::vector<std::string> int_lanes;
  std::vector<std::vector<bool>> foes, response;  ///< [i][j]
};

/// A stop line on a route: the end of the lane that enters a signalised link.
struct StopLine {
  double s = 0.0;          ///< arc length on the route [m]
  std::string lane;        ///< the ingress lane
  std::string tl;          ///< traffic light id
  int link_index = -1;
  std::string egress;      ///< the lane the route's link over the line leads to (an advice's connection)
};

/// The lanes a route drives, with their arc-length ranges on its path.
struct RouteLane {
  std::string lane;
  double s_begin = 0.0, s_end = 0.0;  ///< [m]
};

/// A route through the network as the planner needs it.
struct Route {
  std::vector<std::string> edges;
  std::shared_ptr<const common::ReferencePath> path;  ///< centre line, boundaries, limit by s
  std::vector<RouteLane> lanes;                       ///< in driving order
  std::vector<StopLine> stop_lines;                   ///< in driving order
};

/// How HdMap::load / loadThroughCacheDir came by a map, for the caller's log.
struct MapLoadInfo {
  enum class Source {
    kProcess,    ///< this process had it already (no file read but the net's bytes, for the key)
    kCacheFile,  ///< read from the cache folder
    kParsed,     ///< parsed from the .net.xml (and written to the cache folder, if any)
  };
  Source source = Source::kParsed;
  std::string cache_file;  ///< the cache file read or written; "" without a cache folder
  /// Why a cache file was ignored (truncated, corrupt, other version or build,
  /// another net) or could not be written; "" if nothing went wrong.
  std::string warning;
};

/// The HD map derived from a SUMO .net.xml: lanes with shapes, widths, speed
/// limits, neighbours, connections including internal junction lanes,
/// stop lines and signal links (D3.3 3.1.1: the centre line from the map).
class HdMap {
 public:
  /// Parses a SUMO network file.
  /// @throws std::runtime_error naming the file if it cannot be read or is
  ///         not a SUMO network; std::invalid_argument naming the element for
  ///         a malformed lane.
  static HdMap fromNetFile(const std::string& path);

  /// The map of `net_path`, parsed at most once per process and, with a
  /// `cache_dir`, at most once per cache folder: every AV's nodes of a run
  /// share the parse of the first (docs: "The map cache").
  /// 1. Process cache, keyed by the net's content (size + 64-bit hash of its
  ///    bytes): a hit, or a load another thread has in flight, is shared.
  /// 2. loadThroughCacheDir(net_path, cache_dir).
  /// Thread-safe. A cache file that is truncated, corrupt, of another format
  /// version or build, or of another net is ignored and rewritten (`info`
  /// says why); a cache folder that cannot be written only costs the parse.
  /// @param cache_dir "" = no disk cache (created if missing).
  /// @throws what fromNetFile throws for the net (never for the cache).
  static std::shared_ptr<const HdMap> load(const std::string& net_path, const std::string& cache_dir,
                                           MapLoadInfo* info = nullptr);
  /// Step 2 of load() alone (no process cache): reads
  /// `<cache_dir>/<net stem>-<hash>-<size>.v<format>.hdmap` if it is valid for
  /// these bytes; else, holding `<that file>.lock` (flock: concurrent starters
  /// wait for one parse instead of all parsing), reads it again or parses the
  /// net and writes it atomically (temporary file + rename: a reader never
  /// sees half a file). cache_dir "" = fromNetFile.
  /// @throws what fromNetFile throws for the net (never for the cache).
  static HdMap loadThroughCacheDir(const std::string& net_path, const std::string& cache_dir,
                                   MapLoadInfo* info = nullptr);
  /// Forgets the process cache of load() (tests; maps already handed out stay valid).
  static void clearProcessCache();
  /// Format version of the cache files: bump it whenever the serialization
  /// or what fromNetFile builds changes (a field, a default, a rule). Files
  /// are also stamped with the build of hd_map.cpp, so a rebuilt parser never
  /// reads an older build's file even if the bump was forgotten.
  static constexpr std::uint32_t kCacheFormatVersion = 1;

  bool hasLane(const std::string& id) const { return lanes_.count(id) > 0; }
  bool hasEdge(const std::string& id) const { return edges_.count(id) > 0; }
  /// @throws std::invalid_argument "unknown lane '<id>'".
  const Lane& lane(const std::string& id) const;
  /// @throws std::invalid_argument "unknown edge '<id>'".
  const Edge& edge(const std::string& id) const;
  const std::map<std::string, Lane>& lanes() const { return lanes_; }
  const std::map<std::string, Edge>& edges() const { return edges_; }
  const std::vector<Connection>& connections() const { return connections_; }
  const std::map<std::string, SignalProgram>& signalPrograms() const { return programs_; }
  /// Junctions with internal lanes and their right of way, by junction id.
  const std::map<std::string, JunctionLinks>& junctions() const { return junctions_; }
  /// Reads the tlLogic programs of a SUMO additional file: each replaces the
  /// program of its traffic light (SUMO runs the program loaded last).
  /// @throws std::invalid_argument if the file does not parse, or names a
  ///         traffic light the network does not have.
  void loadSignalPrograms(const std::string& additional_file);

  /// The lane left (index + 1) / right (index - 1) of `id` on its edge, or null.
  const Lane* leftNeighbour(const std::string& id) const;
  const Lane* rightNeighbour(const std::string& id) const;
  /// The id of the lane on side +1 (left, index + 1) / -1 (right, index - 1)
  /// of `lane_id` on the same edge, "" if none.
  /// @throws std::invalid_argument for an unknown lane or a side other than +-1.
  std::string neighbourLane(const std::string& lane_id, int side) const;
  /// Whether a `vclass` vehicle on `lane_id` may change to side +1 (left) / -1
  /// (right): the neighbour lane on that side exists, allows the class, and
  /// the lane's changeLeft / changeRight list (if any) allows the class.
  /// @throws std::invalid_argument for an unknown lane or a side other than +-1.
  bool canChange(const std::string& lane_id, int side, const std::string& vclass = "passenger") const;
  /// Connections leaving lane `lane_id` (its edge and index).
  std::vector<const Connection*> connectionsFrom(const std::string& lane_id) const;

  /// The reference path of a route: one centre line through the lanes of
  /// `edges`, starting on lane `depart_lane` of the first edge, continuous
  /// across junctions through their internal lanes, resampled every
  /// `resolution` metres and smoothed by `smoothing_passes` [1 2 1] / 4
  /// passes; boundaries are the driven lane's half widths and the limit its
  /// speed, by s.
  /// @throws std::invalid_argument naming the missing edge, the lane index, or
  ///         the pair of edges that no connection joins.
  Route route(const std::vector<std::string>& edges, int depart_lane, double resolution,
              int smoothing_passes) const;

  /// The first-edge lane index of `edges` from which route() needs the fewest
  /// lane changes (summed over the lane indices it moves), the lowest such
  /// index; lanes that do not allow passenger cars are skipped (depart_lane
  /// `best`). @throws std::invalid_argument as route() does.
  int bestDepartLane(const std::vector<std::string>& edges) const;

  /// The route variant that starts on lane `lane_id`: the rest of `edges` from
  /// that lane's edge on, starting on that lane (route() of that sub-route).
  /// A lane change follows this variant's reference path; the route of the
  /// depart lane is laneRoute(edges, <first edge>_<depart_lane>).
  /// @throws std::invalid_argument if the lane is unknown, its edge is not on
  ///         the route, or no connection carries it on.
  Route laneRoute(const std::vector<std::string>& edges, const std::string& lane_id, double resolution,
                  int smoothing_passes) const;

 private:
  friend struct HdMapCodec;  // the cache file's (de)serialization, hd_map.cpp
  /// fromNetFile of bytes already read (load() hashes them first); `path` names them in errors.
  static HdMap fromNetBytes(const std::string& bytes, const std::string& path);
  /// Per pair of consecutive edges, the connection route() drives from `depart_lane` on.
  std::vector<const Connection*> routeConnections(const std::vector<std::string>& edges, int depart_lane) const;

  std::map<std::string, Lane> lanes_;
  std::map<std::string, Edge> edges_;
  std::vector<Connection> connections_;
  std::map<std::string, SignalProgram> programs_;
  std::map<std::string, JunctionLinks> junctions_;
};

}  // namespace map
}  // namespace coopdrive
