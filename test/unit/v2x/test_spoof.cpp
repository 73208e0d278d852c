// Fault injection on the V2X path (issue 11): the spoofing sender's forgeries
// (include/coopdrive/v2x/spoof.hpp) decode as valid messages that contradict
// the signal, and the receiver's clock check drops datagrams stamped in the future.
#include <gtest/gtest.h>

// STL
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "coopdrive/v2x/codec.hpp"
#include "coopdrive/v2x/spoof.hpp"

using namespace coopdrive::v2x;

namespace {
GlosaAdvice red(double stamp) {
  GlosaAdvice g;
  g.timestamp = stamp;
  g.intersection_id = "J1";
  g.ingress_lane = "in_W_0";
  g.egress_lanes = {"out_E_0"};
  g.phase = SignalPhase::kRed;
  g.min_end_time = stamp + 20.0;
  g.likely_end_time = stamp + 22.0;
  g.max_end_time = stamp + 30.0;
  g.confidence = 0.8;
  g.zones = {{0, 50, 0.0}, {50, 100, 6.0}, {100, 150, 7.5}};
  return g;
}

Message decodeOne(const std::vector<std::uint8_t>& d) {
  Decoder dec;
  DecodeError e = DecodeError::kCount;
  const auto m = dec.decode(d.data(), d.size(), &e);
  EXPECT_TRUE(m.has_value()) << "forgery does not decode: " << toString(e);
  return m ? *m : Message{};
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
  EXPECT_THROW(Spoofer(SpoofKind::kLamBlocked), std::invalid_argument);  // needs the map's neighbours
}

TEST(Spoof, GreenWhileRedForgesAValidGreen) {
  Spoofer s(SpoofKind::kGreenWhileRed);
  const auto f = s.forge(encode(red(40.0)), 40.05);
  ASSERT_EQ(f.size(), 1u);
  const auto g = std::get<GlosaAdvice>(decodeOne(f[0]));
  EXPECT_EQ(g.phase, SignalPhase::kGreen);
  EXPECT_EQ(g.ingress_lane, "in_W_0");
  EXPECT_GT(g.likely_end_time, 60.0);
  for (const auto& z : g.zones) EXPECT_NEAR(z.speed, 13.89, 1e-9);
  // Nothing to forge from a green lane, a CAM or garbage.
  GlosaAdvice green = red(41.0);
  green.phase = SignalPhase::kGreen;
  EXPECT_TRUE(s.forge(encode(green), 41.0).empty());
  EXPECT_TRUE(s.forge({1, 2, 3}, 41.0).empty());
  EXPECT_EQ(s.forged(), 1u);
}

TEST(Spoof, RedOverEndsTheRedInThePast) {
  Spoofer s(SpoofKind::kRedOver);
  const auto f = s.forge(encode(red(40.0)), 40.0);
  ASSERT_EQ(f.size(), 1u);
  const auto g = std::get<GlosaAdvice>(decodeOne(f[0]));
  EXPECT_EQ(g.phase, SignalPhase::kRed);
  EXPECT_LT(g.max_end_time, 40.0);
  EXPECT_DOUBLE_EQ(g.timestamp, 40.0);
}

TEST(Spoof, LamBlockedAdvisesTheNeighbourLane) {
  Spoofer s(SpoofKind::kLamBlocked, [](const std::string& lane) { return lane == "in_W_0" ? "in_W_1" : ""; });
  const auto f = s.forge(encode(red(40.0)), 40.0);
  ASSERT_EQ(f.size(), 1u);
  const auto l = std::get<LaneAdvice>(decodeOne(f[0]));
  EXPECT_EQ(l.ingress_lane, "in_W_0");
  EXPECT_EQ(l.target_lane, "in_W_1");
  EXPECT_GT(l.trigger_distance, l.threshold_distance);
  GlosaAdvice other = red(40.0);
  other.ingress_lane = "in_N_0";  // no neighbour: no forgery
  EXPECT_TRUE(s.forge(encode(other), 40.0).empty());
}

TEST(Spoof, FutureStampsAreDroppedAndCountedByTheReceiver) {
  Spoofer s(SpoofKind::kFutureStamp);
  const auto f = s.forge(encode(red(40.0)), 40.0);
  ASSERT_EQ(f.size(), 1u);
  Decoder rx;
  DecodeError e = DecodeError::kCount;
  EXPECT_FALSE(rx.decode(f[0].data(), f[0].size(), 40.1, 0.5, &e).has_value());
  EXPECT_EQ(e, DecodeError::kFutureStamp);
  EXPECT_EQ(rx.dropped(DecodeError::kFutureStamp), 1u);
  EXPECT_EQ(rx.accepted(), 0u);
  // Within the skew: accepted; beyond it by a little: dropped; no clock: no check.
  const auto ok = encode(red(40.3));
  EXPECT_TRUE(rx.decode(ok.data(), ok.size(), 40.0, 0.5).has_value());
  const auto late = encode(red(40.6));
  EXPECT_FALSE(rx.decode(late.data(), late.size(), 40.0, 0.5).has_value());
  EXPECT_TRUE(rx.decode(late.data(), late.size(), std::numeric_limits<double>::quiet_NaN(), 0.5).has_value());
  EXPECT_EQ(rx.accepted(), 2u);
  EXPECT_EQ(rx.dropped(DecodeError::kFutureStamp), 2u);
  EXPECT_EQ(rx.droppedTotal(), 2u);
}
