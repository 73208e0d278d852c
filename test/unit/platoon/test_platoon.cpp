#include <gtest/gtest.h>
#include "coopdrive/platoon/platoon.hpp"
TEST(Platoon, HeaderCompiles) { EXPECT_EQ(static_cast<int>(coopdrive::platoon::PlatooningState::kForming), 1); }
