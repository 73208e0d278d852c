// tactical::TacticalCore follows the DMM's manoeuvre over the world model, on
// maps/lam_lane_change's net (in_W: lane 0 at y = 395.2, lane 1 at y = 398.4,
// x 0 .. 689.6, signal J1 at its end).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "coopdrive/tactical_core/platoon_input.hpp"
#include "coopdrive/tactical_core/tactical_core.hpp"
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

// ---------------------------------------------------------------- the platoon logic's input
namespace {
CamInfo cam(const std::string& id, double stamp, std::vector<std::string> route) {
  CamInfo c;
  c.id = id;
  c.stamp = stamp;
  c.capable = c.desire = true;
  c.speed = 12.0;
  c.route_ahead = std::move(route);
  return c;
}
world::Object car(const std::string& id, double x, double y, world::Object::Signal sig = world::Object::Signal::kNone) {
  world::Object o{id, x, y, 12.0, 0.0, 4.5, y == kY0 ? "in_W_0" : "in_W_1", 1.8};
  o.turn_signal = sig;
  return o;
}
}  // namespace

TEST_F(Core, ThePlatoonInputTakesGeometryFromTheSensorsAndTheRouteFromTheMap) {
  const map::Route& r = w->route("in_W_0");
  const double len = r.path->length();
  // The same route: shared from the farther of the two to the route's end.
  EXPECT_NEAR(commonRoute(r, 100.0, 140.0, {"in_W", "out_E"}), len - 140.0, 1e-6);
  // Internal junction edges in the list are skipped; a route that turns off after in_W
  // shares up to in_W's end (the stop line at 689.6 m).
  EXPECT_NEAR(commonRoute(r, 100.0, 140.0, {":J1_0", "in_W", "elsewhere"}), 689.6 - 140.0, 0.5);
  EXPECT_DOUBLE_EQ(commonRoute(r, 100.0, 140.0, {"elsewhere"}), 0.0);
  EXPECT_DOUBLE_EQ(commonRoute(r, 100.0, 140.0, {}), 0.0);

  w->update({10.0, 100.0, kY0, 12.0},
            {car("av1", 140.0, kY0), car("blinker", 125.0, kY1, world::Object::Signal::kRight),
             car("straight", 120.0, kY1), car("left_blinker", 118.0, kY1, world::Object::Signal::kLeft),
             car("behind_blinker", 98.0, kY1, world::Object::Signal::kRight),
             car("far", 200.0, kY1, world::Object::Signal::kRight)});
  PlatoonEgo ego;
  ego.id = "av2";
  ego.capable = ego.desire = true;
  ego.merge_margin = 10.0;
  std::map<std::string, CamInfo> cams = {{"av1", cam("av1", 9.8, {"in_W", "out_E"})},
                                         {"av3", cam("av3", 9.0, {"in_W", "out_E"})},
                                         {"av2", cam("av2", 10.0, {"in_W"})}};  // its own echo: ignored
  std::map<std::string, PlatoonInfo> msgs;
  msgs["av1"].id = "av1";
  msgs["av1"].stamp = 9.9;
  msgs["av1"].role = platoon::Role::kLeader;
  msgs["av1"].follower = "av2";
  const platoon::Input in = buildPlatoonInput(*w, "in_W_0", ego, cams, msgs, "av1");
  EXPECT_DOUBLE_EQ(in.now, 10.0);
  EXPECT_EQ(in.ego_id, "av2");
  EXPECT_NEAR(in.speed_limit, 13.89, 0.01);
  ASSERT_EQ(in.peers.size(), 2u);
  const platoon::Peer& a1 = in.peers[0].id == "av1" ? in.peers[0] : in.peers[1];
  const platoon::Peer& a3 = in.peers[0].id == "av3" ? in.peers[0] : in.peers[1];
  EXPECT_NEAR(a1.cam_age, 0.2, 1e-9);
  EXPECT_NEAR(a1.platoon_age, 0.1, 1e-9);
  EXPECT_EQ(a1.follower, "av2");
  EXPECT_TRUE(a1.same_lane);
  EXPECT_NEAR(a1.gap, (140.0 - 2.25) - (100.0 + 2.3), 0.05);  // its rear to the ego's front
  EXPECT_NEAR(a1.common_route, len - 140.0, 0.05);
  EXPECT_FALSE(a1.others_between);
  EXPECT_TRUE(std::isnan(a3.gap));  // heard, not seen
  EXPECT_FALSE(a3.same_lane);
  EXPECT_TRUE(std::isinf(a3.platoon_age));
  // Mergers: only the car beside, blinking towards the ego's lane, between the ego and its predecessor.
  ASSERT_EQ(in.mergers.size(), 1u);
  EXPECT_EQ(in.mergers[0].id, "blinker");
  EXPECT_FALSE(in.mergers[0].in_lane);
  EXPECT_NEAR(in.mergers[0].gap, (125.0 + 2.25) - 102.3, 0.05);  // its front from the ego's front
  // Once in the lane (no blinker needed), it is a merger in the lane; without a predecessor there is none.
  w->update({10.1, 100.0, kY0, 12.0}, {car("av1", 140.0, kY0), car("blinker", 126.0, kY0)});
  const platoon::Input in2 = buildPlatoonInput(*w, "in_W_0", ego, cams, msgs, "av1");
  ASSERT_EQ(in2.mergers.size(), 1u);
  EXPECT_TRUE(in2.mergers[0].in_lane);
  EXPECT_TRUE(buildPlatoonInput(*w, "in_W_0", ego, cams, msgs, "").mergers.empty());
  // With the merger in the lane, av1 has another vehicle between: no forming with it.
  EXPECT_TRUE(in2.peers[0].id == "av1" ? in2.peers[0].others_between : in2.peers[1].others_between);
}
