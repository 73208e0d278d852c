#include <gtest/gtest.h>
TEST(WorldModelPlaceholder, Builds) { EXPECT_EQ(1 + 1, 2); }
