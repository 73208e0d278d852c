#include <gtest/gtest.h>

#include <cmath>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/sumo/sumo_session.hpp"

using namespace coopdrive;

namespace {
sumo::SessionParams params(const map::Scenario& sc) {
  sumo::SessionParams p;
  p.binary = "sumo";
  p.config_file = sc.sumo_config;
  p.step_length = sc.step_length;
  p.seed = sc.seed;
  return p;
}
}  // namespace

// Runs real SUMO (headless) on maps/curvy_road.
namespace {
/// An AV of the tests: 4.6 x 1.8 m, 10 m/s, on lane 0 at `pos` [m], colour `i`.
sumo::EgoSpec ego(const std::string& id, const std::vector<std::string>& route, double pos, int i) {
  sumo::EgoSpec e;
  e.id = id;
  e.route = route;
  e.depart_lane = 0;
  e.depart_pos = pos;
  e.depart_speed = 10.0;
  e.length = 4.6;
  e.width = 1.8;
  e.front_offset = 2.3;
  e.color = sumo::avColor(i);
  return e;
}
}  // namespace

TEST(SumoSession, EgoFollowsMovesAndSeesTraffic) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  const map::HdMap m = map::HdMap::fromNetFile(sc.net_file);
  const map::Route route = m.route(sc.avs[0].route, 0, 2.0, 3);
  sumo::SumoSession s(params(sc));
  s.addEgo(ego("av1", sc.avs[0].route, 5.0, 0));
  s.step();
  ASSERT_TRUE(s.hasVehicle("av1"));
  // Drive av1 along its lane centre at 10 m/s by moveToXY, 5 s.
  double sp = 5.0;
  for (int i = 0; i < 50; ++i) {
    sp += 1.0;
    const auto p = route.path->centreLine().position(sp);
    s.moveEgo("av1", p.x(), p.y(), route.path->centreLine().heading(sp), 10.0);
    s.step();
  }
  EXPECT_NEAR(s.time(), 5.1, 1e-9);
  const auto p = route.path->centreLine().position(sp);
  const auto all = s.vehiclesNear(p.x(), p.y(), 1e4, {});
  const auto ego = std::find_if(all.begin(), all.end(), [](const auto& v) { return v.id == "av1"; });
  ASSERT_NE(ego, all.end());
  // SUMO reports av1 where it was put (front bumper converted back to the centre).
  EXPECT_NEAR(ego->x, p.x(), 0.05);
  EXPECT_NEAR(ego->y, p.y(), 0.05);
  EXPECT_NEAR(ego->yaw, route.path->centreLine().heading(sp), 0.01);
  EXPECT_EQ(ego->lane_id, "E0_0");
  // The slower vehicle departed at 60 m in the same lane is ahead and near.
  const auto near = s.vehiclesNear(p.x(), p.y(), 150.0, {"av1"});
  const auto slow = std::find_if(near.begin(), near.end(), [](const auto& v) { return v.id == "slow_ahead"; });
  ASSERT_NE(slow, near.end());
  EXPECT_LE(slow->speed, 9.0 + 1e-6);
  EXPECT_TRUE(s.collisions().empty());
  EXPECT_TRUE(s.signals().empty());  // curvy_road has no traffic light
  EXPECT_THROW(s.moveEgo("av2", 0, 0, 0, 0), std::invalid_argument);
  EXPECT_THROW(s.moveEgo("av1", NAN, 0, 0, 0), std::invalid_argument);
}

TEST(SumoSession, AMissingConfigFailsClearly) {
  sumo::SessionParams p;
  p.binary = "sumo";
  p.config_file = "/nonexistent/x.sumocfg";
  p.step_length = 0.1;
  EXPECT_THROW(sumo::SumoSession s(p), std::runtime_error);
}

// TraCI on the port the run gives (its reserved block), not one libtraci finds free:
// two runs started at once were handed the same port and one waited for ever.
TEST(SumoSession, SumoListensOnTheGivenPortAndABadPortIsRefused) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  int port = 0;
  {  // a free port now (this test alone uses it)
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    socklen_t n = sizeof a;
    ASSERT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n), 0);
    port = ntohs(a.sin_port);
    ::close(fd);
  }
  sumo::SessionParams p = params(sc);
  p.port = port;
  sumo::SumoSession s(p);
  s.step();
  // SUMO holds that port: binding it again fails.
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<uint16_t>(port));
  EXPECT_NE(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  ::close(fd);
  for (int bad : {0, -2, 65536}) {
    sumo::SessionParams q = params(sc);
    q.port = bad;
    EXPECT_THROW(q.validate(), std::invalid_argument) << bad;
  }
}

TEST(SumoSession, SurroundingsComeFromOneContextSubscription) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  sumo::SumoSession s(params(sc));
  s.addEgo(ego("av1", sc.avs[0].route, 5.0, 0));
  s.step();
  s.subscribeSurroundings("av1", 150.0);
  for (int i = 0; i < 20; ++i) s.step();
  const auto sub = s.surroundings("av1");
  // The same vehicles, at the same places, as the one-by-one query around av1.
  const auto all = s.vehiclesNear(0, 0, 1e9, {});
  const auto ego = std::find_if(all.begin(), all.end(), [](const auto& v) { return v.id == "av1"; });
  ASSERT_NE(ego, all.end());
  ASSERT_FALSE(sub.empty());
  for (const auto& v : sub) {
    EXPECT_NE(v.id, "av1");
    const auto same = std::find_if(all.begin(), all.end(), [&](const auto& w) { return w.id == v.id; });
    ASSERT_NE(same, all.end());
    EXPECT_DOUBLE_EQ(v.x, same->x);
    EXPECT_DOUBLE_EQ(v.speed, same->speed);
    EXPECT_EQ(v.lane_id, same->lane_id);
  }
  EXPECT_TRUE(std::any_of(sub.begin(), sub.end(), [](const auto& v) { return v.id == "slow_ahead"; }));
}

// Scripted events on a SUMO vehicle (maps/curvy_road's slow_ahead, 8 m/s).
TEST(SumoSession, ScriptedSpeedChangesBrakeAtTheirRateAndHold) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  sumo::SumoSession s(params(sc));
  for (int i = 0; i < 20; ++i) s.step();
  const double v0 = s.vehicleSpeed("slow_ahead");
  ASSERT_GT(v0, 5.0);
  // A stop at 6 m/s^2: harder than its vType's decel (4.0), which SUMO would otherwise cap at.
  s.changeSpeed("slow_ahead", 0.0, 6.0);
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) {
    s.step();
    v.push_back(s.vehicleSpeed("slow_ahead"));
  }
  // Linear: the first steps lose 0.6 m/s each, and it stands from (v0 / 6) s on.
  EXPECT_NEAR(v0 - v[0], 0.6, 0.05);
  EXPECT_NEAR(v[0] - v[1], 0.6, 0.05);
  const int stop_step = static_cast<int>(std::ceil(v0 / 6.0 / 0.1));
  EXPECT_LT(v[stop_step + 1], 0.05);
  for (std::size_t i = stop_step + 2; i < v.size(); ++i) EXPECT_LT(v[i], 1e-6) << "step " << i;  // and stays
  for (std::size_t i = 1; i < v.size(); ++i) EXPECT_LE(v[i], v[i - 1] + 1e-9) << "step " << i;  // never speeds up
  // Speed up to 5 m/s at 1 m/s^2 (below its accel, 1.5), then hold.
  s.changeSpeed("slow_ahead", 5.0, 1.0);
  v.clear();
  for (int i = 0; i < 100; ++i) {
    s.step();
    v.push_back(s.vehicleSpeed("slow_ahead"));
  }
  EXPECT_NEAR(v[20], 2.1, 0.15);
  EXPECT_NEAR(v[70], 5.0, 0.05);
  EXPECT_NEAR(v[99], 5.0, 0.05);
  // Resume: its own driver again (up to its 9 m/s).
  s.resumeVehicle("slow_ahead");
  for (int i = 0; i < 30; ++i) s.step();
  const double v1 = s.vehicleSpeed("slow_ahead");
  EXPECT_GT(v1, 6.0);
  // A hard brake to a speed (lam_abort's L2): 7 m/s^2 down to 3 m/s, monotone, no step of
  // car-following acceleration between the ramp and the hold (SUMO hands the car back after slowDown).
  s.changeSpeed("slow_ahead", 3.0, 7.0);
  v.assign(1, v1);
  for (int i = 0; i < 40; ++i) {
    s.step();
    v.push_back(s.vehicleSpeed("slow_ahead"));
  }
  EXPECT_NEAR(v[0] - v[1], 0.7, 0.05);
  for (std::size_t i = 1; i < v.size(); ++i) EXPECT_LE(v[i], v[i - 1] + 1e-9) << "step " << i;
  EXPECT_NEAR(v.back(), 3.0, 1e-6);
  // Lane changes: a lane the edge does not have and unknown vehicles are errors.
  EXPECT_THROW(s.changeLane("slow_ahead", 5, 3.0), std::runtime_error);
  EXPECT_NO_THROW(s.changeLane("slow_ahead", 1, 3.0));
  EXPECT_THROW(s.changeSpeed("ghost", 0.0, 3.0), std::runtime_error);
  EXPECT_THROW(s.changeSpeed("slow_ahead", 0.0, -1.0), std::invalid_argument);
  EXPECT_THROW(s.resumeVehicle("ghost"), std::runtime_error);
}

TEST(Fleet, AvIdsAreParsedAndSelectedInScenarioOrder) {
  EXPECT_TRUE(sumo::parseAvIds("").empty());
  EXPECT_TRUE(sumo::parseAvIds("  ").empty());
  EXPECT_EQ(sumo::parseAvIds("av1"), (std::vector<std::string>{"av1"}));
  EXPECT_EQ(sumo::parseAvIds(" av3, av1 "), (std::vector<std::string>{"av3", "av1"}));
  EXPECT_THROW(sumo::parseAvIds("av1,,av2"), std::invalid_argument);
  EXPECT_THROW(sumo::parseAvIds("av1,"), std::invalid_argument);
  EXPECT_THROW(sumo::parseAvIds("av1,av1"), std::invalid_argument);
  const std::vector<std::string> scenario = {"av1", "av2", "av3"};
  EXPECT_EQ(sumo::selectAvs(scenario, {}), (std::vector<std::size_t>{0, 1, 2}));            // empty = all
  EXPECT_EQ(sumo::selectAvs(scenario, {"av3", "av1"}), (std::vector<std::size_t>{0, 2}));   // the scenario's order
  EXPECT_EQ(sumo::selectAvs(scenario, {"av2"}), (std::vector<std::size_t>{1}));
  try {
    sumo::selectAvs(scenario, {"av1", "av9"});
    FAIL() << "av9 is not in the scenario";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'av9'"), std::string::npos) << e.what();
  }
}

TEST(Fleet, EveryAvOfTenHasItsOwnColourNoneYellow) {
  for (std::size_t i = 0; i < 10; ++i) {
    const sumo::Rgba c = sumo::avColor(i);
    EXPECT_FALSE(c.r > 200 && c.g > 200 && c.b < 60) << i;  // SUMO's default vehicle colour is yellow
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(c, sumo::avColor(j)) << i << " vs " << j;
  }
  EXPECT_EQ(sumo::avColor(10), sumo::avColor(0));  // the palette repeats
}

TEST(Fleet, RealTimePacingWaitsOnlyWhenTheSimulationWouldRunAhead) {
  const sumo::RealTimePacer on(true), off(false);
  // Step to 2.0 s simulated, 1.75 s of wall time gone: wait 0.25 s.
  EXPECT_NEAR(on.waitBefore(2.0, 1.75), 0.25, 1e-12);
  // The stack is slower than real time (3 s wall for 2 s simulated): no wait.
  EXPECT_EQ(on.waitBefore(2.0, 3.0), 0.0);
  EXPECT_EQ(off.waitBefore(2.0, 0.0), 0.0);
  EXPECT_TRUE(on.enabled());
  EXPECT_FALSE(off.enabled());
}

// Two AVs in one SUMO (maps/curvy_road, headless): each in its own colour, the
// GUI calls fail clearly without a GUI, one leaves when it has arrived.
TEST(SumoSession, TwoAvsKeepTheirColoursAndTrackingNeedsTheGui) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  sumo::SumoSession s(params(sc));
  sumo::EgoSpec a = ego("av1", sc.avs[0].route, 5.0, 0);
  sumo::EgoSpec b = ego("av2", sc.avs[0].route, 30.0, 1);
  a.color = sumo::avColor(0);
  b.color = sumo::avColor(1);
  s.addEgo(a);
  s.addEgo(b);
  s.step();
  ASSERT_TRUE(s.hasVehicle("av1"));
  ASSERT_TRUE(s.hasVehicle("av2"));
  EXPECT_EQ(s.vehicleColor("av1"), sumo::avColor(0));
  EXPECT_EQ(s.vehicleColor("av2"), sumo::avColor(1));
  EXPECT_THROW(s.vehicleColor("ghost"), std::runtime_error);
  EXPECT_THROW(s.trackInGui("av1", 0.0), std::invalid_argument);
  EXPECT_THROW(s.trackInGui("av1", 800.0), std::runtime_error);  // headless sumo has no view
  // An arrived AV leaves the network (its surroundings subscription with it: SUMO
  // would quit on it); the other stays and is still moved.
  s.subscribeSurroundings("av1", 150.0);
  s.subscribeSurroundings("av2", 150.0);
  s.step();
  s.removeEgo("av2");
  s.step();
  s.step();
  EXPECT_FALSE(s.surroundings("av1").empty());
  EXPECT_FALSE(s.hasVehicle("av2"));
  EXPECT_TRUE(s.hasVehicle("av1"));
  EXPECT_THROW(s.moveEgo("av2", 0, 0, 0, 0), std::invalid_argument);
  EXPECT_THROW(s.removeEgo("av2"), std::invalid_argument);
}

// A scripted blinker (scenario.yaml events: signal) shows in the AV's surroundings
// for its duration and is gone after it (SUMO keeps a TraCI signal one step only).
TEST(SumoSession, ATurnSignalShowsForItsDurationOnly) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  sumo::SumoSession s(params(sc));
  s.addEgo(ego("av1", sc.avs[0].route, 5.0, 0));
  s.step();
  s.subscribeSurroundings("av1", 150.0);
  s.step();
  auto signalOf = [&](const std::string& id) {
    for (const auto& v : s.surroundings("av1"))
      if (v.id == id) return v.turn_signal;
    return -1;
  };
  ASSERT_EQ(signalOf("slow_ahead"), 0);  // alone in its lane on a straight: no blinker of its own
  EXPECT_THROW(s.setTurnSignal("slow_ahead", true, 0.0), std::invalid_argument);
  EXPECT_THROW(s.setTurnSignal("ghost", true, 1.0), std::runtime_error);
  s.setTurnSignal("slow_ahead", true, 1.0);  // left, 1 s = 10 steps
  for (int i = 0; i < 5; ++i) s.step();
  EXPECT_EQ(signalOf("slow_ahead"), 1);  // left, and still there after several steps
  s.setTurnSignal("slow_ahead", false, 0.5);  // a new one replaces it: right
  s.step();
  EXPECT_EQ(signalOf("slow_ahead"), 2);
  for (int i = 0; i < 10; ++i) s.step();
  EXPECT_EQ(signalOf("slow_ahead"), 0);  // 1 s later: over
}

// The warm-up runs SUMO alone; an ego given a depart time enters then, SUMO's
// own rule decides whether there is room, and `free` lets SUMO choose the place.
TEST(SumoSession, AnEgoEntersAtItsDepartTimeWhenItsPlaceIsFree) {
  const map::Scenario sc = map::loadScenario(std::string(COOPDRIVE_MAPS_DIR) + "/curvy_road");
  sumo::SumoSession s(params(sc));
  const double begin = s.time();
  s.runUntil(begin + 3.0);
  EXPECT_NEAR(s.time(), begin + 3.0, 1e-9);
  s.runUntil(begin + 1.0);  // already past: no-op
  EXPECT_NEAR(s.time(), begin + 3.0, 1e-9);
  EXPECT_THROW(s.runUntil(NAN), std::invalid_argument);
  // av0 stands at 5 m (moved there every step); av1 asks for the same place at 4 s.
  sumo::EgoSpec blocker = ego("av0", sc.avs[0].route, 5.0, 0);
  blocker.depart_speed = 0.0;
  s.addEgo(blocker);
  // (SUMO tries the vehicles of one depart edge in order and stops at the first
  // that finds no room, unless --eager-insert: av2 goes first.)
  sumo::EgoSpec any = ego("av2", sc.avs[0].route, 5.0, 2);
  any.depart_pos_word = "free";
  any.depart_time = begin + 4.0;
  s.addEgo(any);
  sumo::EgoSpec late = ego("av1", sc.avs[0].route, 5.0, 1);
  late.depart_time = begin + 4.0;
  s.addEgo(late);
  s.step();
  ASSERT_TRUE(s.hasVehicle("av0"));
  const map::HdMap m = map::HdMap::fromNetFile(sc.net_file);
  const map::Route route = m.route(sc.avs[0].route, 0, 2.0, 3);
  const auto hold = route.path->centreLine().position(5.0 - 2.3);
  const double yaw = route.path->centreLine().heading(5.0 - 2.3);
  while (s.time() < begin + 3.95) {
    EXPECT_FALSE(s.hasVehicle("av1")) << "before its depart time, t = " << s.time();
    EXPECT_FALSE(s.hasVehicle("av2")) << "before its depart time, t = " << s.time();
    s.moveEgo("av0", hold.x(), hold.y(), yaw, 0.0);
    s.step();
  }
  for (int i = 0; i < 30; ++i) {  // 3 s: av0 keeps standing on av1's place
    s.moveEgo("av0", hold.x(), hold.y(), yaw, 0.0);
    s.step();
    EXPECT_FALSE(s.hasVehicle("av1")) << "inserted onto a standing car at t = " << s.time();
  }
  ASSERT_TRUE(s.hasVehicle("av2"));  // `free`: SUMO found a place elsewhere on the lane
  const auto [lane, pos] = s.lanePosition("av2");
  EXPECT_EQ(lane, m.edge(sc.avs[0].route.front()).lanes.front());
  EXPECT_GT(std::abs(pos - 5.0), 4.6) << "av2 was put onto av0";
  s.removeEgo("av0");
  s.step();
  s.step();
  ASSERT_TRUE(s.hasVehicle("av1"));  // its place is free now
  EXPECT_NEAR(s.lanePosition("av1").second, 5.0, 10.0 * 0.1 * 2 + 1e-6);
  EXPECT_THROW(s.lanePosition("nobody"), std::runtime_error);
}

// depart_pos free: the middle of the longest stretch where the body fits with
// both gaps kept, never hanging back over the lane's start.
TEST(FreeDepartPos, TheMiddleOfTheLongestStretchThatFits) {
  using sumo::freeDepartPos;
  // An empty 100 m lane, a 5 m body: front from 5 to 100 m.
  EXPECT_NEAR(freeDepartPos({}, 100.0, 5.0, 2.5).value(), 52.5, 1e-12);
  // A 4 m car with its front at 30 m and one at 90 m (min gap 2.5 m each):
  // before the first: front 5 .. 30 - 4 - 2.5 = 23.5 (18.5 m); between: 30 + 2.5 + 5 = 37.5 .. 90 - 4 - 2.5
  // = 83.5 (46 m); after: 90 + 2.5 + 5 = 97.5 .. 100 (2.5 m). The middle one, in its middle.
  const std::vector<sumo::LaneOccupant> two = {{90.0, 4.0, 2.5}, {30.0, 4.0, 2.5}};  // any order
  EXPECT_NEAR(freeDepartPos(two, 100.0, 5.0, 2.5).value(), 60.5, 1e-12);
  // A queue with 3 m between cars: no stretch fits a 5 m body with 2.5 m gaps.
  std::vector<sumo::LaneOccupant> queue;
  for (double f = 4.0; f <= 100.0; f += 7.0) queue.push_back({f, 4.0, 2.5});
  EXPECT_FALSE(freeDepartPos(queue, 100.0, 5.0, 2.5).has_value());
  // A car near the lane's start: the body must not hang back over it.
  const double front = freeDepartPos({{12.0, 4.0, 2.5}}, 20.0, 5.0, 2.5).value_or(-1.0);
  EXPECT_TRUE(front < 0.0 || front >= 5.0) << front;
  EXPECT_THROW(freeDepartPos({}, 100.0, 0.0, 2.5), std::invalid_argument);
  EXPECT_THROW(freeDepartPos({}, 100.0, 5.0, -1.0), std::invalid_argument);
  EXPECT_THROW(freeDepartPos({{NAN, 4.0, 2.5}}, 100.0, 5.0, 2.5), std::invalid_argument);
}
