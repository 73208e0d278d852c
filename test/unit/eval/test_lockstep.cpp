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

TEST(Lockstep, AnAvThatHasNotEnteredIsNotWaitedForUntilItJoins) {
  eval::Lockstep l({"av1", "av2"});
  l.hold("av2");  // departs later
  EXPECT_TRUE(l.held("av2"));
  l.answer("av1", 0.1);
  EXPECT_TRUE(l.ready(0.1));
  EXPECT_FALSE(l.allRetired());  // av2 is still to come
  l.join("av2");                 // SUMO inserted it at 0.1: its answer for 0.2 is due
  EXPECT_FALSE(l.held("av2"));
  l.answer("av1", 0.2);
  EXPECT_EQ(l.missing(0.2), std::vector<std::string>{"av2"});
  l.answer("av2", 0.2);
  EXPECT_TRUE(l.ready(0.2));
  l.retire("av2");
  EXPECT_THROW(l.join("av2"), std::invalid_argument);  // arrived: it does not come back
  EXPECT_THROW(l.hold("av9"), std::invalid_argument);
}
