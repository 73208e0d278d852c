#include <gtest/gtest.h>
TEST(Channel, Placeholder) { SUCCEED(); }
