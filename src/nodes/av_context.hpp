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
#include "coopdrive/world/world_model.hpp"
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
  map::validateAgainstNet(c.scenario, *m);
  const double resolution = requireParam<double>(pnh, "route_resolution");
  const int smoothing = requireParam<int>(pnh, "route_smoothing");
  c.route = m->route(c.spec.route, c.spec.depart_lane, resolution, smoothing);
  c.depart_lane_id = c.route.lanes.front().lane;
  c.variants = std::make_shared<RouteVariants>(m, c.spec.route, resolution, smoothing);
  return c;
}

}  // namespace nodes
}  // namespace coopdrive
