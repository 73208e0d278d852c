#pragma once
// The world model on maps/lam_lane_change's net, shared by the world, DMM
// extraction and tactical core tests: in_W (2 lanes, lane 0 at y = 395.2,
// lane 1 at y = 398.4, x 0 .. 689.6) -> J1 (signal; in_W_0 is link 13,
// in_W_1 link 14) -> out_E (489.6 m). The route in_W -> out_E.
#include <memory>
#include <string>
#include <vector>

#include "coopdrive/world/world_model.hpp"

namespace coopdrive {
namespace test {

constexpr double kLamY0 = 395.2, kLamY1 = 398.4, kLamLine = 689.6;

inline std::shared_ptr<world::RouteVariants> lamNetVariants() {
  auto m = std::make_shared<const map::HdMap>(
      map::HdMap::fromNetFile(std::string(COOPDRIVE_MAPS_DIR) + "/lam_lane_change/aglosa.net.xml"));
  return std::make_shared<world::RouteVariants>(m, std::vector<std::string>{"in_W", "out_E"}, 1.0, 3);
}

/// The shipped values of config/tactical.yaml and the URDF, written out (the
/// tests' geometry: a 4.6 m car, CoG 2.3 m behind its front).
inline world::WorldParams lamNetParams() {
  world::WorldParams p;
  p.advice_timeout = 1.0;
  p.lane_half_width = 1.6;
  p.max_join_length = 150.0;
  p.foe = {1.0, 60.0, 6.0, 4.0};
  p.ego_length = 4.6;
  p.ego_width = 1.8;
  p.front_offset = 2.3;
  p.pass_clearance = 0.4;
  return p;
}

}  // namespace test
}  // namespace coopdrive
