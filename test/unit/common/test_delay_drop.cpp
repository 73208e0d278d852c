// The input fault stage (include/coopdrive/common/delay_drop.hpp): delay and
// drop window in simulation time; in lockstep the consumer gets something for
// every message (the first one held at the start, the last one frozen in the
// drop window).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "coopdrive/common/delay_drop.hpp"

using coopdrive::common::DelayDropStage;

TEST(DelayDrop, ZeroDelayPassesEachMessageAtOnce) {
  DelayDropStage<int> s(0.0, -1.0, 0.0);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(s.push(0.1 * k, k), k);
  EXPECT_EQ(s.passed(), 10u);
  EXPECT_EQ(s.held(), 0u);
}

TEST(DelayDrop, DelayHandsOutTheMessageThatOldAndHoldsTheFirstUntilThen) {
  DelayDropStage<int> s(0.3, -1.0, 0.0);
  // Messages every 0.1 s carrying their index: at t = 0.1 k the consumer gets k - 3, before that the first.
  for (int k = 0; k < 20; ++k) EXPECT_EQ(s.push(0.1 * k, k), k < 3 ? 0 : k - 3) << k;
  EXPECT_EQ(s.held(), 3u);
  EXPECT_EQ(s.passed(), 17u);
}

TEST(DelayDrop, TheDropWindowFreezesTheLastContent) {
  DelayDropStage<int> s(0.0, 1.0, 0.5);
  for (int k = 0; k < 30; ++k) {
    const bool in_window = k >= 10 && k < 15;  // [1.0, 1.5): still the content of 0.9 s
    EXPECT_EQ(s.push(0.1 * k, k), in_window ? 9 : k) << k;
  }
  EXPECT_EQ(s.passed(), 25u);
  EXPECT_EQ(s.held(), 5u);
}

TEST(DelayDrop, DelayAndDropTogether) {
  DelayDropStage<int> s(0.2, 0.5, 0.3);
  std::vector<int> got;
  for (int k = 0; k < 12; ++k) got.push_back(s.push(0.1 * k, k));
  // 0..1: the first held; 2..4: k - 2; 5..7 (the window): frozen at 2; then k - 2 again
  EXPECT_EQ(got, (std::vector<int>{0, 0, 0, 1, 2, 2, 2, 2, 6, 7, 8, 9}));
}

TEST(DelayDrop, BadParametersAreNamed) {
  EXPECT_THROW(DelayDropStage<int>(-0.1, -1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(DelayDropStage<int>(0.0, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(DelayDropStage<int>(NAN, -1.0, 0.0), std::invalid_argument);
}

TEST(DelayDrop, StampsGoingBackRestart) {
  DelayDropStage<int> s(0.2, -1.0, 0.0);
  for (int k = 0; k < 5; ++k) s.push(10.0 + 0.1 * k, k);
  EXPECT_EQ(s.push(0.0, 100), 100);  // a new simulation: nothing 0.2 s old yet, its first held
  EXPECT_EQ(s.push(0.1, 101), 100);
  EXPECT_EQ(s.push(0.2, 102), 100);
  EXPECT_EQ(s.push(0.3, 103), 101);
}
