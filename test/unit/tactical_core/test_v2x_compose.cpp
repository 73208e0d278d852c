// What the tactical decision sends over V2X (include/coopdrive/tactical_core/v2x_compose.hpp):
// the CAM, the platoon message, the planned speed profile, the route ahead.
#include <gtest/gtest.h>

// STL
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "coopdrive/tactical_core/v2x_compose.hpp"

using namespace coopdrive;
using namespace coopdrive::tactical;

namespace {
EgoKinematics ego() { return {12.5, 100.0, 200.0, 7.0, 13.9, -0.4}; }
}  // namespace

TEST(ComposeCam, CarriesTheStateTheIdentityAndTheTurnSignal) {
  const v2x::Cam c = composeCam(ego(), {"av2", 4.6, 1.8, true, false}, {"in_W", "out_E"},
                                dmm::State::kLeftLaneChange);
  EXPECT_DOUBLE_EQ(c.timestamp, 12.5);
  EXPECT_EQ(c.sender_id, "av2");
  EXPECT_DOUBLE_EQ(c.x, 100.0);
  EXPECT_DOUBLE_EQ(c.y, 200.0);
  EXPECT_DOUBLE_EQ(c.heading, 7.0) << "the yaw as is: v2x_interface wraps it for the wire";
  EXPECT_DOUBLE_EQ(c.speed, 13.9);
  EXPECT_DOUBLE_EQ(c.accel, -0.4);
  EXPECT_DOUBLE_EQ(c.length, 4.6);
  EXPECT_DOUBLE_EQ(c.width, 1.8);
  EXPECT_EQ(c.route_ahead, (std::vector<std::string>{"in_W", "out_E"}));
  EXPECT_TRUE(c.platoon_capable);
  EXPECT_FALSE(c.platoon_desire);
  EXPECT_EQ(c.lane_change, v2x::LaneChange::kLeft);
  EXPECT_EQ(composeCam(ego(), {}, {}, dmm::State::kRightLaneChange).lane_change, v2x::LaneChange::kRight);
  for (dmm::State s : {dmm::State::kLaneKeep, dmm::State::kDistanceKeep, dmm::State::kStopAndGo, dmm::State::kDestination})
    EXPECT_EQ(composeCam(ego(), {}, {}, s).lane_change, v2x::LaneChange::kNone);
  EgoKinematics back = ego();
  back.speed = -0.2;  // the plant rolling back a little: the wire's speed is >= 0
  EXPECT_DOUBLE_EQ(composeCam(back, {}, {}, dmm::State::kLaneKeep).speed, 0.0);
}

TEST(RouteAhead, FromTheLanesEdgeAndAcrossAJunction) {
  RouteAhead r({"a", "b", "c", "d"}, 2);
  EXPECT_EQ(r.from("b_0"), (std::vector<std::string>{"b", "c"}));
  // An internal lane: from the route edge after the last one passed (b).
  EXPECT_EQ(r.from(":J1_0_0"), (std::vector<std::string>{"c", "d"}));
  EXPECT_EQ(r.from("d_1"), (std::vector<std::string>{"d"}));
  // Off the route before any route edge: nothing.
  RouteAhead fresh({"a", "b"}, 16);
  EXPECT_TRUE(fresh.from(":J0_0_0").empty());
  EXPECT_THROW(RouteAhead({"a"}, 0), std::invalid_argument);
  EXPECT_THROW(RouteAhead({"a"}, 17), std::invalid_argument);
}

TEST(TrajectoryAhead, FromNowOnAtMostNEvenlyFirstAndLastKept) {
  std::vector<v2x::TrajectorySample> planned;
  for (int i = 0; i < 11; ++i) planned.push_back({10.0 + i, 5.0 + i});  // t 10..20
  planned[7].speed = std::numeric_limits<double>::quiet_NaN();  // t 17: dropped
  // From 12 on: t 12..20 without 17, 8 samples; 3 of them: the first, the middle, the last.
  const auto three = trajectoryAhead(planned, 12.0, 3);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_DOUBLE_EQ(three[0].t, 12.0);
  EXPECT_DOUBLE_EQ(three[1].t, 15.0);  // ahead[1 * 7 / 2] = ahead[3]: t 15
  EXPECT_DOUBLE_EQ(three[2].t, 20.0);
  EXPECT_EQ(trajectoryAhead(planned, 12.0, 50).size(), 8u);
  EXPECT_TRUE(trajectoryAhead(planned, 21.0, 5).empty());
  EXPECT_TRUE(trajectoryAhead({}, 0.0, 5).empty());
  planned[10].speed = -1.0;
  EXPECT_DOUBLE_EQ(trajectoryAhead(planned, 12.0, 3)[2].speed, 0.0) << "speeds >= 0 on the wire";
}

TEST(ComposePlatoonMessage, NoneOutsideAPlatoonTheFieldsInIt) {
  platoon::Output po;
  const std::vector<v2x::TrajectorySample> planned = {{12.0, 13.0}, {13.0, 13.5}, {14.0, 14.0}};
  EXPECT_FALSE(composePlatoonMessage(ego(), "av2", po, planned, 10).has_value());
  po.platooning = platoon::PlatooningState::kInPlatoon;
  po.message = platoon::MessageState::kPlatoonNoTrajectory;
  po.role = platoon::Role::kFollower;
  po.platoon_id = "av1";
  po.position = 1;
  po.predecessor = "av1";
  po.follower = "av3";
  po.distance = platoon::DistanceState::kClose;
  po.headway_target = 0.8;
  auto m = composePlatoonMessage(ego(), "av2", po, planned, 10);
  ASSERT_TRUE(m.has_value());
  EXPECT_DOUBLE_EQ(m->timestamp, 12.5);
  EXPECT_EQ(m->sender_id, "av2");
  EXPECT_EQ(m->platoon_id, "av1");
  EXPECT_EQ(m->role, static_cast<std::uint8_t>(platoon::Role::kFollower));
  EXPECT_EQ(m->position, 1);
  EXPECT_EQ(m->predecessor, "av1");
  EXPECT_EQ(m->follower, "av3");
  EXPECT_EQ(m->distance_state, static_cast<std::uint8_t>(platoon::DistanceState::kClose));
  EXPECT_DOUBLE_EQ(m->x, 100.0);
  EXPECT_DOUBLE_EQ(m->y, 200.0);
  EXPECT_DOUBLE_EQ(m->speed, 13.9);
  EXPECT_DOUBLE_EQ(m->accel, -0.4);
  EXPECT_DOUBLE_EQ(m->time_gap, 0.8);
  EXPECT_TRUE(m->trajectory.empty()) << "PLATOON_NO_TRAJECTORY";
  po.message = platoon::MessageState::kPlatoonWithTrajectory;
  m = composePlatoonMessage(ego(), "av2", po, planned, 10);
  ASSERT_TRUE(m.has_value());
  // From the message's time (12.5) on: t 13 and 14.
  ASSERT_EQ(m->trajectory.size(), 2u);
  EXPECT_DOUBLE_EQ(m->trajectory[0].t, 13.0);
  EXPECT_DOUBLE_EQ(m->trajectory[1].t, 14.0);
  po.platooning = platoon::PlatooningState::kForming;
  po.message = platoon::MessageState::kPlatoonNoTrajectory;
  EXPECT_TRUE(composePlatoonMessage(ego(), "av2", po, planned, 10).has_value()) << "FORMING sends";
  po.platooning = platoon::PlatooningState::kLeaving;
  EXPECT_TRUE(composePlatoonMessage(ego(), "av2", po, planned, 10).has_value()) << "LEAVING sends";
}
