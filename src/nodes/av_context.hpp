#pragma once
// What every per-AV node needs from the scenario: its spec and its route.
#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <vector>
#include <stdexcept>
#include <string>

#include <ros/ros.h>

#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/path_lanes.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/world/world_model.hpp"
#include "coopdrive/common/run_config.hpp"
#include "ros_params.hpp"

namespace coopdrive {
namespace nodes {

using RouteVariants = world::RouteVariants;

struct AvContext {
  map::Scenario scenario;
  map::AvSpec spec;
  map::Route route;              ///< the depart lane's route
  std::string depart_lane_id;    ///< its first lane
  std::shared_ptr<RouteVariants> variants;
  /// One projection of the world per cycle for the AV's process: the DMM's and the
  /// tactical decision's world models share it (world::ProjectionCache).
  std::shared_ptr<world::ProjectionCache> projections;
};

/// The HD map of `net_file` through the run's map cache (map::HdMap::load):
/// the global parameter /coopdrive/map_cache_dir names the folder ("" = no
/// disk cache; launch files set it inside the run's output folder). Logs, as
/// `who` (the node: its private namespace, e.g. /av1/dmm), how the map came
/// (parsed / cache file / this process) and its time, and warns when a cache
/// file was ignored or could not be written.
/// @throws std::invalid_argument if the parameter is missing; what
///         HdMap::fromNetFile throws for a bad net.
inline std::shared_ptr<const map::HdMap> loadHdMap(const std::string& net_file, const std::string& who) {
  const std::string cache_dir = requireParam<std::string>(ros::NodeHandle(), "/coopdrive/map_cache_dir");
  map::MapLoadInfo info;
  const ros::WallTime start = ros::WallTime::now();
  std::shared_ptr<const map::HdMap> m = map::HdMap::load(net_file, cache_dir, &info);
  const double ms = (ros::WallTime::now() - start).toSec() * 1e3;
  const char* how = info.source == map::MapLoadInfo::Source::kCacheFile ? "read from the map cache"
                    : info.source == map::MapLoadInfo::Source::kProcess ? "shared in this process"
                                                                         : "parsed";
  ROS_INFO("%s: map %s %s in %.1f ms%s%s", who.c_str(), net_file.c_str(), how, ms,
           info.cache_file.empty() ? "" : ", cache file ", info.cache_file.c_str());
  if (!info.warning.empty()) ROS_WARN("%s: %s", who.c_str(), info.warning.c_str());
  return m;
}

/// loadHdMap as the process's node (sumo_bridge, rsu_emulator: never nodelets).
inline std::shared_ptr<const map::HdMap> loadHdMap(const std::string& net_file) {
  return loadHdMap(net_file, ros::this_node::getName());
}

/// Reads ~scenario, ~av_id, route.yaml (common::readRouteConfig) and
/// /coopdrive/map_cache_dir and builds the AV's route on the scenario's
/// network: once per process for the same (scenario, AV, resolution,
/// smoothing). The nodes of an AV's process (its nodelet manager) share it:
/// one route, one RouteVariants and one ProjectionCache (thread-safe) per AV,
/// not one per node.
/// @throws naming what is wrong (a failed build is not cached: the next node
///         tries again and fails the same way).
inline AvContext loadAvContext(const ros::NodeHandle& pnh) {
  const std::string who = pnh.getNamespace();
  const std::string scenario_path = requireParam<std::string>(pnh, "scenario");
  const std::string av = requireParam<std::string>(pnh, "av_id");
  const common::RouteConfig route_cfg = common::readRouteConfig(RosParamSource(pnh));
  const double resolution = route_cfg.route_resolution;
  const int smoothing = route_cfg.route_smoothing;
  static std::mutex mutex;
  static std::map<std::string, AvContext> built;  // per process
  const std::string key = scenario_path + '\n' + av + '\n' + std::to_string(resolution) + '\n' + std::to_string(smoothing);
  std::lock_guard<std::mutex> lock(mutex);
  if (const auto it = built.find(key); it != built.end()) {
    ROS_INFO("%s: route of %s shared in this process", who.c_str(), av.c_str());
    return it->second;
  }
  const ros::WallTime start = ros::WallTime::now();
  AvContext c;
  c.scenario = map::loadScenario(scenario_path);
  const auto it = std::find_if(c.scenario.avs.begin(), c.scenario.avs.end(),
                               [&](const map::AvSpec& a) { return a.id == av; });
  if (it == c.scenario.avs.end()) throw std::invalid_argument("av_id '" + av + "' is not in the scenario");
  c.spec = *it;
  const std::shared_ptr<const map::HdMap> m = loadHdMap(c.scenario.net_file, who);
  map::validateAgainstNet(c.scenario, *m);
  c.spec.depart_lane = map::departLaneIndex(c.spec, *m);  // `best` resolved: the route starts on it
  c.route = m->route(c.spec.route, c.spec.depart_lane, resolution, smoothing);
  c.depart_lane_id = c.route.lanes.front().lane;
  c.variants = std::make_shared<RouteVariants>(m, c.spec.route, resolution, smoothing);
  c.projections = std::make_shared<world::ProjectionCache>();
  ROS_INFO("%s: route of %s built in %.1f ms", who.c_str(), av.c_str(), (ros::WallTime::now() - start).toSec() * 1e3);
  built.emplace(key, c);
  return c;
}

}  // namespace nodes
}  // namespace coopdrive
