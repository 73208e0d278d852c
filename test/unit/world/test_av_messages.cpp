// What cooperating AVs send each other (issue 20): world::AvSender's ETSI CAM with MAVEN's
// awareness message and MAVEN's platoon message, read back by world::V2xReceiver. What the
// stack's messages say comes back within the resolution of the standard's units (1 cm and 0.1
// micro-degree, 0.1 degree, 0.01 m/s, 0.1 m/s^2, 1 ms), on a tangent plane and through the
// Bologna net's own projection (PROJ, UTM 32 with its grid convergence); the stations are the
// run's AV names; stamps are read back from generationDeltaTime across its 65.536 s wrap; a CAM
// takes its sender's latest awareness message; what the messages cannot carry is refused at
// the sender, and what a receiver cannot use is counted, never thrown.
#include <gtest/gtest.h>

// STL
#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/net_projection.hpp"
#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/its/maven.hpp"
#include "coopdrive/v2x/uper.hpp"
#include "coopdrive/world/av_messages.hpp"
#include "coopdrive/world/v2x_receiver.hpp"
#include "geo_fixtures.hpp"

using namespace coopdrive;
using coopdrive::test::plane;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSkew = 2.0;

std::shared_ptr<const map::HdMap> grid() {
  static const auto m =
      std::make_shared<const map::HdMap>(map::HdMap::fromNetFile(std::string(COOPDRIVE_TEST_DATA_DIR) + "/grid3x3.net.xml"));
  return m;
}
std::shared_ptr<const map::Projection> tangent() {
  return std::shared_ptr<const map::Projection>(&plane(), [](const map::Projection*) {});
}
std::shared_ptr<const map::Projection> bolognaProj() {
  static const auto p = map::netProjection(
      std::string(COOPDRIVE_MAPS_DIR) + "/bologna_acosta/acosta_buslanes.net.xml", {0.0, 0.0});
  return p;
}
world::StationNames names() { return world::StationNames({"av1", "av2", "av3"}, 2000, 1000); }

struct Link {
  world::AvSender sender;
  world::V2xReceiver receiver;
  Link(std::shared_ptr<const map::Projection> p, const std::string& av, double utc = 0.0)
      : sender(p, {utc}, names(), names().stationOf(av)), receiver(grid(), p, params(utc)) {}
  static world::V2xReceiverParams params(double utc) {
    world::V2xReceiverParams r;
    r.clock = {utc};
    r.stations = names();
    return r;
  }
  world::RxAdvice send(const std::vector<std::vector<std::uint8_t>>& frames, double now) {
    world::RxAdvice out;
    for (const auto& f : frames)
      EXPECT_EQ(receiver.receive(f.data(), f.size(), now, kSkew, &out), world::RxVerdict::kAccepted);
    return out;
  }
};

v2x::Cam cam(double t) {
  v2x::Cam c;
  c.timestamp = t;
  c.sender_id = "av2";
  c.x = 123.456;
  c.y = -78.9;
  c.heading = 0.7;
  c.speed = 13.37;
  c.accel = -1.26;
  c.length = 4.6;
  c.width = 1.8;
  c.route_ahead = {"E1", "E2", ":J3_0"};
  c.platoon_capable = true;
  c.platoon_desire = true;
  c.lane_change = v2x::LaneChange::kLeft;
  return c;
}

double wrap(double a) { return std::atan2(std::sin(a), std::cos(a)); }

}  // namespace

TEST(StationNames, AvsAreTheBlockAfterTheBaseAndStrangersAreNamedByTheirId) {
  const world::StationNames n = names();
  EXPECT_EQ(n.stationOf("av1"), 2000u);
  EXPECT_EQ(n.stationOf("av3"), 2002u);
  EXPECT_EQ(n.nameOf(2001), "av2");
  EXPECT_EQ(n.nameOf(2003), "station_2003");
  EXPECT_EQ(n.nameOf(1000), "station_1000");
  EXPECT_EQ(n.find("station_77"), std::optional<std::uint32_t>(77));
  EXPECT_FALSE(n.find("av9"));
  EXPECT_FALSE(n.find("station_x1"));
  EXPECT_THROW(n.stationOf("av9"), std::invalid_argument);
  EXPECT_THROW(world::StationNames({"av1", "av2"}, 999, 1000), std::invalid_argument) << "overlaps the RSU";
  EXPECT_THROW(world::StationNames({"av1", "av1"}, 2000, 1000), std::invalid_argument);
  EXPECT_THROW(world::StationNames({"station_5"}, 2000, 1000), std::invalid_argument);
  EXPECT_THROW(world::StationNames({"av1"}, -1, 1000), std::invalid_argument);
  EXPECT_THROW(world::StationNames({"av1", "av2"}, 2147483647LL, 1000), std::invalid_argument);
}

TEST(GenerationDeltaTime, IsReadBackAsTheLatestTimeNotAfterTheReceiversAcrossTheWrap) {
  for (const double utc : {0.0, 1234.5}) {
    const v2x::its::SpatClock clock{utc};
    for (const double t : {0.0, 12.3, 65.535, 65.536, 100.0, 1000.7, 86400.1}) {
      const int gdt = static_cast<int>(world::timestampIts(t, clock) % 65536);
      EXPECT_NEAR(world::fromGenerationDeltaTime(gdt, t, clock), t, 1e-9);
      EXPECT_NEAR(world::fromGenerationDeltaTime(gdt, t + 0.5, clock), t, 1e-9);
      EXPECT_NEAR(world::fromGenerationDeltaTime(gdt, t + 65.5, clock), t, 1e-9);
      // more than a wrap later: a wrap later (the newest it can be)
      EXPECT_NEAR(world::fromGenerationDeltaTime(gdt, t + 70.0, clock), t + 65.536, 1e-9);
      // a receiver behind the sender: a wrap earlier (never from the future)
      EXPECT_NEAR(world::fromGenerationDeltaTime(gdt, t - 0.001, clock), t - 65.536, 1e-9);
    }
  }
}

TEST(Heading, IsFromNorthClockwiseOnThePlaneAndThroughProj) {
  const map::Projection& p = plane();
  EXPECT_EQ(world::headingValue(p, {0, 0}, kPi / 2), 0);     // north
  EXPECT_EQ(world::headingValue(p, {0, 0}, 0.0), 900);       // east
  EXPECT_EQ(world::headingValue(p, {0, 0}, -kPi / 2), 1800); // south
  EXPECT_EQ(world::headingValue(p, {0, 0}, kPi), 2700);      // west
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> yaw(-kPi, kPi), xy(-2000.0, 2000.0);
  for (const auto& proj : {tangent(), bolognaProj()})
    for (int i = 0; i < 500; ++i) {
      const Eigen::Vector2d at(xy(rng), xy(rng));
      const double a = yaw(rng);
      const int v = world::headingValue(*proj, at, a);
      ASSERT_GE(v, 0);
      ASSERT_LT(v, 3600);
      EXPECT_LE(std::abs(wrap(world::yawOf(*proj, at, v) - a)), 0.05 * kPi / 180.0 + 1e-9);
    }
  // UTM's grid north is not true north away from the central meridian: the CAM says true north
  const auto& b = *bolognaProj();
  const Eigen::Vector2d centre = b.toXY({44.4949, 11.3426});
  EXPECT_NE(world::headingValue(b, centre, kPi / 2), 0) << "Bologna is ~1.6 degree east of UTM 32's meridian";
}

TEST(AvMessages, ACamAndItsAwarenessComeBackAsSentWithinTheStandardsUnits) {
  for (const auto& proj : {tangent(), bolognaProj()}) {
    Link l(proj, "av2", 17.0);
    const v2x::Cam sent = cam(42.3);
    const auto frames = l.sender.cam(sent);
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(v2x::gn::decode(frames[0]).destination_port, v2x::gn::port::kMavenAwareness) << "awareness first";
    EXPECT_EQ(v2x::gn::decode(frames[1]).destination_port, v2x::gn::port::kCam);
    const world::RxAdvice out = l.send(frames, 42.4);
    ASSERT_EQ(out.cam.size(), 1u);
    const v2x::Cam& got = out.cam[0];
    EXPECT_NEAR(got.timestamp, 42.3, 1e-9);
    EXPECT_EQ(got.sender_id, "av2");
    EXPECT_NEAR(got.x, sent.x, 0.015);
    EXPECT_NEAR(got.y, sent.y, 0.015);
    EXPECT_NEAR(wrap(got.heading - sent.heading), 0.0, 0.05 * kPi / 180.0 + 1e-9);
    EXPECT_NEAR(got.speed, sent.speed, 0.005 + 1e-9);
    EXPECT_NEAR(got.accel, sent.accel, 0.05 + 1e-9);
    EXPECT_NEAR(got.length, sent.length, 0.05 + 1e-9);
    EXPECT_NEAR(got.width, sent.width, 0.05 + 1e-9);
    EXPECT_EQ(got.route_ahead, sent.route_ahead);
    EXPECT_TRUE(got.platoon_capable);
    EXPECT_TRUE(got.platoon_desire);
    EXPECT_EQ(got.lane_change, v2x::LaneChange::kLeft);
    EXPECT_TRUE(out.platoon.empty());
  }
}

TEST(AvMessages, TheCamIsAnEtsiCamWithTheTurnSignalInItsLowFrequencyContainer) {
  Link l(tangent(), "av3");
  v2x::Cam c = cam(5.0);
  c.sender_id = "av3";
  c.lane_change = v2x::LaneChange::kRight;
  const v2x::gn::Frame f = v2x::gn::decode(l.sender.cam(c)[1]);
  EXPECT_EQ(f.source.address.mid, 2002u);
  EXPECT_EQ(f.source.address.station_type, 5);
  EXPECT_TRUE(f.mobile);
  const auto m = v2x::uper::decode<v2x::its::Cam>(f.payload);
  EXPECT_EQ(m.header.messageID, 2);
  EXPECT_EQ(m.header.protocolVersion, 2);
  EXPECT_EQ(m.header.stationID, 2002);
  EXPECT_EQ(m.cam.generationDeltaTime, world::timestampIts(5.0, {0.0}) % 65536);
  const auto& hf = std::get<v2x::its::BasicVehicleContainerHighFrequency>(m.cam.camParameters.highFrequencyContainer.value);
  EXPECT_EQ(hf.speed.speedValue, 1337);
  EXPECT_EQ(hf.longitudinalAcceleration.value, -13);
  EXPECT_EQ(hf.vehicleLength.vehicleLengthValue, 46);
  EXPECT_EQ(hf.vehicleWidth, 18);
  EXPECT_EQ(hf.heading.headingValue, world::headingValue(plane(), {c.x, c.y}, c.heading));
  EXPECT_EQ(hf.curvature.curvatureValue, 1023) << "not known to the stack: unavailable";
  ASSERT_TRUE(m.cam.camParameters.lowFrequencyContainer);
  const auto& lf = std::get<v2x::its::BasicVehicleContainerLowFrequency>(m.cam.camParameters.lowFrequencyContainer->value);
  EXPECT_EQ(lf.exteriorLights.bits, (std::vector<bool>{false, false, false, true, false, false, false, false}));
  EXPECT_EQ(f.source.latitude, m.cam.camParameters.basicContainer.referencePosition.latitude);
  EXPECT_EQ(f.source.speed, 1337);
}

TEST(AvMessages, APlatoonMessageComesBackWithItsStationsAsTheRunsAvs) {
  for (const auto& proj : {tangent(), bolognaProj()}) {
    Link l(proj, "av2");
    v2x::PlatoonMessage p;
    p.timestamp = 100.2;
    p.sender_id = "av2";
    p.platoon_id = "av1";
    p.role = 2;
    p.position = 1;
    p.predecessor = "av1";
    p.follower = "av3";
    p.distance_state = 2;
    p.x = -50.25;
    p.y = 410.0;
    p.speed = 12.345;
    p.accel = 0.96;
    p.time_gap = 1.5;
    for (int k = 0; k < 60; ++k) p.trajectory.push_back({100.2 + 0.5 * k, 12.0 + 0.01 * k});
    const world::RxAdvice out = l.send({l.sender.platoon(p)}, 100.3);
    ASSERT_EQ(out.platoon.size(), 1u);
    const v2x::PlatoonMessage& q = out.platoon[0];
    EXPECT_NEAR(q.timestamp, 100.2, 1e-9);
    EXPECT_EQ(q.sender_id, "av2");
    EXPECT_EQ(q.platoon_id, "av1");
    EXPECT_EQ(q.role, 2);
    EXPECT_EQ(q.position, 1);
    EXPECT_EQ(q.predecessor, "av1");
    EXPECT_EQ(q.follower, "av3");
    EXPECT_EQ(q.distance_state, 2);
    EXPECT_NEAR(q.x, p.x, 0.015);
    EXPECT_NEAR(q.y, p.y, 0.015);
    EXPECT_NEAR(q.speed, p.speed, 0.005 + 1e-9);
    EXPECT_NEAR(q.accel, p.accel, 0.05 + 1e-9);
    EXPECT_NEAR(q.time_gap, 1.5, 1e-9);
    ASSERT_EQ(q.trajectory.size(), 50u) << "the nearest 50 samples: a longer plan is cut";
    for (std::size_t k = 0; k < 50; ++k) {
      EXPECT_NEAR(q.trajectory[k].t, p.trajectory[k].t, 0.005 + 1e-9);
      EXPECT_NEAR(q.trajectory[k].speed, p.trajectory[k].speed, 0.005 + 1e-9);
    }
    // A leader without neighbours, not yet named: absent, and back empty
    v2x::PlatoonMessage lead = p;
    lead.platoon_id.clear();
    lead.predecessor.clear();
    lead.follower.clear();
    lead.trajectory.clear();
    const world::RxAdvice o2 = l.send({l.sender.platoon(lead)}, 100.3);
    ASSERT_EQ(o2.platoon.size(), 1u);
    EXPECT_EQ(o2.platoon[0].platoon_id, "");
    EXPECT_EQ(o2.platoon[0].predecessor, "");
    EXPECT_EQ(o2.platoon[0].follower, "");
    EXPECT_TRUE(o2.platoon[0].trajectory.empty());
  }
}

TEST(AvMessages, ACamTakesItsSendersLatestAwarenessAndNotAnotherStations) {
  Link l2(tangent(), "av2");
  Link l3(tangent(), "av3");
  world::V2xReceiver& rx = l2.receiver;  // one receiver hears both
  world::RxAdvice out;
  // av2: its awareness then its CAM at 10.0
  for (const auto& f : l2.sender.cam(cam(10.0))) rx.receive(f.data(), f.size(), 10.0, kSkew, &out);
  // av3: not capable; its awareness lost: only its CAM arrives
  v2x::Cam c3 = cam(10.0);
  c3.sender_id = "av3";
  const auto f3 = l3.sender.cam(c3);
  rx.receive(f3[1].data(), f3[1].size(), 10.0, kSkew, &out);
  ASSERT_EQ(out.cam.size(), 2u);
  EXPECT_TRUE(out.cam[0].platoon_capable);
  EXPECT_EQ(out.cam[1].sender_id, "av3");
  EXPECT_FALSE(out.cam[1].platoon_capable) << "no awareness of av3: not a platoon candidate";
  EXPECT_TRUE(out.cam[1].route_ahead.empty());
  // av2's next awareness lost: its CAM 0.5 s later keeps the one before
  out = {};
  v2x::Cam later = cam(10.5);
  later.route_ahead = {"E2"};
  const auto f2 = l2.sender.cam(later);
  rx.receive(f2[1].data(), f2[1].size(), 10.5, kSkew, &out);
  ASSERT_EQ(out.cam.size(), 1u);
  EXPECT_TRUE(out.cam[0].platoon_capable);
  EXPECT_EQ(out.cam[0].route_ahead, (std::vector<std::string>{"E1", "E2", ":J3_0"}));
  // ... but not beyond kAwarenessMaxAge
  out = {};
  const auto f4 = l2.sender.cam(cam(10.0 + world::kAwarenessMaxAge + 0.1));
  rx.receive(f4[1].data(), f4[1].size(), 12.2, kSkew, &out);
  ASSERT_EQ(out.cam.size(), 1u);
  EXPECT_FALSE(out.cam[0].platoon_capable);
}

TEST(AvMessages, WhatTheMessagesCannotCarryIsRefusedAtTheSender) {
  Link l(tangent(), "av2");
  v2x::Cam c = cam(1.0);
  c.speed = std::nan("");
  EXPECT_THROW(l.sender.cam(c), std::invalid_argument);
  c = cam(1.0);
  c.length = 0.0;
  EXPECT_THROW(l.sender.cam(c), std::invalid_argument);
  c = cam(1.0);
  c.route_ahead = {std::string(65, 'e')};
  EXPECT_THROW(l.sender.cam(c), std::invalid_argument) << "a road name beyond 64 characters";
  c = cam(1.0);
  c.lane_change = static_cast<v2x::LaneChange>(3);
  EXPECT_THROW(l.sender.cam(c), std::invalid_argument);
  c = cam(1.0);
  c.route_ahead.assign(20, "E");
  EXPECT_EQ(v2x::uper::decode<v2x::its::MavenAwareness>(v2x::gn::decode(l.sender.cam(c)[0]).payload).routeAhead.items.size(),
            16u) << "the nearest 16 edges: a longer route is cut";
  v2x::PlatoonMessage p;
  p.timestamp = 3.0;
  p.sender_id = "av2";
  p.predecessor = "av7";  // not of the run
  p.speed = 10.0;
  EXPECT_THROW(l.sender.platoon(p), std::invalid_argument);
  p.predecessor = "av1";
  p.role = 5;
  EXPECT_THROW(l.sender.platoon(p), std::invalid_argument);
  p.role = 1;
  p.trajectory = {{2.0, 10.0}};  // before the message
  EXPECT_THROW(l.sender.platoon(p), std::invalid_argument);
  p.trajectory = {{3.0, std::nan("")}};
  EXPECT_THROW(l.sender.platoon(p), std::invalid_argument);
  p.trajectory.clear();
  p.time_gap = 11.0;
  EXPECT_THROW(l.sender.platoon(p), std::invalid_argument);
  p.time_gap = 1.0;
  EXPECT_NO_THROW(l.sender.platoon(p));
}

TEST(AvMessages, ACamWithoutPositionOrOfAnRsuIsUnusableAndCountedNeverThrown) {
  Link l(tangent(), "av1");
  auto send = [&](const v2x::its::Cam& m) {
    v2x::gn::Frame f;
    f.destination_port = v2x::gn::port::kCam;
    f.payload = v2x::uper::encode(m);
    const auto d = v2x::gn::encode(f);
    world::RxAdvice out;
    const world::RxVerdict v = l.receiver.receive(d.data(), d.size(), 5.0, kSkew, &out);
    EXPECT_EQ(out.cam.size(), v == world::RxVerdict::kAccepted ? 1u : 0u) << world::toString(v);
    return v;
  };
  v2x::its::Cam m;  // the defaults: position, speed, heading unavailable
  m.header.messageID = 2;
  m.header.stationID = 2001;
  m.cam.camParameters.highFrequencyContainer.value = v2x::its::BasicVehicleContainerHighFrequency();
  EXPECT_EQ(send(m), world::RxVerdict::kUnusable);
  m.cam.camParameters.highFrequencyContainer.value = v2x::its::RsuContainerHighFrequency();
  m.cam.camParameters.basicContainer.referencePosition.latitude = 444949000;
  m.cam.camParameters.basicContainer.referencePosition.longitude = 113426000;
  EXPECT_EQ(send(m), world::RxVerdict::kUnusable) << "an RSU's CAM: not a vehicle";
  m.header.messageID = 4;
  EXPECT_EQ(send(m), world::RxVerdict::kWrongMessage);
  EXPECT_EQ(l.receiver.count(world::RxVerdict::kUnusable), 2u);
  // Speed or heading unavailable alone
  m.cam.camParameters.highFrequencyContainer.value = v2x::its::BasicVehicleContainerHighFrequency();
  m.header.messageID = 2;
  {
    auto& hf = std::get<v2x::its::BasicVehicleContainerHighFrequency>(m.cam.camParameters.highFrequencyContainer.value);
    hf.heading.headingValue = 900;  // speed still unavailable
    EXPECT_EQ(send(m), world::RxVerdict::kUnusable);
    hf.heading.headingValue = 3601;
    hf.speed.speedValue = 500;
    EXPECT_EQ(send(m), world::RxVerdict::kUnusable);
    hf.heading.headingValue = 900;
    EXPECT_EQ(send(m), world::RxVerdict::kAccepted);
  }
}

TEST(AvMessages, RandomFramesNeverThrowAndGiveFiniteMessagesOfThisRunsTime) {
  // Random CAMs / awareness / platoon messages (root values inside every constraint), on the
  // tangent plane and through PROJ (UTM 32 gives infinity far from its zone): never a throw,
  // what comes out is finite, stamped within [0, now + skew].
  for (const auto& proj : {tangent(), bolognaProj()}) {
  Link l(proj, "av1");
  for (std::uint64_t s = 1; s <= 300; ++s) {
    for (const std::uint16_t port : {v2x::gn::port::kCam, v2x::gn::port::kMavenAwareness, v2x::gn::port::kMavenPlatoon}) {
      v2x::gn::Frame f;
      f.destination_port = port;
      if (port == v2x::gn::port::kCam) {
        auto c = v2x::uper::random<v2x::its::Cam>(s);
        c.header.messageID = 2;
        f.payload = v2x::uper::encode(c);
      } else if (port == v2x::gn::port::kMavenAwareness) {
        auto c = v2x::uper::random<v2x::its::MavenAwareness>(s);
        c.header.messageID = 201;
        f.payload = v2x::uper::encode(c);
      } else {
        auto c = v2x::uper::random<v2x::its::MavenPlatoon>(s);
        c.header.messageID = 202;
        f.payload = v2x::uper::encode(c);
      }
      const auto d = v2x::gn::encode(f);
      world::RxAdvice out;
      world::RxVerdict v = world::RxVerdict::kCount;
      ASSERT_NO_THROW(v = l.receiver.receive(d.data(), d.size(), 5.0, kSkew, &out));
      EXPECT_TRUE(v == world::RxVerdict::kAccepted || v == world::RxVerdict::kUnusable ||
                  v == world::RxVerdict::kBeforeStart) << world::toString(v);
      for (const auto& c : out.cam) {
        EXPECT_TRUE(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.heading) && std::isfinite(c.speed));
        EXPECT_LE(c.timestamp, 5.0 + kSkew);
        EXPECT_GE(c.timestamp, 0.0);
      }
      for (const auto& p : out.platoon) {
        EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.speed));
        EXPECT_LE(p.timestamp, 5.0 + kSkew);
        EXPECT_GE(p.timestamp, 0.0);
      }
    }
  }
  EXPECT_GT(l.receiver.count(world::RxVerdict::kAccepted), 100u);
  EXPECT_GT(l.receiver.count(world::RxVerdict::kBeforeStart), 100u) << "gdt drawn at random: most before 5 s";
  }
}

TEST(AvMessages, AStampBeforeTheRunOrAPositionOutsideTheProjectionIsNotUsed) {
  // At 10 s a CAM whose generationDeltaTime is 30 s ahead reads as 35.5 s before the run.
  Link l(tangent(), "av1");
  const auto early = l.sender.cam(cam(40.0));
  world::RxAdvice out;
  EXPECT_EQ(l.receiver.receive(early[1].data(), early[1].size(), 10.0, kSkew, &out), world::RxVerdict::kBeforeStart);
  EXPECT_EQ(l.receiver.receive(early[0].data(), early[0].size(), 10.0, kSkew, &out), world::RxVerdict::kBeforeStart);
  v2x::PlatoonMessage p;
  p.timestamp = 40.0;
  p.sender_id = "av2";
  p.speed = 10.0;
  const auto pf = l.sender.platoon(p);
  EXPECT_EQ(l.receiver.receive(pf.data(), pf.size(), 10.0, kSkew, &out), world::RxVerdict::kBeforeStart);
  EXPECT_TRUE(out.cam.empty() && out.platoon.empty());
  // Through UTM 32, a position at 0 N 100 E is infinite: unusable, not an infinite CAM.
  Link b(bolognaProj(), "av1");
  v2x::its::Cam m = v2x::uper::decode<v2x::its::Cam>(v2x::gn::decode(b.sender.cam(cam(5.0))[1]).payload);
  m.cam.camParameters.basicContainer.referencePosition.latitude = 0;
  m.cam.camParameters.basicContainer.referencePosition.longitude = 1000000000;
  v2x::gn::Frame f;
  f.destination_port = v2x::gn::port::kCam;
  f.payload = v2x::uper::encode(m);
  const auto d = v2x::gn::encode(f);
  EXPECT_EQ(b.receiver.receive(d.data(), d.size(), 5.0, kSkew, &out), world::RxVerdict::kUnusable);
  EXPECT_TRUE(out.cam.empty());
}

TEST(AvMessages, AReorderedAwarenessStillJoinsItsCam) {
  Link l(tangent(), "av2");
  world::RxAdvice out;
  v2x::Cam at10 = cam(10.0);
  at10.route_ahead = {"E1"};
  v2x::Cam at101 = cam(10.1);
  at101.route_ahead = {"E2"};
  at101.platoon_desire = false;
  const auto a = l.sender.cam(at10), b = l.sender.cam(at101);
  // arrive: awareness(10.1), awareness(10.0), CAM(10.1), CAM(10.0)
  for (const auto* f : {&b[0], &a[0], &b[1], &a[1]}) l.receiver.receive(f->data(), f->size(), 10.2, kSkew, &out);
  ASSERT_EQ(out.cam.size(), 2u);
  EXPECT_EQ(out.cam[0].route_ahead, (std::vector<std::string>{"E2"}));
  EXPECT_FALSE(out.cam[0].platoon_desire);
  EXPECT_EQ(out.cam[1].route_ahead, (std::vector<std::string>{"E1"})) << "its own, not the newer one";
  EXPECT_TRUE(out.cam[1].platoon_desire);
}

TEST(AvMessages, AFloodOfForeignStationsNeverPushesOutTheRunsAvs) {
  Link l(tangent(), "av1");
  world::RxAdvice out;
  for (std::uint32_t st = 5000; st < 5600; ++st) {  // 600 forged stations' awareness
    v2x::its::MavenAwareness a;
    a.header.protocolVersion = 2;
    a.header.messageID = 201;
    a.header.stationID = st;
    a.generationDeltaTime = static_cast<int>(world::timestampIts(9.9, {0.0}) % 65536);
    a.platoonCapable = true;
    v2x::gn::Frame f;
    f.destination_port = v2x::gn::port::kMavenAwareness;
    f.payload = v2x::uper::encode(a);
    const auto d = v2x::gn::encode(f);
    ASSERT_EQ(l.receiver.receive(d.data(), d.size(), 10.0, kSkew, &out), world::RxVerdict::kAccepted);
    if (st == 5400)  // av2's own, after 400 of them
      for (const auto& g : Link(tangent(), "av2").sender.cam(cam(10.0)))
        l.receiver.receive(g.data(), g.size(), 10.0, kSkew, &out);
  }
  ASSERT_EQ(out.cam.size(), 1u);
  out = {};
  const auto later = Link(tangent(), "av2").sender.cam(cam(10.3));
  l.receiver.receive(later[1].data(), later[1].size(), 10.3, kSkew, &out);  // its awareness lost
  ASSERT_EQ(out.cam.size(), 1u);
  EXPECT_TRUE(out.cam[0].platoon_capable) << "av2's awareness outlived 600 forged stations";
}
