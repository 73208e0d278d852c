#include <gtest/gtest.h>

#include "coopdrive/infra/spat.hpp"

using namespace coopdrive;
using namespace coopdrive::infra;

namespace {
// Link 0 green in phase 0 (actuated 10..50 s, nominal 30), amber 3 s, red in
// phase 2 (actuated 8..40 s, nominal 20), amber 3 s for the other approach.
std::vector<PhaseBounds> actuated() {
  return {{30.0, 10.0, 50.0, "Gr"}, {3.0, 3.0, 3.0, "yr"}, {20.0, 8.0, 40.0, "rG"}, {3.0, 3.0, 3.0, "ry"}};
}
// Runs `p` through phase durations d[0], d[1], ... from t = 0 (the phase index cycles).
double runThrough(SignalPredictor& p, const std::vector<double>& d, double step = 0.1) {
  double t = 0.0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    const int phase = static_cast<int>(k % 4);
    for (double e = 0.0; e < d[k] - 1e-9; e += step, t += step) p.observe(t, phase, t + d[k] - e);
  }
  return t;
}
}  // namespace

TEST(SignalPredictor, FixedTimeIsExactWithFullConfidence) {
  SignalPredictor p({{30.0, 30.0, 30.0, "Gr"}, {3.0, 3.0, 3.0, "yr"}, {27.0, 27.0, 27.0, "rG"}}, true, 2.0);
  p.observe(100.0, 2, 110.0);  // red for link 0, 10 s left
  const LinkTiming t = p.linkTiming(0);
  EXPECT_EQ(t.phase, v2x::SignalPhase::kRed);
  EXPECT_DOUBLE_EQ(t.min_end, 110.0);
  EXPECT_DOUBLE_EQ(t.likely_end, 110.0);
  EXPECT_DOUBLE_EQ(t.max_end, 110.0);
  EXPECT_DOUBLE_EQ(t.confidence, 1.0);
  // Link 1 is green in phase 2: it ends with it; link 0's green (phase 0) ends before the amber.
  EXPECT_EQ(p.linkTiming(1).phase, v2x::SignalPhase::kGreen);
  EXPECT_DOUBLE_EQ(p.linkTiming(1).max_end, 110.0);
  // The robust timing of a fixed program is the program itself.
  const SignalTiming r = p.robustTiming(0);
  EXPECT_DOUBLE_EQ(r.next_switch, 110.0);
  EXPECT_DOUBLE_EQ(r.phases[0].duration, 30.0);
}

TEST(SignalPredictor, ActuatedWindowFromMinAndMaxDurBeforeAnyHistory) {
  SignalPredictor p(actuated(), false, 2.0);
  // t = 0: phase 2 seen first (its start unknown), then it starts anew at t = 50 after a cycle.
  runThrough(p, {20.0, 3.0, 25.0, 3.0});  // phases 0, 1, 2, 3 from t = 0 (phase 0's start is the run's start)
  p.observe(51.0, 0, 51.0 + 30.0);        // phase 0 (link 0 green) starts at t = 51
  p.observe(56.0, 0, 56.0 + 25.0);        // 5 s into it
  const LinkTiming g = p.linkTiming(0);
  EXPECT_EQ(g.phase, v2x::SignalPhase::kGreen);
  EXPECT_DOUBLE_EQ(g.min_end, 56.0 + 5.0);   // minDur 10 - 5 elapsed
  EXPECT_DOUBLE_EQ(g.max_end, 56.0 + 45.0);  // maxDur 50 - 5
  EXPECT_LE(g.min_end, g.likely_end);
  EXPECT_LE(g.likely_end, g.max_end);
  // Link 0's red: the amber (3 s), then phase 2 [8, 40], then the amber of phase 3.
  p.observe(101.0, 2, 121.0);  // phase 2 starts at 101 (phase 0 lasted 50 s; the amber is skipped in this feed)
  const LinkTiming r = p.linkTiming(0);
  EXPECT_EQ(r.phase, v2x::SignalPhase::kRed);
  EXPECT_DOUBLE_EQ(r.min_end, 101.0 + 8.0 + 3.0);
  EXPECT_DOUBLE_EQ(r.max_end, 101.0 + 40.0 + 3.0);
}

TEST(SignalPredictor, LearnsThePhasesDurationsAndGainsConfidence) {
  SignalPredictor p(actuated(), false, 2.0);
  // Six cycles in which phase 2 (red for link 0) always lasts 14 s, phase 0 35 s.
  std::vector<double> d;
  for (int c = 0; c < 6; ++c) d.insert(d.end(), {35.0, 3.0, 14.0, 3.0});
  const double t = runThrough(p, d);
  p.observe(t, 0, t + 30.0);  // phase 0 again
  EXPECT_EQ(p.history(2).size(), 6u);
  EXPECT_NEAR(p.history(2).front(), 14.0, 0.11);
  // Now in phase 2 at its start: likely its median of 14 s, confidence 6/8.
  const double t2 = t + 35.0 + 3.0;
  p.observe(t + 35.0, 1, t2);
  p.observe(t2, 2, t2 + 20.0);
  const LinkTiming r = p.linkTiming(0);
  EXPECT_NEAR(r.likely_end, t2 + 14.0 + 3.0, 0.11);
  EXPECT_NEAR(r.confidence, 6.0 / 8.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.min_end, t2 + 8.0 + 3.0);
  EXPECT_DOUBLE_EQ(r.max_end, t2 + 40.0 + 3.0);
  // Scattered durations lower the confidence.
  SignalPredictor q(actuated(), false, 2.0);
  std::vector<double> e;
  const double red[] = {9.0, 30.0, 15.0, 38.0, 12.0, 25.0};
  for (double x : red) e.insert(e.end(), {35.0, 3.0, x, 3.0});
  const double tq = runThrough(q, e);
  q.observe(tq, 0, tq + 30.0);
  q.observe(tq + 1.0, 1, tq + 4.0);
  q.observe(tq + 4.0, 2, tq + 24.0);
  EXPECT_LT(q.linkTiming(0).confidence, 0.3);
}

TEST(SignalPredictor, RobustTimingLetsTheCarOnSoonerWithinTheSpread) {
  SignalPredictor p(actuated(), false, 2.0);
  p.observe(0.0, 2, 20.0);
  p.observe(0.1, 2, 20.0);  // no history: confidence 0 -> reds at their minimum, greens at their maximum
  const SignalTiming r = p.robustTiming(0);
  // Phase 2 (red for link 0) seen first, its start unknown: at least minDur 8 s from now.
  EXPECT_NEAR(r.next_switch, 0.1 + 8.0, 1e-9);
  EXPECT_NEAR(r.phases[0].duration, 50.0, 1e-9);  // link 0's green up to maxDur
  EXPECT_NEAR(r.phases[1].duration, 3.0, 1e-9);   // fixed amber
  EXPECT_NEAR(r.phases[2].duration, 8.0, 1e-9);
  const auto g = nextGreen(r, 0, 200.0);
  ASSERT_TRUE(g);
  EXPECT_NEAR(g->first, 0.1 + 8.0 + 3.0, 1e-9);  // after phase 3 (the other approach's amber)
  EXPECT_NEAR(g->second, g->first + 50.0, 1e-9);
  // With a learnt, consistent history the plan is the likely duration.
  SignalPredictor q(actuated(), false, 2.0);
  std::vector<double> d;
  for (int c = 0; c < 20; ++c) d.insert(d.end(), {35.0, 3.0, 14.0, 3.0});
  const double t = runThrough(q, d);
  q.observe(t, 0, t + 30.0);
  const SignalTiming s = q.robustTiming(0);
  // c = 20/22: 35 + (2/22) (50 - 35) and 14 - (2/22) (14 - 8)
  EXPECT_NEAR(s.phases[0].duration, 35.0 + 2.0 / 22.0 * 15.0, 0.11);
  EXPECT_NEAR(s.phases[2].duration, 14.0 - 2.0 / 22.0 * 6.0, 0.11);
}

TEST(SignalPredictor, PlannedGreenStartSpansTheWindowByConfidence) {
  EXPECT_DOUBLE_EQ(plannedGreenStart(10.0, 10.0, 10.0, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(plannedGreenStart(10.0, 15.0, 35.0, 1.0), 15.0);
  EXPECT_DOUBLE_EQ(plannedGreenStart(10.0, 15.0, 35.0, 0.0), 10.0);
  EXPECT_DOUBLE_EQ(plannedGreenStart(10.0, 14.0, 35.0, 0.75), 13.0);
}

TEST(SignalPredictor, RejectsBadInput) {
  EXPECT_THROW(SignalPredictor({}, false, 2.0), std::invalid_argument);
  EXPECT_THROW(SignalPredictor({{10.0, 20.0, 5.0, "G"}}, false, 2.0), std::invalid_argument);
  SignalPredictor p(actuated(), false, 2.0);
  EXPECT_THROW(p.linkTiming(0), std::invalid_argument);  // nothing observed
  EXPECT_THROW(p.observe(0.0, 7, 1.0), std::invalid_argument);
  p.observe(0.0, 0, 1.0);
  EXPECT_THROW(p.linkTiming(5), std::invalid_argument);
}
