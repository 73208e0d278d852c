#include <gtest/gtest.h>
TEST(DmmPlaceholder, Builds) { EXPECT_EQ(1 + 1, 2); }
