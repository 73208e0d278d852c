// The platoon logic (docs/platoon.md): parameters, the state machines over
// simulated cycles of several PlatoonLogic instances exchanging their
// outputs, and the platoon speed candidate worked by hand.
#include <gtest/gtest.h>

// STL
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "coopdrive/platoon/platoon.hpp"

using namespace coopdrive::platoon;

namespace {

const std::string kConfig = std::string(COOPDRIVE_CONFIG_DIR) + "/platoon.yaml";
constexpr double kDt = 0.1;       // [s] cycle
constexpr double kLimit = 13.89;  // [m/s] 50 km/h
const double kNaN = std::numeric_limits<double>::quiet_NaN();

Params params() { return loadParams(kConfig); }

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ---------------------------------------------------------------- harness
/// A car on one straight road: point mass, its platoon logic, and what the
/// others hold of its last platoon message.
struct Car {
  Car(const std::string& name, double front_s, double speed, const Params& p) : id(name), s(front_s), v(speed), logic(p) {}
  std::string id;
  double s = 0.0;  ///< [m] front bumper along the road
  double v = 0.0, a = 0.0;
  double length = 4.5;
  std::string lane = "L0";
  double route_end = 5000.0;  ///< [m] its route leaves the road here
  bool capable = true, desire = true, has_trajectory = false;
  bool sends_platoon = true;  ///< its platoon messages reach the others (CAMs always do)
  bool drives = true;         ///< integrate its kinematics
  bool obey_limit = true;     ///< its speed command is capped at the limit (the tactical's min)
  PlatoonLogic logic;
  Output out;
  // The last platoon message the others received.
  bool sent = false;
  int msg_k = 0;  ///< the cycle it was sent in (ages as whole cycles: exact)
  Output msg;
  std::vector<TrajectorySample> msg_trajectory;
};

struct World {
  Params p = params();
  std::vector<Car> cars;
  double now = 0.0;
  int k = 0;
  std::map<std::string, std::vector<Merger>> mergers;  ///< scripted, per ego

  Car& add(const std::string& id, double front_s, double speed) {
    cars.emplace_back(id, front_s, speed, p);
    return cars.back();
  }
  Car& car(const std::string& id) {
    for (Car& c : cars)
      if (c.id == id) return c;
    throw std::runtime_error("no car " + id);
  }
  /// Bumper gap from `e` to `o` (> 0 ahead), the node's convention.
  static double gap(const Car& e, const Car& o) {
    return o.s > e.s ? (o.s - o.length) - e.s : -((e.s - e.length) - o.s);
  }
  Peer peerOf(const Car& o, const Car& e) const {
    Peer x;
    x.id = o.id;
    x.cam_age = kDt;  // sent last cycle
    x.capable = o.capable;
    x.desire = o.desire;
    x.speed = o.v;
    x.accel = o.a;
    x.same_lane = o.lane == e.lane;
    x.gap = gap(e, o);
    x.common_route = std::max(0.0, std::min(o.route_end, e.route_end) - std::max(o.s, e.s));
    if (o.sent) {
      x.platoon_age = (k - o.msg_k) * kDt;
      x.platoon_id = o.msg.platoon_id;
      x.role = o.msg.role;
      x.position = o.msg.position;
      x.predecessor = o.msg.predecessor;
      x.follower = o.msg.follower;
      x.distance = o.msg.distance;
      x.trajectory = o.msg_trajectory;
    }
    return x;
  }
  /// The tactical in miniature: min(limit, platoon speed, the 1.8 s headway
  /// rule to the car ahead unless the platoon speed stands for it).
  double command(const Car& e) const {
    double v = e.obey_limit ? kLimit : std::numeric_limits<double>::infinity();
    if (e.out.speed > 0.0) v = std::min(v, e.out.speed);
    const Car* front = nullptr;
    for (const Car& o : cars)
      if (&o != &e && o.lane == e.lane && o.s > e.s && (front == nullptr || o.s < front->s)) front = &o;
    if (front != nullptr && front->id != e.out.speed_for)
      v = std::min(v, std::max(0.0, front->v + 0.3 * (gap(e, *front) - (4.0 + 1.8 * e.v))));
    return std::isfinite(v) ? v : kLimit;
  }
  void cycle() {
    now = ++k * kDt;
    std::vector<Input> ins;
    for (const Car& e : cars) {
      Input in;
      in.now = now;
      in.ego_id = e.id;
      in.ego_speed = e.v;
      in.speed_limit = kLimit;
      in.capable = e.capable;
      in.desire = e.desire;
      in.has_trajectory = e.has_trajectory;
      for (const Car& o : cars)
        if (&o != &e) in.peers.push_back(peerOf(o, e));
      const auto m = mergers.find(e.id);
      if (m != mergers.end()) in.mergers = m->second;
      ins.push_back(in);
    }
    for (std::size_t i = 0; i < cars.size(); ++i) cars[i].out = cars[i].logic.step(ins[i]);
    for (Car& c : cars) {
      if (c.out.platooning == PlatooningState::kNotInPlatoon || !c.sends_platoon) continue;
      c.sent = true;
      c.msg_k = k;
      c.msg = c.out;
      c.msg_trajectory.clear();
      if (c.out.message == MessageState::kPlatoonWithTrajectory)
        for (int j = 0; j <= 8; ++j)  // its plan: the present acceleration held for 4 s
          c.msg_trajectory.push_back({now + 0.5 * j, std::max(0.0, c.v + c.a * 0.5 * j)});
    }
    for (Car& c : cars) {
      if (!c.drives) continue;
      c.a = std::clamp(1.5 * (command(c) - c.v), -3.5, 2.0);  // first-order speed tracking, comfort limits
      c.v = std::max(0.0, c.v + c.a * kDt);
      c.s += c.v * kDt;
    }
  }
  void run(double seconds) {
    for (int i = 0, n = static_cast<int>(std::lround(seconds / kDt)); i < n; ++i) cycle();
  }
};

/// A two-car platoon: leader "l" ahead of follower "f" by `gap` [m], both at `speed`.
World twoCars(double gap, double speed) {
  World w;
  w.add("l", 300.0, speed);
  w.add("f", 300.0 - 4.5 - gap, speed);
  return w;
}

// ---------------------------------------------------------------- scripted single ego
/// The vehicle in front as the ego "f" knows it, its CAM only.
Peer front(double gap = 30.0, double speed = 10.0) {
  Peer x;
  x.id = "l";
  x.cam_age = 0.1;
  x.capable = x.desire = true;
  x.speed = speed;
  x.same_lane = true;
  x.gap = gap;
  x.common_route = 1000.0;
  return x;
}
/// ... and with its fresh platoon message as the leader that accepted "f".
Peer leaderOfF(double gap = 30.0, double speed = 10.0) {
  Peer x = front(gap, speed);
  x.platoon_age = 0.1;
  x.platoon_id = "l";
  x.role = Role::kLeader;
  x.position = 0;
  x.follower = "f";
  x.distance = DistanceState::kNormal;
  return x;
}
Input egoIn(double now, double speed, std::vector<Peer> peers) {
  Input in;
  in.now = now;
  in.ego_id = "f";
  in.ego_speed = speed;
  in.speed_limit = kLimit;
  in.capable = in.desire = true;
  in.peers = std::move(peers);
  return in;
}
/// "f" in a platoon behind "l" at t = 0.2 (FORMING at 0.1, accepted at 0.2).
PlatoonLogic followerInPlatoon() {
  PlatoonLogic f(params());
  EXPECT_EQ(f.step(egoIn(0.1, 10.0, {front()})).platooning, PlatooningState::kForming);
  EXPECT_EQ(f.step(egoIn(0.2, 10.0, {leaderOfF()})).platooning, PlatooningState::kInPlatoon);
  return f;
}

}  // namespace

// ================================================================ parameters
TEST(PlatoonParams, LoadsTheShippedConfig) {
  const Params p = params();
  EXPECT_DOUBLE_EQ(p.close_headway, 1.5);
  EXPECT_DOUBLE_EQ(p.gap_headway, 3.0);
  EXPECT_DOUBLE_EQ(p.normal_headway, 1.8);
  EXPECT_DOUBLE_EQ(p.max_brake, 3.0);
  EXPECT_DOUBLE_EQ(p.brake_horizon, 1.0);
  EXPECT_DOUBLE_EQ(p.min_common_route, 300.0);
  EXPECT_DOUBLE_EQ(p.trajectory_lookahead, 0.5);
  EXPECT_NO_THROW(p.validate());
}

TEST(PlatoonParams, AMissingKeyIsNamedWithTheFile) {
  // The shipped file without its gap_headway line.
  const std::string path = testing::TempDir() + "platoon_missing_key.yaml";
  {
    std::ifstream src(kConfig);
    std::ofstream dst(path);
    std::string line;
    while (std::getline(src, line))
      if (line.rfind("gap_headway:", 0) != 0) dst << line << "\n";
  }
  try {
    loadParams(path);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "gap_headway")) << e.what();
    EXPECT_TRUE(contains(e.what(), path)) << e.what();
  }
  EXPECT_THROW(loadParams(testing::TempDir() + "no_such_platoon.yaml"), std::runtime_error);
  std::remove(path.c_str());
}

TEST(PlatoonParams, ValidateNamesTheBadField) {
  struct Case {
    const char* field;
    void (*spoil)(Params&);
  };
  const Case cases[] = {
      {"close_headway", [](Params& p) { p.close_headway = p.normal_headway; }},
      {"gap_headway", [](Params& p) { p.gap_headway = 1.0; }},
      {"leave_common_route", [](Params& p) { p.leave_common_route = p.min_common_route; }},
      {"lost_timeout", [](Params& p) { p.lost_timeout = 0.1; }},
      {"brake_horizon", [](Params& p) { p.brake_horizon = 0.0; }},
      {"max_brake", [](Params& p) { p.max_brake = std::numeric_limits<double>::quiet_NaN(); }},
      {"max_form_gap", [](Params& p) { p.max_form_gap = std::numeric_limits<double>::infinity(); }},
      {"rejoin_hold", [](Params& p) { p.rejoin_hold = -1.0; }},
  };
  for (const Case& c : cases) {
    Params p = params();
    c.spoil(p);
    try {
      p.validate();
      ADD_FAILURE() << c.field << ": no throw";
    } catch (const std::invalid_argument& e) {
      EXPECT_TRUE(contains(e.what(), c.field)) << e.what();
    }
    EXPECT_THROW(PlatoonLogic{p}, std::invalid_argument) << c.field;
  }
}

TEST(PlatoonParams, EnumNames) {
  EXPECT_STREQ(toString(PlatooningState::kLeaving), "LEAVING");
  EXPECT_STREQ(toString(MessageState::kPlatoonWithTrajectory), "PLATOON_WITH_TRAJECTORY");
  EXPECT_STREQ(toString(DistanceState::kGap), "GAP");
  EXPECT_STREQ(toString(Role::kJoiner), "JOINER");
  EXPECT_STREQ(toString(static_cast<Role>(9)), "UNKNOWN");
}

// ================================================================ forming
TEST(PlatoonForming, TwoVehiclesFormAPlatoon) {
  World w = twoCars(60.0, 10.0);
  w.car("l").has_trajectory = true;
  Car &l = w.car("l"), &f = w.car("f");
  EXPECT_EQ(l.logic.last().platooning, PlatooningState::kNotInPlatoon);
  // Cycle 1: the rear vehicle initiates; the front one has heard nothing yet.
  w.cycle();
  EXPECT_EQ(f.out.platooning, PlatooningState::kForming);
  EXPECT_EQ(f.out.role, Role::kJoiner);
  EXPECT_EQ(f.out.predecessor, "l");
  EXPECT_EQ(f.out.platoon_id, "l");
  EXPECT_EQ(f.out.message, MessageState::kPlatoonNoTrajectory);
  EXPECT_TRUE(contains(f.out.last_transition, "NOT_IN_PLATOON->FORMING: joins l")) << f.out.last_transition;
  EXPECT_EQ(l.out.platooning, PlatooningState::kNotInPlatoon);
  EXPECT_EQ(l.out.message, MessageState::kCamOnly);
  // Cycle 2: the front one reads the joiner's message and leads.
  w.cycle();
  EXPECT_EQ(l.out.platooning, PlatooningState::kInPlatoon);
  EXPECT_EQ(l.out.role, Role::kLeader);
  EXPECT_EQ(l.out.platoon_id, "l");
  EXPECT_EQ(l.out.position, 0);
  EXPECT_EQ(l.out.follower, "f");
  EXPECT_EQ(l.out.distance, DistanceState::kNormal);
  EXPECT_EQ(l.out.members, (std::vector<std::string>{"l", "f"}));
  EXPECT_EQ(l.out.message, MessageState::kPlatoonWithTrajectory);
  EXPECT_EQ(l.out.last_transition, "NOT_IN_PLATOON->IN_PLATOON: leads, f joins");
  // It starts waiting for the joiner (the wait ramps up at leader_wait_rate).
  EXPECT_GT(l.out.speed, 0.0);
  EXPECT_LT(l.out.speed, kLimit);
  EXPECT_TRUE(l.out.speed_for.empty());
  EXPECT_EQ(f.out.platooning, PlatooningState::kForming);
  // Cycle 3: the joiner reads the acceptance (its inputs: the state before this cycle's motion).
  const double gap_in = World::gap(f, l), speed_in = f.v;
  w.cycle();
  EXPECT_EQ(f.out.platooning, PlatooningState::kInPlatoon);
  EXPECT_EQ(f.out.role, Role::kFollower);
  EXPECT_EQ(f.out.position, 1);
  EXPECT_EQ(f.out.distance, DistanceState::kClose);
  EXPECT_DOUBLE_EQ(f.out.headway_target, 1.5);
  EXPECT_EQ(f.out.members, (std::vector<std::string>{"l", "f"}));
  EXPECT_EQ(f.out.message, MessageState::kPlatoonNoTrajectory);  // f has no plan to send
  EXPECT_TRUE(contains(f.out.last_transition, "FORMING->IN_PLATOON: accepted by l")) << f.out.last_transition;
  EXPECT_TRUE(contains(f.out.last_transition, "NORMAL->CLOSE")) << f.out.last_transition;
  EXPECT_DOUBLE_EQ(f.out.last_transition_time, w.now);
  EXPECT_TRUE(f.out.predecessor_fresh);
  EXPECT_GT(f.out.speed, 0.0);
  EXPECT_EQ(f.out.speed_for, "l");
  EXPECT_TRUE(f.out.used_trajectory);  // l's plan covers now + 0.5 s
  EXPECT_NEAR(f.out.time_headway, gap_in / speed_in, 1e-9);  // ~60 m / 10 m/s
}

namespace {
struct Closing {
  double reached_at = -1.0;  ///< [s] spacing headway first within 1.5 +- 0.1 s
  double worst_after = 0.0;  ///< [s] largest |spacing headway - 1.5| after that
  double worst_last_10 = 0.0;///< [s] ... over the last 10 s
  double min_gap = 1e9;      ///< [m]
  double leader_speed_at_10 = 0.0;
  bool clamp_held = true;
};
/// 60 s of a follower closing from 100 m behind a leader at limit - 3.
Closing closeFrom100m(bool follower_obeys_limit) {
  World w = twoCars(100.0, kLimit - params().leader_wait_speed);
  w.car("l").has_trajectory = true;
  w.car("f").obey_limit = follower_obeys_limit;
  const Params p = w.p;
  Closing r;
  for (int i = 0; i < 600; ++i) {
    const double v_in = w.car("f").v;
    w.cycle();
    const Car &l = w.car("l"), &f = w.car("f");
    // The braking clamp, every cycle: never more than max_brake over brake_horizon.
    if (f.out.speed > 0.0 && f.out.speed < v_in - p.max_brake * p.brake_horizon - 1e-9) r.clamp_held = false;
    const double g = World::gap(f, l);
    r.min_gap = std::min(r.min_gap, g);
    // The time headway gap / v (the spacing policy: gap = max(4 m, 1.5 s * v)).
    const double err = std::abs(g / f.v - 1.5);
    if (std::abs(w.now - 10.0) < 1e-6) r.leader_speed_at_10 = l.out.speed;
    if (r.reached_at < 0.0 && f.out.distance == DistanceState::kClose && err <= 0.1) r.reached_at = w.now;
    if (r.reached_at > 0.0) r.worst_after = std::max(r.worst_after, err);
    if (w.now > 50.0) r.worst_last_10 = std::max(r.worst_last_10, err);
  }
  // The leader is back at its limit less the headroom for its one follower.
  EXPECT_NEAR(w.car("l").v, kLimit - params().platoon_headroom, 0.05);
  return r;
}
}  // namespace

TEST(PlatoonForming, FollowerClosesFrom100mTo1p5sWithin30s) {
  // The follower's speed candidate alone drives it (a point mass with comfort limits: the spec's test);
  // the leader drives at its own candidate: limit - 3 while the follower closes, then the limit.
  const Closing r = closeFrom100m(false);
  std::printf("[ measured ] candidate only: 1.5 s +- 0.1 at t = %.1f s, worst after %.3f s, last 10 s %.3f s, "
              "min gap %.1f m\n", r.reached_at, r.worst_after, r.worst_last_10, r.min_gap);
  EXPECT_LT(r.leader_speed_at_10, kLimit - 1.0);  // it waits for the follower closing from afar
  EXPECT_TRUE(r.clamp_held);
  ASSERT_GT(r.reached_at, 0.0);
  EXPECT_LE(r.reached_at, 30.0);
  EXPECT_LE(r.worst_after, 0.15);   // the leader's step back to its limit pulls the spacing a little open
  EXPECT_LE(r.worst_last_10, 0.1);  // and it settles again
  EXPECT_GT(r.min_gap, 15.0);
  // The same with the follower held to the speed limit too (the tactical's min): closing at 3 m/s.
  const Closing q = closeFrom100m(true);
  std::printf("[ measured ] capped at the limit: 1.5 s +- 0.1 at t = %.1f s, worst after %.3f s, last 10 s %.3f s\n",
              q.reached_at, q.worst_after, q.worst_last_10);
  ASSERT_GT(q.reached_at, 0.0);
  EXPECT_LE(q.reached_at, 40.0);
  EXPECT_LE(q.worst_last_10, 0.1);
  EXPECT_TRUE(q.clamp_held);
}

TEST(PlatoonForming, ThreeVehiclesKnowTheWholePlatoon) {
  World w;
  w.add("l", 300.0, 10.0);
  w.add("f1", 270.0, 10.0);
  w.add("f2", 240.0, 10.0);
  w.run(3.0);
  const std::vector<std::string> all = {"l", "f1", "f2"};
  const Car &l = w.car("l"), &f1 = w.car("f1"), &f2 = w.car("f2");
  for (const Car* c : {&l, &f1, &f2}) {
    EXPECT_EQ(c->out.platooning, PlatooningState::kInPlatoon) << c->id;
    EXPECT_EQ(c->out.members, all) << c->id;
    EXPECT_EQ(c->out.platoon_id, "l") << c->id;
  }
  EXPECT_EQ(l.out.position, 0);
  EXPECT_EQ(f1.out.position, 1);
  EXPECT_EQ(f2.out.position, 2);
  EXPECT_EQ(l.out.role, Role::kLeader);
  EXPECT_EQ(f1.out.role, Role::kFollower);
  EXPECT_EQ(f2.out.role, Role::kFollower);
  EXPECT_EQ(f1.out.predecessor, "l");
  EXPECT_EQ(f1.out.follower, "f2");
  EXPECT_EQ(f2.out.predecessor, "f1");
  EXPECT_TRUE(f2.out.follower.empty());
  EXPECT_EQ(f2.out.speed_for, "f1");
}

// Four cars at the limit, 40 m apart: every member waits for its follower (a middle one that
// slows falls behind its own predecessor, which then waits for it), so the tail closes too.
TEST(PlatoonForming, AStringAtTheLimitClosesToItsTail) {
  World w;
  w.add("l", 400.0, kLimit);
  w.add("f1", 355.5, kLimit);
  w.add("f2", 311.0, kLimit);
  w.add("f3", 266.5, kLimit);
  w.run(60.0);
  for (const char* id : {"f1", "f2", "f3"}) {
    const Car& f = w.car(id);
    const Car& p = w.car(f.out.predecessor);
    EXPECT_EQ(f.out.platooning, PlatooningState::kInPlatoon) << id;
    EXPECT_NEAR(World::gap(f, p) / f.v, 1.5, 0.1) << id;
  }
  // The leader back at its limit less the headroom for the three behind it (each follower can still
  // close a small error by itself).
  EXPECT_NEAR(w.car("l").v, kLimit - 3.0 * params().platoon_headroom, 0.2);
}

TEST(PlatoonForming, EachCriterionViolatedPreventsForming) {
  struct Case {
    const char* what;
    void (*spoil)(Input&);
  };
  const Case cases[] = {
      {"none (control)", [](Input&) {}},
      {"other lane", [](Input& in) { in.peers[0].same_lane = false; }},
      {"too far", [](Input& in) { in.peers[0].gap = 151.0; }},
      {"behind", [](Input& in) { in.peers[0].gap = -20.0; }},
      {"not seen", [](Input& in) { in.peers[0].gap = std::numeric_limits<double>::quiet_NaN(); }},
      {"short common route", [](Input& in) { in.peers[0].common_route = 299.0; }},
      {"speed difference", [](Input& in) { in.peers[0].speed = in.ego_speed + 5.1; }},
      {"peer no desire", [](Input& in) { in.peers[0].desire = false; }},
      {"peer not capable", [](Input& in) { in.peers[0].capable = false; }},
      {"peer has another follower",
       [](Input& in) {
         in.peers[0].platoon_age = 0.1;
         in.peers[0].platoon_id = "l";
         in.peers[0].role = Role::kLeader;
         in.peers[0].follower = "x";
       }},
      {"peer leaving",
       [](Input& in) {
         in.peers[0].platoon_age = 0.1;
         in.peers[0].role = Role::kLeaver;
       }},
      {"stale CAM", [](Input& in) { in.peers[0].cam_age = params().cam_timeout + 0.1; }},
      {"another vehicle between", [](Input& in) { in.peers[0].others_between = true; }},
      {"ego no desire", [](Input& in) { in.desire = false; }},
      {"ego not capable", [](Input& in) { in.capable = false; }},
      {"nearer non-platooning peer ahead",
       [](Input& in) {
         Peer n = in.peers[0];
         n.id = "n";
         n.gap = 20.0;
         n.desire = false;
         in.peers.push_back(n);
       }},
  };
  for (const Case& c : cases) {
    PlatoonLogic f(params());
    bool formed = false;
    for (int i = 1; i <= 20; ++i) {
      Input in = egoIn(0.1 * i, 10.0, {front(149.0, 14.9)});  // just inside gap and speed difference
      c.spoil(in);
      formed = formed || f.step(in).platooning != PlatooningState::kNotInPlatoon;
    }
    EXPECT_EQ(formed, std::string(c.what) == "none (control)") << c.what;
  }
}

TEST(PlatoonForming, AcceptedPeerWithTheEgoAsFollowerMayBeJoined) {
  PlatoonLogic f(params());
  Peer l = leaderOfF();  // it already names f as its follower
  EXPECT_EQ(f.step(egoIn(0.1, 10.0, {l})).platooning, PlatooningState::kForming);
}

TEST(PlatoonForming, FormingTimesOutThenHoldsBeforeRetrying) {
  const Params p = params();
  PlatoonLogic f(p);
  // l never sends a platoon message: it does not accept.
  ASSERT_EQ(f.step(egoIn(0.1, 10.0, {front()})).platooning, PlatooningState::kForming);
  for (int i = 2; i <= 100; ++i)  // up to t = 10.0: FORMING for 9.9 s
    ASSERT_EQ(f.step(egoIn(0.1 * i, 10.0, {front()})).platooning, PlatooningState::kForming) << i;
  f.step(egoIn(10.1, 10.0, {front()}));  // 10.0 s: at the boundary
  const Output o = f.step(egoIn(10.2, 10.0, {front()}));
  EXPECT_EQ(o.platooning, PlatooningState::kNotInPlatoon);
  EXPECT_TRUE(contains(o.last_transition, "FORMING->NOT_IN_PLATOON: no acceptance from l in 10.0 s")) << o.last_transition;
  const double out_at = o.last_transition_time;
  // No new attempt with l for rejoin_hold, then it tries again.
  int k = 103;
  for (; 0.1 * k < out_at + p.rejoin_hold - 0.05; ++k)
    ASSERT_EQ(f.step(egoIn(0.1 * k, 10.0, {front()})).platooning, PlatooningState::kNotInPlatoon) << 0.1 * k;
  EXPECT_EQ(f.step(egoIn(0.1 * (k + 1), 10.0, {front()})).platooning, PlatooningState::kForming);
}

TEST(PlatoonForming, JoinerGivesUpWhenItsPredecessorTakesAnother) {
  PlatoonLogic f(params());
  ASSERT_EQ(f.step(egoIn(0.1, 10.0, {front()})).platooning, PlatooningState::kForming);
  Peer l = leaderOfF();
  l.follower = "x";
  const Output& o = f.step(egoIn(0.2, 10.0, {l}));
  EXPECT_EQ(o.platooning, PlatooningState::kNotInPlatoon);
  EXPECT_TRUE(contains(o.last_transition, "l accepted x")) << o.last_transition;
}

// ================================================================ distance: GAP for a merger
TEST(PlatoonDistance, MergerOpensTheGapBeforeItEntersAndCloseReturnsAfterTheHold) {
  World w = twoCars(20.0, 10.0);
  w.run(20.0);
  Car &l = w.car("l"), &f = w.car("f");
  ASSERT_EQ(f.out.distance, DistanceState::kClose);
  const double pred_gap = World::gap(f, l);
  // A merger beyond the predecessor (in the lane ahead of it) is no reason for a gap.
  w.mergers["f"] = {{"car9", pred_gap + 6.0, true}};
  w.cycle();
  EXPECT_EQ(f.out.distance, DistanceState::kClose);
  // car7 blinks towards the lane beside the gap: GAP before it changes in.
  w.mergers["f"] = {{"car7", pred_gap - 8.0, false}};
  w.cycle();
  EXPECT_EQ(f.out.distance, DistanceState::kGap);
  EXPECT_DOUBLE_EQ(f.out.headway_target, 3.0);
  EXPECT_EQ(f.out.last_transition, "CLOSE->GAP: car7 merging");
  EXPECT_LT(f.out.speed, l.v);  // it drops back
  // The follower opens towards 3.0 s while car7 waits beside it.
  w.run(40.0);
  const double spacing = World::gap(f, l) / f.v;
  std::printf("[ measured ] GAP spacing headway after 40 s: %.2f s\n", spacing);
  EXPECT_NEAR(spacing, 3.0, 0.15);
  // car7 is in, between the two: still GAP.
  w.mergers["f"] = {{"car7", World::gap(f, l) / 2.0, true}};
  w.run(3.0);
  EXPECT_EQ(f.out.distance, DistanceState::kGap);
  // car7 left the gap: GAP is held for gap_hold_time (2.0 s), then CLOSE.
  w.mergers["f"].clear();
  w.cycle();
  const double gone_at = w.now;
  while (w.now < gone_at + 1.95) {
    w.cycle();
    ASSERT_EQ(f.out.distance, DistanceState::kGap) << w.now - gone_at;
  }
  w.run(0.2);
  EXPECT_EQ(f.out.distance, DistanceState::kClose);
  EXPECT_DOUBLE_EQ(f.out.headway_target, 1.5);
  EXPECT_EQ(f.out.last_transition, "GAP->CLOSE: car7 gone for 2.0 s");
}

TEST(PlatoonDistance, StalePredecessorMessagesGiveNormalThenLeaving) {
  World w = twoCars(20.0, 10.0);
  w.run(10.0);
  Car &l = w.car("l"), &f = w.car("f");
  ASSERT_EQ(f.out.distance, DistanceState::kClose);
  // l's platoon messages stop reaching f (its CAMs still do).
  l.sends_platoon = false;
  const int last_k = l.msg_k;
  for (int age = w.k - last_k + 1; age <= 31; ++age) {  // age in cycles of the last message f holds
    w.cycle();
    if (age <= 5) {
      ASSERT_EQ(f.out.distance, DistanceState::kClose) << age;
    }
    if (age == 6) {
      EXPECT_EQ(f.out.distance, DistanceState::kNormal);
      EXPECT_FALSE(f.out.predecessor_fresh);
      EXPECT_DOUBLE_EQ(f.out.speed, 0.0);
      EXPECT_TRUE(f.out.speed_for.empty());
      EXPECT_DOUBLE_EQ(f.out.headway_target, 1.8);
      EXPECT_EQ(f.out.last_transition, "CLOSE->NORMAL: l messages 0.6 s old");
    }
    if (age <= 30) {
      ASSERT_EQ(f.out.platooning, PlatooningState::kInPlatoon) << age;
    }
  }
  EXPECT_EQ(f.out.platooning, PlatooningState::kLeaving);
  EXPECT_EQ(f.out.role, Role::kLeaver);
  EXPECT_EQ(f.out.distance, DistanceState::kNormal);
  EXPECT_EQ(f.out.message, MessageState::kPlatoonNoTrajectory);
  EXPECT_DOUBLE_EQ(f.out.speed, 0.0);
  EXPECT_EQ(f.out.last_transition, "IN_PLATOON->LEAVING: l messages lost (3.1 s)");
  const double leaving_at = w.now;
  while (w.now < leaving_at + 1.95) {
    w.cycle();
    ASSERT_EQ(f.out.platooning, PlatooningState::kLeaving);
  }
  w.run(0.2);
  EXPECT_EQ(f.out.platooning, PlatooningState::kNotInPlatoon);
  EXPECT_EQ(f.out.message, MessageState::kCamOnly);
  EXPECT_TRUE(f.out.members.empty());
  // The leader dropped its leaving follower and is alone.
  EXPECT_EQ(l.out.platooning, PlatooningState::kNotInPlatoon);
}

TEST(PlatoonDistance, FreshAgainBeforeLostReturnsToClose) {
  PlatoonLogic f = followerInPlatoon();
  Peer l = leaderOfF();
  l.platoon_age = 0.8;  // stale
  EXPECT_EQ(f.step(egoIn(0.3, 10.0, {l})).distance, DistanceState::kNormal);
  EXPECT_DOUBLE_EQ(f.last().speed, 0.0);
  l.platoon_age = 0.1;
  const Output& o = f.step(egoIn(0.4, 10.0, {l}));
  EXPECT_EQ(o.distance, DistanceState::kClose);
  EXPECT_EQ(o.platooning, PlatooningState::kInPlatoon);
  EXPECT_GT(o.speed, 0.0);
  EXPECT_EQ(o.last_transition, "NORMAL->CLOSE: following l (messages fresh)");
}

// ================================================================ leaving
TEST(PlatoonLeaving, RoutesDivergeTheFollowerLeaves) {
  PlatoonLogic f = followerInPlatoon();
  Peer l = leaderOfF();
  l.common_route = 40.0;
  const Output& o = f.step(egoIn(0.3, 10.0, {l}));
  EXPECT_EQ(o.platooning, PlatooningState::kLeaving);
  EXPECT_EQ(o.role, Role::kLeaver);
  EXPECT_EQ(o.last_transition, "IN_PLATOON->LEAVING: routes diverge (40 m common); CLOSE->NORMAL: leaving");
  EXPECT_DOUBLE_EQ(o.speed, 0.0);
  // 50 m is still enough to stay.
  PlatoonLogic g = followerInPlatoon();
  l.common_route = 50.0;
  EXPECT_EQ(g.step(egoIn(0.3, 10.0, {l})).platooning, PlatooningState::kInPlatoon);
}

TEST(PlatoonLeaving, InTheWorldTheLeaderIsAloneAfterTheFollowerTurnsOff) {
  World w = twoCars(20.0, 10.0);
  w.car("f").route_end = 650.0;  // f turns off at 650 m (350 m shared at the start); l goes on
  w.run(3.0);
  ASSERT_EQ(w.car("f").out.platooning, PlatooningState::kInPlatoon);
  std::string f_leaves, l_alone;
  for (int i = 0; i < 400; ++i) {
    w.cycle();
    if (f_leaves.empty() && w.car("f").out.platooning == PlatooningState::kLeaving) f_leaves = w.car("f").out.last_transition;
    if (l_alone.empty() && w.car("l").out.platooning == PlatooningState::kNotInPlatoon) l_alone = w.car("l").out.last_transition;
  }
  EXPECT_TRUE(contains(f_leaves, "IN_PLATOON->LEAVING: routes diverge (")) << f_leaves;  // just below 50 m
  EXPECT_TRUE(contains(l_alone, "follower f dropped: leaves")) << l_alone;
  EXPECT_TRUE(contains(l_alone, "IN_PLATOON->NOT_IN_PLATOON: no follower")) << l_alone;
  EXPECT_EQ(w.car("f").out.platooning, PlatooningState::kNotInPlatoon);  // and no re-forming: 0 m common
}

TEST(PlatoonLeaving, LosingDesireLeavesAndTheVehicleLeftIsHeldOff) {
  const Params p = params();
  PlatoonLogic f = followerInPlatoon();
  Input in = egoIn(0.3, 10.0, {leaderOfF()});
  in.desire = false;
  const Output& o = f.step(in);
  EXPECT_EQ(o.platooning, PlatooningState::kLeaving);
  EXPECT_TRUE(contains(o.last_transition, "IN_PLATOON->LEAVING: no desire")) << o.last_transition;
  // With the desire back, LEAVING still runs its leaving_time; then no forming with l for rejoin_hold.
  double t = 0.3;
  while (f.last().platooning != PlatooningState::kNotInPlatoon) f.step(egoIn(t += 0.1, 10.0, {front()}));
  EXPECT_NEAR(f.last().last_transition_time - 0.3, p.leaving_time, 0.15);
  EXPECT_EQ(f.last().last_transition, "LEAVING->NOT_IN_PLATOON: left l");
  while (t < 0.3 + p.leaving_time + p.rejoin_hold - 0.05)
    ASSERT_EQ(f.step(egoIn(t += 0.1, 10.0, {front()})).platooning, PlatooningState::kNotInPlatoon) << t;
  EXPECT_EQ(f.step(egoIn(t + 0.2, 10.0, {front()})).platooning, PlatooningState::kForming);
}

TEST(PlatoonLeaving, LeaderDropsAFollowerWhoseMessagesAreLost) {
  World w = twoCars(20.0, 10.0);
  w.run(3.0);
  ASSERT_EQ(w.car("l").out.platooning, PlatooningState::kInPlatoon);
  w.car("f").sends_platoon = false;
  const int last_k = w.car("f").msg_k;
  while (w.k - last_k < 31) {  // up to its last message 3.0 s old
    ASSERT_EQ(w.car("l").out.platooning, PlatooningState::kInPlatoon);
    w.cycle();
  }
  EXPECT_EQ(w.car("l").out.platooning, PlatooningState::kNotInPlatoon);
  EXPECT_TRUE(contains(w.car("l").out.last_transition, "follower f dropped: messages lost")) << w.car("l").out.last_transition;
}

TEST(PlatoonLeaving, TailMemberDropsItsFollowerButStays) {
  World w;
  w.add("l", 300.0, 10.0);
  w.add("f1", 270.0, 10.0);
  w.add("f2", 240.0, 10.0);
  w.run(3.0);
  ASSERT_EQ(w.car("f1").out.follower, "f2");
  w.car("f2").desire = false;
  w.run(1.0);
  EXPECT_EQ(w.car("f2").out.platooning, PlatooningState::kLeaving);
  EXPECT_EQ(w.car("f1").out.platooning, PlatooningState::kInPlatoon);
  EXPECT_TRUE(w.car("f1").out.follower.empty());
  EXPECT_EQ(w.car("f1").out.members, (std::vector<std::string>{"l", "f1"}));
  EXPECT_EQ(w.car("l").out.members, (std::vector<std::string>{"l", "f1"}));
}

// ================================================================ the speed candidate
TEST(PlatoonSpeed, FeedForwardFromThePlannedTrajectoryWhenItCoversNowPlusLookahead) {
  PlatoonLogic f = followerInPlatoon();
  Peer l = leaderOfF(30.0, 10.0);
  l.accel = 1.0;
  l.trajectory = {{0.0, 10.0}, {0.5, 10.0}, {1.3, 12.0}};
  // now 0.3: v_ff at 0.8 = 10 + (0.3 / 0.8) * 2 = 10.75; desired gap max(4, 1.5 * 10) = 15 m;
  // v = 10.75 + 0.3 * (30 - 15) = 15.25 (below the cap 10.75 + max_catch_up).
  const double cap = params().max_catch_up;
  Output o = f.step(egoIn(0.3, 10.0, {l}));
  EXPECT_TRUE(o.used_trajectory);
  EXPECT_NEAR(o.speed, std::min(15.25, 10.75 + cap), 1e-9);
  EXPECT_EQ(o.speed_for, "l");
  // Too short (ends before 0.9): the CAM's speed + accel * 0.5 = 10.5, v = 10.5 + 4.5 (or the cap).
  l.trajectory = {{0.0, 10.0}, {0.8, 12.0}};
  o = f.step(egoIn(0.4, 10.0, {l}));
  EXPECT_FALSE(o.used_trajectory);
  EXPECT_NEAR(o.speed, std::min(15.0, 10.5 + cap), 1e-9);
  // Stale (all in the past), or not in time order: the CAM again.
  l.trajectory = {{-3.0, 20.0}, {-1.0, 20.0}};
  o = f.step(egoIn(0.5, 10.0, {l}));
  EXPECT_FALSE(o.used_trajectory);
  EXPECT_NEAR(o.speed, std::min(15.0, 10.5 + cap), 1e-9);
  l.trajectory = {{0.0, 20.0}, {2.0, 20.0}, {1.0, 20.0}};
  EXPECT_FALSE(f.step(egoIn(0.6, 10.0, {l})).used_trajectory);
}

TEST(PlatoonSpeed, BrakingClampAndCatchUpLimit) {
  const Params p = params();
  {
    // Ego 14 m/s, 8 m behind a predecessor at 10 m/s: desired 4 + 1.5 * 14 = 25 m,
    // v = 10 + 0.3 * (8 - 25) = 4.9, below 14 - 3 * 1.0 = 11: the clamp gives 11.
    PlatoonLogic f = followerInPlatoon();
    EXPECT_NEAR(f.step(egoIn(0.3, 14.0, {leaderOfF(8.0, 10.0)})).speed, 11.0, 1e-9);
  }
  {
    // 100 m behind at the same speed: 10 + 0.3 * 85 = 35.5, capped at 10 + max_catch_up.
    PlatoonLogic f = followerInPlatoon();
    EXPECT_NEAR(f.step(egoIn(0.3, 10.0, {leaderOfF(100.0, 10.0)})).speed, 10.0 + p.max_catch_up, 1e-9);
  }
  {
    // Closer than the standstill gap: an emergency, the candidate is withdrawn for the tactical's own rule.
    PlatoonLogic f = followerInPlatoon();
    const Output& o = f.step(egoIn(0.3, 10.0, {leaderOfF(3.0, 5.0)}));
    EXPECT_DOUBLE_EQ(o.speed, 0.0);
    EXPECT_TRUE(o.speed_for.empty());
  }
  // Over a grid of situations the candidate never asks more than max_brake over brake_horizon.
  PlatoonLogic f = followerInPlatoon();
  double t = 0.2;
  int checked = 0;
  for (double v_ego = 0.0; v_ego <= 30.0; v_ego += 2.5)
    for (double v_pred = 0.0; v_pred <= 30.0; v_pred += 2.5)
      for (double gap = 4.0; gap <= 120.0; gap += 7.0) {
        Peer l = leaderOfF(gap, v_pred);
        l.accel = -6.0;
        const Output& o = f.step(egoIn(t += 0.1, v_ego, {l}));
        ASSERT_EQ(o.platooning, PlatooningState::kInPlatoon);
        if (o.speed > 0.0) {
          ++checked;
          ASSERT_GE(o.speed, v_ego - p.max_brake * p.brake_horizon - 1e-9) << v_ego << " " << v_pred << " " << gap;
          ASSERT_LE(o.speed, std::max(v_ego - p.max_brake * p.brake_horizon, std::max(0.0, v_pred - 3.0) + p.max_catch_up) + 1e-9);
        }
      }
  EXPECT_GT(checked, 1000);
}

TEST(PlatoonSpeed, TimeHeadwayIsMeasuredAndNaNWhenSlow) {
  PlatoonLogic f = followerInPlatoon();
  EXPECT_NEAR(f.step(egoIn(0.3, 10.0, {leaderOfF(25.0)})).time_headway, 2.5, 1e-12);  // 25 m / 10 m/s
  EXPECT_TRUE(std::isnan(f.step(egoIn(0.4, 0.4, {leaderOfF(25.0)})).time_headway));
  PlatoonLogic alone(params());
  EXPECT_TRUE(std::isnan(alone.step(egoIn(0.1, 10.0, {})).time_headway));
}

TEST(PlatoonSpeed, LeaderWaitsForAFarFollowerOnly) {
  const Params p = params();
  // A leader with one follower drives platoon_headroom below its limit; the waits come on top.
  const double base = kLimit - p.platoon_headroom;
  PlatoonLogic l(p);
  Peer f;
  f.id = "f";
  f.cam_age = 0.1;
  f.capable = f.desire = true;
  f.speed = kLimit;  // held by the limit: it cannot close on its own
  f.same_lane = true;
  f.gap = -60.0;
  f.common_route = 1000.0;
  f.platoon_age = 0.1;
  f.platoon_id = "l";
  f.role = Role::kJoiner;
  f.predecessor = "l";
  Input in = egoIn(0.1, 10.0, {f});
  in.ego_id = "l";
  EXPECT_EQ(l.step(in).role, Role::kLeader);
  // The wait ramps at leader_wait_rate: 0.1 s later it is 0.1 * rate, long after the whole of it.
  in.now = 0.2;
  EXPECT_NEAR(l.step(in).speed, base - 0.1 * p.leader_wait_rate, 1e-9);
  in.now = 100.0;
  EXPECT_DOUBLE_EQ(l.step(in).speed, base - p.leader_wait_speed);
  // A follower at 1.5 * 13.89 = 20.8 m (or closer) is where it should be: no wait.
  f.role = Role::kFollower;
  f.distance = DistanceState::kClose;
  f.gap = -15.0;
  in.peers = {f};
  in.now = 200.0;
  EXPECT_DOUBLE_EQ(l.step(in).speed, base);
  in.peers[0].gap = -20.0;
  in.now = 300.0;
  EXPECT_DOUBLE_EQ(l.step(in).speed, base);
  // 5 m behind its spacing is within leader_wait_start: its own business, no wait.
  in.peers[0].gap = -(1.5 * kLimit + 5.0);
  in.now = 400.0;
  EXPECT_DOUBLE_EQ(l.step(in).speed, base);
  // 12 m behind: leader_wait_gain * 12 below the limit, and on down to leader_wait_stop (5 m: still).
  in.peers[0].gap = -(1.5 * kLimit + 12.0);
  in.now = 410.0;
  EXPECT_NEAR(l.step(in).speed, base - std::min(p.leader_wait_speed, p.leader_wait_gain * 12.0), 1e-9);
  in.peers[0].gap = -(1.5 * kLimit + 5.0);
  in.now = 420.0;
  EXPECT_NEAR(l.step(in).speed, base - p.leader_wait_gain * 5.0, 1e-9);
  in.peers[0].gap = -(1.5 * kLimit + 0.5);
  in.now = 430.0;
  EXPECT_DOUBLE_EQ(l.step(in).speed, base);
  // 30 m behind: at most leader_wait_speed.
  in.peers[0].gap = -(1.5 * kLimit + 30.0);
  in.now = 500.0;
  EXPECT_DOUBLE_EQ(l.step(in).speed, base - p.leader_wait_speed);
  // The same gap but the follower below the limit (braking after the ego, or accelerating back): it
  // closes by itself, the ego does not pass its transient on.
  in.peers[0].speed = kLimit - 1.0;
  in.now = 550.0;
  EXPECT_DOUBLE_EQ(l.step(in).speed, base);
  in.peers[0].speed = kLimit;
  in.peers[0].accel = -1.5;  // braking
  in.now = 560.0;
  EXPECT_DOUBLE_EQ(l.step(in).speed, base);
  in.peers[0].accel = 0.0;
  in.now = 570.0;
  EXPECT_DOUBLE_EQ(l.step(in).speed, base - p.leader_wait_speed);
  // In GAP its target is 3.0 s: 41.7 m is where it should be.
  in.peers[0].distance = DistanceState::kGap;
  in.peers[0].gap = -3.0 * kLimit;
  in.now = 600.0;
  EXPECT_DOUBLE_EQ(l.step(in).speed, base);
  // Not seen (gap unknown): nothing to wait for.
  in.peers[0].gap = std::numeric_limits<double>::quiet_NaN();
  in.now = 700.0;
  EXPECT_DOUBLE_EQ(l.step(in).speed, base);
}

// ================================================================ messages
TEST(PlatoonMessage, StatesFollowPlatooningAndTrajectory) {
  PlatoonLogic f(params());
  Input in = egoIn(0.1, 10.0, {front()});
  in.has_trajectory = true;
  EXPECT_EQ(f.step(in).message, MessageState::kPlatoonNoTrajectory);  // FORMING
  in.now = 0.2;
  in.peers = {leaderOfF()};
  EXPECT_EQ(f.step(in).message, MessageState::kPlatoonWithTrajectory);
  in.now = 0.3;
  in.has_trajectory = false;
  EXPECT_EQ(f.step(in).message, MessageState::kPlatoonNoTrajectory);
  PlatoonLogic alone(params());
  EXPECT_EQ(alone.step(egoIn(0.1, 10.0, {})).message, MessageState::kCamOnly);
}

// ================================================================ bad input
TEST(PlatoonBadInput, NonFinitePeersAreIgnored) {
  const double nan = kNaN;
  struct Case {
    const char* what;
    void (*spoil)(Peer&);
  };
  const Case cases[] = {
      {"speed NaN", [](Peer& x) { x.speed = std::numeric_limits<double>::quiet_NaN(); }},
      {"accel inf", [](Peer& x) { x.accel = std::numeric_limits<double>::infinity(); }},
      {"cam_age NaN", [](Peer& x) { x.cam_age = std::numeric_limits<double>::quiet_NaN(); }},
      {"gap inf", [](Peer& x) { x.gap = std::numeric_limits<double>::infinity(); }},
      {"common_route inf", [](Peer& x) { x.common_route = std::numeric_limits<double>::infinity(); }},
      {"platoon_age NaN", [](Peer& x) { x.platoon_age = std::numeric_limits<double>::quiet_NaN(); }},
      {"trajectory NaN", [](Peer& x) { x.trajectory = {{0.0, 10.0}, {std::numeric_limits<double>::quiet_NaN(), 1.0}}; }},
  };
  for (const Case& c : cases) {
    PlatoonLogic f(params());
    Peer l = front();
    c.spoil(l);
    EXPECT_EQ(f.step(egoIn(0.1, 10.0, {l})).platooning, PlatooningState::kNotInPlatoon) << c.what;
    // The same bad predecessor while in a platoon: as if absent -> NORMAL, no speed, no throw.
    PlatoonLogic g = followerInPlatoon();
    Peer m = leaderOfF();
    c.spoil(m);
    Output o;
    EXPECT_NO_THROW(o = g.step(egoIn(0.3, 10.0, {m}))) << c.what;
    EXPECT_EQ(o.distance, DistanceState::kNormal) << c.what;
    EXPECT_DOUBLE_EQ(o.speed, 0.0) << c.what;
  }
  // The ego's own speed NaN / the clock NaN: no throw, no candidate, states kept.
  PlatoonLogic g = followerInPlatoon();
  Output o;
  EXPECT_NO_THROW(o = g.step(egoIn(0.3, nan, {leaderOfF()})));
  EXPECT_DOUBLE_EQ(o.speed, 0.0);
  EXPECT_TRUE(std::isnan(o.time_headway));
  EXPECT_NO_THROW(o = g.step(egoIn(nan, 10.0, {leaderOfF()})));
  EXPECT_EQ(o.platooning, PlatooningState::kInPlatoon);
  EXPECT_DOUBLE_EQ(o.speed, 0.0);
  // A merger with a NaN gap is ignored; an unknown role value does not crash.
  Input in = egoIn(0.4, 10.0, {leaderOfF()});
  in.mergers = {{"m", nan, false}, {"", 5.0, false}};
  EXPECT_EQ(g.step(in).distance, DistanceState::kClose);
  Peer odd = leaderOfF();
  odd.role = static_cast<Role>(77);
  EXPECT_NO_THROW(g.step(egoIn(0.5, 10.0, {odd})));
  // An empty ego id never platoons (a joiner with an empty predecessor must not match it).
  PlatoonLogic nameless(params());
  Input ni = egoIn(0.1, 10.0, {front()});
  ni.ego_id.clear();
  EXPECT_EQ(nameless.step(ni).platooning, PlatooningState::kNotInPlatoon);
}
