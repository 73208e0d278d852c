// The input fault stage (include/coopdrive/common/delay_drop.hpp): delay and
// drop window in simulation time.
#include <gtest/gtest.h>

#include <stdexcept>

#include "coopdrive/common/delay_drop.hpp"

using coopdrive::common::DelayDropStage;

TEST(DelayDrop, ZeroDelayPassesEachMessageAtOnce) {
  DelayDropStage<int> s(0.0, -1.0, 0.0);
  for (int k = 0; k < 10; ++k) {
    const auto out = s.push(0.1 * k, k);
    ASSERT_TRUE(out.has_value());
    EXPECT_EQ(*out, k);
  }
  EXPECT_EQ(s.passed(), 10u);
  EXPECT_EQ(s.dropped(), 0u);
}

TEST(DelayDrop, DelayHandsOutTheMessageThatOld) {
  DelayDropStage<int> s(0.3, -1.0, 0.0);
  // Messages every 0.1 s carrying their index: at t = 0.1 k the consumer gets k - 3.
  for (int k = 0; k < 20; ++k) {
    const auto out = s.push(0.1 * k, k);
    if (k < 3) {
      EXPECT_FALSE(out.has_value()) << k;
    } else {
      ASSERT_TRUE(out.has_value()) << k;
      EXPECT_EQ(*out, k - 3);
    }
  }
  EXPECT_EQ(s.dropped(), 3u);
}

TEST(DelayDrop, TheDropWindowPassesNothing) {
  DelayDropStage<int> s(0.0, 1.0, 0.5);
  int passed = 0;
  for (int k = 0; k < 30; ++k) {
    const double t = 0.1 * k;
    const auto out = s.push(t, k);
    const bool in_window = k >= 10 && k < 15;  // [1.0, 1.5)
    EXPECT_EQ(out.has_value(), !in_window) << t;
    passed += out.has_value();
  }
  EXPECT_EQ(passed, 25);
  EXPECT_EQ(s.dropped(), 5u);
}

TEST(DelayDrop, BadParametersAreNamed) {
  EXPECT_THROW(DelayDropStage<int>(-0.1, -1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(DelayDropStage<int>(0.0, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(DelayDropStage<int>(NAN, -1.0, 0.0), std::invalid_argument);
}

TEST(DelayDrop, StampsGoingBackRestart) {
  DelayDropStage<int> s(0.2, -1.0, 0.0);
  for (int k = 0; k < 5; ++k) s.push(10.0 + 0.1 * k, k);
  EXPECT_FALSE(s.push(0.0, 100).has_value());  // a new simulation: nothing 0.2 s old yet
  EXPECT_FALSE(s.push(0.1, 101).has_value());
  const auto out = s.push(0.2, 102);
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(*out, 100);
}
