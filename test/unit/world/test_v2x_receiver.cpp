// The road-side unit's messages end to end (issue 20): infra::RsuBroadcaster builds MAPEM, SPATEM
// and LAM in GeoNetworking frames from the SUMO net and the signal programs; world::V2xReceiver
// matches the MAPEM to the AV's map by geometry and turns the SPATEM / LAM into the advice the
// world model reads, in the AV's own lanes. The advice equals what the RSU's predictor says for
// each connection's link (TimeMarks: min never later, max never earlier, likely within 0.05 s),
// on grid3x3 and on the public Bologna net, also from an RSU frame that is off; frames that are
// not for it are counted by reason and give nothing.
#include <gtest/gtest.h>

// STL
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <set>
#include <string>

#include "coopdrive/infra/rsu_broadcast.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/net_projection.hpp"
#include "coopdrive/v2x/uper.hpp"
#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/world/v2x_receiver.hpp"
#include "geo_fixtures.hpp"

using namespace coopdrive;
using Eigen::Vector2d;
using coopdrive::test::plane;
using coopdrive::test::Skewed;

namespace {

std::shared_ptr<const map::HdMap> grid() {
  static const auto m =
      std::make_shared<const map::HdMap>(map::HdMap::fromNetFile(std::string(COOPDRIVE_TEST_DATA_DIR) + "/grid3x3.net.xml"));
  return m;
}
std::shared_ptr<const map::HdMap> bologna() {
  static const auto m = std::make_shared<const map::HdMap>(
      map::HdMap::fromNetFile(std::string(COOPDRIVE_MAPS_DIR) + "/bologna_acosta/acosta_buslanes.net.xml"));
  return m;
}
std::shared_ptr<const map::Projection> avPlane() {
  return std::shared_ptr<const map::Projection>(&plane(), [](const map::Projection*) {});
}

infra::RsuLayout allSignals(const map::HdMap& m, double rate) {
  infra::RsuLayout l;
  l.broadcast_rate = rate;
  for (const auto& [id, prog] : m.signalPrograms()) l.signals.push_back(infra::rsuSignal(m, id));
  return l;
}

infra::AglosaParams aglosa() {
  infra::AglosaParams a;
  a.zone_bounds = {0.0, 50.0, 100.0, 200.0, 300.0};
  a.min_speed = 3.0;
  a.horizon = 180.0;
  a.arrival_delay = 1.5;
  a.validate();
  return a;
}

struct Broadcast {
  std::size_t advice = 0, lam = 0, checked = 0;
  std::set<std::string> lanes;
};

/// Broadcasts every signal of `m` for `seconds` and checks each advice against a predictor of its own.
Broadcast broadcastAndCheck(const std::shared_ptr<const map::HdMap>& m, const infra::RsuLayout& layout,
                      const std::shared_ptr<const map::Projection>& rsu_frame, double seconds, bool with_aglosa) {
  infra::RsuBroadcastParams bp;
  bp.clock.utc_second_of_hour_at_zero = 1234.5;
  infra::RsuBroadcaster rsu(*m, layout, with_aglosa ? std::optional<infra::AglosaParams>(aglosa()) : std::nullopt,
                            rsu_frame, bp);
  world::V2xReceiverParams rp;
  rp.clock = bp.clock;
  world::V2xReceiver rx(m, avPlane(), rp);
  std::map<std::string, infra::SignalPredictor> ref;
  for (const infra::RsuSignal& s : layout.signals) ref.emplace(s.id, infra::SignalPredictor(s.phases, s.fixed_time, 2.0));
  Broadcast run;
  for (double t = 0.0; t < seconds; t += 0.1) {
    std::vector<std::vector<std::uint8_t>> frames;
    for (const infra::RsuSignal& s : layout.signals) {
      const auto [phase, next] = infra::fixedTimePhaseAt(m->signalPrograms().at(s.id), t);
      rsu.observe(s.id, t, phase, next, frames);
      ref.at(s.id).observe(t, phase, next);
    }
    world::RxAdvice out;
    for (const auto& f : frames) EXPECT_EQ(rx.receive(f.data(), f.size(), t, 2.0, &out), world::RxVerdict::kAccepted);
    for (const v2x::GlosaAdvice& a : out.glosa) {
      ++run.advice;
      run.lanes.insert(a.ingress_lane);
      EXPECT_NEAR(a.timestamp, t, 1e-3);
      EXPECT_EQ(a.egress_lanes.size(), 1u) << a.ingress_lane;
      if (a.egress_lanes.size() != 1) continue;
      // The AV map's link from the ingress lane to that egress lane, and what the RSU's program says of it.
      const map::Connection* link = nullptr;
      for (const map::Connection* c : m->connectionsFrom(a.ingress_lane))
        if (m->edge(c->to_edge).lanes.at(static_cast<std::size_t>(c->to_lane)) == a.egress_lanes[0]) link = c;
      EXPECT_NE(link, nullptr) << a.ingress_lane << " -> " << a.egress_lanes[0];
      if (link == nullptr) continue;
      EXPECT_EQ(a.intersection_id, link->tl);
      const infra::LinkTiming lt = ref.at(link->tl).linkTiming(link->link_index);
      EXPECT_EQ(a.phase, lt.phase) << a.ingress_lane << " at " << t;
      EXPECT_LE(a.min_end_time, std::max(lt.min_end, t) + 1e-6);
      EXPECT_GT(a.min_end_time, std::max(lt.min_end, t) - 0.1 - 1e-6);
      EXPECT_GE(a.max_end_time, lt.max_end - 1e-6);
      EXPECT_LT(a.max_end_time, lt.max_end + 0.1 + 1e-6);
      EXPECT_NEAR(a.likely_end_time, lt.likely_end, 0.05 + 1e-6);
      EXPECT_EQ(a.stop_line_x, m->lane(a.ingress_lane).shape.back().x());
      if (with_aglosa) {
        // The zones of the link's group, planned for the lowest limit of the group's lanes.
        double limit = 1e9;
        for (const map::Connection& c : m->connections())
          if (c.tl == link->tl && !m->edge(c.from_edge).internal &&
              lt.phase == ref.at(link->tl).linkTiming(c.link_index).phase) {
            const auto& served = rsu.served();
            for (const auto& s : served)
              if (s.id == link->tl &&
                  s.mapem.signal_group_of_link.at(c.link_index) == s.mapem.signal_group_of_link.at(link->link_index))
                limit = std::min(limit, m->lane(m->edge(c.from_edge).lanes.at(static_cast<std::size_t>(c.from_lane))).speed);
          }
        const auto want = infra::aglosaZones(aglosa(), ref.at(link->tl).robustTiming(link->link_index), link->link_index, limit);
        std::size_t nonzero = 0;
        for (const auto& z : want) nonzero += z.speed > 0.0;
        EXPECT_EQ(a.zones.size(), nonzero) << a.ingress_lane << " at " << t;
        if (a.zones.size() != nonzero) continue;
        std::size_t k = 0;
        for (const auto& z : want) {
          if (!(z.speed > 0.0)) continue;
          EXPECT_NEAR(a.zones[k].from, z.from, 0.5);
          EXPECT_NEAR(a.zones[k].to, z.to, 0.5);
          EXPECT_NEAR(a.zones[k].speed, std::min(z.speed, 49.9), 0.05 + 1e-9);
          ++k;
        }
      }
      ++run.checked;
    }
    run.lam += out.lam.size();
  }
  return run;
}

/// Every signalised ingress lane of `m` (from a normal lane).
std::set<std::string> signalisedLanes(const map::HdMap& m) {
  std::set<std::string> s;
  for (const map::Connection& c : m.connections())
    if (!c.tl.empty() && !m.edge(c.from_edge).internal) s.insert(m.edge(c.from_edge).lanes.at(static_cast<std::size_t>(c.from_lane)));
  return s;
}

std::vector<std::uint8_t> gnFrame(std::uint16_t port, std::vector<std::uint8_t> payload) {
  v2x::gn::Frame f;
  f.destination_port = port;
  f.payload = std::move(payload);
  return v2x::gn::encode(f);
}

}  // namespace

TEST(V2xReceiver, GridAdviceForEveryConnectionEqualsTheRsusPredictor) {
  const Broadcast r = broadcastAndCheck(grid(), allSignals(*grid(), 10.0), avPlane(), 130.0, true);
  EXPECT_EQ(r.lanes, signalisedLanes(*grid()));
  EXPECT_GT(r.checked, 1000u);
}

TEST(V2xReceiver, AnRsuFrameThatIsOffGivesTheSameLanes) {
  const auto& layout = allSignals(*grid(), 10.0);
  for (const infra::RsuSignal& s : layout.signals) {
    infra::RsuLayout one = layout;
    one.signals = {s};
    auto skewed = std::make_shared<Skewed>(plane(), 4.0, Vector2d(2.0, -1.5), *s.site);
    const Broadcast r = broadcastAndCheck(grid(), one, skewed, 20.0, false);
    std::set<std::string> want;
    for (const infra::RsuIngress& in : s.ingress) want.insert(in.lane);
    EXPECT_EQ(r.lanes, want) << s.id;
  }
}

// The public Bologna net: its 7 signals' advice, each ingress lane's, matched from the MAPEM alone.
TEST(V2xReceiver, BolognaEverySignalisedLaneGetsItsAdvice) {
  const Broadcast r = broadcastAndCheck(bologna(), allSignals(*bologna(), 2.0), avPlane(), 100.0, true);
  EXPECT_EQ(r.lanes, signalisedLanes(*bologna()));
}

TEST(V2xReceiver, LamLanesComeBackInTheAvsNames) {
  infra::RsuLayout layout = allSignals(*grid(), 10.0);
  const infra::RsuSignal& s = layout.signals.front();
  // Two ingress lanes of one edge: advice from the first into the second.
  std::string a, b;
  for (const infra::RsuIngress& x : s.ingress)
    for (const infra::RsuIngress& y : s.ingress)
      if (a.empty() && x.lane != y.lane && grid()->lane(x.lane).edge == grid()->lane(y.lane).edge) {
        a = x.lane;
        b = y.lane;
      }
  ASSERT_FALSE(a.empty());
  v2x::LaneAdvice lam;
  lam.intersection_id = s.id;
  lam.ingress_lane = a;
  lam.target_lane = b;
  lam.trigger_distance = 250.0;
  lam.threshold_distance = 30.5;
  layout.lam = {lam};
  infra::RsuBroadcaster rsu(*grid(), layout, std::nullopt, avPlane(), {});
  world::V2xReceiver rx(grid(), avPlane(), {});
  std::vector<std::vector<std::uint8_t>> frames;
  for (const infra::RsuSignal& x : layout.signals) rsu.observe(x.id, 3.0, 0, 10.0, frames);
  world::RxAdvice out;
  for (const auto& f : frames) rx.receive(f.data(), f.size(), 3.0, 2.0, &out);
  ASSERT_EQ(out.lam.size(), 1u);
  EXPECT_EQ(out.lam[0].intersection_id, s.id);
  EXPECT_EQ(out.lam[0].ingress_lane, a);
  EXPECT_EQ(out.lam[0].target_lane, b);
  EXPECT_DOUBLE_EQ(out.lam[0].trigger_distance, 250.0);
  EXPECT_DOUBLE_EQ(out.lam[0].threshold_distance, 30.5);
  EXPECT_NEAR(out.lam[0].timestamp, 3.0, 1e-3);

  // A LAM whose lanes are not the signal's ingress lanes is refused at start, naming it.
  layout.lam[0].target_lane = grid()->connectionsFrom(a).empty() ? b : grid()->edge(grid()->connectionsFrom(a)[0]->to_edge).lanes[0];
  try {
    infra::RsuBroadcaster bad(*grid(), layout, std::nullopt, avPlane(), {});
    FAIL() << "a LAM into an egress lane was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is not between two of its ingress lanes"), std::string::npos) << e.what();
  }
}

TEST(V2xReceiver, WhatIsNotForItIsCountedByReasonAndGivesNothing) {
  const infra::RsuLayout layout = allSignals(*grid(), 10.0);
  infra::RsuBroadcaster rsu(*grid(), layout, std::nullopt, avPlane(), {});
  world::V2xReceiver rx(grid(), avPlane(), {});
  std::vector<std::vector<std::uint8_t>> frames;
  rsu.observe(layout.signals[0].id, 0.0, 0, 10.0, frames);
  ASSERT_EQ(frames.size(), 2u);  // MAPEM, SPATEM
  world::RxAdvice out;
  // The SPATEM before its MAPEM: nothing to read it by.
  EXPECT_EQ(rx.receive(frames[1].data(), frames[1].size(), 0.0, 2.0, &out), world::RxVerdict::kNoMapem);
  EXPECT_TRUE(out.glosa.empty());
  EXPECT_EQ(rx.receive(frames[0].data(), frames[0].size(), 0.0, 2.0, &out), world::RxVerdict::kAccepted);
  EXPECT_EQ(rx.intersectionsMatched(), 1u);
  EXPECT_TRUE(rx.problems().empty()) << rx.problems().front();
  EXPECT_EQ(rx.receive(frames[1].data(), frames[1].size(), 0.0, 2.0, &out), world::RxVerdict::kAccepted);
  EXPECT_FALSE(out.glosa.empty());
  out = {};
  // Garbage, the project's old format, an unknown port, a payload that is not its port's message,
  // a SPATEM on the MAPEM port, a truncated one.
  const std::vector<std::uint8_t> garbage = {1, 2, 3};
  const std::vector<std::uint8_t> old_format = {0x43, 0x44, 0x56, 0x58, 2, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(rx.receive(garbage.data(), garbage.size(), 0.0, 2.0, &out), world::RxVerdict::kGnMalformed);
  EXPECT_EQ(rx.receive(old_format.data(), old_format.size(), 0.0, 2.0, &out), world::RxVerdict::kGnMalformed);
  const v2x::gn::Frame spat = v2x::gn::decode(frames[1]);
  const auto unknown = gnFrame(2005, spat.payload);
  EXPECT_EQ(rx.receive(unknown.data(), unknown.size(), 0.0, 2.0, &out), world::RxVerdict::kUnknownPort);
  const auto wrong = gnFrame(v2x::gn::port::kMapem, spat.payload);
  EXPECT_NE(rx.receive(wrong.data(), wrong.size(), 0.0, 2.0, &out), world::RxVerdict::kAccepted);
  std::vector<std::uint8_t> cut = spat.payload;
  cut.resize(cut.size() / 2);
  const auto truncated = gnFrame(v2x::gn::port::kSpatem, cut);
  EXPECT_EQ(rx.receive(truncated.data(), truncated.size(), 0.0, 2.0, &out), world::RxVerdict::kUperMalformed);
  // Stamped 100 s ahead of the receiver's clock: dropped, not kept for ever.
  std::vector<std::vector<std::uint8_t>> later;
  rsu.observe(layout.signals[0].id, 100.0, 0, 110.0, later);
  EXPECT_EQ(rx.receive(later.back().data(), later.back().size(), 0.0, 2.0, &out), world::RxVerdict::kFutureStamp);
  EXPECT_TRUE(out.glosa.empty());
  EXPECT_EQ(rx.count(world::RxVerdict::kGnMalformed), 2u);
  EXPECT_EQ(rx.count(world::RxVerdict::kUnknownPort), 1u);
  EXPECT_EQ(rx.count(world::RxVerdict::kFutureStamp), 1u);
}

TEST(V2xReceiver, AMapemOfAnotherPlaceIsReportedAndNotUsed) {
  // Bologna's RSU heard on grid3x3's map: no lane fits.
  const infra::RsuLayout layout = allSignals(*bologna(), 10.0);
  infra::RsuBroadcaster rsu(*bologna(), layout, std::nullopt, avPlane(), {});
  world::V2xReceiver rx(grid(), avPlane(), {});
  std::vector<std::vector<std::uint8_t>> frames;
  rsu.observe(layout.signals[0].id, 0.0, 0, 10.0, frames);
  world::RxAdvice out;
  for (const auto& f : frames) rx.receive(f.data(), f.size(), 0.0, 2.0, &out);
  EXPECT_EQ(rx.intersectionsMatched(), 0u);
  ASSERT_FALSE(rx.problems().empty());
  EXPECT_NE(rx.problems().back().find("not used"), std::string::npos) << rx.problems().back();
  EXPECT_TRUE(out.glosa.empty());
  EXPECT_EQ(rx.count(world::RxVerdict::kNoMapem), 1u);
}

// Mutated RSU frames (bits flipped, bytes set, cut, extended): the receiver never throws, and
// what it gives is advice for the AV map's own lanes with finite, ordered times.
TEST(V2xReceiver, MutatedFramesNeverThrowAndGiveOnlyWellFormedAdvice) {
  const infra::RsuLayout layout = allSignals(*grid(), 10.0);
  infra::RsuBroadcaster rsu(*grid(), layout, aglosa(), avPlane(), {});
  std::vector<std::vector<std::uint8_t>> seeds;
  for (double t = 0.0; t < 3.0; t += 0.1)
    for (const infra::RsuSignal& s : layout.signals) rsu.observe(s.id, t, 0, 30.0, seeds);
  world::V2xReceiver rx(grid(), avPlane(), {});
  world::RxAdvice out;
  for (const auto& f : seeds) rx.receive(f.data(), f.size(), 3.0, 2.0, &out);  // the MAPEMs known
  std::mt19937 rng(7);
  std::size_t advice = 0;
  for (int run = 0; run < 20000; ++run) {
    std::vector<std::uint8_t> d = seeds[static_cast<std::size_t>(run) % seeds.size()];
    for (int k = 0, n = 1 + static_cast<int>(rng() % 3); k < n; ++k) {
      switch (rng() % 4) {
        case 0: d[rng() % d.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
        case 1: d[rng() % d.size()] = static_cast<std::uint8_t>(rng()); break;
        case 2: d.resize(1 + rng() % d.size()); break;
        default: d.resize(d.size() + rng() % 16, static_cast<std::uint8_t>(rng())); break;
      }
    }
    world::RxAdvice got;
    ASSERT_NO_THROW(rx.receive(d.data(), d.size(), 3.0, 2.0, &got));
    for (const v2x::GlosaAdvice& a : got.glosa) {
      ++advice;
      ASSERT_TRUE(grid()->hasLane(a.ingress_lane));
      ASSERT_TRUE(std::isfinite(a.min_end_time) && std::isfinite(a.timestamp));
      ASSERT_LE(a.min_end_time, a.likely_end_time);
      ASSERT_LE(a.likely_end_time, a.max_end_time);
      for (const auto& z : a.zones) ASSERT_TRUE(z.from < z.to && z.speed > 0.0 && z.speed < 50.0);
    }
    for (const v2x::LaneAdvice& l : got.lam) ASSERT_TRUE(grid()->hasLane(l.target_lane));
  }
  EXPECT_GT(advice, 0u);  // some mutations leave a valid SPATEM: the paths were run
  EXPECT_GT(rx.count(world::RxVerdict::kUperMalformed) + rx.count(world::RxVerdict::kGnMalformed), 1000u);
}

// The AV reads the RSU's SPATEM one step after it was sent (the channel's step). Each
// MovementState carries the current and the next state, so at a switch the advice read is the
// state on at the reception step (what the light then shows), not the one before: every step of
// 130 s on grid3x3's fixed-time programs, every connection.
TEST(V2xReceiver, ReadAStepLaterTheAdviceIsTheStateOnThen) {
  const infra::RsuLayout layout = allSignals(*grid(), 10.0);
  infra::RsuBroadcaster rsu(*grid(), layout, std::nullopt, avPlane(), {});
  world::V2xReceiver rx(grid(), avPlane(), {});
  std::vector<std::vector<std::uint8_t>> last;
  int checked = 0, switches = 0;
  std::map<std::string, v2x::SignalPhase> before;
  for (double t = 0.0; t < 130.0; t += 0.1) {
    std::vector<std::vector<std::uint8_t>> frames;
    for (const infra::RsuSignal& s : layout.signals) {
      const auto [phase, next] = infra::fixedTimePhaseAt(grid()->signalPrograms().at(s.id), t);
      rsu.observe(s.id, t, phase, next, frames);
    }
    world::RxAdvice out;
    for (const auto& f : last) rx.receive(f.data(), f.size(), t, 2.0, &out);  // sent a step before
    for (const v2x::GlosaAdvice& a : out.glosa) {
      const map::Connection* link = nullptr;
      for (const map::Connection* c : grid()->connectionsFrom(a.ingress_lane))
        if (!a.egress_lanes.empty() && grid()->edge(c->to_edge).lanes.at(static_cast<std::size_t>(c->to_lane)) == a.egress_lanes[0])
          link = c;
      ASSERT_NE(link, nullptr);
      // The light at t: SUMO's state string of the phase running at t.
      const auto& prog = grid()->signalPrograms().at(link->tl);
      const char c = prog.phases[static_cast<std::size_t>(infra::fixedTimePhaseAt(prog, t).first)].state[static_cast<std::size_t>(link->link_index)];
      const v2x::SignalPhase seen = infra::signalPhase(c);
      EXPECT_EQ(a.phase, seen) << a.ingress_lane << " -> " << a.egress_lanes[0] << " at " << t;
      const std::string key = a.ingress_lane + ">" + a.egress_lanes[0];
      if (before.count(key) && before[key] != seen) ++switches;
      before[key] = seen;
      ++checked;
    }
    last = std::move(frames);
  }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(switches, 50);  // the switches were crossed
}

// Hostile MAPEMs that decode: a reference point "unavailable" (1800000001) or at a pole, and
// lanes with a node on the other side of the Earth. Reported, not used, never thrown, and fast.
TEST(V2xReceiver, AMapemThatCannotBePlacedIsReportedNotThrown) {
  const infra::RsuLayout layout = allSignals(*grid(), 10.0);
  infra::RsuBroadcaster rsu(*grid(), layout, std::nullopt, avPlane(), {});
  std::vector<std::vector<std::uint8_t>> frames;
  rsu.observe(layout.signals[0].id, 0.0, 0, 10.0, frames);
  const v2x::gn::Frame genuine = v2x::gn::decode(frames[0]);
  auto resend = [&](const v2x::its::Mapem& m) {
    v2x::gn::Frame f = genuine;
    f.payload = v2x::uper::encode(m);
    return v2x::gn::encode(f);
  };
  for (int variant = 0; variant < 3; ++variant) {
    v2x::its::Mapem m = v2x::uper::decode<v2x::its::Mapem>(genuine.payload);
    v2x::its::IntersectionGeometry& g = m.map.intersections->items.front();
    if (variant == 0) g.refPoint.long_ = 1800000001;  // unavailable
    if (variant == 1) g.refPoint.lat = 899000000;     // 89.9 degree
    if (variant == 2)
      for (v2x::its::GenericLane& l : g.laneSet.items) {
        auto& nodes = std::get<v2x::its::NodeSetXY>(l.nodeList.value);
        v2x::its::NodeXY far;
        v2x::its::NodeLLmD64b ll;
        ll.lat = -900000000;
        ll.lon = -1799999999;
        far.delta.value = ll;
        if (nodes.items.size() < 63) nodes.items.push_back(far);
      }
    world::V2xReceiver rx(grid(), avPlane(), {});
    world::RxAdvice out;
    const auto f = resend(m);
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(rx.receive(f.data(), f.size(), 0.0, 2.0, &out), world::RxVerdict::kAccepted) << variant;
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0) << variant;
    EXPECT_EQ(rx.intersectionsMatched(), 0u) << variant;
    ASSERT_FALSE(rx.problems().empty()) << variant;
    EXPECT_NE(rx.problems().back().find("not used"), std::string::npos) << rx.problems().back();
  }
}

// The public Bologna net through its own projection (PROJ, UTM zone 32) on both sides.
TEST(V2xReceiver, BolognaThroughTheNetsOwnProjection) {
  const auto proj = map::netProjection(std::string(COOPDRIVE_MAPS_DIR) + "/bologna_acosta/acosta_buslanes.net.xml",
                                       {0.0, 0.0});
  ASSERT_NE(dynamic_cast<const map::NetProjection*>(proj.get()), nullptr);
  const infra::RsuLayout layout = allSignals(*bologna(), 10.0);
  infra::RsuBroadcaster rsu(*bologna(), layout, std::nullopt, proj, {});
  world::V2xReceiver rx(bologna(), proj, {});
  std::vector<std::vector<std::uint8_t>> frames;
  for (const infra::RsuSignal& s : layout.signals) rsu.observe(s.id, 0.0, 0, 10.0, frames);
  world::RxAdvice out;
  for (const auto& f : frames) rx.receive(f.data(), f.size(), 0.0, 2.0, &out);
  EXPECT_EQ(rx.intersectionsMatched(), 7u);
  EXPECT_EQ(rx.lanesMatched(), 135u);
  EXPECT_TRUE(rx.problems().empty()) << rx.problems().front();
  std::set<std::string> lanes;
  for (const auto& a : out.glosa) lanes.insert(a.ingress_lane);
  EXPECT_EQ(lanes, signalisedLanes(*bologna()));
}
