#pragma once

// STL
#include <map>
#include <optional>
#include <set>
#include <string>

// Eigen
#include <Eigen/Core>

#include "coopdrive/map/hd_map.hpp"

namespace coopdrive {
namespace map {

/// Where a lane's traffic enters a route's path.
struct PathJoin {
  double s = 0.0;          ///< [m] arc length on the route where it joins (the joined lane's start)
  Eigen::Vector2d point;   ///< that point, map frame [m]
  std::string lane;        ///< the route lane it joins
};

/// An internal lane whose link crosses or merges with the path's link inside
/// a junction (the net's <request foes>).
struct PathFoe {
  double s_entry = 0.0;     ///< [m] on the route: where the path enters that junction
  bool must_yield = false;  ///< the path's link yields to it (<request response>)
  Eigen::Vector2d lane_end; ///< for an approach lane: its end (where its vehicles enter the junction)
};

/// When a junction foe is yielded to (config/tactical.yaml, path).
struct FoeParams {
  double min_speed = 0.0;       ///< [m/s] a slower foe (waiting) is not yielded to
  double range = 0.0;           ///< [m] foes count when the junction is at most this far ahead
  double yield_time = 0.0;      ///< [s] critical gap for a priority vehicle on an approach
  double max_stop_decel = 0.0;  ///< [m/s^2] only while the ego can stop before the junction with this
};

/// The path a route drives as a sequence of SUMO lanes (internal junction
/// lanes included), and the lanes whose traffic flows into it: an object on
/// such a lane is in the AV's path once it is ahead of the AV, wherever its
/// lane comes from (a merging lane, a lane it changed to that merges later,
/// an internal lane of a junction that ends on the path).
///
/// Joining lanes are looked for among (a) internal lanes, whose vehicles are
/// inside a junction already, and (b) the other lanes of the route's own
/// edges (same-direction neighbours); a cross street's vehicles waiting at
/// their own stop line are not in the path until they enter the junction.
class PathLanes {
 public:
  /// @param max_join_length how far along a lane's successors (beyond the
  ///        lane itself) a join is looked for [m] (> 0)
  PathLanes(const HdMap& map, const Route& route, double max_join_length);
  /// The lane is one of the route's lanes (the sequence the AV drives).
  bool onPath(const std::string& lane) const { return path_.count(lane) > 0; }
  /// Where the lane's traffic joins the path, if it does (never for a lane on it).
  std::optional<PathJoin> join(const std::string& lane) const;
  /// Where a vehicle at (x, y) on `lane` stands in the path: the join's s
  /// less its straight distance to the join (a lower bound of the distance it
  /// drives there: it is never taken as farther away than it is); nothing if
  /// its lane does not join the path.
  std::optional<double> sInPath(const std::string& lane, double x, double y) const;
  /// The lane is an internal lane of a junction on the path whose link is a
  /// foe of the path's link there: where the path enters the junction.
  std::optional<PathFoe> foe(const std::string& lane) const;
  /// The lane leads, without a signal, into a junction of the path through a
  /// link the path's link must yield to: its vehicles have the right of way.
  std::optional<PathFoe> priorityApproach(const std::string& lane) const;
  /// Where the ego (front bumper at ego_front_s on the route, speed ego_v)
  /// must stand for a vehicle at (x, y) on `lane` moving at `speed`, or
  /// nothing: a vehicle moving on a foe internal lane (whoever has the right
  /// of way: it is in the junction), or one on a priority approach that
  /// reaches the junction before the ego plus p.yield_time; only while the
  /// junction is within p.range and the ego can still stop before it.
  std::optional<double> yieldPoint(const std::string& lane, double x, double y, double speed, double ego_front_s,
                                   double ego_v, const FoeParams& p) const;

 private:
  std::map<std::string, double> path_;  ///< route lane -> s_begin
  std::map<std::string, PathJoin> joins_;
  std::map<std::string, PathFoe> foes_, approaches_;
};

}  // namespace map
}  // namespace coopdrive
