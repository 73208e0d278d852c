#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>
#include <vector>
#include <limits>

#include "coopdrive/tactical/speed_decision.hpp"
#include "../test_support.hpp"

using namespace coopdrive;
using namespace coopdrive::tactical;

namespace {
SpeedParams params() { return loadSpeedParams(std::string(COOPDRIVE_CONFIG_DIR) + "/tactical.yaml"); }
}  // namespace

TEST(SpeedDecider, OnAStraightFreeRoadTheLimitWins) {
  const SpeedDecider dec(params());
  const SpeedDecision d = dec.decide(*test::road("straight"), 100.0, 12.0, 4.6, {});
  EXPECT_STREQ(toString(d.source), "speed_limit");
  EXPECT_DOUBLE_EQ(d.desired_speed, 13.89);
  EXPECT_TRUE(d.front_id.empty());
}

TEST(SpeedDecider, InACurveTheLateralComfortSpeedWins) {
  const SpeedDecider dec(params());
  // In the R = 50 m arc: v = sqrt(a_lat R) = sqrt(2 * 50) = 10 m/s.
  const SpeedDecision d = dec.decide(*test::road("curve_r50"), 100.0, 10.0, 4.6, {});
  EXPECT_STREQ(toString(d.source), "lateral_comfort");
  EXPECT_NEAR(d.desired_speed, 10.0, 0.15);
  // 40 m before the arc: sqrt(10^2 + 2 * 1.0 * 40) = 13.4 m/s.
  const SpeedDecision e = dec.decide(*test::road("curve_r50"), 20.0, 10.0, 4.6, {});
  EXPECT_NEAR(e.comfort_speed, std::sqrt(100.0 + 80.0), 0.3);
}

TEST(SpeedDecider, BehindASlowerVehicleTheHeadwaySpeedWins) {
  const SpeedParams p = params();
  const SpeedDecider dec(p);
  // Ego at s = 100 (4.6 m long) at 10 m/s; a car at s = 130 (4.4 m long) at 8 m/s in the
  // lane: gap = (130 - 2.2) - (100 + 2.3) = 25.5 m, desired gap = 4 + 1.8 * 10 = 22 m,
  // v = 8 + 0.3 * (25.5 - 22) = 9.05 m/s.
  const std::vector<RouteObject> objs = {{"slow", 130.0, 0.2, 8.0, 4.4}, {"left", 110.0, 3.5, 5.0, 4.4},
                                         {"behind", 80.0, 0.0, 20.0, 4.4}};
  const SpeedDecision d = dec.decide(*test::road("straight"), 100.0, 10.0, 4.6, objs);
  EXPECT_STREQ(toString(d.source), "headway");
  EXPECT_EQ(d.front_id, "slow");
  EXPECT_NEAR(d.front_gap, 25.5, 1e-9);
  EXPECT_NEAR(d.desired_speed, 8.0 + p.headway_gain * (25.5 - 22.0), 1e-9);
}

// In a platoon the headway candidate keeps the platoon's target (1.5 s CLOSE,
// 3.0 s GAP) to the predecessor only; a car that merged in front keeps the
// usual 1.8 s; the platoon speed is one more candidate under the minimum.
TEST(SpeedDecider, ThePlatoonHeadwayAppliesToThePredecessorOnly) {
  const SpeedParams p = params();
  const SpeedDecider dec(p);
  // gap 25.5 m as above; 1.5 s: desired max(4, 15) = 15 m -> 8 + 0.3 * 10.5 = 11.15 m/s.
  const std::vector<RouteObject> objs = {{"av1", 130.0, 0.2, 8.0, 4.4}};
  CooperativeSpeeds c;
  c.platoon_predecessor = "av1";
  c.platoon_headway = 1.5;
  const SpeedDecision close = dec.decide(*test::road("straight"), 100.0, 10.0, 4.6, objs, 0.0, nullptr, c);
  EXPECT_NEAR(close.headway_speed, 8.0 + p.headway_gain * (25.5 - 15.0), 1e-9);
  EXPECT_STREQ(toString(close.source), "headway");
  c.platoon_headway = 3.0;  // GAP: desired 30 m -> 8 - 0.3 * 4.5 = 6.65 m/s
  EXPECT_NEAR(dec.decide(*test::road("straight"), 100.0, 10.0, 4.6, objs, 0.0, nullptr, c).headway_speed,
              8.0 + p.headway_gain * (25.5 - 30.0), 1e-9);
  // Near standstill the standstill gap binds: at 1 m/s desired max(4, 1.5) = 4 m.
  EXPECT_NEAR(dec.decide(*test::road("straight"), 100.0, 1.0, 4.6, objs, 0.0, nullptr, c).headway_speed,
              8.0 + p.headway_gain * (25.5 - 4.0), 1e-9);
  c.platoon_predecessor = "someone_else";  // the front car is not the predecessor: 1.8 s
  EXPECT_NEAR(dec.decide(*test::road("straight"), 100.0, 10.0, 4.6, objs, 0.0, nullptr, c).headway_speed,
              8.0 + p.headway_gain * (25.5 - 22.0), 1e-9);
  c.platoon_predecessor = "av1";
  c.platoon_headway = std::numeric_limits<double>::quiet_NaN();  // garbage: the usual headway
  EXPECT_NEAR(dec.decide(*test::road("straight"), 100.0, 10.0, 4.6, objs, 0.0, nullptr, c).headway_speed,
              8.0 + p.headway_gain * (25.5 - 22.0), 1e-9);
  c.platoon_headway = 1.5;
  c.platoon = 9.0;  // the platoon speed below the headway speed wins
  const SpeedDecision pl = dec.decide(*test::road("straight"), 100.0, 10.0, 4.6, objs, 0.0, nullptr, c);
  EXPECT_STREQ(toString(pl.source), "platoon");
  EXPECT_DOUBLE_EQ(pl.desired_speed, 9.0);
}

// Lateral comfort, the stop profile and the braking jerk are the vehicle.yaml beside tactical.yaml
// (the planner reads the same): a folder whose vehicle.yaml says otherwise is read as it says.
TEST(SpeedDecider, TheSharedLimitsAreTheVehicleFilesBesideIt) {
  const std::string dir = ::testing::TempDir() + "speed_limits/";
  std::filesystem::create_directories(dir);
  std::ifstream t(std::string(COOPDRIVE_CONFIG_DIR) + "/tactical.yaml");
  std::ofstream(dir + "tactical.yaml") << t.rdbuf();
  std::ifstream v(std::string(COOPDRIVE_CONFIG_DIR) + "/vehicle.yaml");
  std::string text((std::istreambuf_iterator<char>(v)), std::istreambuf_iterator<char>());
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"lateral_accel: 2.0", "lateral_accel: 1.5"}, {"stop_decel: 2.0", "stop_decel: 1.25"}, {"jerk: 2.5", "jerk: 1.75"}}) {
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
  }
  std::ofstream(dir + "vehicle.yaml") << text;
  const SpeedParams p = loadSpeedParams(dir + "tactical.yaml");
  EXPECT_DOUBLE_EQ(p.max_lateral_accel, 1.5);
  EXPECT_DOUBLE_EQ(p.stop_decel, 1.25);
  EXPECT_DOUBLE_EQ(p.stop_jerk, 1.75);
  EXPECT_NE(params().max_lateral_accel, 1.5);
  // In curve_r50's arc the comfort speed is then sqrt(1.5 x 50) = 8.66 m/s (2.0: 10 m/s).
  const SpeedDecision d = SpeedDecider(p).decide(*test::road("curve_r50"), 100.0, 10.0, 4.6, {});
  EXPECT_STREQ(toString(d.source), "lateral_comfort");
  EXPECT_NEAR(d.desired_speed, std::sqrt(1.5 * 50.0), 0.15);
  std::filesystem::remove(dir + "vehicle.yaml");
  try {
    loadSpeedParams(dir + "tactical.yaml");
    ADD_FAILURE() << "a tactical.yaml without vehicle.yaml was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "vehicle.yaml"), std::string::npos) << e.what();
  }
}

TEST(SpeedDecider, ValidateNamesTheField) {
  SpeedParams p = params();
  p.time_headway = 0.0;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("time_headway"), std::string::npos);
  }
}

TEST(SpeedDecider, AglosaZoneSpeedAndRedLightStopPoint) {
  const SpeedParams p = params();
  const SpeedDecider dec(p);
  const auto road = test::road("straight");
  // Stop line at s = 300; ego at s = 180 (120 m before it) at 13 m/s, front 2.2 m ahead of the CoG.
  StopLineInput stop;
  stop.s = 300.0;
  stop.advice = true;
  stop.zones = {{{0, 50}, 0.0}, {{50, 100}, 8.0}, {{100, 150}, 9.5}};
  // Green now (no stop point): the zone [100, 150) speed wins.
  SpeedDecision d = dec.decide(*road, 180.0, 13.0, 4.6, {}, 2.2, &stop);
  EXPECT_STREQ(toString(d.source), "aglosa");
  EXPECT_DOUBLE_EQ(d.desired_speed, 9.5);
  EXPECT_LT(d.stop_s, 0.0);
  // Red, green in 20 s: arrival at 13 m/s in 120 / 13 = 9.2 s is too early -> stop point at
  // 300 - 2.2 - 1.5 = 296.3, profile sqrt(2 * 2 * 116.3) = 21.6 m/s (the zone speed still wins).
  stop.signal_known = stop.red = true;
  stop.green_start = 20.0;
  d = dec.decide(*road, 180.0, 13.0, 4.6, {}, 2.2, &stop);
  EXPECT_NEAR(d.stop_s, 296.3, 1e-9);
  EXPECT_NEAR(d.stop_speed, std::sqrt(4.0 * 116.3), 1e-9);
  EXPECT_STREQ(toString(d.source), "aglosa");
  // Inside the zone the ego keeps to the plan: 120 m in 20 + 1 s = 5.71 m/s (< 9.5).
  EXPECT_NEAR(d.aglosa_speed, 120.0 / (20.0 + p.glosa_arrival_margin), 1e-9);
  EXPECT_TRUE(std::isinf(d.stop_until));  // no latest end known: it binds throughout
  // The red's latest end known (20 s): the stop point binds the plan until
  // then, and its profile asks no slower than arriving there at that time.
  // (+ red_end_margin: the light seen lags the advice).
  stop.red_until = 20.0;
  d = dec.decide(*road, 180.0, 13.0, 4.6, {}, 2.2, &stop);
  EXPECT_NEAR(d.stop_until, 20.0 + p.red_end_margin, 1e-9);
  EXPECT_NEAR(d.stop_s, 296.3, 1e-9);
  stop.red_until = 2.0;  // 6.3 m before it, 2.5 s to go: 2.52 m/s
  d = dec.decide(*road, 290.0, 3.0, 4.6, {}, 2.2, &stop);
  EXPECT_NEAR(d.stop_speed, std::max(std::sqrt(4.0 * 6.3), 6.3 / (2.0 + p.red_end_margin)), 1e-9);
  // The latest end just behind (the light still seen red a step later): timed
  // by the margin; further behind it binds throughout.
  stop.red_until = -0.1;
  EXPECT_NEAR(dec.decide(*road, 290.0, 3.0, 4.6, {}, 2.2, &stop).stop_until, p.red_end_margin - 0.1, 1e-9);
  stop.red_until = -p.red_end_margin;
  EXPECT_TRUE(std::isinf(dec.decide(*road, 290.0, 3.0, 4.6, {}, 2.2, &stop).stop_until));
  // A nearer stop point (the safe distance behind a car ahead) binds throughout.
  const RouteObject slow{"lead", 294.0, 0.0, 0.0, 4.6};
  d = dec.decide(*road, 285.0, 8.0, 4.6, {slow}, 2.2, &stop);
  EXPECT_TRUE(d.follow_stop);
  EXPECT_TRUE(std::isinf(d.stop_until));
  stop.red_until = std::numeric_limits<double>::infinity();
  // The light still seen red while the advice already says green (green_start
  // +inf): the zone speed as advised, not an arrival plan toward "never"; the
  // red is still respected with a stop point.
  stop.green_start = std::numeric_limits<double>::infinity();
  d = dec.decide(*road, 180.0, 13.0, 4.6, {}, 2.2, &stop);
  EXPECT_DOUBLE_EQ(d.aglosa_speed, 9.5);
  EXPECT_NEAR(d.stop_s, 296.3, 1e-9);
  // Green starts in 5 s, arrival in 9.2 s: the advice never lifts the stop
  // point of an observed red (it held until D3.3 #8: the car crossed at red).
  stop.green_start = 5.0;
  EXPECT_NEAR(dec.decide(*road, 180.0, 13.0, 4.6, {}, 2.2, &stop).stop_s, 296.3, 1e-9);
  // Without advice a red lasts: stop point, and 20 m before it the profile wins: sqrt(2 * 2 * 16.3).
  stop.advice = false;
  d = dec.decide(*road, 280.0, 8.0, 4.6, {}, 2.2, &stop);
  EXPECT_STREQ(toString(d.source), "stop_point");
  EXPECT_NEAR(d.desired_speed, std::sqrt(4.0 * 16.3), 1e-9);
  // Amber 10 m before the line at 13 m/s needs 13^2 / (2 * 6.3) = 13.4 m/s^2 > 4: go.
  stop.amber = true;
  EXPECT_LT(dec.decide(*road, 290.0, 13.0, 4.6, {}, 2.2, &stop).stop_s, 0.0);
  // Amber 11.8 m before the line (front) at 8.6 m/s: 8.6^2 / (2 * 4) = 9.2 m at
  // once, but 9.2 + 8.6 * 1.6 / 2 = 16.1 m with the braking built up at
  // stop_jerk: go. 20 m before it: stop.
  EXPECT_EQ(p.stop_jerk, 2.5);
  EXPECT_LT(dec.decide(*road, 300.0 - 2.2 - 11.8, 8.6, 4.6, {}, 2.2, &stop).stop_s, 0.0);
  EXPECT_GE(dec.decide(*road, 300.0 - 2.2 - 20.0, 8.6, 4.6, {}, 2.2, &stop).stop_s, 0.0);
  // Red 10 m before at 13 m/s: stop point anyway (no red is passed).
  stop.amber = false;
  EXPECT_GE(dec.decide(*road, 290.0, 13.0, 4.6, {}, 2.2, &stop).stop_s, 0.0);
}

namespace {
// The stop line of the tests below: s = 300 on the straight road, the front
// 2.2 m ahead of the CoG, stop point 300 - 2.2 - 1.5 = 296.3.
StopLineInput redLine() {
  StopLineInput stop;
  stop.s = 300.0;
  stop.signal_known = stop.red = true;
  return stop;
}
}  // namespace

TEST(SpeedDecider, CreepingAtARedLineWithAdviceOfAnImminentGreenStaysBehindIt) {
  // Issue #8 on a real network: standing ~1 m before the line (front at 299),
  // an advice expecting green within seconds gave an AGLOSA candidate of
  // 0.4-0.7 m/s; the stop point alternated with it and the car crept over.
  const SpeedDecider dec(params());
  const auto road = test::road("straight");
  StopLineInput stop = redLine();
  stop.advice = true;
  stop.green_start = 1.5;
  stop.zones = {{{0, 50}, 0.6}};
  for (const double v : {0.0, 0.3, 0.7}) {
    const SpeedDecision d = dec.decide(*road, 296.8, v, 4.6, {}, 2.2, &stop);
    EXPECT_NEAR(d.stop_s, 296.8, 1e-9) << "v = " << v;  // max(296.3, ego_s): hold where it is
    EXPECT_STREQ(toString(d.source), "stop_point") << "v = " << v;
    EXPECT_DOUBLE_EQ(d.desired_speed, 0.0) << "v = " << v;
  }
  // Amber after the red at standstill: stopping needs nothing, the stop holds.
  stop.amber = true;
  EXPECT_GE(dec.decide(*road, 296.8, 0.0, 4.6, {}, 2.2, &stop).stop_s, 0.0);
  // Only an observed green lifts it.
  stop.red = stop.amber = false;
  const SpeedDecision g = dec.decide(*road, 296.8, 0.0, 4.6, {}, 2.2, &stop);
  EXPECT_LT(g.stop_s, 0.0);
  EXPECT_GT(g.desired_speed, 0.0);
}

TEST(SpeedDecider, AdviceClaimingTheRedIsOverDoesNotLiftTheStopPoint) {
  // A tester sent "red, likely_end_time <= now" and the car crossed at 13.9 m/s.
  const SpeedDecider dec(params());
  const auto road = test::road("straight");
  StopLineInput stop = redLine();
  stop.advice = true;
  for (const double g : {-3.0, 0.0, 0.2}) {
    stop.green_start = g;
    const SpeedDecision d = dec.decide(*road, 250.0, 13.9, 4.6, {}, 2.2, &stop);
    EXPECT_NEAR(d.stop_s, 296.3, 1e-9) << "green_start = " << g;
    EXPECT_NEAR(d.stop_speed, std::sqrt(4.0 * 46.3), 1e-9);
    EXPECT_STREQ(toString(d.source), "stop_point");
  }
}

TEST(SpeedDecider, OnlyAFrontThatCrossedAtGreenOrAmberClearsTheJunction) {
  const SpeedDecider dec(params());
  const auto road = test::road("straight");
  StopLineInput stop = redLine();
  // Front 0.5 m over the line (CoG at 298.3), the light red.
  stop.front_crossed_on_green = false;  // it crept over at red: stop where it is
  SpeedDecision d = dec.decide(*road, 298.3, 0.4, 4.6, {}, 2.2, &stop);
  EXPECT_NEAR(d.stop_s, 298.3, 1e-9);
  EXPECT_DOUBLE_EQ(d.desired_speed, 0.0);
  stop.front_crossed_on_green = true;   // it entered at green and the light turned: clear the junction
  d = dec.decide(*road, 298.3, 8.0, 4.6, {}, 2.2, &stop);
  EXPECT_LT(d.stop_s, 0.0);
  EXPECT_GT(d.desired_speed, 8.0);
}

TEST(CrossingMemory, RemembersTheLightAtTheMomentTheFrontReachedTheLine) {
  CrossingMemory m;
  EXPECT_FALSE(m.update("J1|a_0", 300.0, 290.0, false));  // before the line
  EXPECT_TRUE(m.update("J1|a_0", 300.0, 300.5, false));   // crosses at green
  EXPECT_TRUE(m.update("J1|a_0", 300.0, 302.0, true));    // the light turns red behind it: still clears
  // A new line: crossed at red stays "at red" even when green comes later.
  EXPECT_FALSE(m.update("J2|b_0", 500.0, 499.0, true));
  EXPECT_FALSE(m.update("J2|b_0", 500.0, 500.2, true));
  EXPECT_FALSE(m.update("J2|b_0", 500.0, 500.3, false));
  // At amber the crossing is legal.
  EXPECT_TRUE(m.update("J3|c_0", 700.0, 700.1, false));
}

TEST(SpeedDecider, TheDmmsStopPointBindsBehindAStaticObstacleAndAtTheDestination) {
  const SpeedParams p = params();
  const SpeedDecider dec(p);
  // A car standing 30 m ahead (gap 30 - 2.2 - 2.3 = 25.5 m); the DMM stops the
  // front 6 m behind it: front at 100 + 2.3 + 19.5 = 121.8, CoG stop point 119.5.
  const std::vector<RouteObject> car{{"broken", 130.0, 0.0, 0.0, 4.4}};
  ManoeuvreStop ms;
  ms.kind = ManoeuvreStop::Kind::kObstacle;
  ms.front_s = 100.0 + 2.3 + 19.5;
  SpeedDecision d = dec.decide(*test::road("straight"), 100.0, 5.0, 4.6, car, 2.3, nullptr, {}, ms);
  EXPECT_NEAR(d.stop_s, 119.5, 1e-9);  // the planner's hard bound
  EXPECT_NEAR(d.manoeuvre_speed, std::sqrt(2.0 * p.stop_decel * 19.5), 1e-9);
  EXPECT_LE(d.desired_speed, d.manoeuvre_speed);  // the headway candidate may be lower still
  // Where it is the lowest candidate it is the source.
  d = dec.decide(*test::road("straight"), 110.0, 5.0, 4.6, {}, 2.3, nullptr, {}, ms);
  EXPECT_STREQ(toString(d.source), "obstacle_stop");
  EXPECT_NEAR(d.desired_speed, std::sqrt(2.0 * p.stop_decel * 9.5), 1e-9);
  // Without it the headway candidate alone would keep a (small) positive speed
  // at the standstill gap: the creeping the stop point removes.
  const SpeedDecision free = dec.decide(*test::road("straight"), 100.0, 5.0, 4.6, car, 2.3);
  EXPECT_LT(free.stop_s, 0.0);
  // At the stop point: 0, and never a point behind the ego.
  d = dec.decide(*test::road("straight"), 121.0, 0.0, 4.6, car, 2.3, nullptr, {}, ms);
  EXPECT_DOUBLE_EQ(d.desired_speed, 0.0);
  EXPECT_DOUBLE_EQ(d.stop_s, 121.0);
  // The destination, and a red light nearer: the nearer stop point binds.
  ms.kind = ManoeuvreStop::Kind::kDestination;
  ms.front_s = 300.0;
  StopLineInput red;
  red.s = 200.0;
  red.signal_known = red.red = true;
  d = dec.decide(*test::road("straight"), 100.0, 10.0, 4.6, {}, 2.3, &red, {}, ms);
  EXPECT_NEAR(d.stop_s, 200.0 - 2.3 - p.stop_margin, 1e-9);
  d = dec.decide(*test::road("straight"), 280.0, 10.0, 4.6, {}, 2.3, nullptr, {}, ms);
  EXPECT_STREQ(toString(d.source), "destination");
  EXPECT_NEAR(d.stop_s, 300.0 - 2.3, 1e-9);
  EXPECT_NEAR(d.desired_speed, std::sqrt(2.0 * p.stop_decel * (300.0 - 2.3 - 280.0)), 1e-9);
}

// The safe distance (regression sweep, fleet_three seeds 5/11/17): a car that
// cuts in close while braking makes the point behind where it would stand,
// braking at leader_decel, a hard stop point; ordinary following does not.
TEST(SpeedDecider, ACloseCutInMakesTheSafeDistanceAHardStopPoint) {
  const SpeedParams p = params();
  const SpeedDecider dec(p);
  const double fo = 2.3;  // CoG to front bumper
  // Following at 1.8 s (as in the headway test): no stop point.
  SpeedDecision d = dec.decide(*test::road("straight"), 100.0, 10.0, 4.6, {{"slow", 130.0, 0.0, 8.0, 4.4}}, fo);
  EXPECT_LT(d.stop_s, 0.0);
  EXPECT_FALSE(d.follow_stop);
  // Ordinary following at 14 m/s, 1.8 s + 4 m behind a car at the same speed: none either.
  const double s_lead = 100.0 + 2.3 + 4.0 + 1.8 * 14.0 + 2.2;
  d = dec.decide(*test::road("straight"), 100.0, 14.0, 4.6, {{"lead", s_lead, 0.0, 14.0, 4.4}}, fo);
  EXPECT_FALSE(d.follow_stop);
  // A car cuts in 3.5 m ahead at 9 m/s while the ego drives 11.6 m/s: were it to brake
  // at 4 m/s^2 it would stand at 105.8 + 81 / 8 = 115.925; the ego's CoG must stop
  // standstill_gap + fo before that.
  d = dec.decide(*test::road("straight"), 100.0, 11.6, 4.6, {{"cutter", 108.0, 0.0, 9.0, 4.4}}, fo);
  ASSERT_TRUE(d.follow_stop);
  EXPECT_NEAR(d.stop_s, 105.8 + 81.0 / (2.0 * p.leader_decel) - p.standstill_gap - fo, 1e-9);
  // Standing 3 m behind a standing car: held where it is.
  d = dec.decide(*test::road("straight"), 100.0, 0.0, 4.6, {{"queue", 100.0 + 2.3 + 3.0 + 2.2, 0.0, 0.0, 4.4}}, fo);
  ASSERT_TRUE(d.follow_stop);
  EXPECT_DOUBLE_EQ(d.stop_s, 100.0);
  // The same car driving off: no stop point once the ego could stand behind it at 3 m/s^2.
  d = dec.decide(*test::road("straight"), 100.0, 0.0, 4.6, {{"queue", 100.0 + 2.3 + 3.0 + 2.2, 0.0, 6.0, 4.4}}, fo);
  EXPECT_FALSE(d.follow_stop);
}
