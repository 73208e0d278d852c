#pragma once
// What every per-AV node needs from the scenario: its spec and its route.
#include <algorithm>
#include <map>
#include <memory>
#include <vector>
#include <stdexcept>
#include <string>

#include <ros/ros.h>

#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/path_lanes.hpp"
#include "coopdrive/map/scenario.hpp"
#include "ros_params.hpp"

namespace coopdrive {
namespace nodes {

/// The AV's route variants by the lane they start on (a lane change follows
/// another one); built on first use, the same in every node.
class RouteVariants {
 public:
  RouteVariants(std::shared_ptr<const map::HdMap> m, std::vector<std::string> edges, double resolution,
                int smoothing)
      : map_(std::move(m)), edges_(std::move(edges)), resolution_(resolution), smoothing_(smoothing) {}
  /// @throws std::invalid_argument if the lane is not on the route or no connection carries it on.
  const map::Route& lane(const std::string& lane_id) {
    auto it = cache_.find(lane_id);
    if (it == cache_.end()) it = cache_.emplace(lane_id, map_->laneRoute(edges_, lane_id, resolution_, smoothing_)).first;
    return it->second;
  }
  /// The lanes of that variant's path and those that join it (map::PathLanes).
  const map::PathLanes& pathLanes(const std::string& lane_id, double max_join_length) {
    auto it = paths_.find(lane_id);
    if (it == paths_.end()) it = paths_.emplace(lane_id, map::PathLanes(*map_, lane(lane_id), max_join_length)).first;
    return it->second;
  }
  const map::HdMap& hdMap() const { return *map_; }
  double resolution() const { return resolution_; }

 private:
  std::shared_ptr<const map::HdMap> map_;
  std::vector<std::string> edges_;
  double resolution_;
  int smoothing_;
  std::map<std::string, map::Route> cache_;
  std::map<std::string, map::PathLanes> paths_;
};

struct AvContext {
  map::Scenario scenario;
  map::AvSpec spec;
  map::Route route;              ///< the depart lane's route
  std::string depart_lane_id;    ///< its first lane
  std::shared_ptr<RouteVariants> variants;
};

/// Reads ~scenario, ~av_id, ~route_resolution, ~route_smoothing and builds
/// the AV's route on the scenario's network. @throws naming what is wrong.
inline AvContext loadAvContext(const ros::NodeHandle& pnh) {
  AvContext c;
  c.scenario = map::loadScenario(requireParam<std::string>(pnh, "scenario"));
  const std::string av = requireParam<std::string>(pnh, "av_id");
  const auto it = std::find_if(c.scenario.avs.begin(), c.scenario.avs.end(),
                               [&](const map::AvSpec& a) { return a.id == av; });
  if (it == c.scenario.avs.end()) throw std::invalid_argument("av_id '" + av + "' is not in the scenario");
  c.spec = *it;
  auto m = std::make_shared<const map::HdMap>(map::HdMap::fromNetFile(c.scenario.net_file));
  const double resolution = requireParam<double>(pnh, "route_resolution");
  const int smoothing = requireParam<int>(pnh, "route_smoothing");
  c.route = m->route(c.spec.route, c.spec.depart_lane, resolution, smoothing);
  c.depart_lane_id = c.route.lanes.front().lane;
  c.variants = std::make_shared<RouteVariants>(m, c.spec.route, resolution, smoothing);
  return c;
}

}  // namespace nodes
}  // namespace coopdrive
