#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include <zlib.h>

#include "coopdrive/v2x/codec.hpp"

using namespace coopdrive::v2x;

namespace {
GlosaAdvice glosa() {
  GlosaAdvice g;
  g.timestamp = 12.5;
  g.intersection_id = "J1";
  g.ingress_lane = "in_0";
  g.egress_lanes = {"out_0", "out_1"};
  g.phase = SignalPhase::kRed;
  g.min_end_time = 20.0;
  g.likely_end_time = 22.0;
  g.max_end_time = 31.0;
  g.confidence = 0.6;
  g.stop_line_x = 850.0;
  g.stop_line_y = -1.6;
  g.zones = {{0, 50, 0.0}, {50, 100, 8.3}, {100, 150, 9.7}};
  return g;
}
LaneAdvice lam() { return {3.0, "J1", "in_0", "in_1", 200.0, 40.0}; }
PlatoonMessage platoon() { return {1.0, "av1", "p1", 1, 0, 10.0, -2.0, 13.0, 0.5, 1.5}; }

// Rewrites the header's length and CRC for a changed payload (to reach the payload checks).
void fixHeader(std::vector<std::uint8_t>& d) {
  const std::uint32_t len = static_cast<std::uint32_t>(d.size() - kHeaderSize);
  const std::uint32_t crc = static_cast<std::uint32_t>(crc32(0L, d.data() + kHeaderSize, len));
  for (int i = 0; i < 4; ++i) {
    d[8 + i] = static_cast<std::uint8_t>(len >> (8 * i));
    d[12 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  }
}
DecodeError errorOf(Decoder& dec, const std::vector<std::uint8_t>& d) {
  DecodeError e = DecodeError::kCount;
  EXPECT_FALSE(dec.decode(d.data(), d.size(), &e).has_value());
  return e;
}
}  // namespace

TEST(V2xCodec, RoundTripsEveryMessage) {
  Decoder dec;
  for (const Message& m : {Message(glosa()), Message(lam()), Message(platoon())}) {
    const auto bytes = encode(m);
    const auto back = dec.decode(bytes.data(), bytes.size());
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->index(), m.index());
    EXPECT_TRUE(*back == m);
  }
  EXPECT_EQ(dec.accepted(), 3u);
  EXPECT_EQ(dec.droppedTotal(), 0u);
}

TEST(V2xCodec, HeaderIsTheDocumentedLayout) {
  const auto b = encode(lam());
  // "CDVX" little-endian magic, version 2, type 2 (LaneAdvice), reserved 0.
  EXPECT_EQ(std::string(b.begin(), b.begin() + 4), "CDVX");
  EXPECT_EQ(b[4], 2);
  EXPECT_EQ(b[5], 2);
  EXPECT_EQ(b[6] | (b[7] << 8), 0);
  // payload: f64 + 3 strings (2+2, 2+4, 2+4) + 2 f64 = 8 + 16 + 16 = 40 bytes
  EXPECT_EQ(b[8] | (b[9] << 8), 40);
  EXPECT_EQ(b.size(), kHeaderSize + 40);
}

TEST(V2xCodec, DropsAndCountsEveryKindOfGarbage) {
  Decoder dec;
  const auto good = encode(glosa());
  auto d = good;
  d.resize(10);
  EXPECT_EQ(errorOf(dec, d), DecodeError::kShort);
  d = good;
  d.pop_back();
  EXPECT_EQ(errorOf(dec, d), DecodeError::kShort);
  d = good;
  d.push_back(0);
  EXPECT_EQ(errorOf(dec, d), DecodeError::kLong);
  d = good;
  d[0] ^= 1;
  EXPECT_EQ(errorOf(dec, d), DecodeError::kBadMagic);
  d = good;
  d[4] = 3;
  EXPECT_EQ(errorOf(dec, d), DecodeError::kBadVersion);
  d = good;
  d[5] = 9;
  EXPECT_EQ(errorOf(dec, d), DecodeError::kUnknownType);
  d = good;
  d[kHeaderSize + 3] ^= 0x40;
  EXPECT_EQ(errorOf(dec, d), DecodeError::kBadCrc);
  // A NaN timestamp with a valid CRC.
  d = good;
  const double nan = std::nan("");
  std::memcpy(d.data() + kHeaderSize, &nan, 8);
  fixHeader(d);
  EXPECT_EQ(errorOf(dec, d), DecodeError::kNonFinite);
  // A trailing byte inside the payload length.
  d = good;
  d.push_back(7);
  fixHeader(d);
  EXPECT_EQ(errorOf(dec, d), DecodeError::kMalformed);
  // A zone speed of 100 m/s (the last f64 of the payload).
  d = good;
  const double fast = 100.0;
  std::memcpy(d.data() + d.size() - 8, &fast, 8);
  fixHeader(d);
  EXPECT_EQ(errorOf(dec, d), DecodeError::kOutOfRange);
  EXPECT_EQ(dec.droppedTotal(), 10u);
  EXPECT_EQ(dec.dropped(DecodeError::kShort), 2u);
  EXPECT_EQ(dec.accepted(), 0u);
  EXPECT_FALSE(dec.decode(nullptr, 0).has_value());
}

TEST(V2xCodec, AVersionOneGlosaAdviceIsDroppedAndCounted) {
  // Version 1 (before max_end_time / confidence): the same header with version
  // 1 and the payload without the two fields, CRC correct.
  const GlosaAdvice g = glosa();
  auto v2 = encode(g);
  std::vector<std::uint8_t> payload(v2.begin() + kHeaderSize, v2.end());
  // timestamp 8, two strings, egress list, phase 1, min 8, likely 8 -> then max, confidence (16 bytes)
  std::size_t off = 8 + 2 + g.intersection_id.size() + 2 + g.ingress_lane.size() + 1;
  for (const auto& e : g.egress_lanes) off += 2 + e.size();
  off += 1 + 8 + 8;
  payload.erase(payload.begin() + static_cast<long>(off), payload.begin() + static_cast<long>(off + 16));
  std::vector<std::uint8_t> v1(v2.begin(), v2.begin() + kHeaderSize);
  v1[4] = 1;
  const std::uint32_t len = static_cast<std::uint32_t>(payload.size());
  const std::uint32_t crc = static_cast<std::uint32_t>(crc32(0L, payload.data(), static_cast<uInt>(len)));
  for (int k = 0; k < 4; ++k) {
    v1[8 + k] = static_cast<std::uint8_t>(len >> (8 * k));
    v1[12 + k] = static_cast<std::uint8_t>(crc >> (8 * k));
  }
  v1.insert(v1.end(), payload.begin(), payload.end());
  Decoder dec;
  DecodeError e = DecodeError::kCount;
  EXPECT_FALSE(dec.decode(v1.data(), v1.size(), &e));
  EXPECT_EQ(e, DecodeError::kBadVersion);
  EXPECT_EQ(dec.dropped(DecodeError::kBadVersion), 1u);
  // Read as version 2 its fields shift: dropped (here as out of range), never a wrong advice.
  v1[4] = 2;
  EXPECT_FALSE(dec.decode(v1.data(), v1.size(), &e));
  EXPECT_NE(e, DecodeError::kBadVersion);
}

TEST(V2xCodec, TheEncoderRefusesWhatWouldNotDecode) {
  GlosaAdvice g = glosa();
  g.zones[1].speed = -1.0;
  EXPECT_THROW(encode(g), std::invalid_argument);
  g = glosa();
  g.max_end_time = g.likely_end_time - 1.0;  // the window must hold the likely end
  EXPECT_THROW(encode(g), std::invalid_argument);
  g = glosa();
  g.confidence = 1.5;
  EXPECT_THROW(encode(g), std::invalid_argument);
  LaneAdvice l = lam();
  l.trigger_distance = 10.0;  // below the threshold
  EXPECT_THROW(encode(l), std::invalid_argument);
  PlatoonMessage p = platoon();
  p.sender_id = std::string(65, 'a');
  EXPECT_THROW(encode(p), std::invalid_argument);
}
