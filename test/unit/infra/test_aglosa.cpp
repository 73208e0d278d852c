#include <gtest/gtest.h>

#include "coopdrive/infra/aglosa.hpp"

using namespace coopdrive;
using namespace coopdrive::infra;

namespace {
// Link 0: green 30 s, amber 3 s, red 27 s (cycle 60 s).
SignalTiming timing(int phase, double now, double next_switch) {
  return {{{30.0, "G"}, {3.0, "y"}, {27.0, "r"}}, phase, now, next_switch};
}
}  // namespace

TEST(Aglosa, NextGreenWalksTheCycle) {
  // In red, 10 s left: green from t + 10 to t + 40.
  auto g = nextGreen(timing(2, 100.0, 110.0), 0, 120.0);
  ASSERT_TRUE(g);
  EXPECT_DOUBLE_EQ(g->first, 110.0);
  EXPECT_DOUBLE_EQ(g->second, 140.0);
  // In green, 5 s left: green now until t + 5.
  g = nextGreen(timing(0, 100.0, 105.0), 0, 120.0);
  ASSERT_TRUE(g);
  EXPECT_DOUBLE_EQ(g->first, 100.0);
  EXPECT_DOUBLE_EQ(g->second, 105.0);
  EXPECT_EQ(linkPhase(timing(1, 0, 1), 0), v2x::SignalPhase::kAmber);
  EXPECT_THROW(nextGreen(timing(0, 0, 1), 3, 10.0), std::invalid_argument);
}

TEST(Aglosa, ZoneSpeedsReachTheStopLineInTheNextGreen) {
  const AglosaParams p{{0, 50, 100, 150, 200, 250, 300}, 5.0, 120.0, 0.0};
  const double limit = 13.89;
  // Red, green in 20 s (for 30 s).
  const auto z = aglosaZones(p, timing(2, 0.0, 20.0), 0, limit);
  ASSERT_EQ(z.size(), 6u);
  // [0, 50): 50 m in 20 s = 2.5 m/s < 5 -> no advice.
  EXPECT_DOUBLE_EQ(z[0].speed, 0.0);
  // [100, 150): 150 / 20 = 7.5 m/s.
  EXPECT_DOUBLE_EQ(z[2].speed, 7.5);
  // [250, 300): 300 / 20 = 15 > limit; 300 / 13.89 = 21.6 s is inside the green: the limit.
  EXPECT_DOUBLE_EQ(z[5].speed, limit);
  // Green with 5 s left: 50 m at the limit takes 3.6 s (advice: the limit), 100 m 7.2 s
  // (misses it; the next green starts at 5 + 3 + 27 = 35 s: 100 / 35 = 2.9 < 5, no advice).
  const auto g = aglosaZones(p, timing(0, 0.0, 5.0), 0, limit);
  EXPECT_DOUBLE_EQ(g[0].speed, limit);
  EXPECT_DOUBLE_EQ(g[1].speed, 0.0);
  // [250, 300): the next green at 35 s: 300 / 35 = 8.57 m/s.
  EXPECT_NEAR(g[5].speed, 300.0 / 35.0, 1e-12);
  // The windows: [0, 5), [35, 65), [95, 125), [155, 185).
  const auto w = greenWindows(timing(0, 0.0, 5.0), 0, 120.0);
  ASSERT_GE(w.size(), 3u);
  EXPECT_DOUBLE_EQ(w[1].first, 35.0);
  EXPECT_DOUBLE_EQ(w[1].second, 65.0);
  // Always green: one window, no endless walk.
  EXPECT_EQ(greenWindows({{{10.0, "G"}}, 0, 0.0, 10.0}, 0, 60.0).size(), 1u);
}
