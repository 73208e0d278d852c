#include <gtest/gtest.h>

#include "coopdrive/common/yaml.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include "coopdrive/map/hd_map.hpp"

using coopdrive::map::HdMap;

namespace {
const std::string kGrid = std::string(COOPDRIVE_TEST_DATA_DIR) + "/grid3x3.net.xml";
const std::string kCurvy = std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road/curvy_road.net.xml";

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "<no throw>";
}
}  // namespace

// grid3x3.net.xml: netgenerate --grid --grid.number 3 --grid.length 100
// --default.lanenumber 2 --tls.guess true (SUMO 1.15).
TEST(HdMap, ParsesLanesConnectionsAndSignals) {
  const HdMap m = HdMap::fromNetFile(kGrid);
  const auto& l = m.lane("A0A1_0");
  EXPECT_EQ(l.edge, "A0A1");
  EXPECT_EQ(l.index, 0);
  EXPECT_NEAR(l.speed, 13.89, 1e-9);
  EXPECT_DOUBLE_EQ(l.width, 3.2);  // SUMO's default: no width attribute in the file
  EXPECT_FALSE(l.internal);
  ASSERT_NE(m.leftNeighbour("A0A1_0"), nullptr);
  EXPECT_EQ(m.leftNeighbour("A0A1_0")->id, "A0A1_1");
  EXPECT_EQ(m.rightNeighbour("A0A1_0"), nullptr);
  EXPECT_TRUE(m.lane(":A1_9_0").internal);
  bool found = false;
  for (const auto* c : m.connectionsFrom("A0A1_0"))
    if (c->to_edge == "A1A2") {
      found = true;
      EXPECT_EQ(c->via, ":A1_9_0");
      EXPECT_EQ(c->tl, "A1");
      EXPECT_EQ(c->link_index, 9);
      EXPECT_EQ(c->dir, 's');
    }
  EXPECT_TRUE(found);
  ASSERT_EQ(m.signalPrograms().count("A1"), 1u);
  const auto& prog = m.signalPrograms().at("A1");
  ASSERT_FALSE(prog.phases.empty());
  // A state character per link index of the junction (16 links at A1).
  EXPECT_GT(prog.phases.front().state.size(), 9u);
}

TEST(HdMap, RouteThroughASignalisedJunctionIsContinuousWithAStopLine) {
  const HdMap m = HdMap::fromNetFile(kGrid);
  const auto r = m.route({"A0A1", "A1A2"}, 0, 2.0, 3);
  // The path runs A0A1_0, the internal lane :A1_9_0, A1A2_0.
  ASSERT_EQ(r.lanes.size(), 3u);
  EXPECT_EQ(r.lanes[1].lane, ":A1_9_0");
  const double expected = m.lane("A0A1_0").length + m.lane(":A1_9_0").length + m.lane("A1A2_0").length;
  EXPECT_NEAR(r.path->length(), expected, 0.01 * expected);
  // Continuous: consecutive knots no farther apart than the resolution.
  const auto& knots = r.path->centreLine().knots();
  for (std::size_t i = 1; i < knots.size(); ++i) EXPECT_LE(knots[i] - knots[i - 1], 2.0 + 1e-3);
  // Straight on: heading constant (north) all along, the lane ends on the line.
  for (double s = 1.0; s < r.path->length() - 1.0; s += 5.0)
    EXPECT_NEAR(r.path->centreLine().heading(s), M_PI / 2, 0.02) << "s=" << s;
  ASSERT_EQ(r.stop_lines.size(), 1u);
  EXPECT_EQ(r.stop_lines[0].tl, "A1");
  EXPECT_EQ(r.stop_lines[0].link_index, 9);
  EXPECT_NEAR(r.stop_lines[0].s, m.lane("A0A1_0").length, 0.2);
  // Boundaries are the lane's half width, the limit its speed.
  EXPECT_NEAR(r.path->leftBoundary(10.0), 1.6, 1e-9);
  EXPECT_NEAR(r.path->speedLimit(10.0), 13.89, 1e-9);
}

TEST(HdMap, RouteTurningRightFollowsTheInternalLaneCurve) {
  const HdMap m = HdMap::fromNetFile(kGrid);
  const auto r = m.route({"A0A1", "A1B1"}, 0, 1.0, 3);
  const double s_mid = 0.5 * (r.lanes[1].s_begin + r.lanes[1].s_end);
  EXPECT_LT(r.path->centreLine().curvature(s_mid), -0.02);  // a right turn: negative curvature
  EXPECT_NEAR(r.path->centreLine().heading(r.path->length() - 1.0), 0.0, 0.05);  // east
}

TEST(HdMap, LaneRouteIsTheParallelVariantOfTheRoute) {
  const HdMap m = HdMap::fromNetFile(kGrid);
  const auto r0 = m.route({"A0A1", "A1A2"}, 0, 2.0, 3);
  const auto r1 = m.laneRoute({"A0A1", "A1A2"}, "A0A1_1", 2.0, 3);
  EXPECT_EQ(r1.lanes.front().lane, "A0A1_1");
  EXPECT_EQ(r1.lanes.back().lane, "A1A2_1");
  // Parallel, one lane width (3.2 m) to the left of the depart-lane route.
  for (double s = 10.0; s < 90.0; s += 10.0) {
    double d = 0.0;
    r0.path->centreLine().project(r1.path->centreLine().position(s), &d);
    EXPECT_NEAR(d, 3.2, 0.05) << "s=" << s;
  }
  // The variant from a later edge starts there; off-route lanes are refused.
  EXPECT_EQ(m.laneRoute({"A0A1", "A1A2"}, "A1A2_0", 2.0, 3).lanes.front().lane, "A1A2_0");
  EXPECT_NE(errorOf([&] { m.laneRoute({"A0A1", "A1A2"}, "B0B1_0", 2.0, 3); }).find("not on an edge of the route"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { m.laneRoute({"A0A1"}, "nope_0", 2.0, 3); }).find("unknown lane 'nope_0'"),
            std::string::npos);
}

TEST(HdMap, RouteErrorsNameTheCulprit) {
  const HdMap m = HdMap::fromNetFile(kGrid);
  EXPECT_NE(errorOf([&] { m.route({"A0A1", "nowhere"}, 0, 2.0, 3); }).find("'nowhere'"), std::string::npos);
  EXPECT_NE(errorOf([&] { m.route({"A0A1", "B0A0"}, 0, 2.0, 3); }).find("no connection from edge 'A0A1' to 'B0A0'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { m.route({"A0A1"}, 5, 2.0, 3); }).find("depart_lane 5"), std::string::npos);
  EXPECT_NE(errorOf([&] { m.lane("X_0"); }).find("unknown lane 'X_0'"), std::string::npos);
}

TEST(HdMap, BadFilesFailWithTheirName) {
  EXPECT_NE(errorOf([] { HdMap::fromNetFile("/nonexistent.net.xml"); }).find("/nonexistent.net.xml"),
            std::string::npos);
  const std::string notnet = ::testing::TempDir() + "notnet.xml";
  std::ofstream(notnet) << "<routes/>";
  EXPECT_NE(errorOf([&] { HdMap::fromNetFile(notnet); }).find("not a SUMO network"), std::string::npos);
  const std::string bad = ::testing::TempDir() + "badshape.net.xml";
  std::ofstream(bad) << "<net><edge id=\"e\"><lane id=\"e_0\" index=\"0\" speed=\"10\" length=\"5\" "
                        "shape=\"0,0 x,1\"/></edge></net>";
  EXPECT_NE(errorOf([&] { HdMap::fromNetFile(bad); }).find("e_0"), std::string::npos);
}

TEST(HdMap, CurvyRoadRouteHasItsCurves) {
  const HdMap m = HdMap::fromNetFile(kCurvy);
  const auto r = m.route({"E0", "E1", "E2"}, 0, 2.0, 3);
  // Built from 150 + 314.2 + 100 + 125.7 + 100 + 83.8 + 200 = 1073.6 m of centre
  // line; the right lane (offset 1.6 m right) is shorter in the left curves.
  EXPECT_GT(r.path->length(), 1000.0);
  double kmax = 0.0, kmin = 0.0;
  for (double s = 0.0; s < r.path->length(); s += 1.0) {
    kmax = std::max(kmax, r.path->centreLine().curvature(s));
    kmin = std::min(kmin, r.path->centreLine().curvature(s));
  }
  // The right lane lies 1.6 m right of the road's axis: in the R = 40 m left
  // curve it runs on R = 41.6 m (kappa = 0.024), in the R = 80 m right curve
  // on R = 78.4 m (kappa = -0.0128).
  EXPECT_NEAR(kmax, 1.0 / 41.6, 0.004);
  EXPECT_NEAR(kmin, -1.0 / 78.4, 0.002);
  EXPECT_NEAR(r.path->speedLimit(500.0), 13.89, 1e-9);
}

#include "coopdrive/map/scenario.hpp"

TEST(Scenario, LoadsTheShippedCurvyRoad) {
  const auto sc = coopdrive::map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  EXPECT_EQ(sc.name, "curvy_road");
  EXPECT_DOUBLE_EQ(sc.step_length, 0.1);
  ASSERT_EQ(sc.avs.size(), 1u);
  EXPECT_EQ(sc.avs[0].route, (std::vector<std::string>{"E0", "E1", "E2"}));
  const HdMap m = HdMap::fromNetFile(sc.net_file);
  EXPECT_NO_THROW(m.route(sc.avs[0].route, sc.avs[0].depart_lane, 2.0, 3));
}

namespace {
// A scenario folder of its own under the test's temp dir with curvy_road's SUMO
// files (the test writes its scenario.yaml).
std::filesystem::path curvyRoadCopy(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / name;
  fs::create_directories(dir);
  const std::string src = std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road/";
  for (const char* f : {"curvy_road.sumocfg", "curvy_road.net.xml", "curvy_road.rou.xml"})
    fs::copy_file(src + f, dir / f, fs::copy_options::overwrite_existing);
  return dir;
}
}  // namespace

TEST(Scenario, BadScenariosNameFileAndKey) {
  namespace fs = std::filesystem;
  const fs::path dir = curvyRoadCopy("bad_scenario");
  auto write = [&](const std::string& yaml) { std::ofstream(dir / "scenario.yaml") << yaml; };
  const std::string good =
      "name: x\nsumo_config: curvy_road.sumocfg\nstep_length: 0.1\nseed: 1\nduration: 10\n"
      "avs:\n  - {id: av1, route: [E0], depart_lane: 0, depart_pos: 5, depart_speed: 10, arrival_pos: -1}\n";
  write(good);
  EXPECT_NO_THROW(coopdrive::map::loadScenario(dir.string()));
  write("name: x\nsumo_config: curvy_road.sumocfg\nseed: 1\nduration: 10\navs: []\n");
  EXPECT_NE(errorOf([&] { coopdrive::map::loadScenario(dir.string()); }).find("step_length"), std::string::npos);
  write("name: x\nsumo_config: missing.sumocfg\nstep_length: 0.1\nseed: 1\nduration: 10\navs: []\n");
  EXPECT_NE(errorOf([&] { coopdrive::map::loadScenario(dir.string()); }).find("missing.sumocfg"), std::string::npos);
  write(good.substr(0, good.find("depart_speed")) + "arrival_pos: -1}\n");
  const std::string msg = errorOf([&] { coopdrive::map::loadScenario(dir.string()); });
  EXPECT_NE(msg.find("avs[0].depart_speed"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scenario.yaml"), std::string::npos) << msg;
  // A route edge the network does not have is named when the route is built.
  const HdMap m = HdMap::fromNetFile((dir / "curvy_road.net.xml").string());
  EXPECT_NE(errorOf([&] { m.route({"E0", "E7"}, 0, 2.0, 3); }).find("'E7'"), std::string::npos);
}

TEST(HdMap, AnAdditionalFilesActuatedProgramReplacesTheNetsOne) {
  HdMap m = HdMap::fromNetFile(kGrid);
  ASSERT_TRUE(m.signalPrograms().at("A1").fixedTime());
  const std::string state = m.signalPrograms().at("A1").phases.front().state;
  const std::string other(state.size(), 'r');
  const auto dir = std::filesystem::temp_directory_path() / "coopdrive_test_tls";
  std::filesystem::create_directories(dir);
  const std::string add = (dir / "tls.add.xml").string();
  std::ofstream(add) << "<additional>\n  <tlLogic id=\"A1\" type=\"actuated\" programID=\"act\" offset=\"0\">\n"
                     << "    <phase duration=\"31\" minDur=\"5\" maxDur=\"45\" state=\"" << state << "\"/>\n"
                     << "    <phase duration=\"4\" state=\"" << other << "\"/>\n  </tlLogic>\n</additional>\n";
  m.loadSignalPrograms(add);
  const coopdrive::map::SignalProgram& p = m.signalPrograms().at("A1");
  EXPECT_EQ(p.program_id, "act");
  EXPECT_EQ(p.type, "actuated");
  EXPECT_FALSE(p.fixedTime());
  ASSERT_EQ(p.phases.size(), 2u);
  EXPECT_DOUBLE_EQ(p.phases[0].min_dur, 5.0);
  EXPECT_DOUBLE_EQ(p.phases[0].max_dur, 45.0);
  EXPECT_DOUBLE_EQ(p.phases[1].min_dur, 4.0);  // no bounds: fixed at its duration
  EXPECT_DOUBLE_EQ(p.phases[1].max_dur, 4.0);
  // A program for a light the net does not have, and a broken file, are errors naming the file.
  std::ofstream(add) << "<additional><tlLogic id=\"nope\" type=\"static\" programID=\"x\"/></additional>\n";
  EXPECT_THROW(m.loadSignalPrograms(add), std::invalid_argument);
  std::ofstream(add) << "<additional><tlLogic";
  try {
    m.loadSignalPrograms(add);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tls.add.xml"), std::string::npos);
  }
}

// lane_permissions.net.xml (SUMO 1.15): nodes A (0,0), B (200,0), C (400,0);
// edges E0 A->B and E1 B->C, 3 lanes at 13.89 m/s, lane 2 allow="bus" on both;
// on E0 lane 0 changeLeft="authority" (a solid line for everyone else: SUMO
// rejects changeLeft="") and lane 1 changeRight="bus emergency"; then
// netconvert --no-turnarounds true. (netconvert drops a prohibition that would
// make a dead end, with a warning: E0 3 lanes into a 2-lane E1 lost it.)
TEST(HdMap, LaneChangePermissionsFromChangeLeftAndChangeRight) {
  const HdMap m = HdMap::fromNetFile(std::string(COOPDRIVE_TEST_DATA_DIR) + "/lane_permissions.net.xml");
  const auto& l0 = m.lane("E0_0");
  EXPECT_TRUE(l0.change_left_set);
  EXPECT_EQ(l0.change_left, (std::vector<std::string>{"authority"}));
  EXPECT_FALSE(l0.change_right_set);
  EXPECT_EQ(m.lane("E0_1").change_right, (std::vector<std::string>{"emergency", "bus"}));
  EXPECT_EQ(m.lane("E0_2").allow, (std::vector<std::string>{"bus"}));
  // Neighbours on the same edge.
  EXPECT_EQ(m.neighbourLane("E0_0", +1), "E0_1");
  EXPECT_EQ(m.neighbourLane("E0_0", -1), "");
  EXPECT_EQ(m.neighbourLane("E0_2", +1), "");
  EXPECT_EQ(m.neighbourLane("E0_2", -1), "E0_1");
  // The solid line: a passenger car on E0_0 may not go left, an authority vehicle may.
  EXPECT_FALSE(m.canChange("E0_0", +1));
  EXPECT_FALSE(m.canChange("E0_0", +1, "passenger"));
  EXPECT_TRUE(m.canChange("E0_0", +1, "authority"));
  EXPECT_FALSE(m.canChange("E0_0", -1, "authority"));  // no lane to the right
  // E0_1 -> right only for buses and emergency vehicles; left is the bus lane.
  EXPECT_FALSE(m.canChange("E0_1", -1));
  EXPECT_TRUE(m.canChange("E0_1", -1, "bus"));
  EXPECT_FALSE(m.canChange("E0_1", +1));  // E0_2 does not allow passenger cars
  EXPECT_TRUE(m.canChange("E0_1", +1, "bus"));
  EXPECT_TRUE(m.canChange("E0_2", -1, "bus"));
  EXPECT_FALSE(m.canChange("E0_2", +1, "bus"));
  // No attributes: everything allowed (E1).
  EXPECT_TRUE(m.canChange("E1_0", +1));
  EXPECT_TRUE(m.canChange("E1_1", -1));
  EXPECT_FALSE(m.canChange("E1_1", +1));  // bus lane
  // A lane without changeLeft/changeRight (grid3x3): all may change.
  const HdMap g = HdMap::fromNetFile(kGrid);
  EXPECT_FALSE(g.lane("A0A1_0").change_left_set);
  EXPECT_TRUE(g.canChange("A0A1_0", +1));
  EXPECT_TRUE(g.canChange("A0A1_1", -1, "truck"));
  EXPECT_THROW(m.canChange("E0_0", 0), std::invalid_argument);
  EXPECT_THROW(m.canChange("nope_0", 1), std::invalid_argument);
  EXPECT_THROW(m.neighbourLane("E0_0", 2), std::invalid_argument);
}

// A key the loader does not know is an error naming the file, the key and the
// closest known one: `expct:` must not drop the run's promises unseen.
TEST(Scenario, AnUnknownKeyIsAnErrorWithTheClosestKnownKey) {
  namespace fs = std::filesystem;
  const fs::path dir = curvyRoadCopy("typo_scenario");
  const std::string av = "  - {id: av1, route: [E0], depart_lane: 0, depart_pos: 5, depart_speed: 10, arrival_pos: -1}\n";
  const std::string head = "name: x\nsumo_config: curvy_road.sumocfg\nstep_length: 0.1\nseed: 1\nduration: 10\n";
  auto error = [&](const std::string& text) {
    std::ofstream(dir / "scenario.yaml") << text;
    return errorOf([&] { coopdrive::map::loadScenario(dir.string()); });
  };
  std::ofstream(dir / "scenario.yaml") << head << "avs:\n" << av << "expect:\n  avs: {av1: [arrive]}\n";
  EXPECT_NO_THROW(coopdrive::map::loadScenario(dir.string()));
  std::string msg = error(head + "avs:\n" + av + "expct:\n  avs: {av1: [arrive]}\n");
  EXPECT_NE(msg.find("scenario.yaml: unknown key 'expct' (did you mean 'expect'?)"), std::string::npos) << msg;
  msg = error(head + "avs:\n  - {id: av1, route: [E0], depart_lane: 0, depart_pos: 5, depart_sped: 10, arrival_pos: -1}\n");
  EXPECT_NE(msg.find("avs[0]: unknown key 'depart_sped' (did you mean 'depart_speed'?)"), std::string::npos) << msg;
  msg = error(head + "avs:\n" + av + "expect:\n  headway_flor: 0.5\n");
  EXPECT_NE(msg.find("expect: unknown key 'headway_flor' (did you mean 'headway_floor'?)"), std::string::npos) << msg;
  // Nothing close: the known keys are listed.
  msg = error(head + "avs:\n" + av + "colour: red\n");
  EXPECT_NE(msg.find("unknown key 'colour' (known: name, sumo_config"), std::string::npos) << msg;
}

TEST(Yaml, ClosestKeyIsWithinAThirdOfItsLength) {
  using coopdrive::common::closestKey;
  const std::vector<std::string> known = {"expect", "events", "seed", "step_length"};
  EXPECT_EQ(closestKey("expct", known), "expect");
  EXPECT_EQ(closestKey("evnets", known), "events");
  EXPECT_EQ(closestKey("sed", known), "seed");
  EXPECT_EQ(closestKey("steplength", known), "step_length");
  EXPECT_EQ(closestKey("colour", known), "");
}

TEST(Scenario, EventsParseWithTriggersAndActions) {
  namespace fs = std::filesystem;
  using coopdrive::map::ScenarioEvent;
  const fs::path dir = curvyRoadCopy("event_scenario");
  const std::string head =
      "name: x\nsumo_config: curvy_road.sumocfg\nstep_length: 0.1\nseed: 1\nduration: 10\n"
      "avs:\n  - {id: av1, route: [E0], depart_lane: 0, depart_pos: 5, depart_speed: 10, arrival_pos: -1}\n";
  auto load = [&](const std::string& events) {
    std::ofstream(dir / "scenario.yaml") << head << events;
    return coopdrive::map::loadScenario(dir.string());
  };
  auto error = [&](const std::string& events) { return errorOf([&] { load(events); }); };
  EXPECT_TRUE(load("").events.empty());
  const auto sc = load(
      "events:\n"
      "  - {at: 3.5, vehicle: car1, stop: {decel: 4.0}}\n"
      "  - {when: {av: av1, distance: 120}, vehicle: L2, speed: {speed: 2.0, decel: 7.0}}\n"
      "  - at: 20\n    vehicle: car1\n    lane: {index: 1, duration: 5}\n"
      "  - {at: 30, vehicle: car1, resume: {}}\n");
  ASSERT_EQ(sc.events.size(), 4u);
  const ScenarioEvent& e0 = sc.events[0];
  EXPECT_EQ(e0.trigger, ScenarioEvent::Trigger::kTime);
  EXPECT_DOUBLE_EQ(e0.at, 3.5);
  EXPECT_EQ(e0.vehicle, "car1");
  EXPECT_EQ(e0.action, ScenarioEvent::Action::kStop);
  EXPECT_DOUBLE_EQ(e0.speed, 0.0);
  EXPECT_DOUBLE_EQ(e0.decel, 4.0);
  EXPECT_EQ(e0.actionName(), "stop");
  const ScenarioEvent& e1 = sc.events[1];
  EXPECT_EQ(e1.trigger, ScenarioEvent::Trigger::kDistance);
  EXPECT_EQ(e1.av, "av1");
  EXPECT_DOUBLE_EQ(e1.distance, 120.0);
  EXPECT_EQ(e1.action, ScenarioEvent::Action::kSpeed);
  EXPECT_DOUBLE_EQ(e1.speed, 2.0);
  EXPECT_DOUBLE_EQ(e1.decel, 7.0);
  EXPECT_EQ(sc.events[2].action, ScenarioEvent::Action::kLane);
  EXPECT_EQ(sc.events[2].lane_index, 1);
  EXPECT_DOUBLE_EQ(sc.events[2].duration, 5.0);
  EXPECT_EQ(sc.events[3].action, ScenarioEvent::Action::kResume);
  EXPECT_EQ(sc.events[3].actionName(), "resume");

  // Errors name scenario.yaml, the event and the key.
  auto expectError = [&](const std::string& events, const std::string& what) {
    const std::string msg = error(events);
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
    EXPECT_NE(msg.find("scenario.yaml"), std::string::npos) << msg;
  };
  const std::string ok0 = "events:\n  - {at: 1, vehicle: c, stop: {decel: 3}}\n";
  expectError(ok0 + "  - {at: 1, vehicle: c, stop: {decel: 3}}\n  - {at: 2, stop: {decel: 3}}\n",
              "events[2].vehicle missing");
  expectError(ok0 + "  - {at: 2, vehicle: c, fly: {height: 3}}\n", "events[1]: unknown key 'fly'");
  expectError(ok0 + "  - {at: 2, vehicle: c}\n", "events[1]: no action");
  expectError(ok0 + "  - {at: 2, vehicle: c, stop: {decel: 3}, resume: {}}\n", "more than one action");
  expectError(ok0 + "  - {at: 2, vehicle: c, stop: {decel: -3}}\n", "events[1].stop.decel must be > 0");
  expectError(ok0 + "  - {at: 2, vehicle: c, stop: {}}\n", "events[1].stop.decel missing");
  expectError(ok0 + "  - {at: 2, vehicle: c, speed: {speed: 5}}\n", "events[1].speed.decel missing");
  expectError(ok0 + "  - {at: 2, vehicle: c, speed: {speed: -1, decel: 2}}\n", "events[1].speed.speed must be >= 0");
  expectError(ok0 + "  - {at: 2, vehicle: c, lane: {index: 1.5, duration: 3}}\n", "events[1].lane.index");
  expectError(ok0 + "  - {at: 2, vehicle: c, lane: {index: 1}}\n", "events[1].lane.duration missing");
  expectError(ok0 + "  - {vehicle: c, stop: {decel: 3}}\n", "events[1]: no trigger");
  expectError(ok0 + "  - {at: 1, when: {av: av1, distance: 3}, vehicle: c, stop: {decel: 3}}\n", "both 'at' and 'when'");
  expectError(ok0 + "  - {at: -1, vehicle: c, stop: {decel: 3}}\n", "events[1].at must be >= 0");
  expectError(ok0 + "  - {at: x, vehicle: c, stop: {decel: 3}}\n", "events[1].at must be a number");
  expectError(ok0 + "  - {when: {av: av9, distance: 3}, vehicle: c, stop: {decel: 3}}\n",
              "events[1].when.av 'av9' is not in avs");
  expectError(ok0 + "  - {when: {av: av1}, vehicle: c, stop: {decel: 3}}\n", "events[1].when.distance missing");
  expectError(ok0 + "  - {at: 2, vehicle: av1, stop: {decel: 3}}\n", "is an AV");
  expectError("events: {at: 1}\n", "events must be a list");
}

// Every shipped scenario's AVs are valid on its network; each kind of
// mismatch SUMO would only warn about fails at start, naming file and key.
TEST(Scenario, ShippedScenariosAreValidOnTheirNetsAndMismatchesNameTheKey) {
  namespace fs = std::filesystem;
  using coopdrive::map::Scenario;
  using coopdrive::map::loadScenario;
  using coopdrive::map::validateAgainstNet;
  int n = 0;
  for (const auto& d : fs::directory_iterator(COOPDRIVE_MAPS_DIR)) {
    if (!fs::exists(d.path() / "scenario.yaml")) continue;
    const Scenario s = loadScenario(d.path().string());
    const HdMap m = HdMap::fromNetFile(s.net_file);
    EXPECT_NO_THROW(validateAgainstNet(s, m)) << d.path();
    ++n;
  }
  EXPECT_GE(n, 15);
  const Scenario good = loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  const HdMap m = HdMap::fromNetFile(good.net_file);
  auto expectError = [&](Scenario s, const std::string& key, const std::string& what) {
    try {
      validateAgainstNet(s, m);
      ADD_FAILURE() << "no error for " << key;
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("scenario.yaml: avs[0]." + key), std::string::npos) << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg;
    }
  };
  Scenario s = good;
  s.avs[0].route[1] = "nowhere";
  expectError(s, "route[1]", "unknown route edge 'nowhere'");
  s = good;
  s.avs[0].depart_lane = 7;
  expectError(s, "depart_lane", "lane(s)");
  s = good;
  s.avs[0].depart_pos = 5000.0;
  expectError(s, "depart_pos", "is not on edge");
  s = good;
  s.avs[0].arrival_pos = 5000.0;
  expectError(s, "arrival_pos", "beyond edge");
  s = good;
  std::swap(s.avs[0].route[0], s.avs[0].route[2]);  // E2, E1, E0: not connected that way
  expectError(s, "route", "");
}

// ---------------------------------------------------------------- the map cache (HdMap::load)

namespace {
namespace fs = std::filesystem;
using coopdrive::map::MapLoadInfo;
using Source = coopdrive::map::MapLoadInfo::Source;

const std::string kBologna = std::string(COOPDRIVE_MAPS_DIR) + "/bologna_acosta/acosta_buslanes.net.xml";
const std::string kActuated = std::string(COOPDRIVE_MAPS_DIR) + "/actuated_intersection/actuated.net.xml";
const std::string kPermissions = std::string(COOPDRIVE_TEST_DATA_DIR) + "/lane_permissions.net.xml";

template <class T>
std::string str(const T& v) {
  std::ostringstream os;
  os << v;
  return os.str();
}
std::string str(const std::vector<std::string>& v) {
  std::string s = "[";
  for (const auto& x : v) s += x + " ";
  return s + "]";
}

/// The first field in which b differs from a, "" if none: every field of
/// every lane, edge, connection, signal program and junction the API
/// exposes. Doubles must be bit-equal (the cache stores their 8 bytes).
std::string firstDifference(const HdMap& a, const HdMap& b) {
  auto differ = [](const std::string& what, const auto& x, const auto& y) -> std::string {
    if (x == y) return "";
    return what + ": " + str(x) + " vs " + str(y);
  };
#define CD_DIFF(what, x, y)                        \
  if (std::string d = differ((what), (x), (y)); !d.empty()) return d
  CD_DIFF("lane count", a.lanes().size(), b.lanes().size());
  for (const auto& [id, la] : a.lanes()) {
    if (!b.hasLane(id)) return "lane " + id + " missing";
    const auto& lb = b.lane(id);
    const std::string w = "lane " + id + " ";
    CD_DIFF(w + "id", la.id, lb.id);
    CD_DIFF(w + "edge", la.edge, lb.edge);
    CD_DIFF(w + "index", la.index, lb.index);
    CD_DIFF(w + "speed", la.speed, lb.speed);
    CD_DIFF(w + "length", la.length, lb.length);
    CD_DIFF(w + "width", la.width, lb.width);
    CD_DIFF(w + "internal", la.internal, lb.internal);
    CD_DIFF(w + "shape size", la.shape.size(), lb.shape.size());
    for (std::size_t k = 0; k < la.shape.size(); ++k) {
      CD_DIFF(w + "shape x " + str(k), la.shape[k].x(), lb.shape[k].x());
      CD_DIFF(w + "shape y " + str(k), la.shape[k].y(), lb.shape[k].y());
    }
    CD_DIFF(w + "allow", la.allow, lb.allow);
    CD_DIFF(w + "disallow", la.disallow, lb.disallow);
    CD_DIFF(w + "change_left", la.change_left, lb.change_left);
    CD_DIFF(w + "change_right", la.change_right, lb.change_right);
    CD_DIFF(w + "change_left_set", la.change_left_set, lb.change_left_set);
    CD_DIFF(w + "change_right_set", la.change_right_set, lb.change_right_set);
  }
  CD_DIFF("edge count", a.edges().size(), b.edges().size());
  for (const auto& [id, ea] : a.edges()) {
    if (!b.hasEdge(id)) return "edge " + id + " missing";
    const auto& eb = b.edge(id);
    const std::string w = "edge " + id + " ";
    CD_DIFF(w + "id", ea.id, eb.id);
    CD_DIFF(w + "from", ea.from, eb.from);
    CD_DIFF(w + "to", ea.to, eb.to);
    CD_DIFF(w + "internal", ea.internal, eb.internal);
    CD_DIFF(w + "lanes", ea.lanes, eb.lanes);
  }
  CD_DIFF("connection count", a.connections().size(), b.connections().size());
  for (std::size_t i = 0; i < a.connections().size(); ++i) {
    const auto& ca = a.connections()[i];
    const auto& cb = b.connections()[i];
    const std::string w = "connection " + str(i) + " ";
    CD_DIFF(w + "from_edge", ca.from_edge, cb.from_edge);
    CD_DIFF(w + "to_edge", ca.to_edge, cb.to_edge);
    CD_DIFF(w + "from_lane", ca.from_lane, cb.from_lane);
    CD_DIFF(w + "to_lane", ca.to_lane, cb.to_lane);
    CD_DIFF(w + "via", ca.via, cb.via);
    CD_DIFF(w + "tl", ca.tl, cb.tl);
    CD_DIFF(w + "link_index", ca.link_index, cb.link_index);
    CD_DIFF(w + "dir", ca.dir, cb.dir);
  }
  CD_DIFF("program count", a.signalPrograms().size(), b.signalPrograms().size());
  for (const auto& [id, pa] : a.signalPrograms()) {
    if (!b.signalPrograms().count(id)) return "program " + id + " missing";
    const auto& pb = b.signalPrograms().at(id);
    const std::string w = "program " + id + " ";
    CD_DIFF(w + "id", pa.id, pb.id);
    CD_DIFF(w + "program_id", pa.program_id, pb.program_id);
    CD_DIFF(w + "type", pa.type, pb.type);
    CD_DIFF(w + "offset", pa.offset, pb.offset);
    CD_DIFF(w + "phase count", pa.phases.size(), pb.phases.size());
    for (std::size_t k = 0; k < pa.phases.size(); ++k) {
      const std::string p = w + "phase " + str(k) + " ";
      CD_DIFF(p + "duration", pa.phases[k].duration, pb.phases[k].duration);
      CD_DIFF(p + "state", pa.phases[k].state, pb.phases[k].state);
      CD_DIFF(p + "min_dur", pa.phases[k].min_dur, pb.phases[k].min_dur);
      CD_DIFF(p + "max_dur", pa.phases[k].max_dur, pb.phases[k].max_dur);
    }
  }
  CD_DIFF("junction count", a.junctions().size(), b.junctions().size());
  for (const auto& [id, ja] : a.junctions()) {
    if (!b.junctions().count(id)) return "junction " + id + " missing";
    const auto& jb = b.junctions().at(id);
    const std::string w = "junction " + id + " ";
    CD_DIFF(w + "id", ja.id, jb.id);
    CD_DIFF(w + "int_lanes", ja.int_lanes, jb.int_lanes);
    if (ja.foes != jb.foes) return w + "foes differ";
    if (ja.response != jb.response) return w + "response differs";
  }
#undef CD_DIFF
  return "";
}

/// A fresh, empty folder of this test (tests of several users may run at once).
std::string freshDir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("coopdrive_map_cache." + std::to_string(::getpid()) + "." + name);
  fs::remove_all(d);
  return d.string();
}

/// The files in `dir` whose name ends with `suffix`.
std::vector<std::string> filesEndingWith(const std::string& dir, const std::string& suffix) {
  std::vector<std::string> out;
  for (const auto& f : fs::directory_iterator(dir)) {
    const std::string n = f.path().filename().string();
    if (n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
      out.push_back(f.path().string());
  }
  return out;
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

/// Files left behind by a writer (`<cache file>.tmp.<pid>.<n>`).
std::size_t leftoverTmpFiles(const std::string& dir) {
  std::size_t n = 0;
  for (const auto& f : fs::directory_iterator(dir)) n += f.path().filename().string().find(".tmp.") != std::string::npos;
  return n;
}

/// Loads `net` through `dir` once (it writes the cache file) and returns that file.
std::string writtenCacheFile(const std::string& net, const std::string& dir) {
  MapLoadInfo info;
  HdMap::loadThroughCacheDir(net, dir, &info);
  EXPECT_EQ(info.source, Source::kParsed);
  EXPECT_EQ(info.warning, "");
  EXPECT_TRUE(fs::exists(info.cache_file)) << info.cache_file;
  return info.cache_file;
}

/// The spoilt cache file of `net` in `dir` is ignored with a warning naming
/// it and containing `why`, the net parsed (the map equal to fromNetFile),
/// and the file rewritten: the next load reads it.
void expectIgnoredAndRewritten(const std::string& net, const std::string& dir, const std::string& why) {
  const HdMap parsed = HdMap::fromNetFile(net);
  MapLoadInfo info;
  const HdMap m = HdMap::loadThroughCacheDir(net, dir, &info);
  EXPECT_EQ(info.source, Source::kParsed);
  EXPECT_NE(info.warning.find(why), std::string::npos) << info.warning;
  EXPECT_NE(info.warning.find(info.cache_file), std::string::npos) << info.warning;  // names the file
  EXPECT_EQ(firstDifference(parsed, m), "");
  MapLoadInfo again;
  const HdMap m2 = HdMap::loadThroughCacheDir(net, dir, &again);
  EXPECT_EQ(again.source, Source::kCacheFile) << again.warning;
  EXPECT_EQ(again.warning, "");
  EXPECT_EQ(firstDifference(parsed, m2), "");
}

/// Removes this process's folders and files of freshDir when each test ends.
class MapCache : public ::testing::Test {
 protected:
  void TearDown() override {
    const std::string prefix = "coopdrive_map_cache." + std::to_string(::getpid()) + ".";
    std::vector<fs::path> mine;
    for (const auto& f : fs::directory_iterator(::testing::TempDir()))
      if (f.path().filename().string().rfind(prefix, 0) == 0) mine.push_back(f.path());
    for (const fs::path& p : mine) fs::remove_all(p);
  }
};
}  // namespace

// The comparison itself sees a difference (else the tests below prove nothing).
TEST_F(MapCache, TheComparisonSeesEveryKindOfDifference) {
  const HdMap grid = HdMap::fromNetFile(kGrid);
  EXPECT_EQ(firstDifference(grid, HdMap::fromNetFile(kGrid)), "");
  EXPECT_NE(firstDifference(grid, HdMap::fromNetFile(kCurvy)), "");
  HdMap actuated = grid;  // only one program's phases change
  const std::string add = freshDir("cmp") + ".add.xml";
  std::ofstream(add) << "<additional><tlLogic id=\"A1\" type=\"actuated\" programID=\"a\" offset=\"0\">"
                     << "<phase duration=\"31\" minDur=\"5\" maxDur=\"45\" state=\"GGGGrrrrGGGGrrrr\"/>"
                     << "</tlLogic></additional>";
  actuated.loadSignalPrograms(add);
  EXPECT_NE(firstDifference(grid, actuated).find("program A1"), std::string::npos);
}

// On Bologna (650 lanes, bus lanes, 7 programs, 145 junctions) and small nets
// covering lane-change permissions and an actuated program, the map read from
// the cache file equals the parsed one field by field, and so does a route.
TEST_F(MapCache, TheCachedMapEqualsTheParsedOne) {
  int allow = 0, change = 0, actuated = 0, foes = 0;
  for (const std::string& net : {kBologna, kGrid, kCurvy, kPermissions, kActuated}) {
    SCOPED_TRACE(net);
    const std::string dir = freshDir("equal");
    const HdMap parsed = HdMap::fromNetFile(net);
    MapLoadInfo first, second;
    const HdMap written = HdMap::loadThroughCacheDir(net, dir, &first);
    EXPECT_EQ(first.source, Source::kParsed);
    EXPECT_EQ(first.warning, "");
    const HdMap cached = HdMap::loadThroughCacheDir(net, dir, &second);
    EXPECT_EQ(second.source, Source::kCacheFile);
    EXPECT_EQ(second.warning, "");
    EXPECT_EQ(second.cache_file, first.cache_file);
    // <dir>/<stem>-<hash>-<size>.v<format>.hdmap
    const std::string stem = fs::path(net).filename().string().substr(0, fs::path(net).filename().string().find('.'));
    EXPECT_EQ(fs::path(second.cache_file).parent_path(), fs::path(dir));
    EXPECT_EQ(fs::path(second.cache_file).filename().string().rfind(stem + "-", 0), 0u) << second.cache_file;
    EXPECT_EQ(firstDifference(parsed, written), "");
    EXPECT_EQ(firstDifference(parsed, cached), "");
    EXPECT_EQ(filesEndingWith(dir, ".hdmap").size(), 1u);
    EXPECT_EQ(leftoverTmpFiles(dir), 0u);
    for (const auto& [id, l] : cached.lanes()) {
      allow += !l.allow.empty() || !l.disallow.empty();
      change += l.change_left_set || l.change_right_set;
    }
    for (const auto& [id, p] : cached.signalPrograms()) actuated += !p.fixedTime();
    for (const auto& [id, j] : cached.junctions())
      for (const auto& row : j.foes) foes += std::count(row.begin(), row.end(), true);
  }
  // The nets exercise the fields whose loss the comparison would catch.
  EXPECT_GT(allow, 0);
  EXPECT_GT(change, 0);
  EXPECT_GT(actuated, 0);
  EXPECT_GT(foes, 0);
  // What the nodes build from it: av1's Bologna route (maps/bologna_acosta/scenario.yaml).
  const std::vector<std::string> edges = {"85", "72[0]", "72[1]", "69", "161", "122", "3", "2", "202", "34", "113", "209"};
  const std::string dir = freshDir("route");
  HdMap::loadThroughCacheDir(kBologna, dir);
  const auto a = HdMap::fromNetFile(kBologna).route(edges, 1, 2.0, 3);
  const auto b = HdMap::loadThroughCacheDir(kBologna, dir).route(edges, 1, 2.0, 3);
  EXPECT_EQ(a.path->centreLine().length(), b.path->centreLine().length());
  ASSERT_EQ(a.lanes.size(), b.lanes.size());
  for (std::size_t i = 0; i < a.lanes.size(); ++i) {
    EXPECT_EQ(a.lanes[i].lane, b.lanes[i].lane);
    EXPECT_EQ(a.lanes[i].s_end, b.lanes[i].s_end);
  }
  ASSERT_EQ(a.stop_lines.size(), b.stop_lines.size());
  EXPECT_GE(a.stop_lines.size(), 7u);  // 7 signalised junctions on the way
  for (std::size_t i = 0; i < a.stop_lines.size(); ++i) {
    EXPECT_EQ(a.stop_lines[i].s, b.stop_lines[i].s);
    EXPECT_EQ(a.stop_lines[i].tl, b.stop_lines[i].tl);
    EXPECT_EQ(a.stop_lines[i].link_index, b.stop_lines[i].link_index);
  }
}

TEST_F(MapCache, ATruncatedCacheFileIsIgnoredAndRewritten) {
  for (const std::string& net : {kBologna, kGrid}) {
    SCOPED_TRACE(net);
    const std::string dir = freshDir("truncated");
    const std::string file = writtenCacheFile(net, dir);
    const std::string whole = bytesOf(file);
    // Empty, inside the 56-byte header, half the payload, one byte short.
    for (const std::size_t size : {std::size_t{0}, std::size_t{20}, whole.size() / 2, whole.size() - 1}) {
      SCOPED_TRACE(size);
      fs::resize_file(file, size);
      expectIgnoredAndRewritten(net, dir, "truncated");
      EXPECT_EQ(bytesOf(file), whole);  // rewritten in full
    }
    // One byte too many is no more trusted than one too few.
    writeBytes(file, whole + "x");
    expectIgnoredAndRewritten(net, dir, "overlong");
  }
}

TEST_F(MapCache, ACorruptOrForeignCacheFileIsIgnoredAndRewritten) {
  const std::string dir = freshDir("corrupt");
  const std::string file = writtenCacheFile(kGrid, dir);
  std::string bytes = bytesOf(file);
  bytes[bytes.size() / 2] ^= 0x01;  // one bit of a payload byte (offset >= 56)
  writeBytes(file, bytes);
  expectIgnoredAndRewritten(kGrid, dir, "corrupt (payload checksum mismatch)");
  writeBytes(file, std::string(bytes.size(), 'x'));
  expectIgnoredAndRewritten(kGrid, dir, "not a coopdrive map cache file");
}

TEST_F(MapCache, ACacheFileOfAnotherFormatVersionIsIgnoredAndRewritten) {
  const std::string dir = freshDir("version");
  const std::string file = writtenCacheFile(kGrid, dir);
  std::string bytes = bytesOf(file);
  // Offset 8: the u32 format version (layout in hd_map.cpp).
  const std::uint32_t other = HdMap::kCacheFormatVersion + 1;
  std::memcpy(&bytes[8], &other, 4);
  writeBytes(file, bytes);
  expectIgnoredAndRewritten(kGrid, dir,
                            "format version " + std::to_string(other) + ", this build reads " +
                                std::to_string(HdMap::kCacheFormatVersion));
}

// Another net's cache file under this net's name (e.g. copied by hand) gives
// this net's map, not the other one.
TEST_F(MapCache, ACacheFileOfAnotherNetIsIgnoredAndRewritten) {
  const std::string grid_file = writtenCacheFile(kGrid, freshDir("other_grid"));
  const std::string dir = freshDir("other_curvy");
  const std::string curvy_file = writtenCacheFile(kCurvy, dir);
  fs::copy_file(grid_file, curvy_file, fs::copy_options::overwrite_existing);
  expectIgnoredAndRewritten(kCurvy, dir, "of another net");
  EXPECT_EQ(HdMap::loadThroughCacheDir(kCurvy, dir).lanes().size(), HdMap::fromNetFile(kCurvy).lanes().size());
}

// A net edited in place has another key: its new content is parsed, both by
// the cache folder and by the process cache (never the stale map).
TEST_F(MapCache, AnEditedNetIsParsedAgain) {
  HdMap::clearProcessCache();
  const std::string dir = freshDir("edited");
  const std::string net = dir + ".net.xml";
  fs::copy_file(kGrid, net, fs::copy_options::overwrite_existing);
  const auto grid = HdMap::load(net, dir);
  EXPECT_TRUE(grid->hasEdge("A0A1"));
  fs::copy_file(kCurvy, net, fs::copy_options::overwrite_existing);
  MapLoadInfo info;
  const auto curvy = HdMap::load(net, dir, &info);
  EXPECT_EQ(info.source, Source::kParsed);
  EXPECT_EQ(firstDifference(HdMap::fromNetFile(kCurvy), *curvy), "");
  EXPECT_EQ(filesEndingWith(dir, ".hdmap").size(), 2u);  // one per content
}

TEST_F(MapCache, WithoutACacheFolderOrWithAnUnusableOneTheNetIsParsed) {
  HdMap::clearProcessCache();
  MapLoadInfo info;
  const auto m = HdMap::load(kGrid, "", &info);
  EXPECT_EQ(info.source, Source::kParsed);
  EXPECT_EQ(info.cache_file, "");
  EXPECT_EQ(info.warning, "");
  EXPECT_EQ(firstDifference(HdMap::fromNetFile(kGrid), *m), "");
  // A folder that cannot be made (its parent is a file): parsed, with a warning, no throw.
  const std::string blocker = freshDir("blocker");
  writeBytes(blocker, "a file");
  const HdMap p = HdMap::loadThroughCacheDir(kGrid, blocker + "/cache", &info);
  EXPECT_EQ(info.source, Source::kParsed);
  EXPECT_NE(info.warning.find("cannot create map cache folder"), std::string::npos) << info.warning;
  EXPECT_EQ(firstDifference(HdMap::fromNetFile(kGrid), p), "");
  // A net that cannot be read fails naming it, as fromNetFile does; the process cache is not poisoned.
  EXPECT_NE(errorOf([] { HdMap::load("/nonexistent.net.xml", ""); }).find("/nonexistent.net.xml"), std::string::npos);
  const std::string notnet = freshDir("notnet") + ".net.xml";
  writeBytes(notnet, "<routes/>");
  EXPECT_NE(errorOf([&] { HdMap::load(notnet, freshDir("notnet_cache")); }).find("not a SUMO network"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { HdMap::load(notnet, ""); }).find("not a SUMO network"), std::string::npos);
}

// One parse per process: the second load shares the first one's map.
TEST_F(MapCache, TheProcessCacheSharesOneMap) {
  HdMap::clearProcessCache();
  const std::string dir = freshDir("process");
  MapLoadInfo first, second;
  const auto a = HdMap::load(kCurvy, dir, &first);
  const auto b = HdMap::load(kCurvy, dir, &second);
  EXPECT_EQ(first.source, Source::kParsed);
  EXPECT_EQ(second.source, Source::kProcess);
  EXPECT_EQ(a.get(), b.get());
  // After clearProcessCache the next load reads the cache file.
  HdMap::clearProcessCache();
  const auto c = HdMap::load(kCurvy, dir, &second);
  EXPECT_EQ(second.source, Source::kCacheFile);
  EXPECT_NE(c.get(), a.get());
  EXPECT_EQ(firstDifference(*a, *c), "");
}

// Threads starting together on an empty cache: all get the correct map and
// the net is parsed once (load: the process cache; loadThroughCacheDir: the
// lock file, as for concurrent processes).
TEST_F(MapCache, ThreadsLoadingAtOnceAllGetTheCorrectMapFromOneParse) {
  const HdMap parsed = HdMap::fromNetFile(kBologna);
  auto runTogether = [](int n, const std::function<void(int)>& f) {
    std::atomic<int> ready{0};
    std::vector<std::thread> threads;
    for (int i = 0; i < n; ++i)
      threads.emplace_back([&, i] {
        ++ready;
        while (ready.load() < n) std::this_thread::yield();
        f(i);
      });
    for (auto& t : threads) t.join();
  };
  {
    HdMap::clearProcessCache();
    const std::string dir = freshDir("threads_process");
    std::vector<std::shared_ptr<const HdMap>> maps(2);
    std::vector<MapLoadInfo> infos(2);
    runTogether(2, [&](int i) { maps[i] = HdMap::load(kBologna, dir, &infos[i]); });
    ASSERT_NE(maps[0], nullptr);
    EXPECT_EQ(maps[0].get(), maps[1].get());
    EXPECT_EQ(firstDifference(parsed, *maps[0]), "");
    EXPECT_EQ((infos[0].source == Source::kProcess) + (infos[1].source == Source::kProcess), 1);
  }
  {
    const std::string dir = freshDir("threads_dir");
    constexpr int kThreads = 6;
    std::vector<HdMap> maps(kThreads);
    std::vector<MapLoadInfo> infos(kThreads);
    runTogether(kThreads, [&](int i) { maps[i] = HdMap::loadThroughCacheDir(kBologna, dir, &infos[i]); });
    int parses = 0;
    for (int i = 0; i < kThreads; ++i) {
      EXPECT_EQ(firstDifference(parsed, maps[i]), "") << "thread " << i;
      EXPECT_EQ(infos[i].warning, "") << "thread " << i;
      parses += infos[i].source == Source::kParsed;
    }
    EXPECT_EQ(parses, 1);
    EXPECT_EQ(filesEndingWith(dir, ".hdmap").size(), 1u);
    EXPECT_EQ(leftoverTmpFiles(dir), 0u);
  }
}

TEST(Scenario, TheAvIndexIsItsPlaceInTheScenario) {
  coopdrive::map::Scenario sc;
  sc.folder = "/tmp/sc";
  for (const char* id : {"lead", "av1", "truck"}) {
    coopdrive::map::AvSpec a;
    a.id = id;
    sc.avs.push_back(a);
  }
  EXPECT_EQ(coopdrive::map::avIndex(sc, "lead"), 0u);
  EXPECT_EQ(coopdrive::map::avIndex(sc, "truck"), 2u);
  try {
    coopdrive::map::avIndex(sc, "av9");
    ADD_FAILURE() << "av9 found";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("av9"), std::string::npos) << e.what();
  }
}

// depart: and warmup:, and SUMO's words for the depart place (docs/scenarios.md
// "Depart and warm-up"): parsed, checked, and `best` resolved from the map.
TEST(Scenario, DepartWarmupAndSumosDepartWords) {
  namespace fs = std::filesystem;
  using coopdrive::map::AvSpec;
  const fs::path dir = curvyRoadCopy("depart_scenario");
  const std::string head = "name: x\nsumo_config: curvy_road.sumocfg\nstep_length: 0.1\nseed: 1\nduration: 60\n";
  auto load = [&](const std::string& text) {
    std::ofstream(dir / "scenario.yaml") << text;
    return coopdrive::map::loadScenario(dir.string());
  };
  auto error = [&](const std::string& text) { return errorOf([&] { load(text); }); };
  const auto plain = load(head + "avs:\n  - {id: av1, route: [E0], depart_lane: 0, depart_pos: 5, depart_speed: 10, "
                                 "arrival_pos: -1}\n");
  EXPECT_DOUBLE_EQ(plain.warmup, 0.0);
  EXPECT_DOUBLE_EQ(plain.begin, 0.0);  // curvy_road.sumocfg has no <begin>
  EXPECT_DOUBLE_EQ(plain.avs[0].depart, 0.0);
  EXPECT_EQ(plain.avs[0].depart_pos_mode, AvSpec::DepartPos::kGiven);
  const auto sc = load(head + "warmup: 300\navs:\n"
                              "  - {id: av1, route: [E0, E1], depart: 12.5, depart_lane: best, depart_pos: free, "
                              "depart_speed: 0, arrival_pos: -1}\n"
                              "  - {id: av2, route: [E0], depart_lane: 0, depart_pos: base, depart_speed: 0, "
                              "arrival_pos: -1}\n");
  EXPECT_DOUBLE_EQ(sc.warmup, 300.0);
  EXPECT_DOUBLE_EQ(sc.avs[0].depart, 12.5);
  EXPECT_EQ(sc.avs[0].depart_lane, AvSpec::kBestLane);
  EXPECT_EQ(sc.avs[0].depart_pos_mode, AvSpec::DepartPos::kFree);
  EXPECT_EQ(sc.avs[1].depart_pos_mode, AvSpec::DepartPos::kBase);
  const HdMap m = HdMap::fromNetFile(sc.net_file);
  EXPECT_NO_THROW(coopdrive::map::validateAgainstNet(sc, m));
  EXPECT_EQ(coopdrive::map::departLaneIndex(sc.avs[0], m), 0);  // one lane each way
  EXPECT_EQ(coopdrive::map::departLaneIndex(sc.avs[1], m), 0);
  const std::string av_tail = "depart_speed: 0, arrival_pos: -1}\n";
  std::string msg = error(head + "avs:\n  - {id: av1, route: [E0], depart_lane: 0, depart_pos: middle, " + av_tail);
  EXPECT_NE(msg.find("avs[0].depart_pos: 'middle' is neither metres nor 'free' / 'base'"), std::string::npos) << msg;
  msg = error(head + "avs:\n  - {id: av1, route: [E0], depart_lane: left, depart_pos: 5, " + av_tail);
  EXPECT_NE(msg.find("avs[0].depart_lane: 'left' is neither a lane index (>= 0) nor 'best'"), std::string::npos) << msg;
  msg = error(head + "avs:\n  - {id: av1, route: [E0], depart: 60, depart_lane: 0, depart_pos: 5, " + av_tail);
  EXPECT_NE(msg.find("avs[0].depart must be in [0, duration)"), std::string::npos) << msg;
  msg = error(head + "warmup: -5\navs:\n  - {id: av1, route: [E0], depart_lane: 0, depart_pos: 5, " + av_tail);
  EXPECT_NE(msg.find("warmup must be >= 0"), std::string::npos) << msg;
  msg = error(head + "warmpu: 5\navs:\n  - {id: av1, route: [E0], depart_lane: 0, depart_pos: 5, " + av_tail);
  EXPECT_NE(msg.find("unknown key 'warmpu' (did you mean 'warmup'?)"), std::string::npos) << msg;
  // The .sumocfg's <begin> is read; a clock time SUMO would take is refused with its value.
  std::ifstream in(dir / "curvy_road.sumocfg");
  std::string cfg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  auto withBegin = [&](const std::string& v) {
    std::string c = cfg;
    c.insert(c.find("</configuration>"), "    <time>\n        <begin value=\"" + v + "\"/>\n    </time>\n");
    std::ofstream(dir / "curvy_road.sumocfg") << c;
  };
  withBegin("50300");
  EXPECT_DOUBLE_EQ(load(head + "avs:\n  - {id: av1, route: [E0], depart_lane: 0, depart_pos: 5, " + av_tail).begin,
                   50300.0);
  withBegin("13:58:20");
  msg = error(head + "avs:\n  - {id: av1, route: [E0], depart_lane: 0, depart_pos: 5, " + av_tail);
  EXPECT_NE(msg.find("<begin value=\"13:58:20\"> is not a number of seconds"), std::string::npos) << msg;
  std::ofstream(dir / "curvy_road.sumocfg") << cfg;
}

// `best`: the depart lane from which the route needs the fewest lane changes.
TEST(HdMap, TheBestDepartLaneNeedsTheFewestLaneChanges) {
  const HdMap g = HdMap::fromNetFile(kGrid);
  EXPECT_EQ(g.bestDepartLane({"A0B0", "B0B1"}), 1);  // the left turn leaves from lane 1 only
  EXPECT_EQ(g.bestDepartLane({"A0A1", "A1A2"}), 0);  // straight on from both: the lower index
  EXPECT_EQ(g.bestDepartLane({"A0B0"}), 0);
  // Lanes that do not allow passenger cars are not chosen: E0's lane 2 is a bus lane.
  const HdMap p = HdMap::fromNetFile(std::string(COOPDRIVE_TEST_DATA_DIR) + "/lane_permissions.net.xml");
  EXPECT_NE(p.bestDepartLane({"E0", "E1"}), 2);
  EXPECT_THROW(g.bestDepartLane({"nowhere"}), std::invalid_argument);
  EXPECT_THROW(g.bestDepartLane({"A0B0", "B1B2"}), std::invalid_argument);  // no connection
}

// An AV's id is its ROS namespace: a letter, then letters, digits or '_'.
TEST(Scenario, AnAvIdMustBeARosName) {
  namespace fs = std::filesystem;
  const fs::path dir = curvyRoadCopy("id_scenario");
  const std::string head = "name: x\nsumo_config: curvy_road.sumocfg\nstep_length: 0.1\nseed: 1\nduration: 10\n";
  auto error = [&](const std::string& id) {
    std::ofstream(dir / "scenario.yaml") << head << "avs:\n  - {id: '" << id
                                         << "', route: [E0], depart_lane: 0, depart_pos: 5, depart_speed: 0, "
                                            "arrival_pos: -1}\n";
    return errorOf([&] { coopdrive::map::loadScenario(dir.string()); });
  };
  EXPECT_EQ(error("av_1"), "<no throw>");
  EXPECT_EQ(error("Car7"), "<no throw>");
  for (const char* bad : {"av/1", "av 1", "1av", "av-1", "", "av,2"})
    EXPECT_NE(error(bad).find("(it is the AV's ROS namespace)"), std::string::npos) << bad;
}
