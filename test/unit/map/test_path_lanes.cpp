#include <gtest/gtest.h>

#include <string>

#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/path_lanes.hpp"

using namespace coopdrive::map;

namespace {
// a (1 lane) -> J1 -> b (2 lanes) -> J2 -> c (1 lane); both lanes of b merge into c
// inside J2; a side road s turns right into c at J2 (test/data/merge.README.md).
const std::string kMerge = std::string(COOPDRIVE_TEST_DATA_DIR) + "/merge.net.xml";

// The route a -> b -> c from lane 0 on that net, and its path lanes.
class MergeNet : public ::testing::Test {
 protected:
  const HdMap m = HdMap::fromNetFile(kMerge);
  const Route r = m.route({"a", "b", "c"}, 0, 2.0, 3);
  const PathLanes p{m, r, 150.0};
  /// Where route lane `lane` begins on the route (-1 if not on it).
  double sBegin(const std::string& lane) const {
    for (const RouteLane& l : r.lanes)
      if (l.lane == lane) return l.s_begin;
    return -1.0;
  }
};
}  // namespace

TEST_F(MergeNet, TheRouteIsASequenceOfLanesIncludingInternalOnes) {
  for (const char* l : {"a_0", ":J1_0_0", "b_0", ":J2_1_0", "c_0"}) EXPECT_TRUE(p.onPath(l)) << l;
  EXPECT_FALSE(p.onPath("b_1"));
  EXPECT_FALSE(p.join("b_0"));  // on the path: no join
}

TEST_F(MergeNet, ANeighbourLaneThatMergesLaterJoinsThePathWhereItMerges) {
  const double c_begin = sBegin("c_0");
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

TEST_F(MergeNet, ACrossStreetJoinsOnlyOnceItsVehicleIsInTheJunction) {
  EXPECT_FALSE(p.join("s_0"));  // waiting on its own road: not in our path
  const auto j = p.join(":J2_0_0");  // turning right into c inside J2: in it
  ASSERT_TRUE(j);
  EXPECT_EQ(j->lane, "c_0");
  EXPECT_FALSE(p.join("no_such_lane"));
  EXPECT_FALSE(p.sInPath("s_0", 0.0, 0.0));
}

TEST_F(MergeNet, JoinsFartherThanTheLengthAreNotLookedFor) {
  // :J1_0_1 leads to b_1 (~190 m) and only then into c_0.
  EXPECT_FALSE(PathLanes(m, r, 150.0).join(":J1_0_1"));
  EXPECT_TRUE(PathLanes(m, r, 400.0).join(":J1_0_1"));
  EXPECT_THROW(PathLanes(m, r, 0.0), std::invalid_argument);
}

TEST_F(MergeNet, JunctionFoesAndRightOfWayComeFromTheNetsRequests) {
  // J2: link 0 = s_0's right turn (:J2_0_0), link 1 = b_0 (:J2_1_0), link 2 = b_1 (:J2_1_1);
  // the route's link (b_0 -> c_0) merges with both others.
  const JunctionLinks& j = m.junctions().at("J2");
  ASSERT_EQ(j.int_lanes.size(), 3u);
  const double entry = sBegin(":J2_1_0");
  ASSERT_GT(entry, 0.0);
  for (std::size_t k = 0; k < j.int_lanes.size(); ++k) {
    const std::string& lane = j.int_lanes[k];
    if (p.onPath(lane)) continue;
    const auto f = p.foe(lane);
    ASSERT_TRUE(f) << lane;
    EXPECT_DOUBLE_EQ(f->s_entry, entry);
    // must_yield as the net says: our link's response bit for that link
    std::size_t mine = 0;
    while (j.int_lanes[mine] != ":J2_1_0") ++mine;
    EXPECT_EQ(f->must_yield, static_cast<bool>(j.response[mine][k])) << lane;
  }
  EXPECT_FALSE(p.foe("b_0"));
  EXPECT_FALSE(p.foe(":J1_0_1"));  // J1: a_0 splits, no foe of a_0 -> b_0
  // The side road s_0 enters J2 unsignalised: an approach if our link yields to its link.
  const bool yields_to_s = j.response[1][0];
  EXPECT_EQ(static_cast<bool>(p.priorityApproach("s_0")), yields_to_s);
}

TEST_F(MergeNet, AMovingFoeInsideTheJunctionIsYieldedToWhileTheEgoCanStop) {
  // s_0's right-turn lane :J2_0_0 merges with the path's :J2_1_0 inside J2.
  const FoeParams fp{1.0, 60.0, 6.0, 4.0};
  const double entry = sBegin(":J2_1_0");
  const Eigen::Vector2d at = m.lane(":J2_0_0").shape.front();
  // 30 m before the junction at 8 m/s (stopping needs 8 m): stand at its entry.
  const auto y = p.yieldPoint(":J2_0_0", at.x(), at.y(), 5.0, entry - 30.0, 8.0, fp);
  ASSERT_TRUE(y);
  EXPECT_DOUBLE_EQ(*y, entry);
  EXPECT_FALSE(p.yieldPoint(":J2_0_0", at.x(), at.y(), 0.5, entry - 30.0, 8.0, fp));   // it waits
  EXPECT_FALSE(p.yieldPoint(":J2_0_0", at.x(), at.y(), 5.0, entry - 5.0, 8.0, fp));    // too late to stop
  EXPECT_FALSE(p.yieldPoint(":J2_0_0", at.x(), at.y(), 5.0, entry - 80.0, 8.0, fp));   // beyond the range
  EXPECT_FALSE(p.yieldPoint(":J2_0_0", at.x(), at.y(), 5.0, entry + 1.0, 8.0, fp));    // already in it
  EXPECT_FALSE(p.yieldPoint("s_0", at.x(), at.y(), 5.0, entry - 30.0, 8.0, fp));       // we have the right of way over s
  // b_1's link has the right of way over ours: a vehicle on b_1 is yielded to
  // when it reaches J2 before the ego + the critical gap, not when it is far.
  const Eigen::Vector2d end = m.lane("b_1").shape.back();
  EXPECT_TRUE(p.yieldPoint("b_1", end.x() - 20.0, end.y(), 10.0, entry - 30.0, 8.0, fp));   // 2 s < 3.75 + 6
  EXPECT_FALSE(p.yieldPoint("b_1", end.x() - 150.0, end.y(), 10.0, entry - 30.0, 8.0, fp)); // 15 s > 9.75
}
