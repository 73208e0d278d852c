#include <gtest/gtest.h>

#include <cmath>

#include "coopdrive/tactical/lane_change.hpp"
#include "coopdrive/tactical/speed_decision.hpp"
#include "../test_support.hpp"

using namespace coopdrive;
using namespace coopdrive::tactical;

namespace {
const std::string kConfig = std::string(COOPDRIVE_CONFIG_DIR) + "/tactical.yaml";
LaneChangeParams params() { return loadLaneChangeParams(kConfig); }

// Fig. 11: ego on the right lane at s = 100, 13 m/s; three cars on the left
// lane at 12 m/s: L1 40 m ahead, L2 18 m behind L1 (a 13.6 m gap: too short),
// L3 62 m behind L2.
std::vector<LaneObject> fig11(double shift = 0.0) {
  return {{"L1", 140.0 + shift, 12.0, 4.4}, {"L2", 122.0 + shift, 12.0, 4.4}, {"L3", 60.0 + shift, 12.0, 4.4}};
}

LaneChanger::Input input(double t, double s, const std::vector<LaneObject>& objs, double d_target = -3.2) {
  LaneChanger::Input in;
  in.t = t;
  in.speed = 13.0;
  in.ego_length = 4.6;
  in.s_origin = in.s_target = s;
  in.d_target = d_target;
  in.d_origin = d_target + 3.2;
  in.target_objects = objs;
  return in;
}
}  // namespace

TEST(GapAnalysis, GapsFrontToBackWithCostTheSecondBetweenL2AndL3Wins) {
  const LaneChangeParams p = params();
  const std::vector<Gap> g = analyseGaps(p, 100.0, 13.0, 4.6, fig11());
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g[0].preceding, "");
  EXPECT_EQ(g[0].following, "L1");
  EXPECT_EQ(g[1].preceding, "L1");
  EXPECT_EQ(g[1].following, "L2");
  EXPECT_FALSE(g[1].feasible);  // 13.6 m cannot hold 4.6 m + 2 x 2 m + 1.2 s at 12-13 m/s
  EXPECT_TRUE(std::isinf(g[1].cost));
  EXPECT_EQ(g[2].preceding, "L2");
  EXPECT_EQ(g[2].following, "L3");
  // The fitting window: behind L2 by s0 + T v_ego, ahead of L3 by s0 + T v_L3.
  EXPECT_NEAR(g[2].s_max, 122.0 - 2.2 - p.standstill_gap - p.start_headway_front * 13.0 - 2.3, 1e-9);
  EXPECT_NEAR(g[2].s_min, 60.0 + 2.2 + p.standstill_gap + p.start_headway_rear * 12.0 + 2.3, 1e-9);
  EXPECT_NEAR(g[2].fit_s, g[2].s_max - p.fit_margin, 1e-9);  // the ego (100) is just ahead of it
  const double slack = (g[2].s_max - g[2].s_min) / 13.0;
  EXPECT_NEAR(g[2].cost, p.w_distance * (100.0 - g[2].fit_s) + p.w_speed * 1.0 + p.w_headway / slack, 1e-9);
  EXPECT_EQ(g[3].preceding, "L3");
  EXPECT_EQ(g[3].following, "");
  // Overtaking L1 or falling behind L3 means moving ~60 m: dearer.
  EXPECT_GT(g[0].cost, g[2].cost);
  EXPECT_GT(g[3].cost, g[2].cost);
  // No vehicle: one open gap that fits where the ego is.
  const std::vector<Gap> free = analyseGaps(p, 100.0, 13.0, 4.6, {});
  ASSERT_EQ(free.size(), 1u);
  EXPECT_TRUE(free[0].feasible);
  EXPECT_DOUBLE_EQ(free[0].fit_s, 100.0);
}

TEST(GapAnalysis, VehiclesOutOfRangeOrNotFiniteAreIgnored) {
  const LaneChangeParams p = params();
  const std::vector<Gap> g = analyseGaps(p, 100.0, 13.0, 4.6,
                                         {{"far", 100.0 + p.range_ahead + 1.0, 12.0, 4.4},
                                          {"nan", std::nan(""), 12.0, 4.4},
                                          {"near", 130.0, 12.0, 4.4}});
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].following, "near");
}

TEST(LaneChanger, TheChoiceIsConsistentNoFlipFlop) {
  const LaneChangeParams p = params();
  LaneChanger lc(p);
  lc.request(0.0);
  // A at 170 and B at 100 on the target lane: windows A-B [120.9, 147.9] and
  // behind B (<= 77.9). At s = 80 the gap behind B is cheaper, at s = 118 A-B
  // is (by far more than switch_margin); the ego fits in neither.
  const std::vector<LaneObject> objs = {{"A", 170.0, 12.0, 4.4}, {"B", 100.0, 12.0, 4.4}};
  LaneChangeOutput o = lc.update(input(0.0, 80.0, objs));
  ASSERT_EQ(o.state, LaneChangeState::kMerging);
  EXPECT_EQ(o.gap.preceding, "B");
  const auto cost_at = [&](double s, int i) { return analyseGaps(p, s, 13.0, 4.6, objs)[i].cost; };
  ASSERT_LT(cost_at(118.0, 1), (1.0 - p.switch_margin) * cost_at(118.0, 2));
  // Views alternating faster than switch_time: the choice stays.
  double t = 0.0;
  for (int k = 1; k <= 4 * static_cast<int>(p.switch_time / 0.1); ++k) {
    t += 0.1;
    o = lc.update(input(t, (k % 2) ? 118.0 : 80.0, objs));
    ASSERT_EQ(o.state, LaneChangeState::kMerging);
    EXPECT_EQ(o.gap.preceding, "B") << "flipped at t=" << t;
  }
  // A sustained better gap wins after switch_time, not before.
  const double t0 = t + 0.1;
  for (t = t0; t < t0 + p.switch_time + 0.25; t += 0.1) {
    o = lc.update(input(t, 118.0, objs));
    ASSERT_EQ(o.state, LaneChangeState::kMerging);
    if (t - t0 < p.switch_time - 1e-9) {
      EXPECT_EQ(o.gap.preceding, "B") << "t - t0 = " << t - t0;
    }
  }
  EXPECT_EQ(o.gap.preceding, "A");
  EXPECT_EQ(o.gap.following, "B");
}

TEST(LaneChanger, MergesIntoTheSecondGapAndCompletes) {
  const LaneChangeParams p = params();
  LaneChanger lc(p);
  EXPECT_EQ(lc.state(), LaneChangeState::kIdle);
  lc.request(0.0);
  // Ego slightly ahead of the L2-L3 window: merging, speed adapted to L3's.
  LaneChangeOutput o = lc.update(input(0.0, 100.0, fig11()));
  EXPECT_EQ(o.state, LaneChangeState::kMerging);
  EXPECT_EQ(o.gap_index, 2);
  EXPECT_EQ(o.gap.following, "L3");
  EXPECT_FALSE(o.follow_target);
  EXPECT_LT(o.merge_speed, 12.0);  // L3's speed, less for the metres to fall back
  EXPECT_NEAR(o.merge_speed, 12.0 + p.merge_gain * (o.gap.fit_s - 100.0), 1e-9);
  // Inside the window, but the DMM has not said go: still merging (the
  // changer never starts a change itself) ...
  o = lc.update(input(0.1, 90.0, fig11()));
  EXPECT_EQ(o.state, LaneChangeState::kMerging);
  // ... on its go the change starts from where the ego is.
  auto go = input(0.1, 90.0, fig11());
  go.go = true;
  o = lc.update(go);
  EXPECT_EQ(o.state, LaneChangeState::kChanging);
  EXPECT_TRUE(o.follow_target);
  EXPECT_TRUE(o.transition);
  EXPECT_DOUBLE_EQ(o.transition_s, 90.0);
  EXPECT_DOUBLE_EQ(o.transition_offset, -3.2);
  EXPECT_DOUBLE_EQ(o.transition_length, 13.0 * p.duration);
  // The speed along it keeps the peak lateral acceleration to transition_lat_accel.
  const double kappa = 5.7735 * 3.2 / (o.transition_length * o.transition_length);
  EXPECT_NEAR(o.transition_speed, std::sqrt(p.transition_lat_accel / kappa), 1e-6);
  EXPECT_NEAR(o.transition_speed * o.transition_speed * kappa, p.transition_lat_accel, 1e-6);
  EXPECT_NEAR(o.merge_speed, 12.0, 1e-9);  // keeps L3's speed: its headway stays
  // Half-way and then on the lane centre after the transition: done.
  o = lc.update(input(0.2, 110.0, fig11(10.0), -1.0));
  EXPECT_EQ(o.state, LaneChangeState::kChanging);
  o = lc.update(input(4.2, 90.0 + 13.0 * p.duration + 1.0, fig11(50.0), 0.1));
  EXPECT_EQ(o.state, LaneChangeState::kDone);
  EXPECT_TRUE(o.follow_target);
  EXPECT_FALSE(o.transition);
  // Done stays done until reset; a request then is a new one.
  lc.request(5.0);
  EXPECT_EQ(lc.update(input(5.0, 200.0, {})).state, LaneChangeState::kDone);
  lc.reset();
  EXPECT_EQ(lc.state(), LaneChangeState::kIdle);
}

LaneChanger::Input withGo(LaneChanger::Input in) {
  in.go = true;
  return in;
}
LaneChanger::Input withAbort(LaneChanger::Input in) {
  in.abort = true;
  return in;
}

TEST(LaneChanger, AbortsCleanlyOnTheDmmsAbortBeforeCrossing) {
  const LaneChangeParams p = params();
  LaneChanger lc(p);
  lc.request(0.0);
  ASSERT_EQ(lc.update(withGo(input(0.0, 90.0, fig11()))).state, LaneChangeState::kChanging);
  // L3 accelerates into the gap while the ego is still in its own lane: a
  // closing gap alone does not abort (that is the DMM's decision) ...
  std::vector<LaneObject> closing = fig11();
  closing[2] = {"L3", 90.0 - 2.3 - 2.2 - 0.5 * 12.0, 12.0, 4.4};  // 0.5 s headway
  EXPECT_EQ(lc.update(input(0.1, 91.0, closing, -2.8)).state, LaneChangeState::kChanging);
  // ... the DMM's abort does.
  LaneChangeOutput o = lc.update(withAbort(input(0.1, 91.0, closing, -2.8)));
  EXPECT_EQ(o.state, LaneChangeState::kAborting);
  EXPECT_FALSE(o.follow_target);  // back to the origin lane ...
  EXPECT_TRUE(o.transition);      // ... along a transition from where the ego is
  EXPECT_DOUBLE_EQ(o.transition_s, 91.0);
  EXPECT_NEAR(o.transition_offset, 0.4, 1e-9);
  EXPECT_EQ(o.merge_speed, 0.0);
  // The DMM's go again while still aborting (half-way back): changing again
  // from where the ego is (no deadlock of a DMM in LLC and a changer aborting).
  {
    LaneChanger again(p);
    again.request(0.0);
    ASSERT_EQ(again.update(withGo(input(0.0, 90.0, fig11()))).state, LaneChangeState::kChanging);
    ASSERT_EQ(again.update(withAbort(input(0.1, 91.0, closing, -2.8))).state, LaneChangeState::kAborting);
    const LaneChangeOutput g = again.update(withGo(input(0.5, 95.0, fig11(), -3.0)));
    EXPECT_EQ(g.state, LaneChangeState::kChanging);
    EXPECT_DOUBLE_EQ(g.transition_s, 95.0);
    EXPECT_DOUBLE_EQ(g.transition_offset, -3.0);
  }
  // Back on the origin lane centre: merging again (choose anew).
  o = lc.update(input(5.0, 91.0 + 13.0 * p.duration + 1.0, fig11(60.0), -3.2));
  EXPECT_EQ(o.state, LaneChangeState::kMerging);
  // Past the crossing a closing gap does not abort (a half-done change back is worse).
  LaneChanger lc2(p);
  lc2.request(0.0);
  ASSERT_EQ(lc2.update(withGo(input(0.0, 90.0, fig11()))).state, LaneChangeState::kChanging);
  EXPECT_EQ(lc2.update(withAbort(input(0.1, 91.0, closing, -1.0))).state, LaneChangeState::kChanging);
}

TEST(LaneChanger, ValidateNamesTheField) {
  LaneChangeParams p = params();
  p.start_headway_rear = 0.0;
  try {
    p.validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("start_headway_rear"), std::string::npos);
  }
}

TEST(SpeedDecider, MergingAndPlatoonCandidatesJoinTheMinimum) {
  const SpeedDecider dec(loadSpeedParams(kConfig));
  const auto road = test::road("straight");
  auto coop = [](double merge, double platoon) {
    CooperativeSpeeds c;
    c.merge = merge;
    c.platoon = platoon;
    return c;
  };
  SpeedDecision d = dec.decide(*road, 100.0, 12.0, 4.6, {}, 2.2, nullptr, coop(11.0, 0.0));
  EXPECT_STREQ(toString(d.source), "merging");
  EXPECT_DOUBLE_EQ(d.desired_speed, 11.0);
  d = dec.decide(*road, 100.0, 12.0, 4.6, {}, 2.2, nullptr, coop(11.0, 10.5));
  EXPECT_STREQ(toString(d.source), "platoon");
  EXPECT_DOUBLE_EQ(d.platoon_speed, 10.5);
  d = dec.decide(*road, 100.0, 12.0, 4.6, {}, 2.2, nullptr, coop(std::nan(""), 0.0));
  EXPECT_STREQ(toString(d.source), "speed_limit");  // a NaN candidate is none
}

TEST(SpeedDecider, AdviceConflictingWithTheSafeDistanceIsRejected) {
  const SpeedDecider dec(loadSpeedParams(kConfig));
  StopLineInput stop;
  stop.s = 300.0;
  stop.signal_known = true;
  stop.advice = true;
  stop.zones = {{{0.0, 300.0}, 12.0}};
  // A car 15 m ahead at 6 m/s: the headway speed is far below the advice.
  const SpeedDecision d =
      dec.decide(*test::road("straight"), 100.0, 12.0, 4.6, {{"slow", 119.6, 0.0, 6.0, 4.4}}, 2.2, &stop);
  EXPECT_DOUBLE_EQ(d.aglosa_speed, 12.0);
  EXPECT_TRUE(d.advice_rejected);
  EXPECT_STREQ(toString(d.source), "headway");
  EXPECT_LT(d.desired_speed, 6.0);
}
