// tactical::TacticalCore follows the DMM's manoeuvre over the world model, on
// maps/lam_lane_change's net (in_W: lane 0 at y = 395.2, lane 1 at y = 398.4,
// x 0 .. 689.6, signal J1 at its end).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "coopdrive/tactical/tactical_core.hpp"
#include "../lam_net.hpp"

using namespace coopdrive;
using namespace coopdrive::tactical;

namespace {
const std::string kCfg = std::string(COOPDRIVE_CONFIG_DIR) + "/tactical.yaml";
constexpr double kY0 = test::kLamY0, kY1 = test::kLamY1;

class Core : public ::testing::Test {
 protected:
  Core()
      : w(std::make_unique<world::WorldModel>(test::lamNetVariants(), test::lamNetParams())),
        core(std::make_unique<TacticalCore>(loadSpeedParams(kCfg), loadLaneChangeParams(kCfg), "in_W_0", 4.6, 2.3)) {}
  Request step(double t, double x, double y, double v, const ManoeuvreInput& m, std::vector<world::Object> o = {}) {
    w->update({t, x, y, v}, std::move(o));
    w->observeSignal("J1", {std::string(20, 'G'), t});
    return core->cycle(*w, m);
  }
  static ManoeuvreInput keep(const std::string& lane = "in_W_0") {
    ManoeuvreInput m;
    m.route_lane = lane;
    return m;
  }
  static ManoeuvreInput pending() {
    ManoeuvreInput m = keep();
    m.lam_status = dmm::LamStatus::kPending;
    m.lam_target_lane = "in_W_1";
    return m;
  }
  static ManoeuvreInput llc() {
    ManoeuvreInput m = keep();
    m.state = dmm::State::kLeftLaneChange;
    m.target_lane = "in_W_1";
    m.lam_status = dmm::LamStatus::kAccepted;
    return m;
  }
  std::unique_ptr<world::WorldModel> w;
  std::unique_ptr<TacticalCore> core;
};
}  // namespace

TEST_F(Core, LaneKeepFollowsTheRouteLaneAtTheLimit) {
  const Request r = step(0.0, 200.0, kY0, 13.0, keep());
  EXPECT_EQ(r.route_lane, "in_W_0");
  EXPECT_EQ(r.reference_lane, "in_W_0");
  EXPECT_EQ(r.lane_change.state, LaneChangeState::kIdle);
  EXPECT_EQ(r.speed.source, SpeedSource::kSpeedLimit);
  EXPECT_LT(r.speed.stop_s, 0.0);  // green: no stop point
}

TEST_F(Core, APendingLamMergesTheLlcIsTheGoAndTheDmmsCompletionSwitchesTheLaneAfterTheTransition) {
  const std::vector<world::Object> left{{"L3", 150.0, kY1, 12.0, 0.0, 4.4, "in_W_1", 1.8}};
  Request r = step(0.0, 200.0, kY0, 13.0, pending(), left);
  EXPECT_EQ(r.lane_change.state, LaneChangeState::kMerging);  // gap chosen, speed adapted
  EXPECT_EQ(r.route_lane, "in_W_0");
  EXPECT_EQ(r.target_lane, "in_W_1");
  EXPECT_GT(r.lane_change.merge_speed, 0.0);
  // The DMM says go: the transition starts from where the ego is, onto in_W_1.
  r = step(0.1, 201.3, kY0, 13.0, llc(), left);
  ASSERT_EQ(r.lane_change.state, LaneChangeState::kChanging);
  EXPECT_EQ(r.route_lane, "in_W_1");
  EXPECT_TRUE(r.lane_change.transition);
  EXPECT_NEAR(r.lane_change.transition_offset, -3.2, 0.05);
  const double end = r.lane_change.transition_s + r.lane_change.transition_length;
  // The DMM completes (its route lane is the target) near the centre but
  // before the transition's end: the transition is still followed ...
  ManoeuvreInput done = keep("in_W_1");
  r = step(3.0, end - 10.0, kY1 - 0.2, 13.0, done, left);
  EXPECT_EQ(r.lane_change.state, LaneChangeState::kChanging);
  EXPECT_TRUE(r.lane_change.transition);
  // ... to its end; then done once, and in_W_1 is the ego's lane.
  r = step(4.0, end + 1.0, kY1 - 0.05, 13.0, done, left);
  EXPECT_EQ(r.lane_change.state, LaneChangeState::kDone);
  EXPECT_EQ(r.route_lane, "in_W_1");
  EXPECT_FALSE(r.lane_change.transition);
  r = step(4.1, end + 2.3, kY1, 13.0, done, left);
  EXPECT_EQ(r.lane_change.state, LaneChangeState::kIdle);
  EXPECT_EQ(core->originLane(), "in_W_1");
}

TEST_F(Core, LeavingTheLaneChangeStateBeforeCrossingIsAnAbortBackToTheOrigin) {
  step(0.0, 200.0, kY0, 13.0, pending());
  Request r = step(0.1, 201.3, kY0, 13.0, llc());
  ASSERT_EQ(r.lane_change.state, LaneChangeState::kChanging);
  ManoeuvreInput aborted = keep();  // the DMM: T15(2), back to LANE_KEEP on in_W_0
  aborted.lam_status = dmm::LamStatus::kAborted;
  r = step(0.5, 206.5, kY0 + 0.5, 13.0, aborted);
  EXPECT_EQ(r.lane_change.state, LaneChangeState::kAborting);
  EXPECT_EQ(r.route_lane, "in_W_0");
  EXPECT_TRUE(r.lane_change.transition);
  EXPECT_NEAR(r.lane_change.transition_offset, 0.5, 0.05);
  // Back on the centre after the abort's transition, nothing pending: idle.
  r = step(6.0, 206.5 + r.lane_change.transition_length + 1.0, kY0, 13.0, aborted);
  EXPECT_EQ(r.lane_change.state, LaneChangeState::kIdle);
  EXPECT_EQ(core->originLane(), "in_W_0");
}

TEST_F(Core, ARefusedLamEndsTheMerging) {
  EXPECT_EQ(step(0.0, 200.0, kY0, 13.0, pending()).lane_change.state, LaneChangeState::kMerging);
  ManoeuvreInput refused = keep();
  refused.lam_status = dmm::LamStatus::kRefused;
  refused.lam_target_lane = "in_W_1";
  const Request r = step(0.1, 201.3, kY0, 13.0, refused);
  EXPECT_EQ(r.lane_change.state, LaneChangeState::kIdle);
  EXPECT_EQ(r.speed.merge_speed, 0.0);
}

TEST_F(Core, StopAndGoBehindAStaticObstacleAndDestinationSetStopPoints) {
  ManoeuvreInput sg = keep();
  sg.state = dmm::State::kStopAndGo;
  sg.stop_distance = 20.0;  // the front stops 20 m from where it is
  Request r = step(0.0, 200.0, kY0, 5.0, sg);
  EXPECT_NEAR(r.speed.stop_s, w->egoOn("in_W_0").s + 20.0, 1e-6);  // CoG = front - front_offset
  EXPECT_EQ(r.speed.source, SpeedSource::kObstacleStop);
  ManoeuvreInput dest = keep();
  dest.state = dmm::State::kDestination;
  dest.stop_distance = 15.0;
  r = step(0.1, 200.5, kY0, 5.0, dest);
  EXPECT_EQ(r.speed.source, SpeedSource::kDestination);
  EXPECT_NEAR(r.speed.stop_s, w->egoOn("in_W_0").s + 15.0, 1e-6);
  // Never nearer than the ego can stop at max_stop_decel: a stop distance of 0
  // at 8 m/s is 8^2 / (2 * 4) = 8 m ahead of the front.
  sg.stop_distance = 0.0;
  r = step(0.15, 201.0, kY0, 8.0, sg);
  EXPECT_NEAR(r.speed.stop_s, w->egoOn("in_W_0").s + 64.0 / (2.0 * loadSpeedParams(kCfg).max_stop_decel), 1e-6);
  // S&G without a stop distance (a red light: the tactical's own stop line) sets none from the DMM.
  sg.stop_distance = -1.0;
  r = step(0.2, 201.0, kY0, 5.0, sg);
  EXPECT_LT(r.speed.stop_s, 0.0);
}
