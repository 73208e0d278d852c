// Fault injection on the V2X path (issue 11, on the ETSI messages of issue 20): the spoofing
// sender's forgeries (include/coopdrive/v2x/spoof.hpp) are GN frames with a SPATEM / LAM that
// the AV's receiver reads as valid advice contradicting the signal, and a forgery stamped in
// the future is dropped by the receiver's clock check.
#include <gtest/gtest.h>

// STL
#include <memory>
#include <stdexcept>
#include <vector>

#include "coopdrive/infra/rsu_broadcast.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/spoof.hpp"
#include "coopdrive/world/v2x_receiver.hpp"

using namespace coopdrive;
using namespace coopdrive::v2x;

namespace {
std::shared_ptr<const map::HdMap> grid() {
  static const auto m =
      std::make_shared<const map::HdMap>(map::HdMap::fromNetFile(std::string(COOPDRIVE_TEST_DATA_DIR) + "/grid3x3.net.xml"));
  return m;
}
std::shared_ptr<const map::Projection> plane() {
  static const auto p = std::make_shared<map::LocalTangentPlane>(map::GeoPoint{44.4949, 11.3426});
  return p;
}
constexpr double kNow = 40.0;

/// The RSU's frames for grid3x3's first signal at kNow (MAPEM, SPATEM), some of its groups red.
struct Rsu {
  std::string id;
  std::vector<std::vector<std::uint8_t>> frames;
};
Rsu rsuFrames() {
  infra::RsuLayout l;
  l.broadcast_rate = 10.0;
  for (const auto& [id, prog] : grid()->signalPrograms()) l.signals.push_back(infra::rsuSignal(*grid(), id));
  l.signals.resize(1);
  infra::RsuBroadcaster rsu(*grid(), l, std::nullopt, plane(), {});
  Rsu r{l.signals[0].id, {}};
  rsu.observe(r.id, kNow, 0, kNow + 20.0, r.frames);
  return r;
}

/// What the AV reads of the genuine frames and then of the forgeries.
struct Read {
  world::RxAdvice genuine, forged;
  std::vector<world::RxVerdict> verdicts;
};
Read readThrough(Spoofer& s) {
  const Rsu r = rsuFrames();
  world::V2xReceiver rx(grid(), plane(), {});
  Read out;
  std::vector<std::vector<std::uint8_t>> forgeries;
  for (const auto& f : r.frames) {
    rx.receive(f.data(), f.size(), kNow, 2.0, &out.genuine);
    for (auto& x : s.forge(f, kNow + 0.05)) forgeries.push_back(std::move(x));
  }
  for (const auto& f : forgeries) out.verdicts.push_back(rx.receive(f.data(), f.size(), kNow + 0.05, 2.0, &out.forged));
  return out;
}
}  // namespace

TEST(Spoof, KindsParseAndUnknownIsNamed) {
  EXPECT_EQ(parseSpoofKind("green_while_red"), SpoofKind::kGreenWhileRed);
  EXPECT_EQ(parseSpoofKind("future_stamp"), SpoofKind::kFutureStamp);
  try {
    parseSpoofKind("greenwhilered");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("greenwhilered"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("red_over"), std::string::npos);
  }
}

TEST(Spoof, GreenWhileRedForgesAValidGreen) {
  Spoofer s(SpoofKind::kGreenWhileRed);
  const Read r = readThrough(s);
  ASSERT_EQ(r.verdicts, std::vector<world::RxVerdict>{world::RxVerdict::kAccepted});
  EXPECT_EQ(s.forged(), 1u);
  int red = 0, turned = 0;
  for (std::size_t i = 0; i < r.genuine.glosa.size(); ++i) {
    const GlosaAdvice& g = r.genuine.glosa[i];
    const GlosaAdvice& f = r.forged.glosa.at(i);  // the same lanes and connections, in the same order
    EXPECT_EQ(f.ingress_lane, g.ingress_lane);
    if (g.phase != SignalPhase::kRed) {
      EXPECT_EQ(f.phase, g.phase);
      continue;
    }
    ++red;
    turned += f.phase == SignalPhase::kGreen;
    EXPECT_NEAR(f.max_end_time, kNow + 30.05, 0.11);
  }
  EXPECT_GT(red, 0);
  EXPECT_EQ(turned, red);
}

TEST(Spoof, RedOverEndsTheRedInThePast) {
  Spoofer s(SpoofKind::kRedOver);
  const Read r = readThrough(s);
  ASSERT_EQ(r.verdicts, std::vector<world::RxVerdict>{world::RxVerdict::kAccepted});
  int red = 0;
  for (const GlosaAdvice& f : r.forged.glosa) {
    if (f.phase != SignalPhase::kRed) continue;
    ++red;
    EXPECT_LT(f.max_end_time, kNow);
    EXPECT_DOUBLE_EQ(f.confidence, 1.0);
  }
  EXPECT_GT(red, 0);
}

TEST(Spoof, LamBlockedAdvisesTheNeighbourLane) {
  Spoofer s(SpoofKind::kLamBlocked);
  const Read r = readThrough(s);
  ASSERT_EQ(r.verdicts, std::vector<world::RxVerdict>{world::RxVerdict::kAccepted});
  ASSERT_FALSE(r.forged.lam.empty());
  for (const LaneAdvice& l : r.forged.lam) {
    EXPECT_NE(l.ingress_lane, l.target_lane);
    EXPECT_EQ(grid()->lane(l.ingress_lane).edge, grid()->lane(l.target_lane).edge);  // its neighbour
    EXPECT_DOUBLE_EQ(l.trigger_distance, 250.0);
  }
}

TEST(Spoof, FutureStampsAreDroppedAndCountedByTheReceiver) {
  Spoofer s(SpoofKind::kFutureStamp);
  const Read r = readThrough(s);
  EXPECT_EQ(r.verdicts, std::vector<world::RxVerdict>{world::RxVerdict::kFutureStamp});
  EXPECT_TRUE(r.forged.glosa.empty());
}

TEST(Spoof, GarbageAndOtherMessagesGiveNothing) {
  Spoofer s(SpoofKind::kGreenWhileRed);
  EXPECT_TRUE(s.forge({1, 2, 3}, kNow).empty());
  const Rsu r = rsuFrames();
  EXPECT_TRUE(s.forge(r.frames[0], kNow).empty());  // the MAPEM: learnt, nothing forged
  std::vector<std::uint8_t> cut = r.frames[1];
  cut.resize(cut.size() - 3);
  EXPECT_TRUE(s.forge(cut, kNow).empty());
  EXPECT_EQ(s.forged(), 0u);
}
