#include <gtest/gtest.h>

#include <cmath>

#include "coopdrive/eval/kpi.hpp"

using namespace coopdrive;

TEST(KpiRecorder, CountsStopsHeadwayAndWorstCase) {
  eval::KpiRecorder k("unit");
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
  EXPECT_NE(j2.find("\"fallback_cycles\": 1, \"hold_cycles\": 1, \"safety_braking_cycles\": 0"), std::string::npos) << j2;
  k.safetyBraking("a");  // counted on its own: the cycle is also a solve or a fallback
  EXPECT_NE(k.json().find("\"safety_braking_cycles\": 1"), std::string::npos);
  EXPECT_NE(j.find("\"rms_lateral_deviation_m\": 0.3"), std::string::npos) << j;
  EXPECT_NE(j.find("\"ok\": true"), std::string::npos);
  k.fail("sumo died");
  EXPECT_NE(k.json().find("\"ok\": false, \"error\": \"sumo died\""), std::string::npos);
  EXPECT_THROW(k.sample("c", {}), std::invalid_argument);
}

TEST(KpiRecorder, ALaneChangeIsReportedAndLeftOutOfTheDeviation) {
  eval::KpiRecorder k("unit");
  k.addVehicle("a");
  eval::KpiSample keep{0.0, 10.0, 13.89, 0.0, 0.0, 0.2, -1.0, 0.0};
  k.sample("a", keep);
  eval::KpiSample between = keep;
  between.t = 0.1;
  between.lateral_deviation = -3.0;  // the reference is the target lane already
  between.changing_lane = true;
  k.sample("a", between);
  EXPECT_EQ(k.json().find("lane_change"), std::string::npos);  // none reported: no key
  eval::LaneChangeKpi lc;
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

TEST(KpiRecorder, TheRedLightDetectorFiresOnACrossingAtRedOnly) {
  eval::KpiRecorder k("unit");
  k.addVehicle("a");
  const auto lines = [](char state) { return std::vector<eval::StopLineState>{{100.0, "J1", state}, {400.0, "J2", 'G'}}; };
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

TEST(KpiRecorder, DmmTransitionsDestinationAndEvents) {
  eval::KpiRecorder k("unit");
  k.addVehicle("a");
  k.addVehicle("b");
  k.setEventCount(3);
  // No DMM and no arrival point: an empty dmm object, null destination.
  std::string j = k.json();
  EXPECT_NE(j.find("\"b\": {"), std::string::npos) << j;
  EXPECT_NE(j.find("\"destination_error\": null, \"destination_reached\": null, \"dmm\": {}"), std::string::npos) << j;
  EXPECT_NE(j.find("\"events\": [], \"events_not_fired\": [0, 1, 2]"), std::string::npos) << j;
  using C = eval::DmmCycle;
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
  eval::KpiRecorder k("unit");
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
  eval::KpiRecorder none("empty");
  EXPECT_NE(none.json().find("\"fleet\": {\"avs\": 0, \"ids\": [], \"arrived\": 0, \"collisions\": 0, \"red_light_violations\": 0, "
                             "\"stops\": 0, \"mean_travel_time_s\": null, \"max_travel_time_s\": null}"),
            std::string::npos)
      << none.json();
}


// ----------------------------------------------------------------- the verdict (issue 11)
TEST(KpiRecorder, SafeOnlyWithoutViolationsAndEachBrokenPromiseIsNamed) {
  eval::KpiRecorder k("unit");
  k.addVehicle("a");
  k.addVehicle("b");
  eval::Promises p;
  p.asked_duration = 60.0;
  p.headway_floor = 0.5;
  p.expect = {{"a", {"lam_accepted", "lane_change"}}, {"b", {"arrive"}}};
  k.setPromises(p);
  // a at 10 m/s, 8 m behind its leader: 0.8 s, above the floor.
  k.sample("a", {0.0, 10.0, 13.89, 0.0, 0.0, 0.0, 8.0, 10.0});
  k.sample("b", {0.0, 10.0, 13.89, 0.0, 0.0, 0.0, -1.0, 0.0});
  using C = eval::DmmCycle;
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
  eval::KpiRecorder r("unit");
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
  eval::KpiRecorder k("unit");
  k.addVehicle("a");
  eval::Promises p;
  p.asked_duration = 10.0;
  p.headway_floor = 0.5;
  p.headway_grace = 3.0;
  k.setPromises(p);
  eval::KpiSample s{0.0, 10.0, 13.89, 0.0, 0.0, 0.0, 20.0, 10.0};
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

// The comfort jerk leaves out the samples within safety_braking_window of a
// safety-braking cycle (the jerk bound is released there); max_abs_jerk keeps them.
TEST(KpiRecorder, ComfortJerkLeavesOutSafetyBraking) {
  eval::KpiRecorder k("unit");
  k.addVehicle("a");
  eval::Promises p;
  p.safety_braking_window = 0.5;
  k.setPromises(p);
  eval::KpiSample s{0.0, 10.0, 13.89, 0.0, 0.0, 0.0, -1.0, 0.0};
  // 1 m/s^3 for 1 s (10 samples of jerk 1, t 0.1 .. 1.0), then a safety-braking
  // cycle and a step 1.0 -> 0.2 m/s^2 in 0.1 s (8 m/s^3), then 1 s of 1 m/s^3 again.
  for (int i = 0; i <= 10; ++i) {
    s.t = 0.1 * i;
    s.long_accel = 0.1 * i;
    k.sample("a", s);
  }
  k.safetyBraking("a");
  s.t = 1.1;
  s.long_accel = 0.2;
  k.sample("a", s);
  for (int i = 1; i <= 10; ++i) {
    s.t = 1.1 + 0.1 * i;
    s.long_accel = 0.2 + 0.1 * i;
    k.sample("a", s);
  }
  const std::string j = k.json();
  EXPECT_NE(j.find("\"max_abs_jerk\": 8"), std::string::npos) << j;
  // 10 before, 6 after: the braking step and the 4 samples within 0.5 s of it (t <= 1.5) are left out.
  EXPECT_NE(j.find("\"comfort_jerk\": {\"p99\": 1, \"max\": 1, \"samples\": 16}"), std::string::npos) << j;
}
