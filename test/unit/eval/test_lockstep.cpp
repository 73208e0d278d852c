#include <gtest/gtest.h>

#include <cmath>

#include "coopdrive/eval/lockstep.hpp"

using namespace coopdrive;

TEST(Lockstep, ReadyOnlyWhenEveryDrivingAvHasAnsweredForTheStep) {
  eval::Lockstep l({"av1", "av2"});
  EXPECT_FALSE(l.ready(0.1));
  EXPECT_EQ(l.missing(0.1), (std::vector<std::string>{"av1", "av2"}));
  l.answer("av1", 0.1);
  EXPECT_EQ(l.missing(0.1), std::vector<std::string>{"av2"});
  l.answer("av2", 0.0999999999);  // within the stamp tolerance
  EXPECT_TRUE(l.ready(0.1));
  EXPECT_FALSE(l.ready(0.2));
  l.answer("av2", 0.2);
  l.answer("av2", 0.1);  // an older stamp (a late duplicate) does not go back
  EXPECT_DOUBLE_EQ(l.stamp("av2"), 0.2);
  l.retire("av1");  // arrived: not waited for
  EXPECT_TRUE(l.ready(0.2));
  EXPECT_FALSE(l.allRetired());
  l.retire("av2");
  EXPECT_TRUE(l.allRetired());
}

TEST(Lockstep, BadInputIsRefused) {
  EXPECT_THROW(eval::Lockstep({}), std::invalid_argument);
  EXPECT_THROW(eval::Lockstep({"av1", "av1"}), std::invalid_argument);
  eval::Lockstep l({"av1"});
  EXPECT_THROW(l.answer("av9", 0.1), std::invalid_argument);
  EXPECT_THROW(l.answer("av1", NAN), std::invalid_argument);
  EXPECT_DOUBLE_EQ(l.stamp("av1"), -1.0);
}
