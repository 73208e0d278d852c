#include <gtest/gtest.h>

#include <cmath>

#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/sumo/sumo_session.hpp"

using namespace coopdrive;

namespace {
sumo::SessionParams params(const map::Scenario& sc) {
  sumo::SessionParams p;
  p.binary = "sumo";
  p.config_file = sc.sumo_config;
  p.step_length = sc.step_length;
  p.seed = sc.seed;
  return p;
}
}  // namespace

// Runs real SUMO (headless) on maps/curvy_road.
TEST(SumoSession, EgoFollowsMovesAndSeesTraffic) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  const map::HdMap m = map::HdMap::fromNetFile(sc.net_file);
  const map::Route route = m.route(sc.avs[0].route, 0, 2.0, 3);
  sumo::SumoSession s(params(sc));
  s.addEgo({"av1", sc.avs[0].route, 0, 5.0, 10.0, 4.6, 1.8});
  s.step();
  ASSERT_TRUE(s.hasVehicle("av1"));
  // Drive av1 along its lane centre at 10 m/s by moveToXY, 5 s.
  double sp = 5.0;
  for (int i = 0; i < 50; ++i) {
    sp += 1.0;
    const auto p = route.path->centreLine().position(sp);
    s.moveEgo("av1", p.x(), p.y(), route.path->centreLine().heading(sp), 10.0);
    s.step();
  }
  EXPECT_NEAR(s.time(), 5.1, 1e-9);
  const auto p = route.path->centreLine().position(sp);
  const auto all = s.vehiclesNear(p.x(), p.y(), 1e4, {});
  const auto ego = std::find_if(all.begin(), all.end(), [](const auto& v) { return v.id == "av1"; });
  ASSERT_NE(ego, all.end());
  // SUMO reports av1 where it was put (front bumper converted back to the centre).
  EXPECT_NEAR(ego->x, p.x(), 0.05);
  EXPECT_NEAR(ego->y, p.y(), 0.05);
  EXPECT_NEAR(ego->yaw, route.path->centreLine().heading(sp), 0.01);
  EXPECT_EQ(ego->lane_id, "E0_0");
  // The slower vehicle departed at 60 m in the same lane is ahead and near.
  const auto near = s.vehiclesNear(p.x(), p.y(), 150.0, {"av1"});
  const auto slow = std::find_if(near.begin(), near.end(), [](const auto& v) { return v.id == "slow_ahead"; });
  ASSERT_NE(slow, near.end());
  EXPECT_LE(slow->speed, 9.0 + 1e-6);
  EXPECT_TRUE(s.collisions().empty());
  EXPECT_TRUE(s.signals().empty());  // curvy_road has no traffic light
  EXPECT_THROW(s.moveEgo("av2", 0, 0, 0, 0), std::invalid_argument);
  EXPECT_THROW(s.moveEgo("av1", NAN, 0, 0, 0), std::invalid_argument);
}

TEST(SumoSession, AMissingConfigFailsClearly) {
  sumo::SessionParams p;
  p.binary = "sumo";
  p.config_file = "/nonexistent/x.sumocfg";
  p.step_length = 0.1;
  EXPECT_THROW(sumo::SumoSession s(p), std::runtime_error);
}
