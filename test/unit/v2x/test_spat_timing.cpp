// The stack's SPaT as SPATEM MovementEvents (include/coopdrive/v2x/its/spat_timing.hpp):
// TimeMark across the hour's wrap, the rounding that never promises more, confidence as
// TimeIntervalConfidence, phases both ways, and the AGLOSA zones as AdvisorySpeed entries.
#include <gtest/gtest.h>

// STL
#include <cmath>
#include <random>

#include "coopdrive/v2x/its/spat_timing.hpp"
#include "coopdrive/v2x/uper.hpp"

using namespace coopdrive::v2x;
using its::Rounding;

TEST(SpatTiming, TimeMarksWrapAtTheHour) {
  const its::SpatClock clock{3599.5};  // simulation time 0 is half a second before the hour
  EXPECT_EQ(its::toTimeMark(0.0, clock, Rounding::kNearest), 35995);
  EXPECT_EQ(its::toTimeMark(0.6, clock, Rounding::kNearest), 1);  // 0.1 s into the next hour
  EXPECT_NEAR(*its::fromTimeMark(1, 0.0, clock), 0.6, 1e-9);
  EXPECT_NEAR(*its::fromTimeMark(35990, 1.0, clock), -0.5, 1e-9);  // just before: the hour before
  EXPECT_NEAR(*its::fromTimeMark(35995, 1000.0, clock), 0.0, 1e-9);     // the occurrence nearest now:
  EXPECT_NEAR(*its::fromTimeMark(35995, 2000.0, clock), 3600.0, 1e-9);  // 1000 s ago, or 1600 s ahead
  EXPECT_FALSE(its::fromTimeMark(36001, 0.0, clock).has_value());  // unknown
  EXPECT_EQ(its::toTimeMark(std::nan(""), clock, Rounding::kNearest), 36001);
  // Rounding: down for a minimum, up for a maximum.
  const its::SpatClock zero{0.0};
  EXPECT_EQ(its::toTimeMark(10.04, zero, Rounding::kDown), 100);
  EXPECT_EQ(its::toTimeMark(10.04, zero, Rounding::kUp), 101);
  EXPECT_EQ(its::toTimeMark(10.04, zero, Rounding::kNearest), 100);
  EXPECT_EQ(its::toTimeMark(10.1, zero, Rounding::kUp), 101);  // on the tenth: not one more
}

TEST(SpatTiming, RandomTimingsComeBackNeverPromisingMore) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 5000; ++i) {
    const its::SpatClock clock{3600.0 * u(rng)};
    const double now = 86400.0 * u(rng);
    its::GroupTiming g;
    g.phase = static_cast<SignalPhase>(1 + i % 3);
    g.min_end = now + 60.0 * u(rng);
    g.likely_end = g.min_end + 30.0 * u(rng);
    g.max_end = g.likely_end + 30.0 * u(rng);
    g.confidence = u(rng);
    its::Spatem m;  // through the wire as well
    its::IntersectionState is;
    its::MovementState ms;
    ms.stateTimeSpeed.items = {its::movementEvent(g, now, clock)};
    is.states.items = {ms};
    m.spat.intersections.items = {is};
    const its::Spatem back = uper::decode<its::Spatem>(uper::encode(m));
    const its::GroupTiming r = its::groupTiming(back.spat.intersections.items[0].states.items[0].stateTimeSpeed.items[0],
                                                now + 0.05, clock);  // read a little later
    ASSERT_EQ(r.phase, g.phase);
    ASSERT_LE(r.min_end, g.min_end + 1e-6) << i;  // never later than promised
    ASSERT_GE(r.min_end, g.min_end - 0.1 - 1e-6) << i;
    ASSERT_GE(r.max_end, g.max_end - 1e-6) << i;  // never earlier
    ASSERT_LE(r.max_end, g.max_end + 0.1 + 1e-6) << i;
    ASSERT_NEAR(r.likely_end, g.likely_end, 0.05 + 1e-6) << i;
    ASSERT_LE(r.confidence, g.confidence + 1e-9) << i;  // never more confident
  }
}

TEST(SpatTiming, ConfidenceAndPhases) {
  EXPECT_EQ(its::confidenceIndex(1.0), 15);
  EXPECT_EQ(its::confidenceIndex(0.9), 10);  // 88 %: the largest not above 90 %
  EXPECT_EQ(its::confidenceIndex(0.1), 0);
  EXPECT_DOUBLE_EQ(its::confidenceOf(10), 0.88);
  EXPECT_DOUBLE_EQ(its::confidenceOf(0), 0.0);  // "21 % or less"
  for (SignalPhase p : {SignalPhase::kRed, SignalPhase::kAmber, SignalPhase::kGreen, SignalPhase::kUnknown})
    EXPECT_EQ(its::signalPhase(its::phaseState(p)), p);
  EXPECT_EQ(its::signalPhase(its::PhaseState::kPermissiveAllowed), SignalPhase::kGreen);
  EXPECT_EQ(its::signalPhase(its::PhaseState::kPreMovement), SignalPhase::kRed);
  EXPECT_EQ(its::signalPhase(its::PhaseState::kDark), SignalPhase::kUnknown);
}

TEST(SpatTiming, AglosaZonesAreAdvisorySpeedsByDistance) {
  its::GroupTiming g;
  g.phase = SignalPhase::kRed;
  g.min_end = g.likely_end = g.max_end = 20.0;
  g.zones = {{0.0, 50.0, 8.3}, {50.0, 120.0, 11.1}};
  const its::MovementEvent e = its::movementEvent(g, 0.0, {});
  ASSERT_TRUE(e.speeds.has_value());
  ASSERT_EQ(e.speeds->items.size(), 2u);
  EXPECT_EQ(e.speeds->items[0].type, 1);  // greenwave
  EXPECT_EQ(e.speeds->items[0].speed.value(), 83);
  EXPECT_EQ(e.speeds->items[1].distance.value(), 120);
  EXPECT_EQ(its::groupTiming(e, 0.0, {}).zones, g.zones);
  // A gap between zones is an entry without a speed; it comes back as a gap.
  g.zones = {{0.0, 30.0, 6.0}, {60.0, 120.0, 9.0}};
  const its::MovementEvent gap = its::movementEvent(g, 0.0, {});
  ASSERT_EQ(gap.speeds->items.size(), 3u);
  EXPECT_EQ(gap.speeds->items[1].type, 0);
  EXPECT_FALSE(gap.speeds->items[1].speed.has_value());
  EXPECT_EQ(its::groupTiming(gap, 0.0, {}).zones, g.zones);
  // Overlapping zones and min > max are refused.
  g.zones = {{0.0, 60.0, 6.0}, {50.0, 120.0, 9.0}};
  EXPECT_THROW(its::movementEvent(g, 0.0, {}), std::invalid_argument);
  g.zones.clear();
  g.min_end = 30.0;
  EXPECT_THROW(its::movementEvent(g, 0.0, {}), std::invalid_argument);
}
