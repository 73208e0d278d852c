// What the RSU serves, from scenario.yaml's infrastructure over the net
// (include/coopdrive/infra/rsu_layout.hpp), on maps/lam_aglosa (J1 at the end
// of in_W: lane 0 at y = 395.2 is link 13, lane 1 at y = 398.4 link 14, x 689.6).
#include <gtest/gtest.h>

// STL
#include <functional>
#include <stdexcept>
#include <string>

#include "coopdrive/infra/rsu_layout.hpp"
#include "../lam_net.hpp"

using namespace coopdrive;

namespace {

const std::string kMaps = COOPDRIVE_MAPS_DIR;

struct Loaded {
  map::Scenario sc;
  map::HdMap net;
};

Loaded load(const std::string& name) {
  map::Scenario sc = map::loadScenario(kMaps + "/" + name);
  map::HdMap net = map::HdMap::fromNetFile(sc.net_file);
  return {sc, net};
}

// loadRsuLayout's error for the scenario with its infrastructure edited by `edit`.
std::string errorOf(const std::string& name, const std::function<void(YAML::Node&)>& edit) {
  Loaded l = load(name);
  l.sc.infrastructure = YAML::Clone(l.sc.infrastructure);
  edit(l.sc.infrastructure);
  try {
    infra::loadRsuLayout(l.sc, l.net);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RsuLayout, LamAglosaServesJ1WithItsLanesZonesAndLam) {
  const Loaded l = load("lam_aglosa");
  const auto layout = infra::loadRsuLayout(l.sc, l.net);
  ASSERT_TRUE(layout.has_value());
  EXPECT_DOUBLE_EQ(layout->broadcast_rate, 10.0);
  ASSERT_EQ(layout->signals.size(), 1u);
  const infra::RsuSignal& j1 = layout->signals[0];
  EXPECT_EQ(j1.id, "J1");
  EXPECT_FALSE(j1.phases.empty());
  EXPECT_EQ(j1.fixed_time, j1.type == "static");
  const infra::RsuIngress* lane0 = nullptr;
  const infra::RsuIngress* lane1 = nullptr;
  for (const infra::RsuIngress& in : j1.ingress) {
    if (in.lane == "in_W_0") lane0 = &in;
    if (in.lane == "in_W_1") lane1 = &in;
  }
  ASSERT_NE(lane0, nullptr);
  ASSERT_NE(lane1, nullptr);
  EXPECT_EQ(lane0->link_index, 13);
  EXPECT_EQ(lane1->link_index, 14);
  EXPECT_NEAR(lane0->stop_line.x(), test::kLamLine, 0.05);
  EXPECT_NEAR(lane0->stop_line.y(), test::kLamY0, 0.05);
  EXPECT_NEAR(lane1->stop_line.y(), test::kLamY1, 0.05);
  EXPECT_GT(lane0->limit, 0.0);
  EXPECT_FALSE(lane0->egress.empty());
  ASSERT_TRUE(layout->aglosa.has_value());
  EXPECT_EQ(layout->aglosa->zone_bounds, (std::vector<double>{0, 50, 100, 150, 200, 250, 300}));
  EXPECT_DOUBLE_EQ(layout->aglosa->min_speed, 5.0);
  ASSERT_EQ(layout->lam.size(), 1u);
  EXPECT_EQ(layout->lam[0].intersection_id, "J1");
  EXPECT_EQ(layout->lam[0].ingress_lane, "in_W_0");
  EXPECT_EQ(layout->lam[0].target_lane, "in_W_1");
  EXPECT_DOUBLE_EQ(layout->lam[0].trigger_distance, 400.0);
  EXPECT_DOUBLE_EQ(layout->lam[0].threshold_distance, 150.0);
  // The site: the centroid of J1's ingress stop lines, one per link, so on the junction.
  ASSERT_TRUE(j1.site.has_value());
  ASSERT_EQ(layout->sites().size(), 1u);
  Eigen::Vector2d sum(0.0, 0.0);
  int links = 0;
  for (const map::Connection& c : l.net.connections())
    if (c.tl == "J1" && !l.net.edge(c.from_edge).internal) {
      sum += l.net.lane(l.net.edge(c.from_edge).lanes.at(c.from_lane)).shape.back();
      ++links;
    }
  ASSERT_GT(links, 0);
  EXPECT_NEAR((layout->sites()[0] - sum / static_cast<double>(links)).norm(), 0.0, 1e-9);
}

TEST(RsuLayout, AllSignalsAndNoInfrastructure) {
  const Loaded l = load("lam_aglosa");
  map::Scenario all = l.sc;
  all.infrastructure = YAML::Clone(l.sc.infrastructure);
  all.infrastructure["signals"] = "all";
  const auto layout = infra::loadRsuLayout(all, l.net);
  ASSERT_TRUE(layout.has_value());
  EXPECT_EQ(layout->signals.size(), l.net.signalPrograms().size());
  EXPECT_FALSE(infra::loadRsuLayout(load("curvy_road").sc, load("curvy_road").net).has_value());
}

TEST(RsuLayout, BadInfrastructureNamesTheKey) {
  auto expectError = [](const std::string& what, const std::function<void(YAML::Node&)>& edit) {
    const std::string e = errorOf("lam_aglosa", edit);
    EXPECT_NE(e.find(what), std::string::npos) << "got: '" << e << "'";
    EXPECT_NE(e.find("scenario.yaml"), std::string::npos) << e;
  };
  expectError("broadcast_rate", [](YAML::Node& n) { n.remove("broadcast_rate"); });
  expectError("broadcast_rate", [](YAML::Node& n) { n["broadcast_rate"] = 0.0; });
  expectError("signals", [](YAML::Node& n) { n.remove("signals"); });
  expectError("unknown traffic light 'J9'", [](YAML::Node& n) { n["signals"].push_back("J9"); });
  expectError("min_speed", [](YAML::Node& n) { n["aglosa"].remove("min_speed"); });
  expectError("lam[0]", [](YAML::Node& n) { n["lam"][0]["target_lane"] = "no_such_lane_0"; });
  expectError("lam[0]", [](YAML::Node& n) { n["lam"][0].remove("signal"); });
}
