#include <gtest/gtest.h>

#include <cmath>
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
  EXPECT_EQ(d.source, "speed_limit");
  EXPECT_DOUBLE_EQ(d.desired_speed, 13.89);
  EXPECT_TRUE(d.front_id.empty());
}

TEST(SpeedDecider, InACurveTheLateralComfortSpeedWins) {
  const SpeedDecider dec(params());
  // In the R = 50 m arc: v = sqrt(a_lat R) = sqrt(2 * 50) = 10 m/s.
  const SpeedDecision d = dec.decide(*test::road("curve_r50"), 100.0, 10.0, 4.6, {});
  EXPECT_EQ(d.source, "lateral_comfort");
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
  EXPECT_EQ(d.source, "headway");
  EXPECT_EQ(d.front_id, "slow");
  EXPECT_NEAR(d.front_gap, 25.5, 1e-9);
  EXPECT_NEAR(d.desired_speed, 8.0 + p.headway_gain * (25.5 - 22.0), 1e-9);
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
  EXPECT_EQ(d.source, "aglosa");
  EXPECT_DOUBLE_EQ(d.desired_speed, 9.5);
  EXPECT_LT(d.stop_s, 0.0);
  // Red, green in 20 s: arrival at 13 m/s in 120 / 13 = 9.2 s is too early -> stop point at
  // 300 - 2.2 - 1.5 = 296.3, profile sqrt(2 * 2 * 116.3) = 21.6 m/s (the zone speed still wins).
  stop.signal_known = stop.red = true;
  stop.green_start = 20.0;
  d = dec.decide(*road, 180.0, 13.0, 4.6, {}, 2.2, &stop);
  EXPECT_NEAR(d.stop_s, 296.3, 1e-9);
  EXPECT_NEAR(d.stop_speed, std::sqrt(4.0 * 116.3), 1e-9);
  EXPECT_EQ(d.source, "aglosa");
  // Inside the zone the ego keeps to the plan: 120 m in 20 + 1 s = 5.71 m/s (< 9.5).
  EXPECT_NEAR(d.aglosa_speed, 120.0 / (20.0 + p.glosa_arrival_margin), 1e-9);
  // The light still seen red while the advice already says green (green_start
  // +inf): the zone speed as advised, not an arrival plan toward "never"; the
  // red is still respected with a stop point.
  stop.green_start = std::numeric_limits<double>::infinity();
  d = dec.decide(*road, 180.0, 13.0, 4.6, {}, 2.2, &stop);
  EXPECT_DOUBLE_EQ(d.aglosa_speed, 9.5);
  EXPECT_NEAR(d.stop_s, 296.3, 1e-9);
  // Green starts in 5 s, arrival in 9.2 s: no stop point.
  stop.green_start = 5.0;
  EXPECT_LT(dec.decide(*road, 180.0, 13.0, 4.6, {}, 2.2, &stop).stop_s, 0.0);
  // Without advice a red lasts: stop point, and 20 m before it the profile wins: sqrt(2 * 2 * 16.3).
  stop.advice = false;
  d = dec.decide(*road, 280.0, 8.0, 4.6, {}, 2.2, &stop);
  EXPECT_EQ(d.source, "stop_point");
  EXPECT_NEAR(d.desired_speed, std::sqrt(4.0 * 16.3), 1e-9);
  // Amber 10 m before the line at 13 m/s needs 13^2 / (2 * 6.3) = 13.4 m/s^2 > 4: go.
  stop.amber = true;
  EXPECT_LT(dec.decide(*road, 290.0, 13.0, 4.6, {}, 2.2, &stop).stop_s, 0.0);
  // Red 10 m before at 13 m/s: stop point anyway (no red is passed).
  stop.amber = false;
  EXPECT_GE(dec.decide(*road, 290.0, 13.0, 4.6, {}, 2.2, &stop).stop_s, 0.0);
}
