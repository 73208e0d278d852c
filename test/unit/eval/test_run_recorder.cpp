#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "coopdrive/eval/run_recorder.hpp"

// The run judge fed plain per-step structs: no SUMO, no ROS. The world is the
// shipped aglosa network (J1 at x = 700: in_W -> out_E, lane 0 at y = 395.2).
using namespace coopdrive;

namespace {
std::shared_ptr<const map::HdMap> net() {
  static const auto m =
      std::make_shared<const map::HdMap>(map::HdMap::fromNetFile(std::string(COOPDRIVE_MAPS_DIR) + "/red_light/aglosa.net.xml"));
  return m;
}

map::Scenario scenario(double arrival_pos = -1.0) {
  map::Scenario sc;
  sc.name = "unit";
  sc.folder = "unit";
  sc.step_length = 0.1;
  sc.duration = 60.0;
  map::AvSpec av;
  av.id = "av1";
  av.route = {"in_W", "out_E"};
  av.depart_lane = 0;
  av.arrival_pos = arrival_pos;
  sc.avs.push_back(av);
  return sc;
}

eval::RunParams params() {  // the unit's own numbers, not the shipped config's
  eval::RunParams p;
  p.lane_half_width = 1.6;
  p.arrival_margin = 5.0;
  p.vehicle_length = 4.5;
  p.front_offset = 3.5;
  p.contact_range = 50.0;
  p.contact_tolerance = 0.0;
  return p;
}

eval::Promises promises() {
  eval::Promises p;
  p.asked_duration = 60.0;
  return p;
}

eval::AvStep at(double t, double x, double speed = 10.0) {
  eval::AvStep s;
  s.t = t;
  s.x = x;
  s.y = 395.2;
  s.speed = speed;
  return s;
}

eval::Footprint box(const std::string& id, double cx, double cy, double yaw) {
  return {id, cx + 2.25 * std::cos(yaw), cy + 2.25 * std::sin(yaw), yaw, 4.5, 1.8};
}
}  // namespace

TEST(RunRecorder, CrossingTheStopLineOnRedIsAViolationOnGreenNot) {
  eval::RunRecorder r(scenario(), net(), params(), promises(), 1.0, 0);
  const map::Route& route = r.route("av1");
  ASSERT_FALSE(route.stop_lines.empty());
  const map::StopLine& sl = route.stop_lines.front();
  std::map<std::string, std::string> signals = {{sl.tl, std::string(20, 'G')}};
  // base_link 3.5 m behind the front: the front crosses the line between these two steps.
  const double x0 = route.path->centreLine().position(sl.s - 4.0).x();
  EXPECT_EQ(r.step("av1", at(1.0, x0), signals).red_lights, 0);
  EXPECT_EQ(r.step("av1", at(1.1, x0 + 1.0), signals).red_lights, 0);  // green
  eval::RunRecorder red(scenario(), net(), params(), promises(), 1.0, 0);
  signals[sl.tl][sl.link_index] = 'r';
  red.step("av1", at(1.0, x0), signals);
  EXPECT_EQ(red.step("av1", at(1.1, x0 + 1.0), signals).red_lights, 1);
  const auto v = red.kpi().violations();
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].find("av1: red-light violation (1)"), std::string::npos) << v[0];
}

TEST(RunRecorder, ArrivalAtTheRouteEndAndAtAnArrivalPos) {
  eval::RunRecorder r(scenario(), net(), params(), promises(), 1.0, 0);
  const double end = r.route("av1").path->length();
  EXPECT_FALSE(r.step("av1", at(1.0, r.route("av1").path->centreLine().position(end - 10.0).x()), {}).arrived);
  EXPECT_TRUE(r.step("av1", at(1.1, r.route("av1").path->centreLine().position(end - 4.0).x()), {}).arrived);
  EXPECT_TRUE(r.arrived("av1"));
  EXPECT_THROW(r.step("av1", at(1.2, 0.0), {}), std::invalid_argument);  // out of the world
  EXPECT_THROW(r.step("av9", at(1.2, 0.0), {}), std::invalid_argument);

  // arrival_pos 100 m on out_E: standing 1 s with the front 0.5 m before it is reaching it.
  eval::RunRecorder d(scenario(100.0), net(), params(), promises(), 1.0, 0);
  const map::Route& route = d.route("av1");
  const auto last = std::find_if(route.lanes.begin(), route.lanes.end(), [](const map::RouteLane& l) { return l.lane == "out_E_0"; });
  ASSERT_NE(last, route.lanes.end());
  const double x_stand = route.path->centreLine().position(last->s_begin + 100.0 - 0.5 - 3.5).x();
  eval::AvStepResult res;
  for (int i = 0; i <= 10; ++i) res = d.step("av1", at(10.0 + 0.1 * i, x_stand, 0.0), {});
  EXPECT_TRUE(res.arrived);
  EXPECT_TRUE(res.standing_arrival);
  EXPECT_TRUE(res.destination_reached);
  EXPECT_NEAR(res.destination_error, -0.5, 0.05);
}

TEST(RunRecorder, TheLogIsWrittenByColumnNameWithTheVehicleAhead) {
  eval::RunRecorder r(scenario(), net(), params(), promises(), 1.0, 0);
  auto owned = std::make_unique<std::ostringstream>();
  std::ostringstream* log = owned.get();
  r.openLog("av1", std::move(owned));
  eval::AvStep s = at(2.0, 300.0);
  const double s_ego = r.route("av1").path->centreLine().project({300.0, 395.2});
  s.objects.push_back({"lead", 330.0, 395.2, s_ego + 30.0, 0.0, 8.0, 5.0});  // 30 m ahead: 25.25 m gap
  s.objects.push_back({"beside", 310.0, 398.4, s_ego + 10.0, 3.2, 8.0, 5.0});  // the next lane: not ahead
  s.request = eval::RequestSeen{};
  s.request->desired_speed = 12.5;
  s.request->speed_source = "speed_limit";
  r.step("av1", s, {});
  std::istringstream in(log->str());
  r.closeLogs();
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header + "\n", eval::CsvTable(eval::avLogColumns()).header());
  std::vector<std::string> cells;
  std::stringstream rs(row);
  for (std::string c; std::getline(rs, c, ',');) cells.push_back(c);
  cells.resize(eval::avLogColumns().size());
  const eval::CsvTable t(eval::avLogColumns());
  EXPECT_NEAR(std::stod(cells[t.index("front_gap")]), 30.0 - 2.5 - 2.25, 1e-6);
  EXPECT_EQ(cells[t.index("speed_source")], "speed_limit");
  EXPECT_EQ(cells[t.index("desired_speed")], "12.5");
  EXPECT_EQ(cells[t.index("dmm_state")], "-1");  // no DMM in this run
  EXPECT_THROW(t.row().set("no_such_column", 1.0), std::logic_error);
  EXPECT_THROW(eval::CsvTable({"a", "a"}), std::invalid_argument);
}

TEST(RunRecorder, AContactCountsACollisionOfTheAvNamingBothOnceAnEpisode) {
  eval::RunRecorder r(scenario(), net(), params(), promises(), 1.0, 0);
  const double yaw40 = 40.0 * 3.14159265358979 / 180.0;
  // av1 swung 40 deg inside J1, the car in the next lane beside it: the boxes overlap.
  const std::vector<eval::Footprint> swing = {box("av1", 700.5, 395.6, yaw40), box("car7", 700.0, 398.4, 0.0)};
  const auto began = r.contacts(50.0, swing, {});
  ASSERT_EQ(began.size(), 1u);
  EXPECT_EQ(began[0].a, "av1");
  EXPECT_EQ(began[0].b, "car7");
  EXPECT_TRUE(r.contacts(50.1, swing, {{"car7", "av1"}}).empty());  // the same episode, SUMO agreeing
  const auto v = r.kpi().violations();
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].find("av1: collision (1)"), std::string::npos) << v[0];
  EXPECT_NE(v[0].find("car7"), std::string::npos) << v[0];
  const std::string json = r.kpi().json();
  EXPECT_NE(json.find("\"contacts\": [{\"a\": \"av1\", \"b\": \"car7\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"box\": true, \"sumo\": true"), std::string::npos) << json;
  // Two other vehicles touching far from any AV: not this run's contact.
  EXPECT_TRUE(r.contacts(51.0, {box("av1", 300.0, 395.2, 0.0), box("p", 600.0, 395.2, 0.0), box("q", 603.0, 395.2, 0.0)}, {{"p", "q"}}).empty());
  EXPECT_EQ(r.kpi().violations().size(), 1u);
}

TEST(RunRecorder, BadParamsAreRefusedWithTheFieldNamed) {
  eval::RunParams p = params();
  p.contact_range = 0.0;
  try {
    eval::RunRecorder r(scenario(), net(), p, promises(), 1.0, 0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("contact_range"), std::string::npos);
  }
  EXPECT_THROW(eval::RunRecorder(scenario(5000.0), net(), params(), promises(), 1.0, 0), std::invalid_argument);
}
