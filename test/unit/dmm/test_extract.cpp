// dmm::extract: the world model's answers as the DMM's Snapshot, on
// maps/lam_lane_change's net (in_W: lane 0 at y = 395.2, lane 1 at y = 398.4,
// x 0 .. 689.6, J1's stop line at its end; in_W_0 is J1 link 13).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "coopdrive/dmm/extract.hpp"
#include "../lam_net.hpp"

using namespace coopdrive;

namespace {
constexpr double kY0 = test::kLamY0, kY1 = test::kLamY1, kLine = test::kLamLine;

class Extract : public ::testing::Test {
 protected:
  Extract() : w(std::make_unique<world::WorldModel>(test::lamNetVariants(), test::lamNetParams())) {
    xp.range = 150.0;
    xp.arrival_pos = 100.0;
  }
  std::unique_ptr<world::WorldModel> w;
  dmm::ExtractParams xp;
};
}  // namespace

TEST_F(Extract, OlvLvFvStopLineDestinationAndLam) {
  w->observeSignal("J1", {std::string(13, 'G') + "r" + "GGGGGG", 10.0});  // link 13 red
  w->receiveLam({"J1", "in_W_0", "in_W_1", 400.0, 150.0, 10.0});
  w->update({10.0, 400.0, kY0, 12.0},
            {{"olv", 430.0, kY0, 0.0, 0.0, 4.4, "in_W_0", 1.8},
             {"lv", 420.0, kY1, 10.0, -5.0, 4.4, "in_W_1", 1.8},
             {"fv", 380.0, kY1, 14.0, 0.0, 4.4, "in_W_1", 1.8},
             {"far", 700.0, kY0, 10.0, 0.0, 4.4, "in_W_0", 1.8}});
  const dmm::Snapshot s = dmm::extract(*w, "in_W_0", "", xp);
  EXPECT_TRUE(s.fresh);
  EXPECT_EQ(s.ego_lane, "in_W_0");
  EXPECT_DOUBLE_EQ(s.ego_speed, 12.0);
  EXPECT_NEAR(s.speed_limit, 13.89, 1e-6);
  ASSERT_TRUE(s.olv.present);
  EXPECT_EQ(s.olv.id, "olv");  // the nearest ahead in the lane, not "far"
  EXPECT_NEAR(s.olv.gap, 30.0 - 2.2 - 2.3, 0.5);
  // The left lane: exists (in_W_1 carries the route), crossable (no prohibition in this net).
  EXPECT_TRUE(s.left.exists);
  EXPECT_TRUE(s.left.crossable);
  EXPECT_EQ(s.left.lane, "in_W_1");
  ASSERT_TRUE(s.left.lv.present);
  EXPECT_EQ(s.left.lv.id, "lv");
  EXPECT_DOUBLE_EQ(s.left.lv.accel, -5.0);
  ASSERT_TRUE(s.left.fv.present);
  EXPECT_EQ(s.left.fv.id, "fv");
  EXPECT_NEAR(s.left.fv.gap, 20.0 - 2.2 - 2.3, 0.5);
  EXPECT_FALSE(s.right.exists);  // lane 0 is the rightmost
  // J1's stop line ahead of the front, red for in_W_0.
  ASSERT_TRUE(s.stop.present);
  EXPECT_EQ(s.stop.tl, "J1");
  EXPECT_NEAR(s.stop.distance, kLine - 402.3, 0.5);
  EXPECT_EQ(s.stop.signal, dmm::Signal::kRed);
  EXPECT_FALSE(s.stop.olv_crossed);
  // arrival_pos 100 m into out_E.
  EXPECT_NEAR(s.destination_distance, 810.4 - 402.3, 1.5);
  // The LAM (289.6 m before the line: within 400), to the left, 139.6 m to its threshold.
  ASSERT_TRUE(s.lam.present);
  EXPECT_EQ(s.lam.side, +1);
  EXPECT_EQ(s.lam.target_lane, "in_W_1");
  EXPECT_NEAR(s.lam.to_threshold, kLine - 400.0 - 150.0, 0.5);
  // The threat list's input: the path objects ahead in range ("far" is 300 m away).
  ASSERT_EQ(s.path_objects.size(), 1u);
  EXPECT_EQ(s.path_objects[0].id, "olv");
  EXPECT_NEAR(s.path_objects[0].closing_speed, 12.0, 1e-9);
  // No change running: no target offset.
  EXPECT_TRUE(std::isinf(s.target_offset));
}

TEST_F(Extract, DuringAChangeTheTargetOffsetAndTheTargetLanesCarsCount) {
  w->update({0.0, 300.0, kY0 + 2.0, 12.0}, {{"lv", 330.0, kY1, 10.0, 0.0, 4.4, "in_W_1", 1.8}});
  const dmm::Snapshot s = dmm::extract(*w, "in_W_0", "in_W_1", xp);
  EXPECT_NEAR(s.target_offset, -1.2, 0.05);
  EXPECT_TRUE(s.crossed_boundary);  // 1.2 m from the target's centre, 2.0 from the origin's
  bool lv = false;
  for (const auto& o : s.path_objects) lv = lv || o.id == "lv";
  EXPECT_TRUE(lv);  // the car ahead on the target lane is on the path now
}

TEST_F(Extract, ALightNotSeenIsUnknownAndALamBeyondItsTriggerIsAbsent) {
  w->receiveLam({"J1", "in_W_0", "in_W_1", 400.0, 150.0, 0.0});
  w->update({0.0, 100.0, kY0, 12.0}, {});
  const dmm::Snapshot s = dmm::extract(*w, "in_W_0", "", xp);
  EXPECT_EQ(s.stop.signal, dmm::Signal::kUnknown);
  EXPECT_FALSE(s.lam.present);  // 589.6 m before the line
  EXPECT_FALSE(s.olv.present);
}
