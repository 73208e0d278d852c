// The world model core (world::WorldModel): what is where, per cycle, on
// maps/lam_lane_change's net: in_W (2 lanes, lane 0 at y = 395.2, lane 1 at
// y = 398.4, x 0 .. 689.6) -> J1 (signal, in_W_0 is link 13, in_W_1 link 14)
// -> out_E (489.6 m).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "coopdrive/world/world_model.hpp"
#include "../lam_net.hpp"

using namespace coopdrive;
using namespace coopdrive::world;

namespace {
constexpr double kY0 = test::kLamY0, kY1 = test::kLamY1, kLine = test::kLamLine;

class LamNet : public ::testing::Test {
 protected:
  LamNet() : variants(test::lamNetVariants()), w(std::make_unique<WorldModel>(variants, test::lamNetParams())) {}
  /// The ego at x on lane 0 at time t, with objects.
  void at(double t, double x, double speed, std::vector<Object> objs = {}, double y = kY0) {
    w->update({t, x, y, speed}, std::move(objs));
  }
  /// A 13-link state string with link 13 and 14 set.
  static std::string state(char c13, char c14 = 'r') { return std::string(13, 'r') + c13 + c14 + "rrrrr"; }
  std::shared_ptr<RouteVariants> variants;
  std::unique_ptr<WorldModel> w;
};

// An advice for in_W_0 at J1, sent at 29.9 s: red, ending at 50 s (fixed time),
// 9 m/s in the zone [0, 300) m.
GlosaAdvice fixedTimeRed() {
  GlosaAdvice a;
  a.intersection_id = "J1";
  a.ingress_lane = "in_W_0";
  a.phase = v2x::SignalPhase::kRed;
  a.min_end_time = a.likely_end_time = a.max_end_time = 50.0;
  a.confidence = 1.0;
  a.zones = {{{0.0, 300.0}, 9.0}};
  a.stamp = 29.9;
  return a;
}
}  // namespace

TEST_F(LamNet, ProjectsTheEgoAndNamesItsLaneAndTheNextStopLine) {
  at(10.0, 300.0, 10.0);
  const Frenet e = w->egoOn("in_W_0");
  EXPECT_NEAR(e.s, 300.0, 0.5);
  EXPECT_NEAR(e.d, 0.0, 0.05);
  EXPECT_EQ(laneAt(w->route("in_W_0"), e.s), "in_W_0");
  // On lane 1's route the ego is 3.2 m to its right.
  EXPECT_NEAR(w->egoOn("in_W_1").d, -3.2, 0.05);
  const StopLineView v = w->nextSignal("in_W_0");
  ASSERT_NE(v.line, nullptr);
  EXPECT_EQ(v.line->tl, "J1");
  EXPECT_EQ(v.line->link_index, 13);
  EXPECT_NEAR(v.to_front, kLine - 300.0 - 2.3, 0.5);
  // Far beyond the junction on out_E: no signal ahead.
  at(11.0, 1000.0, 10.0);
  EXPECT_EQ(w->nextSignal("in_W_0").line, nullptr);
}

TEST_F(LamNet, ANonFiniteObjectIsDropped) {
  at(0.0, 100.0, 10.0, {{"nan", NAN, kY0, 5.0, 0.0, 4.4, "in_W_0"}, {"ok", 150.0, kY0, 5.0, NAN, 4.4, "in_W_0"}});
  ASSERT_EQ(w->objects().size(), 1u);
  EXPECT_EQ(w->objects()[0].id, "ok");
  EXPECT_EQ(w->objects()[0].accel, 0.0);  // a non-finite acceleration reads as none
}

TEST_F(LamNet, LaneTrafficGivesLeaderAndFollowerWithGapsAndTtc) {
  at(0.0, 200.0, 12.0,
     {{"ahead", 230.0, kY0, 8.0, 0.0, 4.4, "in_W_0"},
      {"far", 260.0, kY0, 8.0, 0.0, 4.4, "in_W_0"},
      {"behind", 180.0, kY0, 15.0, 0.0, 4.4, "in_W_0"},
      {"left", 210.0, kY1, 5.0, 0.0, 4.4, "in_W_1"}});
  const LaneTraffic own = w->laneTraffic("in_W_0", 100.0);
  ASSERT_NE(own.leader.object, nullptr);
  EXPECT_EQ(own.leader.object->id, "ahead");  // the nearest, not "far"
  EXPECT_NEAR(own.leader.gap, 30.0 - 2.2 - 2.3, 0.5);
  EXPECT_NEAR(own.leader.ttc, own.leader.gap / 4.0, 0.1);
  ASSERT_NE(own.follower.object, nullptr);
  EXPECT_EQ(own.follower.object->id, "behind");
  EXPECT_NEAR(own.follower.ttc, own.follower.gap / 3.0, 0.1);
  // On the left lane: only "left", ahead of the ego's centre, not closing.
  const LaneTraffic left = w->laneTraffic("in_W_1", 100.0);
  ASSERT_NE(left.leader.object, nullptr);
  EXPECT_EQ(left.leader.object->id, "left");
  EXPECT_TRUE(std::isinf(left.leader.ttc) == false);  // the ego (12) is faster than it (5): closing
  EXPECT_EQ(left.follower.object, nullptr);
  // Out of range: absent.
  EXPECT_EQ(w->laneTraffic("in_W_0", 20.0).leader.object, nullptr);
}

TEST_F(LamNet, ALightNotSeenOrStaleOrFromTheFutureCountsAsRed) {
  at(20.0, 600.0, 10.0);
  auto in = w->stopLineInput("in_W_0");
  ASSERT_TRUE(in.has_value());
  EXPECT_TRUE(in->red);  // not seen
  EXPECT_FALSE(w->nextSignal("in_W_0").seen);
  w->observeSignal("J1", {state('G'), 20.0});
  in = w->stopLineInput("in_W_0");
  EXPECT_FALSE(in->red);
  EXPECT_FALSE(in->amber);
  w->observeSignal("J1", {state('y'), 20.0});
  in = w->stopLineInput("in_W_0");
  EXPECT_TRUE(in->red);
  EXPECT_TRUE(in->amber);
  w->observeSignal("J1", {state('G'), 18.5});  // 1.5 s old, timeout 1 s
  EXPECT_TRUE(w->stopLineInput("in_W_0")->red);
  w->observeSignal("J1", {state('G'), 25.0});  // stamped in the future
  EXPECT_TRUE(w->stopLineInput("in_W_0")->red);
  // The lane's own link: link 14 green is not in_W_0's light.
  w->observeSignal("J1", {state('r', 'G'), 20.0});
  EXPECT_TRUE(w->stopLineInput("in_W_0")->red);
  EXPECT_FALSE(w->stopLineInput("in_W_1")->red);
}

TEST_F(LamNet, FreshAdviceForTheLinesLaneAndSignalShapesTheStopLineInput) {
  at(30.0, 400.0, 10.0);
  GlosaAdvice a = fixedTimeRed();
  w->receiveGlosa(a);
  auto in = w->stopLineInput("in_W_0");
  ASSERT_TRUE(in->advice);
  EXPECT_NEAR(in->green_start, 20.0, 1e-9);  // fixed time: planned at its likely end
  EXPECT_NEAR(in->red_until, 20.0, 1e-9);    // and at the latest then
  ASSERT_EQ(in->zones.size(), 1u);
  EXPECT_EQ(in->zones[0].second, 9.0);
  // For another signal, or stale: no advice (each in a world of its own: the
  // world keeps the freshest agreeing advice of the last few, see below).
  a.intersection_id = "J9";
  w = std::make_unique<WorldModel>(variants, test::lamNetParams());
  at(30.0, 400.0, 10.0);
  w->receiveGlosa(a);
  EXPECT_FALSE(w->stopLineInput("in_W_0")->advice);
  a.intersection_id = "J1";
  a.stamp = 28.0;
  w = std::make_unique<WorldModel>(variants, test::lamNetParams());
  at(30.0, 400.0, 10.0);
  w->receiveGlosa(a);
  EXPECT_FALSE(w->stopLineInput("in_W_0")->advice);
  // Green advice: nothing to wait for.
  a.stamp = 30.0;
  a.phase = v2x::SignalPhase::kGreen;
  w->receiveGlosa(a);
  EXPECT_TRUE(std::isinf(w->stopLineInput("in_W_0")->green_start));
  EXPECT_TRUE(std::isinf(w->stopLineInput("in_W_0")->red_until));
}

// The red's latest end (SPaT maxEndTime) is what the stop point may be timed
// by: an actuated red that may end between 40 and 60 s ends at the latest at
// 60; one whose latest end lies behind (the light still red) has none.
TEST_F(LamNet, TheRedsLatestEndComesFromTheAdvicesMaxEndTime) {
  at(30.0, 400.0, 10.0);
  GlosaAdvice a = fixedTimeRed();
  a.min_end_time = 40.0;  // actuated: it may end between 40 and 60 s
  a.likely_end_time = 45.0;
  a.max_end_time = 60.0;
  a.confidence = 0.5;
  w->receiveGlosa(a);
  auto in = w->stopLineInput("in_W_0");
  ASSERT_TRUE(in->advice);
  EXPECT_NEAR(in->red_until, 30.0, 1e-9);
  EXPECT_LT(in->green_start, in->red_until);  // the approach is planned earlier than the bound ends
  a.max_end_time = 29.95;  // already over (kept within the advice timeout): behind now
  a.min_end_time = a.likely_end_time = 29.95;
  a.stamp = 30.0;
  w = std::make_unique<WorldModel>(variants, test::lamNetParams());
  at(30.0, 400.0, 10.0);
  w->receiveGlosa(a);
  in = w->stopLineInput("in_W_0");
  ASSERT_TRUE(in->advice);
  EXPECT_NEAR(in->red_until, -0.05, 1e-9);
}

// Spoofed advice (issue 11): an advice that contradicts the light seen is not
// used (a green while red, a red "already over" while still red, a stamp from
// the future); the one that agrees is.
TEST_F(LamNet, AdviceThatContradictsTheLightSeenIsSetAside) {
  at(30.0, 400.0, 10.0);
  w->observeSignal("J1", {state('r'), 30.0});
  GlosaAdvice a = fixedTimeRed();
  w->receiveGlosa(a);
  EXPECT_TRUE(w->stopLineInput("in_W_0")->advice);  // agrees: used
  EXPECT_EQ(w->inconsistentAdvice(), 0u);
  a.phase = v2x::SignalPhase::kGreen;  // green while the light is red, after the genuine one
  w->receiveGlosa(a);
  auto in = w->stopLineInput("in_W_0");
  ASSERT_TRUE(in->advice);  // the genuine red one is still used, the forgery is not
  EXPECT_NEAR(in->green_start, 20.0, 1e-9);
  EXPECT_TRUE(in->red);
  EXPECT_EQ(w->inconsistentAdvice(), 1u);
  // Forgeries only (the genuine one stale): no advice at all.
  at(31.5, 400.0, 10.0);
  w->observeSignal("J1", {state('r'), 31.5});
  a.stamp = 31.4;
  w->receiveGlosa(a);
  in = w->stopLineInput("in_W_0");
  EXPECT_FALSE(in->advice);
  EXPECT_TRUE(in->red);
  a.phase = v2x::SignalPhase::kRed;  // red over 2 s ago, but the light is still red
  a.min_end_time = a.likely_end_time = a.max_end_time = 28.0;
  w->receiveGlosa(a);
  EXPECT_FALSE(w->stopLineInput("in_W_0")->advice);
  a.min_end_time = a.likely_end_time = a.max_end_time = 50.0;
  a.stamp = 1e6;  // from the future
  w->receiveGlosa(a);
  EXPECT_FALSE(w->stopLineInput("in_W_0")->advice);
  EXPECT_EQ(w->inconsistentAdvice(), 4u);
  // A genuine one again: used, whatever forgeries come after it.
  a.stamp = 31.5;
  w->observeSignal("J1", {state('r'), 31.5});
  w->receiveGlosa(a);
  a.stamp = 1e6;
  w->receiveGlosa(a);
  ASSERT_TRUE(w->stopLineInput("in_W_0")->advice);
  EXPECT_NEAR(w->stopLineInput("in_W_0")->green_start, 50.0 - 31.5, 1e-9);
  // The light turns green and the advice says green: used again.
  w->observeSignal("J1", {state('G'), 31.5});
  a.phase = v2x::SignalPhase::kGreen;
  a.stamp = 31.5;
  w->receiveGlosa(a);
  EXPECT_TRUE(w->stopLineInput("in_W_0")->advice);
}

TEST_F(LamNet, ALamCountsWithinItsTriggerDistanceForTheEgosIngressLane) {
  LaneAdvice a{"J1", "in_W_0", "in_W_1", 400.0, 150.0, 0.0};
  w->receiveLam(a);
  at(0.0, 200.0, 12.0);  // 489.6 m before the line: not yet
  EXPECT_EQ(w->laneAdvice("in_W_0").advice, nullptr);
  at(0.05, 300.0, 12.0);  // 389.6 m
  LamView v = w->laneAdvice("in_W_0");
  ASSERT_NE(v.advice, nullptr);
  EXPECT_TRUE(v.invalid.empty());
  EXPECT_NEAR(v.to_line, kLine - 300.0, 0.5);
  EXPECT_NEAR(v.to_threshold, kLine - 300.0 - 150.0, 0.5);
  // Stale: gone.
  at(1.5, 300.0, 12.0);
  EXPECT_EQ(w->laneAdvice("in_W_0").advice, nullptr);
  // A target lane on another edge is named invalid, with the reason.
  w->receiveLam({"J1", "in_W_0", "out_E_0", 400.0, 150.0, 1.5});
  v = w->laneAdvice("in_W_0");
  ASSERT_NE(v.advice, nullptr);
  EXPECT_NE(v.invalid.find("edge"), std::string::npos);
  // Only the LAM of the route's own ingress lane counts: one for in_W_1 is
  // not for an ego on in_W_0's route.
  at(3.0, 300.0, 12.0);  // the in_W_0 LAM above is stale by now
  w->receiveLam({"J1", "in_W_1", "in_W_0", 400.0, 150.0, 3.0});
  EXPECT_EQ(w->laneAdvice("in_W_0").advice, nullptr);
  EXPECT_NE(w->laneAdvice("in_W_1").advice, nullptr);
}

TEST_F(LamNet, DestinationDistanceIsToArrivalPosOnTheLastEdgeFromTheFront) {
  at(0.0, 600.0, 10.0);
  EXPECT_FALSE(w->destinationDistance("in_W_0", -1.0).has_value());
  const auto d = w->destinationDistance("in_W_0", 100.0);
  ASSERT_TRUE(d.has_value());
  // out_E starts behind the junction (x = 710.4): 710.4 + 100 - (600 + 2.3), the
  // junction's internal lane a little longer than the straight 20.8 m.
  EXPECT_NEAR(*d, 810.4 - 602.3, 1.5);
  // arrival_pos beyond the edge's end: at its end.
  EXPECT_NEAR(*w->destinationDistance("in_W_0", 5000.0), 1200.0 - 602.3, 2.0);
}

TEST_F(LamNet, PathObjectsAreTheOwnLanesAndBetweenLanesBoth) {
  at(0.0, 200.0, 12.0, {{"own", 240.0, kY0, 8.0, 0.0, 4.4, "in_W_0"}, {"left", 230.0, kY1, 8.0, 0.0, 4.4, "in_W_1"}});
  auto ro = w->pathObjects("in_W_0");
  ASSERT_EQ(ro.size(), 2u);
  for (const auto& o : ro) {
    if (o.id == "own") {
      EXPECT_NEAR(o.d, 0.0, 0.05);
    } else {
      EXPECT_NEAR(o.d, 3.2, 0.05);  // "left", beside: not in the lane
    }
  }
  // Between in_W_0 and in_W_1 (a change): the left lane's car is in the ego's lane.
  ro = w->pathObjects("in_W_0", "in_W_1", true);
  for (const auto& o : ro) EXPECT_NEAR(o.d, 0.0, 0.05) << o.id;
}

TEST_F(LamNet, DuringAChangeACarOnTheLaneLeftIsBesideThePlannedPathOnlyWithClearance) {
  ASSERT_DOUBLE_EQ(w->params().ego_width, 1.8);
  ASSERT_DOUBLE_EQ(w->params().pass_clearance, 0.4);
  // The ego stands on in_W_0 at x = 200, a broken-down car's centre 12.5 m
  // ahead (rear 8 m before the ego's front); the change to in_W_1 starts here.
  at(0.0, 200.0, 0.0, {{"broken", 212.5, kY0, 0.0, 0.0, 4.4, "in_W_0", 1.8}});
  const double s0 = w->egoOn("in_W_1").s;
  // A 12 m transition: where the front reaches the car's rear the path is
  // 0.67 m right of in_W_1's centre, 2.5 m left of the car: beside it.
  LateralPlan quick{s0, -3.2, 12.0};
  auto ro = w->pathObjects("in_W_1", "in_W_0", true, &quick);
  ASSERT_EQ(ro.size(), 1u);
  EXPECT_NEAR(ro[0].d, -3.2, 0.05);
  // A 40 m transition is still in the car's lane there: it is ahead.
  LateralPlan slow{s0, -3.2, 40.0};
  ro = w->pathObjects("in_W_1", "in_W_0", true, &slow);
  EXPECT_DOUBLE_EQ(ro[0].d, 0.0);
  // Without a plan (the old rule) both lanes count as the ego's.
  EXPECT_DOUBLE_EQ(w->pathObjects("in_W_1", "in_W_0", true)[0].d, 0.0);
}

// The nodes of one AV's process (nodelets on the manager's threads) share its RouteVariants:
// concurrent first uses build each variant once and hand every caller the same one.
TEST(RouteVariantsShared, ConcurrentFirstUsesGetTheSameVariantsAndPaths) {
  const std::shared_ptr<world::RouteVariants> v = test::lamNetVariants();
  constexpr int kThreads = 4;
  std::vector<const map::Route*> routes0(kThreads), routes1(kThreads);
  std::vector<const map::PathLanes*> paths(kThreads);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i)
    threads.emplace_back([&, i] {
      // Half start with the path lanes (which build the variant inside), half with the variant.
      if (i % 2 == 0) paths[i] = &v->pathLanes("in_W_0", 150.0);
      routes0[i] = &v->lane("in_W_0");
      routes1[i] = &v->lane("in_W_1");
      if (i % 2 == 1) paths[i] = &v->pathLanes("in_W_0", 150.0);
    });
  for (auto& t : threads) t.join();
  for (int i = 1; i < kThreads; ++i) {
    EXPECT_EQ(routes0[i], routes0[0]);
    EXPECT_EQ(routes1[i], routes1[0]);
    EXPECT_EQ(paths[i], paths[0]);
  }
  EXPECT_NE(routes0[0], routes1[0]);
  EXPECT_EQ(routes0[0]->lanes.front().lane, "in_W_0");
  EXPECT_EQ(routes1[0]->lanes.front().lane, "in_W_1");
  EXPECT_FALSE(v->carries("no_such_lane"));
}

// The DMM's and the tactical decision's world models of one AV share one projection per cycle
// (world::ProjectionCache): the second model of a cycle joins the first's, and reads what a
// model of its own would compute; another cycle (or other objects) starts a new one.
TEST(ProjectionCacheShared, TwoModelsOfOneCycleShareItsProjections) {
  const auto variants = test::lamNetVariants();
  const auto cache = std::make_shared<world::ProjectionCache>();
  WorldModel dmm(variants, test::lamNetParams(), cache), tactical(variants, test::lamNetParams(), cache);
  WorldModel alone(variants, test::lamNetParams());
  const std::vector<Object> objs{{"own", 240.0, kY0, 8.0, 0.0, 4.4, "in_W_0"}, {"left", 230.0, kY1, 8.0, 0.0, 4.4, "in_W_1"}};
  dmm.update({1.0, 200.0, kY0, 12.0}, objs);
  tactical.update({1.0, 200.0, kY0, 12.0}, objs);
  alone.update({1.0, 200.0, kY0, 12.0}, objs);
  EXPECT_EQ(cache->started(), 1u);
  EXPECT_EQ(cache->joined(), 1u);
  const auto a = dmm.pathObjects("in_W_0");  // computes the projections ...
  const auto b = tactical.pathObjects("in_W_0");  // ... which this one reads
  const auto c = alone.pathObjects("in_W_0");
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), a.size());
  ASSERT_EQ(c.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, c[i].id);
    EXPECT_EQ(b[i].id, c[i].id);
    EXPECT_EQ(a[i].s, c[i].s);
    EXPECT_EQ(b[i].s, c[i].s);
    EXPECT_EQ(b[i].d, c[i].d);
  }
  EXPECT_EQ(tactical.egoOn("in_W_1").d, alone.egoOn("in_W_1").d);
  // The next cycle, and one with other objects: new cycles, not joined.
  dmm.update({1.1, 201.2, kY0, 12.0}, objs);
  tactical.update({1.1, 201.2, kY0, 12.0}, {objs[0]});
  EXPECT_EQ(cache->started(), 3u);
  EXPECT_EQ(cache->joined(), 1u);
  EXPECT_EQ(tactical.objects().size(), 1u);
  EXPECT_EQ(tactical.pathObjects("in_W_0").size(), 1u);
  EXPECT_EQ(dmm.pathObjects("in_W_0").size(), 2u);
}

// A lane the route cannot go on from has no variant: the map's route from it would run on
// another lane over the whole edge (HdMap::route takes the lane of the next connection), so
// the ego projected on that "variant" sits on its centre line and a change to it would be
// completed at the start. Bologna's 85 (3 lanes) into 72[0]: only 85_0 and 85_1 connect on; in
// its morning peak the DMM went LK -> LLC -> LK every 0.1 s for 16 s to "overtake" on 85_2.
TEST(RouteVariantsBologna, ALaneWithNoConnectionOnHasNoVariant) {
  const auto m = std::make_shared<const map::HdMap>(
      map::HdMap::fromNetFile(std::string(COOPDRIVE_MAPS_DIR) + "/bologna_acosta/acosta_buslanes.net.xml"));
  const std::vector<std::string> edges = {"85", "72[0]", "72[1]", "69", "161"};
  // The map's route from lane index 2 of 85 runs on another lane from the start: 85_2 does
  // not lead into 72[0].
  ASSERT_NE(m->route(edges, 2, 1.0, 8).lanes.front().lane, "85_2");
  ASSERT_EQ(m->route(edges, 1, 1.0, 8).lanes.front().lane, "85_1");
  RouteVariants v(m, edges, 1.0, 8);
  EXPECT_TRUE(v.carries("85_1"));
  EXPECT_EQ(v.lane("85_1").lanes.front().lane, "85_1");
  EXPECT_FALSE(v.carries("85_2"));
  try {
    v.lane("85_2");
    ADD_FAILURE() << "a variant for 85_2";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("does not go on from lane '85_2'"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(v.carries("85_2"));  // refused again, from the cache of refusals
}

// Misbehaviour (issue 22): an advice that contradicts the light although the light has shown
// its phase since advice_timeout before the advice was generated is reported once, with the
// certificate that signed it; one that a phase change crossed on its way is not.
TEST_F(LamNet, AdviceContradictingALongShownLightIsReportedWithItsSigner) {
  for (double t : {28.0, 28.5, 29.0, 29.5, 30.0}) w->observeSignal("J1", {state('r'), t});
  at(30.0, 400.0, 10.0);
  const std::string egress = w->nextSignal("in_W_0").line->egress;
  ASSERT_FALSE(egress.empty());
  GlosaAdvice a = fixedTimeRed();
  a.egress_lanes = {"other_lane", egress};  // its signal group controls the route's connection
  a.phase = v2x::SignalPhase::kGreen;  // green while red for 2 s: a signed forgery of the RSU's key
  a.signer = "rsu 0011223344556677";
  w->receiveGlosa(a);
  EXPECT_FALSE(w->stopLineInput("in_W_0")->advice);  // not used, as before
  EXPECT_FALSE(w->stopLineInput("in_W_0")->advice);
  std::vector<Misbehaviour> m = w->takeMisbehaviour();
  ASSERT_EQ(m.size(), 1u) << "once, however often it is looked at";
  EXPECT_EQ(m[0].signer, "rsu 0011223344556677");
  EXPECT_EQ(m[0].reason, "phase");
  EXPECT_EQ(m[0].advised, v2x::SignalPhase::kGreen);
  EXPECT_EQ(m[0].seen, v2x::SignalPhase::kRed);
  EXPECT_DOUBLE_EQ(m[0].advice_stamp, 29.9);
  EXPECT_EQ(m[0].intersection_id, "J1");
  EXPECT_EQ(m[0].ingress_lane, "in_W_0");
  EXPECT_TRUE(w->takeMisbehaviour().empty());
  // an advice of another signal group of the lane (a protected turn): not about this connection
  GlosaAdvice other = a;
  other.egress_lanes = {"other_lane"};
  other.stamp = 29.92;
  w->receiveGlosa(other);
  w->stopLineInput("in_W_0");
  EXPECT_TRUE(w->takeMisbehaviour().empty());
  // a red whose latest end is past while the light is still red
  a = fixedTimeRed();
  a.egress_lanes = {egress};
  a.min_end_time = a.likely_end_time = a.max_end_time = 27.0;
  a.stamp = 29.95;
  a.signer = "rsu 0011223344556677";
  w->receiveGlosa(a);
  EXPECT_FALSE(w->stopLineInput("in_W_0")->advice);
  m = w->takeMisbehaviour();
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].reason, "red_over");
  EXPECT_EQ(w->misbehaviourCount(), 2u);
}

TEST_F(LamNet, AnAdviceCrossedByAPhaseChangeIsNotMisbehaviour) {
  for (double t : {28.0, 29.0, 29.9}) w->observeSignal("J1", {state('r'), t});
  w->observeSignal("J1", {state('G'), 30.0});  // green from 30.0
  at(30.0, 400.0, 10.0);
  GlosaAdvice a = fixedTimeRed();  // generated at 29.9, still red then: it arrives after the change
  a.egress_lanes = {w->nextSignal("in_W_0").line->egress};
  a.min_end_time = a.likely_end_time = a.max_end_time = 30.0;
  a.signer = "rsu 0011223344556677";
  w->receiveGlosa(a);
  w->stopLineInput("in_W_0");
  a.stamp = 30.8;  // red 0.8 s into the green: within advice_timeout of the change, not reported
  a.min_end_time = a.likely_end_time = a.max_end_time = 40.0;
  at(30.8, 400.0, 10.0);
  w->observeSignal("J1", {state('G'), 30.8});
  w->receiveGlosa(a);
  w->stopLineInput("in_W_0");
  EXPECT_TRUE(w->takeMisbehaviour().empty());
  // still red 1.2 s into a green the light shows: reported
  a.stamp = 31.2;
  at(31.3, 400.0, 10.0);
  w->observeSignal("J1", {state('G'), 31.3});
  w->receiveGlosa(a);
  w->stopLineInput("in_W_0");
  const std::vector<Misbehaviour> m = w->takeMisbehaviour();
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].seen, v2x::SignalPhase::kGreen);
  EXPECT_DOUBLE_EQ(m[0].advice_stamp, 31.2);
  // the genuine advice that agrees with the light is no misbehaviour
  a.phase = v2x::SignalPhase::kGreen;
  a.stamp = 31.3;
  w->receiveGlosa(a);
  EXPECT_TRUE(w->stopLineInput("in_W_0")->advice);
  EXPECT_TRUE(w->takeMisbehaviour().empty());
}

TEST_F(LamNet, ALightNotSeenForAWhileStartsItsPhaseAgain) {
  // red seen from 20 s, then not seen (out of sight) until 29.5 s: since when it is red is not
  // known, so a green advice of 29.9 is not yet misbehaviour (the light was red for 0.4 s seen)
  w->observeSignal("J1", {state('r'), 20.0});
  w->observeSignal("J1", {state('r'), 29.5});
  w->observeSignal("J1", {state('r'), 30.0});
  at(30.0, 400.0, 10.0);
  GlosaAdvice a = fixedTimeRed();
  a.egress_lanes = {w->nextSignal("in_W_0").line->egress};
  a.phase = v2x::SignalPhase::kGreen;
  w->receiveGlosa(a);
  EXPECT_FALSE(w->stopLineInput("in_W_0")->advice);
  EXPECT_TRUE(w->takeMisbehaviour().empty());
  EXPECT_EQ(w->inconsistentAdvice(), 1u) << "still not used";
}
