#include <gtest/gtest.h>

#include <string>

#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/path_lanes.hpp"

using namespace coopdrive::map;

namespace {
// a (1 lane) -> J1 -> b (2 lanes) -> J2 -> c (1 lane); both lanes of b merge into c
// inside J2; a side road s turns right into c at J2 (test/data/merge.README.md).
const std::string kMerge = std::string(COOPDRIVE_TEST_DATA_DIR) + "/merge.net.xml";
}  // namespace

TEST(PathLanes, TheRouteIsASequenceOfLanesIncludingInternalOnes) {
  const HdMap m = HdMap::fromNetFile(kMerge);
  const Route r = m.route({"a", "b", "c"}, 0, 2.0, 3);
  const PathLanes p(m, r, 150.0);
  for (const char* l : {"a_0", ":J1_0_0", "b_0", ":J2_1_0", "c_0"}) EXPECT_TRUE(p.onPath(l)) << l;
  EXPECT_FALSE(p.onPath("b_1"));
  EXPECT_FALSE(p.join("b_0"));  // on the path: no join
}

TEST(PathLanes, ANeighbourLaneThatMergesLaterJoinsThePathWhereItMerges) {
  const HdMap m = HdMap::fromNetFile(kMerge);
  const Route r = m.route({"a", "b", "c"}, 0, 2.0, 3);
  const PathLanes p(m, r, 150.0);
  double c_begin = -1.0;
  for (const RouteLane& l : r.lanes)
    if (l.lane == "c_0") c_begin = l.s_begin;
  ASSERT_GT(c_begin, 0.0);
  // b_1 (the car ahead moved over) and its internal lane :J2_1_1 both end on c_0.
  for (const char* l : {"b_1", ":J2_1_1"}) {
    const auto j = p.join(l);
    ASSERT_TRUE(j) << l;
    EXPECT_EQ(j->lane, "c_0");
    EXPECT_DOUBLE_EQ(j->s, c_begin);
  }
  // A vehicle on b_1 30 m before the end of b: in the path 30+ m before the join,
  // never farther than it is (the straight distance is a lower bound).
  const Lane& b1 = m.lane("b_1");
  const auto s = p.sInPath("b_1", b1.shape.back().x() - 30.0, b1.shape.back().y());
  ASSERT_TRUE(s);
  EXPECT_LT(*s, c_begin - 30.0);
  EXPECT_GT(*s, c_begin - 45.0);
}

TEST(PathLanes, ACrossStreetJoinsOnlyOnceItsVehicleIsInTheJunction) {
  const HdMap m = HdMap::fromNetFile(kMerge);
  const Route r = m.route({"a", "b", "c"}, 0, 2.0, 3);
  const PathLanes p(m, r, 150.0);
  EXPECT_FALSE(p.join("s_0"));  // waiting on its own road: not in our path
  const auto j = p.join(":J2_0_0");  // turning right into c inside J2: in it
  ASSERT_TRUE(j);
  EXPECT_EQ(j->lane, "c_0");
  EXPECT_FALSE(p.join("no_such_lane"));
  EXPECT_FALSE(p.sInPath("s_0", 0.0, 0.0));
}

TEST(PathLanes, JoinsFartherThanTheLengthAreNotLookedFor) {
  const HdMap m = HdMap::fromNetFile(kMerge);
  const Route r = m.route({"a", "b", "c"}, 0, 2.0, 3);
  // :J1_0_1 leads to b_1 (~190 m) and only then into c_0.
  EXPECT_FALSE(PathLanes(m, r, 150.0).join(":J1_0_1"));
  EXPECT_TRUE(PathLanes(m, r, 400.0).join(":J1_0_1"));
  EXPECT_THROW(PathLanes(m, r, 0.0), std::invalid_argument);
}
