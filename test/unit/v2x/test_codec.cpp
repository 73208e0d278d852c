#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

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
PlatoonMessage platoon() {
  PlatoonMessage p;
  p.timestamp = 1.0;
  p.sender_id = "av2";
  p.platoon_id = "av1";
  p.role = 2;  // follower
  p.position = 1;
  p.predecessor = "av1";
  p.follower = "av3";
  p.distance_state = 1;  // close
  p.x = 10.0;
  p.y = -2.0;
  p.speed = 13.0;
  p.accel = 0.5;
  p.time_gap = 1.5;
  p.trajectory = {{1.0, 13.0}, {1.5, 13.2}, {2.0, 13.4}};
  return p;
}
Cam cam() {
  Cam c;
  c.timestamp = 4.0;
  c.sender_id = "av3";
  c.x = 120.5;
  c.y = -3.25;
  c.heading = -1.2;
  c.speed = 12.0;
  c.accel = -0.75;
  c.length = 4.6;
  c.lane = "E0_1";
  c.route_ahead = {"E0", "E1", "E2"};
  c.platoon_capable = true;
  c.platoon_desire = false;
  c.lane_change = LaneChange::kRight;
  return c;
}

// The documented layout written by hand (docs/v2x_wire_format.md), so that a
// field can carry what encode() refuses to write.
struct Payload {
  std::vector<std::uint8_t> b;
  Payload& u8(std::uint8_t v) {
    b.push_back(v);
    return *this;
  }
  Payload& f64(double v) {
    std::uint8_t raw[8];
    std::memcpy(raw, &v, 8);  // little-endian host (x86 / arm64)
    b.insert(b.end(), raw, raw + 8);
    return *this;
  }
  Payload& str(const std::string& s) {
    b.push_back(static_cast<std::uint8_t>(s.size()));
    b.push_back(static_cast<std::uint8_t>(s.size() >> 8));
    b.insert(b.end(), s.begin(), s.end());
    return *this;
  }
};
std::vector<std::uint8_t> datagram(std::uint8_t type, const Payload& p) {
  std::vector<std::uint8_t> d(kHeaderSize + p.b.size(), 0);
  const std::uint8_t head[6] = {0x43, 0x44, 0x56, 0x58, kVersion, type};  // "CDVX", version, type
  std::copy(head, head + 6, d.begin());
  std::copy(p.b.begin(), p.b.end(), d.begin() + static_cast<long>(kHeaderSize));
  const std::uint32_t len = static_cast<std::uint32_t>(p.b.size());
  const std::uint32_t crc = static_cast<std::uint32_t>(crc32(0L, p.b.data(), len));
  for (int i = 0; i < 4; ++i) {
    d[8 + i] = static_cast<std::uint8_t>(len >> (8 * i));
    d[12 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  }
  return d;
}
// Cam / PlatoonMessage fields as raw wire values (counts and flags as bytes).
struct RawCam {
  Cam c = cam();
  int route_count = -1;  // -1: the list's size
  std::uint8_t capable = 1, desire = 0, lane_change = 2;
  std::size_t cut = 0;   // drop this many bytes off the end
};
std::vector<std::uint8_t> rawCam(const RawCam& r) {
  Payload p;
  p.f64(r.c.timestamp).str(r.c.sender_id).f64(r.c.x).f64(r.c.y).f64(r.c.heading).f64(r.c.speed).f64(r.c.accel);
  p.f64(r.c.length).str(r.c.lane);
  p.u8(static_cast<std::uint8_t>(r.route_count < 0 ? r.c.route_ahead.size() : static_cast<std::size_t>(r.route_count)));
  for (const auto& e : r.c.route_ahead) p.str(e);
  p.u8(r.capable).u8(r.desire).u8(r.lane_change);
  p.b.resize(p.b.size() - r.cut);
  return datagram(4, p);
}
struct RawPlatoon {
  PlatoonMessage m = platoon();
  int trajectory_count = -1;  // -1: the list's size
  std::size_t cut = 0;
};
std::vector<std::uint8_t> rawPlatoon(const RawPlatoon& r) {
  Payload p;
  const PlatoonMessage& m = r.m;
  p.f64(m.timestamp).str(m.sender_id).str(m.platoon_id).u8(m.role).u8(m.position).str(m.predecessor).str(m.follower);
  p.u8(m.distance_state).f64(m.x).f64(m.y).f64(m.speed).f64(m.accel).f64(m.time_gap);
  p.u8(static_cast<std::uint8_t>(r.trajectory_count < 0 ? m.trajectory.size()
                                                         : static_cast<std::size_t>(r.trajectory_count)));
  for (const auto& q : m.trajectory) p.f64(q.t).f64(q.speed);
  p.b.resize(p.b.size() - r.cut);
  return datagram(3, p);
}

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
  PlatoonMessage bare = platoon();  // no trajectory, no neighbours: empty lists and strings
  bare.trajectory.clear();
  bare.predecessor.clear();
  bare.follower.clear();
  Cam quiet = cam();
  quiet.route_ahead.clear();
  quiet.lane.clear();
  quiet.lane_change = LaneChange::kNone;
  for (const Message& m : {Message(glosa()), Message(lam()), Message(platoon()), Message(bare), Message(cam()),
                           Message(quiet)}) {
    const auto bytes = encode(m);
    const auto back = dec.decode(bytes.data(), bytes.size());
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->index(), m.index());
    EXPECT_TRUE(*back == m);
  }
  EXPECT_EQ(dec.accepted(), 6u);
  EXPECT_EQ(dec.droppedTotal(), 0u);
}

TEST(V2xCodec, PlatoonMessageAndCamAreTheDocumentedLayout) {
  // encode() writes exactly what docs/v2x_wire_format.md says, byte for byte.
  EXPECT_EQ(encode(cam()), rawCam({}));
  EXPECT_EQ(encode(platoon()), rawPlatoon({}));
  // Cam payload: f64 + str(2+3) + 6 f64 + str(2+4) + u8 + 3 str(2+2) + 3 u8
  //            = 8 + 5 + 48 + 6 + 1 + 12 + 3 = 83 bytes
  const auto c = encode(cam());
  EXPECT_EQ(c[5], 4);
  EXPECT_EQ(c.size(), kHeaderSize + 83);
  // PlatoonMessage: f64 + str(2+3) + str(2+3) + 2 u8 + str(2+3) + str(2+3) + u8
  //                 + 5 f64 + u8 + 3 x (2 f64) = 8 + 5 + 5 + 2 + 5 + 5 + 1 + 40 + 1 + 48 = 120
  const auto p = encode(platoon());
  EXPECT_EQ(p[5], 3);
  EXPECT_EQ(p.size(), kHeaderSize + 120);
  // The largest of each fits a datagram: 50 samples, 16 route edges of 64 characters.
  PlatoonMessage big = platoon();
  big.trajectory.clear();
  for (int k = 0; k < 50; ++k) big.trajectory.push_back({1.0 + 0.1 * k, 10.0});
  Cam wide = cam();
  wide.route_ahead.assign(16, std::string(64, 'e'));
  Decoder dec;
  for (const Message& m : {Message(big), Message(wide)}) {
    const auto d = encode(m);
    EXPECT_LE(d.size(), kMaxDatagram);
    const auto back = dec.decode(d.data(), d.size());
    ASSERT_TRUE(back.has_value());
    EXPECT_TRUE(*back == m);
  }
}

TEST(V2xCodec, DropsEveryBadPlatoonMessageField) {
  Decoder dec;
  auto expectDrop = [&](const RawPlatoon& r, DecodeError want, const char* what) {
    const auto d = rawPlatoon(r);
    DecodeError e = DecodeError::kCount;
    EXPECT_FALSE(dec.decode(d.data(), d.size(), &e).has_value()) << what;
    EXPECT_EQ(e, want) << what << ": " << toString(e);
  };
  RawPlatoon r;
  r.m.role = 5;
  expectDrop(r, DecodeError::kOutOfRange, "role 5");
  r = {};
  r.m.distance_state = 3;
  expectDrop(r, DecodeError::kOutOfRange, "distance_state 3");
  r = {};
  r.m.sender_id.clear();
  expectDrop(r, DecodeError::kOutOfRange, "empty sender");
  r = {};
  r.m.predecessor = "av\x01";
  expectDrop(r, DecodeError::kMalformed, "control character in predecessor");
  r = {};
  r.m.follower = std::string(65, 'f');
  expectDrop(r, DecodeError::kMalformed, "follower of 65 characters");
  r = {};
  r.m.trajectory.assign(51, {1.0, 1.0});
  for (int k = 0; k < 51; ++k) r.m.trajectory[static_cast<std::size_t>(k)].t = 1.0 + k;
  expectDrop(r, DecodeError::kOutOfRange, "51 trajectory samples");
  r = {};
  r.m.trajectory[1].speed = -0.1;
  expectDrop(r, DecodeError::kOutOfRange, "negative planned speed");
  r = {};
  r.m.trajectory[2].t = r.m.trajectory[1].t;
  expectDrop(r, DecodeError::kOutOfRange, "trajectory times not increasing");
  r = {};
  r.m.trajectory[0].t = -1.0;
  expectDrop(r, DecodeError::kOutOfRange, "negative trajectory time");
  r = {};
  r.m.trajectory[1].t = std::nan("");
  expectDrop(r, DecodeError::kNonFinite, "NaN trajectory time");
  r = {};
  r.trajectory_count = 4;  // says 4, carries 3
  expectDrop(r, DecodeError::kMalformed, "trajectory count beyond the payload");
  r = {};
  r.trajectory_count = 2;  // says 2, carries 3: trailing bytes
  expectDrop(r, DecodeError::kMalformed, "trajectory count short of the payload");
  r = {};
  r.cut = 1;
  expectDrop(r, DecodeError::kMalformed, "truncated last sample");
  r = {};
  r.m.time_gap = 10.5;
  expectDrop(r, DecodeError::kOutOfRange, "time gap 10.5 s");
  EXPECT_EQ(dec.droppedTotal(), 14u);
  EXPECT_EQ(dec.accepted(), 0u);
}

TEST(V2xCodec, DropsEveryBadCamField) {
  Decoder dec;
  auto expectDrop = [&](const RawCam& r, DecodeError want, const char* what) {
    const auto d = rawCam(r);
    DecodeError e = DecodeError::kCount;
    EXPECT_FALSE(dec.decode(d.data(), d.size(), &e).has_value()) << what;
    EXPECT_EQ(e, want) << what << ": " << toString(e);
  };
  const double pi = std::acos(-1.0);
  RawCam r;
  r.c.heading = pi + 1e-9;
  expectDrop(r, DecodeError::kOutOfRange, "heading above pi");
  r = {};
  r.c.heading = -2.0 * pi;
  expectDrop(r, DecodeError::kOutOfRange, "heading -2 pi (not wrapped)");
  r = {};
  r.c.heading = std::numeric_limits<double>::infinity();
  expectDrop(r, DecodeError::kNonFinite, "infinite heading");
  r = {};
  r.c.speed = -0.5;
  expectDrop(r, DecodeError::kOutOfRange, "negative speed");
  r = {};
  r.c.accel = 25.0;
  expectDrop(r, DecodeError::kOutOfRange, "accel 25");
  r = {};
  r.c.length = 0.0;
  expectDrop(r, DecodeError::kOutOfRange, "length 0");
  r = {};
  r.c.length = 30.5;
  expectDrop(r, DecodeError::kOutOfRange, "length 30.5");
  r = {};
  r.c.sender_id.clear();
  expectDrop(r, DecodeError::kOutOfRange, "empty sender");
  r = {};
  r.c.lane = "E0\x7f";
  expectDrop(r, DecodeError::kMalformed, "DEL in the lane id");
  r = {};
  r.c.route_ahead.assign(17, "E");
  expectDrop(r, DecodeError::kOutOfRange, "17 route edges");
  r = {};
  r.route_count = 5;  // says 5, carries 3
  expectDrop(r, DecodeError::kMalformed, "route count beyond the payload");
  r = {};
  r.capable = 2;
  expectDrop(r, DecodeError::kOutOfRange, "platoon_capable 2");
  r = {};
  r.desire = 0xff;
  expectDrop(r, DecodeError::kOutOfRange, "platoon_desire 255");
  r = {};
  r.lane_change = 3;
  expectDrop(r, DecodeError::kOutOfRange, "lane_change 3");
  r = {};
  r.cut = 1;
  expectDrop(r, DecodeError::kMalformed, "no lane_change byte");
  r = {};
  r.c.x = 2e7;
  expectDrop(r, DecodeError::kOutOfRange, "x beyond 1e7 m");
  EXPECT_EQ(dec.droppedTotal(), 16u);
  // The edge values themselves pass: heading +-pi, length 30, speed 0.
  r = {};
  r.c.heading = pi;
  r.c.length = 30.0;
  r.c.speed = 0.0;
  const auto ok = rawCam(r);
  EXPECT_TRUE(dec.decode(ok.data(), ok.size()).has_value());
  r.c.heading = -pi;
  const auto ok2 = rawCam(r);
  EXPECT_TRUE(dec.decode(ok2.data(), ok2.size()).has_value());
  EXPECT_EQ(dec.accepted(), 2u);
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
  p = platoon();
  p.distance_state = 3;
  EXPECT_THROW(encode(p), std::invalid_argument);
  p = platoon();
  p.trajectory.push_back({0.5, 1.0});  // earlier than the last sample
  EXPECT_THROW(encode(p), std::invalid_argument);
  p = platoon();
  p.trajectory.assign(51, {0.0, 0.0});
  EXPECT_THROW(encode(p), std::invalid_argument);
  Cam c = cam();
  c.heading = 3.5;  // the sender wraps its yaw into [-pi, pi]
  EXPECT_THROW(encode(c), std::invalid_argument);
  c = cam();
  c.route_ahead.assign(17, "E0");
  EXPECT_THROW(encode(c), std::invalid_argument);
  c = cam();
  c.lane_change = static_cast<LaneChange>(3);
  EXPECT_THROW(encode(c), std::invalid_argument);
  c = cam();
  c.length = -4.0;
  EXPECT_THROW(encode(c), std::invalid_argument);
}
