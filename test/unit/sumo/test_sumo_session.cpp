#include <gtest/gtest.h>

#include <cmath>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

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
  s.addEgo({"av1", sc.avs[0].route, 0, 5.0, 10.0, 4.6, 1.8, 2.3, sumo::avColor(0)});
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

// TraCI on the port the run gives (its reserved block), not one libtraci finds free:
// two runs started at once were handed the same port and one waited for ever.
TEST(SumoSession, SumoListensOnTheGivenPortAndABadPortIsRefused) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  int port = 0;
  {  // a free port now (this test alone uses it)
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    socklen_t n = sizeof a;
    ASSERT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n), 0);
    port = ntohs(a.sin_port);
    ::close(fd);
  }
  sumo::SessionParams p = params(sc);
  p.port = port;
  sumo::SumoSession s(p);
  s.step();
  // SUMO holds that port: binding it again fails.
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  EXPECT_NE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ::close(fd);
  for (int bad : {0, -2, 65536}) {
    sumo::SessionParams q = params(sc);
    q.port = bad;
    EXPECT_THROW(q.validate(), std::invalid_argument) << bad;
  }
}

#include "coopdrive/sumo/kpi.hpp"

TEST(KpiRecorder, CountsStopsHeadwayAndWorstCase) {
  sumo::KpiRecorder k("unit");
  k.addVehicle("a");
  k.addVehicle("b");
  // a: 10 m/s, 15 m behind a car at 8 m/s: headway 1.5 s, TTC 15 / 2 = 7.5 s; then stops once.
  k.sample("a", {0.0, 10.0, 13.89, 0.0, 0.0, 0.1, 15.0, 8.0});
  k.sample("a", {0.1, 5.0, 13.89, -2.0, 0.0, -0.1, -1.0, 0.0});
  k.sample("a", {0.2, 0.0, 13.89, -3.0, 0.0, 0.1, -1.0, 0.0});
  k.sample("a", {0.3, 0.0, 13.89, 0.0, 0.0, 0.1, -1.0, 0.0});
  k.sample("b", {0.0, 15.0, 13.89, 1.0, 2.2, 0.3, -1.0, 0.0});
  k.solve("a", 3.0, false);
  k.solve("b", 9.0, true);
  const std::string j = k.json();
  EXPECT_NE(j.find("\"stops\": 1"), std::string::npos) << j;
  EXPECT_NE(j.find("\"min_time_headway_s\": 1.5"), std::string::npos) << j;
  EXPECT_NE(j.find("\"min_ttc_s\": 7.5"), std::string::npos) << j;
  // Jerk of a: |(-3) - (-2)| / 0.1 = 30 m/s^3 at most... |-2 - 0| / 0.1 = 20, |-3 + 2| / 0.1 = 10, |0 + 3| / 0.1 = 30.
  EXPECT_NE(j.find("\"max_abs_jerk\": 30"), std::string::npos) << j;
  // Worst case: b's lateral acceleration, b's speed 1.11 m/s over the limit, b's deviation 0.3 m.
  EXPECT_NE(j.find("\"max_abs_lat_accel\": 2.2"), std::string::npos) << j;
  EXPECT_NE(j.find("\"deadline_misses\": 1"), std::string::npos) << j;
  EXPECT_NE(j.find("\"fallback_cycles\": 0"), std::string::npos) << j;
  // A fallback is a missed deadline and counted as such; a hold is neither.
  k.solve("a", 4.0, false, true);
  k.hold("a");
  const std::string j2 = k.json();
  EXPECT_NE(j2.find("\"deadline_misses\": 2"), std::string::npos) << j2;
  EXPECT_NE(j2.find("\"fallback_cycles\": 1, \"hold_cycles\": 1"), std::string::npos) << j2;
  EXPECT_NE(j.find("\"rms_lateral_deviation_m\": 0.3"), std::string::npos) << j;
  EXPECT_NE(j.find("\"ok\": true"), std::string::npos);
  k.fail("sumo died");
  EXPECT_NE(k.json().find("\"ok\": false, \"error\": \"sumo died\""), std::string::npos);
  EXPECT_THROW(k.sample("c", {}), std::invalid_argument);
}

TEST(KpiRecorder, ALaneChangeIsReportedAndLeftOutOfTheDeviation) {
  sumo::KpiRecorder k("unit");
  k.addVehicle("a");
  sumo::KpiSample keep{0.0, 10.0, 13.89, 0.0, 0.0, 0.2, -1.0, 0.0};
  k.sample("a", keep);
  sumo::KpiSample between = keep;
  between.t = 0.1;
  between.lateral_deviation = -3.0;  // the reference is the target lane already
  between.changing_lane = true;
  k.sample("a", between);
  EXPECT_EQ(k.json().find("lane_change"), std::string::npos);  // none reported: no key
  sumo::LaneChangeKpi lc;
  lc.state = "done";
  lc.target_lane = "in_W_1";
  lc.gap_index = 2;
  lc.gap_preceding = "L2";
  lc.gap_following = "L3";
  lc.start_t = 11.4;
  lc.done_t = 15.7;
  lc.done_distance_to_stop_line = 305.8;
  lc.min_new_follower_headway = 1.93;
  k.laneChange("a", lc);
  const std::string j = k.json();
  EXPECT_NE(j.find("\"rms_lateral_deviation_m\": 0.2"), std::string::npos) << j;  // the -3 m sample is out
  EXPECT_NE(j.find("\"lane_change\": {\"state\": \"done\", \"target_lane\": \"in_W_1\", \"gap_index\": 2, "
                   "\"gap_preceding\": \"L2\", \"gap_following\": \"L3\", \"start_t\": 11.4"),
            std::string::npos)
      << j;
  EXPECT_NE(j.find("\"min_new_follower_headway_s\": 1.93"), std::string::npos) << j;
  EXPECT_NE(j.find("\"samples\": 2"), std::string::npos) << j;
}

TEST(SumoSession, SurroundingsComeFromOneContextSubscription) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  sumo::SumoSession s(params(sc));
  s.addEgo({"av1", sc.avs[0].route, 0, 5.0, 10.0, 4.6, 1.8, 2.3, sumo::avColor(0)});
  s.step();
  s.subscribeSurroundings("av1", 150.0);
  for (int i = 0; i < 20; ++i) s.step();
  const auto sub = s.surroundings("av1");
  // The same vehicles, at the same places, as the one-by-one query around av1.
  const auto all = s.vehiclesNear(0, 0, 1e9, {});
  const auto ego = std::find_if(all.begin(), all.end(), [](const auto& v) { return v.id == "av1"; });
  ASSERT_NE(ego, all.end());
  ASSERT_FALSE(sub.empty());
  for (const auto& v : sub) {
    EXPECT_NE(v.id, "av1");
    const auto same = std::find_if(all.begin(), all.end(), [&](const auto& w) { return w.id == v.id; });
    ASSERT_NE(same, all.end());
    EXPECT_DOUBLE_EQ(v.x, same->x);
    EXPECT_DOUBLE_EQ(v.speed, same->speed);
    EXPECT_EQ(v.lane_id, same->lane_id);
  }
  EXPECT_TRUE(std::any_of(sub.begin(), sub.end(), [](const auto& v) { return v.id == "slow_ahead"; }));
}

TEST(KpiRecorder, TheRedLightDetectorFiresOnACrossingAtRedOnly) {
  sumo::KpiRecorder k("unit");
  k.addVehicle("a");
  const auto lines = [](char state) { return std::vector<sumo::StopLineState>{{100.0, "J1", state}, {400.0, "J2", 'G'}}; };
  // Standing / creeping before the line at red: nothing.
  EXPECT_EQ(k.frontMoved("a", 1.0, 98.0, 99.9, lines('r')), 0);
  // Over it at green and at amber: nothing.
  EXPECT_EQ(k.frontMoved("a", 2.0, 99.9, 100.4, lines('G')), 0);
  EXPECT_EQ(k.frontMoved("a", 2.0, 99.9, 100.4, lines('y')), 0);
  EXPECT_NE(k.json().find("\"red_light_violations\": 0"), std::string::npos);
  // The synthetic crossing at red (the front from 99.9 to 100.2 m, the line at 100 m): one, logged with its time.
  EXPECT_EQ(k.frontMoved("a", 3.5, 99.9, 100.2, lines('r')), 1);
  EXPECT_EQ(k.frontMoved("a", 3.6, 100.2, 101.0, lines('r')), 0);  // already over: not counted twice
  EXPECT_EQ(k.frontMoved("a", 9.0, 399.0, 401.0, {{400.0, "J2", 'u'}}), 1);  // red-amber is red
  const std::string j = k.json();
  EXPECT_NE(j.find("\"red_light_violations\": 2"), std::string::npos) << j;
  EXPECT_NE(j.find("\"red_light_log\": [\"3.5 s at J1\", \"9 s at J2\"]"), std::string::npos) << j;
}

// Scripted events on a SUMO vehicle (maps/curvy_road's slow_ahead, 8 m/s).
TEST(SumoSession, ScriptedSpeedChangesBrakeAtTheirRateAndHold) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  sumo::SumoSession s(params(sc));
  for (int i = 0; i < 20; ++i) s.step();
  const double v0 = s.vehicleSpeed("slow_ahead");
  ASSERT_GT(v0, 5.0);
  // A stop at 6 m/s^2: harder than its vType's decel (4.0), which SUMO would otherwise cap at.
  s.changeSpeed("slow_ahead", 0.0, 6.0);
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) {
    s.step();
    v.push_back(s.vehicleSpeed("slow_ahead"));
  }
  // Linear: the first steps lose 0.6 m/s each, and it stands from (v0 / 6) s on.
  EXPECT_NEAR(v0 - v[0], 0.6, 0.05);
  EXPECT_NEAR(v[0] - v[1], 0.6, 0.05);
  const int stop_step = static_cast<int>(std::ceil(v0 / 6.0 / 0.1));
  EXPECT_LT(v[stop_step + 1], 0.05);
  for (std::size_t i = stop_step + 2; i < v.size(); ++i) EXPECT_LT(v[i], 1e-6) << "step " << i;  // and stays
  for (std::size_t i = 1; i < v.size(); ++i) EXPECT_LE(v[i], v[i - 1] + 1e-9) << "step " << i;  // never speeds up
  // Speed up to 5 m/s at 1 m/s^2 (below its accel, 1.5), then hold.
  s.changeSpeed("slow_ahead", 5.0, 1.0);
  v.clear();
  for (int i = 0; i < 100; ++i) {
    s.step();
    v.push_back(s.vehicleSpeed("slow_ahead"));
  }
  EXPECT_NEAR(v[20], 2.1, 0.15);
  EXPECT_NEAR(v[70], 5.0, 0.05);
  EXPECT_NEAR(v[99], 5.0, 0.05);
  // Resume: its own driver again (up to its 9 m/s).
  s.resumeVehicle("slow_ahead");
  for (int i = 0; i < 30; ++i) s.step();
  const double v1 = s.vehicleSpeed("slow_ahead");
  EXPECT_GT(v1, 6.0);
  // A hard brake to a speed (lam_abort's L2): 7 m/s^2 down to 3 m/s, monotone, no step of
  // car-following acceleration between the ramp and the hold (SUMO hands the car back after slowDown).
  s.changeSpeed("slow_ahead", 3.0, 7.0);
  v.assign(1, v1);
  for (int i = 0; i < 40; ++i) {
    s.step();
    v.push_back(s.vehicleSpeed("slow_ahead"));
  }
  EXPECT_NEAR(v[0] - v[1], 0.7, 0.05);
  for (std::size_t i = 1; i < v.size(); ++i) EXPECT_LE(v[i], v[i - 1] + 1e-9) << "step " << i;
  EXPECT_NEAR(v.back(), 3.0, 1e-6);
  // Lane changes: a lane the edge does not have and unknown vehicles are errors.
  EXPECT_THROW(s.changeLane("slow_ahead", 5, 3.0), std::runtime_error);
  EXPECT_NO_THROW(s.changeLane("slow_ahead", 1, 3.0));
  EXPECT_THROW(s.changeSpeed("ghost", 0.0, 3.0), std::runtime_error);
  EXPECT_THROW(s.changeSpeed("slow_ahead", 0.0, -1.0), std::invalid_argument);
  EXPECT_THROW(s.resumeVehicle("ghost"), std::runtime_error);
}

TEST(KpiRecorder, DmmTransitionsDestinationAndEvents) {
  sumo::KpiRecorder k("unit");
  k.addVehicle("a");
  k.addVehicle("b");
  k.setEventCount(3);
  // No DMM and no arrival point: an empty dmm object, null destination.
  std::string j = k.json();
  EXPECT_NE(j.find("\"b\": {"), std::string::npos) << j;
  EXPECT_NE(j.find("\"destination_error\": null, \"destination_reached\": null, \"dmm\": {}"), std::string::npos) << j;
  EXPECT_NE(j.find("\"events\": [], \"events_not_fired\": [0, 1, 2]"), std::string::npos) << j;
  using C = sumo::DmmCycle;
  // LANE_KEEP -> LEFT (T12) ... aborted (back to LANE_KEEP with abort), again, completed; a LAM accepted twice, then refused.
  k.dmmCycle("a", C{0.0, 10.0, 0, 0, 0, 0, false, 1});
  k.dmmCycle("a", C{1.0, 20.0, 3, 0, 12, 1, false, 2});
  k.dmmCycle("a", C{1.1, 21.0, 3, 3, 0, 0, false, 2});
  k.dmmCycle("a", C{2.0, 30.0, 0, 3, 15, 2, true, 5});
  k.dmmCycle("a", C{3.0, 40.0, 3, 0, 12, 1, false, 2});
  k.dmmCycle("a", C{4.0, 50.0, 0, 3, 15, 1, false, 4});
  k.dmmCycle("a", C{5.0, 60.0, 0, 0, 0, 0, false, 3});
  k.dmmCycle("a", C{5.1, 61.0, 0, 0, 0, 0, false, 3});
  k.destination("a", -1.5, true);
  k.event(1, 2.5, "L2", "stop");
  j = k.json();
  EXPECT_NE(j.find("\"destination_error\": -1.5, \"destination_reached\": true"), std::string::npos) << j;
  EXPECT_NE(j.find("{\"t\": 1, \"s\": 20, \"from\": \"LANE_KEEP\", \"to\": \"LEFT_LANE_CHANGE\", \"transition\": 12, "
                   "\"condition\": 1}"),
            std::string::npos)
      << j;
  EXPECT_NE(j.find("\"transition\": 15, \"condition\": 2, \"abort\": true}"), std::string::npos) << j;
  EXPECT_NE(j.find("\"lane_changes_completed\": 1, \"lane_change_aborts\": 1, \"lam_refused\": 1, \"lam_accepted\": 2"),
            std::string::npos)
      << j;
  EXPECT_NE(j.find("\"events\": [{\"index\": 1, \"t\": 2.5, \"vehicle\": \"L2\", \"action\": \"stop\"}], "
                   "\"events_not_fired\": [0, 2]"),
            std::string::npos)
      << j;
  // An error text with quotes stays valid JSON.
  k.fail("event 1: vehicle \"L2\" missing");
  EXPECT_NE(k.json().find("\"error\": \"event 1: vehicle \\\"L2\\\" missing\""), std::string::npos) << k.json();
}

// ----------------------------------------------------------------- many AVs

TEST(KpiRecorder, TheFleetSumsAndAveragesPerAv) {
  sumo::KpiRecorder k("unit");
  k.addVehicle("av2");  // the run's order, not the ids' (sumo-gui colours follow it)
  k.addVehicle("av1");
  k.addVehicle("av3");
  k.addVehicle("av1");  // once only
  // av1: samples from t = 0 to 10 s, stops once, arrives at 40 s: travel 40 s.
  k.sample("av1", {0.0, 10.0, 13.89, 0.0, 0.0, 0.0, -1.0, 0.0});
  k.sample("av1", {10.0, 0.0, 13.89, 0.0, 0.0, 0.0, -1.0, 0.0});
  k.arrived("av1", 40.0);
  // av2: from t = 2 s, arrives at 32 s: travel 30 s; one collision, one red light.
  k.sample("av2", {2.0, 10.0, 13.89, 0.0, 0.0, 0.0, -1.0, 0.0});
  k.arrived("av2", 32.0);
  k.collision("av2", 20.0, "car7");
  k.frontMoved("av2", 21.0, 10.0, 11.0, {{10.5, "J1", 'r'}});
  // av3: samples from 0 to 50 s, never arrives: per_av travel 50 s (driven so far).
  k.sample("av3", {0.0, 10.0, 13.89, 0.0, 0.0, 0.0, -1.0, 0.0});
  k.sample("av3", {50.0, 10.0, 13.89, 0.0, 0.0, 0.0, -1.0, 0.0});
  const std::string j = k.json();
  // mean (40 + 30 + 50) / 3 = 40 s, max 50 s; 2 of 3 arrived; stops 1 (av1's).
  EXPECT_NE(j.find("\"fleet\": {\"avs\": 3, \"ids\": [\"av2\", \"av1\", \"av3\"], \"arrived\": 2, \"collisions\": 1, \"red_light_violations\": 1, "
                   "\"stops\": 1, \"mean_travel_time_s\": 40, \"max_travel_time_s\": 50}"),
            std::string::npos)
      << j;
  // The top level stays the worst case: not every AV arrived.
  EXPECT_NE(j.find("\"arrived\": false"), std::string::npos) << j;
  EXPECT_NE(j.find("\"av3\": {"), std::string::npos) << j;
  sumo::KpiRecorder none("empty");
  EXPECT_NE(none.json().find("\"fleet\": {\"avs\": 0, \"ids\": [], \"arrived\": 0, \"collisions\": 0, \"red_light_violations\": 0, "
                             "\"stops\": 0, \"mean_travel_time_s\": null, \"max_travel_time_s\": null}"),
            std::string::npos)
      << none.json();
}

#include "coopdrive/sumo/fleet.hpp"

TEST(Fleet, AvIdsAreParsedAndSelectedInScenarioOrder) {
  EXPECT_TRUE(sumo::parseAvIds("").empty());
  EXPECT_TRUE(sumo::parseAvIds("  ").empty());
  EXPECT_EQ(sumo::parseAvIds("av1"), (std::vector<std::string>{"av1"}));
  EXPECT_EQ(sumo::parseAvIds(" av3, av1 "), (std::vector<std::string>{"av3", "av1"}));
  EXPECT_THROW(sumo::parseAvIds("av1,,av2"), std::invalid_argument);
  EXPECT_THROW(sumo::parseAvIds("av1,"), std::invalid_argument);
  EXPECT_THROW(sumo::parseAvIds("av1,av1"), std::invalid_argument);
  const std::vector<std::string> scenario = {"av1", "av2", "av3"};
  EXPECT_EQ(sumo::selectAvs(scenario, {}), (std::vector<std::size_t>{0, 1, 2}));            // empty = all
  EXPECT_EQ(sumo::selectAvs(scenario, {"av3", "av1"}), (std::vector<std::size_t>{0, 2}));   // the scenario's order
  EXPECT_EQ(sumo::selectAvs(scenario, {"av2"}), (std::vector<std::size_t>{1}));
  try {
    sumo::selectAvs(scenario, {"av1", "av9"});
    FAIL() << "av9 is not in the scenario";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'av9'"), std::string::npos) << e.what();
  }
}

TEST(Fleet, EveryAvOfTenHasItsOwnColourNoneYellow) {
  for (std::size_t i = 0; i < 10; ++i) {
    const sumo::Rgba c = sumo::avColor(i);
    EXPECT_FALSE(c.r > 200 && c.g > 200 && c.b < 60) << i;  // SUMO's default vehicle colour is yellow
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(c, sumo::avColor(j)) << i << " vs " << j;
  }
  EXPECT_EQ(sumo::avColor(10), sumo::avColor(0));  // the palette repeats
}

TEST(Fleet, RealTimePacingWaitsOnlyWhenTheSimulationWouldRunAhead) {
  const sumo::RealTimePacer on(true), off(false);
  // Step to 2.0 s simulated, 1.75 s of wall time gone: wait 0.25 s.
  EXPECT_NEAR(on.waitBefore(2.0, 1.75), 0.25, 1e-12);
  // The stack is slower than real time (3 s wall for 2 s simulated): no wait.
  EXPECT_EQ(on.waitBefore(2.0, 3.0), 0.0);
  EXPECT_EQ(off.waitBefore(2.0, 0.0), 0.0);
  EXPECT_TRUE(on.enabled());
  EXPECT_FALSE(off.enabled());
}

// Two AVs in one SUMO (maps/curvy_road, headless): each in its own colour, the
// GUI calls fail clearly without a GUI, one leaves when it has arrived.
TEST(SumoSession, TwoAvsKeepTheirColoursAndTrackingNeedsTheGui) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  sumo::SumoSession s(params(sc));
  sumo::EgoSpec a{"av1", sc.avs[0].route, 0, 5.0, 10.0, 4.6, 1.8, 2.3, {}};
  sumo::EgoSpec b{"av2", sc.avs[0].route, 0, 30.0, 10.0, 4.6, 1.8, 2.3, {}};
  a.color = sumo::avColor(0);
  b.color = sumo::avColor(1);
  s.addEgo(a);
  s.addEgo(b);
  s.step();
  ASSERT_TRUE(s.hasVehicle("av1"));
  ASSERT_TRUE(s.hasVehicle("av2"));
  EXPECT_EQ(s.vehicleColor("av1"), sumo::avColor(0));
  EXPECT_EQ(s.vehicleColor("av2"), sumo::avColor(1));
  EXPECT_THROW(s.vehicleColor("ghost"), std::runtime_error);
  EXPECT_THROW(s.trackInGui("av1", 0.0), std::invalid_argument);
  EXPECT_THROW(s.trackInGui("av1", 800.0), std::runtime_error);  // headless sumo has no view
  // An arrived AV leaves the network (its surroundings subscription with it: SUMO
  // would quit on it); the other stays and is still moved.
  s.subscribeSurroundings("av1", 150.0);
  s.subscribeSurroundings("av2", 150.0);
  s.step();
  s.removeEgo("av2");
  s.step();
  s.step();
  EXPECT_FALSE(s.surroundings("av1").empty());
  EXPECT_FALSE(s.hasVehicle("av2"));
  EXPECT_TRUE(s.hasVehicle("av1"));
  EXPECT_THROW(s.moveEgo("av2", 0, 0, 0, 0), std::invalid_argument);
  EXPECT_THROW(s.removeEgo("av2"), std::invalid_argument);
}

// A scripted blinker (scenario.yaml events: signal) shows in the AV's surroundings
// for its duration and is gone after it (SUMO keeps a TraCI signal one step only).
TEST(SumoSession, ATurnSignalShowsForItsDurationOnly) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  sumo::SumoSession s(params(sc));
  s.addEgo({"av1", sc.avs[0].route, 0, 5.0, 10.0, 4.6, 1.8, 2.3, sumo::avColor(0)});
  s.step();
  s.subscribeSurroundings("av1", 150.0);
  s.step();
  auto signalOf = [&](const std::string& id) {
    for (const auto& v : s.surroundings("av1"))
      if (v.id == id) return v.turn_signal;
    return -1;
  };
  ASSERT_EQ(signalOf("slow_ahead"), 0);  // alone in its lane on a straight: no blinker of its own
  EXPECT_THROW(s.setTurnSignal("slow_ahead", true, 0.0), std::invalid_argument);
  EXPECT_THROW(s.setTurnSignal("ghost", true, 1.0), std::runtime_error);
  s.setTurnSignal("slow_ahead", true, 1.0);  // left, 1 s = 10 steps
  for (int i = 0; i < 5; ++i) s.step();
  EXPECT_EQ(signalOf("slow_ahead"), 1);  // left, and still there after several steps
  s.setTurnSignal("slow_ahead", false, 0.5);  // a new one replaces it: right
  s.step();
  EXPECT_EQ(signalOf("slow_ahead"), 2);
  for (int i = 0; i < 10; ++i) s.step();
  EXPECT_EQ(signalOf("slow_ahead"), 0);  // 1 s later: over
}

// ----------------------------------------------------------------- the verdict (issue 11)
TEST(KpiRecorder, SafeOnlyWithoutViolationsAndEachBrokenPromiseIsNamed) {
  sumo::KpiRecorder k("unit");
  k.addVehicle("a");
  k.addVehicle("b");
  sumo::Promises p;
  p.asked_duration = 60.0;
  p.headway_floor = 0.5;
  p.expect = {{"a", {"lam_accepted", "lane_change"}}, {"b", {"arrive"}}};
  k.setPromises(p);
  // a at 10 m/s, 8 m behind its leader: 0.8 s, above the floor.
  k.sample("a", {0.0, 10.0, 13.89, 0.0, 0.0, 0.0, 8.0, 10.0});
  k.sample("b", {0.0, 10.0, 13.89, 0.0, 0.0, 0.0, -1.0, 0.0});
  using C = sumo::DmmCycle;
  k.dmmCycle("a", C{0.0, 10.0, 0, 0, 0, 0, false, 1});
  k.dmmCycle("a", C{1.0, 20.0, 3, 0, 12, 1, false, 2});  // LAM accepted, change begins
  k.dmmCycle("a", C{4.0, 50.0, 0, 3, 15, 1, false, 4});  // ... completed
  k.arrived("b", 30.0);
  k.setSimulated(60.0);  // the whole duration
  EXPECT_TRUE(k.violations().empty()) << k.json();
  EXPECT_NE(k.json().find("\"safe\": true, \"violations\": []"), std::string::npos) << k.json();
  // A headway under the floor, a collision, a red light: each named with its AV.
  k.sample("a", {0.1, 10.0, 13.89, 0.0, 0.0, 0.0, 4.0, 10.0});  // 0.4 s
  k.collision("a", 0.1, "car7");
  k.setSimulated(30.0);  // ended early, a not arrived
  std::vector<std::string> v = k.violations();
  ASSERT_EQ(v.size(), 3u) << k.json();
  EXPECT_EQ(v[0].rfind("a: collision (1)", 0), 0u) << v[0];
  EXPECT_EQ(v[1], "a: following headway 0.40 s below its floor 0.50 s");
  EXPECT_EQ(v[2].rfind("run shorter than asked: 30.00 of 60.00 s", 0), 0u) << v[2];  // a did not arrive
  EXPECT_NE(k.json().find("\"safe\": false"), std::string::npos);
  // An expected manoeuvre that did not come.
  sumo::KpiRecorder r("unit");
  r.addVehicle("a");
  p.expect = {{"a", {"lam_refused", "platoon", "arrive"}}};
  r.setPromises(p);
  r.sample("a", {0.0, 10.0, 13.89, 0.0, 0.0, 0.0, -1.0, 0.0});
  r.dmmCycle("a", C{0.0, 10.0, 0, 0, 0, 0, false, 1});
  r.dmmCycle("a", C{1.0, 20.0, 3, 0, 12, 1, false, 2});  // accepted, not refused
  r.setSimulated(60.0);
  v = r.violations();
  ASSERT_EQ(v.size(), 3u) << r.json();
  EXPECT_EQ(v[0], "a: expected lam_refused: the LAM was accepted");
  EXPECT_EQ(v[1], "a: expected platoon: never in a platoon");
  EXPECT_EQ(v[2], "a: expected arrive: it did not arrive");
}

// A car that cuts in close (a new leader) gives the AV headway_grace to open
// the gap: its first seconds count in min_time_headway_s, not in the following
// headway the floor is checked against (found on bologna_acosta seeds 5 and 20:
// a faster car changing into av1's lane 2.3 m ahead, pulling away).
TEST(KpiRecorder, ACutInIsGivenTheGraceBeforeTheFloorCounts) {
  sumo::KpiRecorder k("unit");
  k.addVehicle("a");
  sumo::Promises p;
  p.asked_duration = 10.0;
  p.headway_floor = 0.5;
  p.headway_grace = 3.0;
  k.setPromises(p);
  sumo::KpiSample s{0.0, 10.0, 13.89, 0.0, 0.0, 0.0, 20.0, 10.0};
  s.front_id = "lead";
  for (int i = 0; i < 40; ++i, s.t += 0.1) k.sample("a", s);  // 2 s headway for 4 s
  s.front_id = "cutter";  // 3 m ahead, faster: the gap opens 0.5 m per 0.1 s
  s.front_gap = 3.0;
  s.front_speed = 15.0;
  for (int i = 0; i < 25; ++i, s.t += 0.1, s.front_gap += 0.5) k.sample("a", s);  // 0.3 s .. 1.5 s
  k.setSimulated(10.0);
  EXPECT_TRUE(k.violations().empty()) << k.json();
  EXPECT_NE(k.json().find("\"min_time_headway_s\": 0.3"), std::string::npos) << k.json();
  // The same car still that close after the grace: a violation.
  s.front_gap = 3.0;
  for (int i = 0; i < 40; ++i, s.t += 0.1) k.sample("a", s);
  const auto v = k.violations();
  ASSERT_EQ(v.size(), 1u) << k.json();
  EXPECT_EQ(v[0], "a: following headway 0.30 s below its floor 0.50 s");
}
