// Seeded randomized fuzzing of the V2X decoder: 100k mutated datagrams in
// `make test`, COOPDRIVE_FUZZ_RUNS of them when set (`make fuzz`: 1e6).
// Built with AddressSanitizer and UndefinedBehaviorSanitizer (CMakeLists), so
// an out-of-bounds read or an undefined shift fails the run.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <zlib.h>

#include "coopdrive/v2x/codec.hpp"
#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/its/cam.hpp"
#include "coopdrive/v2x/its/lam.hpp"
#include "coopdrive/v2x/its/mapem.hpp"
#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/uper.hpp"

using namespace coopdrive::v2x;

namespace {
constexpr double kReceiverClock = 100.0;  // [s] simulation time of the receiver
constexpr double kSkew = 2.0;             // [s] config/v2x.yaml max_future_skew
}  // namespace

TEST(V2xFuzz, MutatedDatagramsOfEveryType) {
  GlosaAdvice g;
  g.timestamp = 1.0;
  g.intersection_id = "J1";
  g.ingress_lane = "in_0";
  g.egress_lanes = {"out_0"};
  g.phase = SignalPhase::kGreen;
  g.min_end_time = 5.0;
  g.likely_end_time = 6.0;
  g.max_end_time = 9.0;
  g.confidence = 0.5;
  g.zones = {{0, 50, 7.0}, {50, 120, 9.0}};
  PlatoonMessage p;  // the extended platoon message: neighbours, distance state, planned trajectory
  p.timestamp = 3.0;
  p.sender_id = "av2";
  p.platoon_id = "av1";
  p.role = 2;
  p.position = 1;
  p.predecessor = "av1";
  p.follower = "av3";
  p.distance_state = 2;
  p.x = 5.0;
  p.y = 6.0;
  p.speed = 12.0;
  p.accel = -0.5;
  p.time_gap = 1.5;
  p.trajectory = {{3.0, 12.0}, {3.5, 12.1}, {4.0, 12.3}, {4.5, 12.4}};
  PlatoonMessage leader = p;  // and one without trajectory or neighbours
  leader.sender_id = "av1";
  leader.role = 1;
  leader.position = 0;
  leader.predecessor.clear();
  leader.trajectory.clear();
  Cam c;
  c.timestamp = 4.0;
  c.sender_id = "av3";
  c.x = -20.0;
  c.y = 7.5;
  c.heading = 3.0;
  c.speed = 9.0;
  c.accel = 0.25;
  c.length = 4.6;
  c.lane = "E1_0";
  c.route_ahead = {"E1", "E2"};
  c.platoon_capable = true;
  c.platoon_desire = true;
  c.lane_change = LaneChange::kLeft;
  const std::vector<std::vector<std::uint8_t>> seeds = {
      encode(g), encode(LaneAdvice{2.0, "J1", "in_0", "in_1", 200.0, 40.0}), encode(p), encode(leader), encode(c)};
  // Per message type (1..4): how many of its datagrams the decoder accepted.
  std::array<int, 5> accepted_by_type{};
  std::mt19937 rng(20261213);
  Decoder dec;
  int kRuns = 100000;
  if (const char* env = std::getenv("COOPDRIVE_FUZZ_RUNS")) {
    kRuns = std::stoi(env);
    ASSERT_GT(kRuns, 0) << "COOPDRIVE_FUZZ_RUNS must be > 0";
  }
  const auto t0 = std::chrono::steady_clock::now();
  int accepted = 0;
  for (int run = 0; run < kRuns; ++run) {
    std::vector<std::uint8_t> d = seeds[run % seeds.size()];
    const int mutations = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < mutations; ++k) {
      switch (rng() % 6) {
        case 0: if (!d.empty()) d[rng() % d.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
        case 1: if (!d.empty()) d[rng() % d.size()] = static_cast<std::uint8_t>(rng()); break;
        case 2: d.resize(rng() % (d.size() + 1)); break;  // truncate
        case 3: d.insert(d.begin() + static_cast<long>(rng() % (d.size() + 1)), static_cast<std::uint8_t>(rng())); break;
        case 4: for (int j = 0; j < 8 && !d.empty(); ++j) d[rng() % d.size()] = 0xff; break;  // NaN-ish bytes
        default: d.resize(d.size() + rng() % 64, static_cast<std::uint8_t>(rng())); break;  // extend
      }
    }
    // Half of the runs get a consistent header, so the payload parser is exercised.
    if (run % 2 == 0 && d.size() >= kHeaderSize) {
      const std::uint32_t len = static_cast<std::uint32_t>(d.size() - kHeaderSize);
      const std::uint32_t crc = static_cast<std::uint32_t>(crc32(0L, d.data() + kHeaderSize, len));
      for (int i = 0; i < 4; ++i) {
        d[8 + i] = static_cast<std::uint8_t>(len >> (8 * i));
        d[12 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
      }
    }
    // Against a receiver's clock (the seeds are stamped before it): a mutated
    // timestamp far ahead is a future_stamp drop, as v2x_interface does.
    const auto m = dec.decode(d.data(), d.size(), kReceiverClock, kSkew);
    if (m) {
      ++accepted;
      accepted_by_type[d[5]]++;
      // Whatever gets through is a valid message that encodes to these very bytes.
      EXPECT_EQ(validate(*m), "");
      EXPECT_EQ(encode(*m), d);
    }
  }
  std::printf("fuzz: %d mutated datagrams (GLOSA, LAM, 2 platoon, CAM seeds), %d accepted (GLOSA %d, LAM %d, "
              "platoon %d, CAM %d), %.1f s under ASan + UBSan\n",
              kRuns, accepted, accepted_by_type[1], accepted_by_type[2], accepted_by_type[3], accepted_by_type[4],
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  EXPECT_EQ(dec.accepted() + dec.droppedTotal(), static_cast<std::uint64_t>(kRuns));
  EXPECT_EQ(dec.accepted(), static_cast<std::uint64_t>(accepted));
  // Mutations that leave a datagram valid (a changed value in range) reach
  // every type's accepting path too, not only its rejections.
  if (kRuns >= 10000) {
    for (int t = 1; t <= 4; ++t) EXPECT_GT(accepted_by_type[static_cast<std::size_t>(t)], 0) << "type " << t;
  }
  // Every kind of drop was reached by the mutations.
  for (int e = 0; e < static_cast<int>(DecodeError::kCount); ++e)
    EXPECT_GT(dec.dropped(static_cast<DecodeError>(e)), 0u) << toString(static_cast<DecodeError>(e));
}

// The ETSI ITS UPER decoder (uper.hpp, the CAM, SPATEM and MAPEM of its/): mutated frames of random
// messages. A frame that decodes is inside every constraint; no read past a frame, no undefined
// shift, no allocation beyond what the frame's bits can hold.
namespace {
template <class T>
void fuzzUper(const char* what, std::uint32_t seed) {
  namespace uper = coopdrive::v2x::uper;
  std::vector<std::vector<std::uint8_t>> seeds;
  for (std::uint64_t s = 1; s <= 64; ++s) seeds.push_back(uper::encode(uper::random<T>(s)));
  int runs = 100000;
  if (const char* env = std::getenv("COOPDRIVE_FUZZ_RUNS")) runs = std::stoi(env);
  std::mt19937 rng(seed);
  int accepted = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int run = 0; run < runs; ++run) {
    std::vector<std::uint8_t> d = seeds[run % seeds.size()];
    const int mutations = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < mutations; ++k) {
      switch (rng() % 5) {
        case 0: if (!d.empty()) d[rng() % d.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
        case 1: if (!d.empty()) d[rng() % d.size()] = static_cast<std::uint8_t>(rng()); break;
        case 2: d.resize(rng() % (d.size() + 1)); break;
        case 3: for (int j = 0; j < 4 && !d.empty(); ++j) d[rng() % d.size()] = 0xff; break;  // long lengths
        default: d.resize(d.size() + rng() % 32, static_cast<std::uint8_t>(rng())); break;
      }
    }
    try {
      const T m = uper::decode<T>(d);
      ++accepted;
      EXPECT_EQ(uper::validate(m), "");
    } catch (const uper::DecodeError&) {
    }
  }
  std::printf("fuzz: %d mutated UPER %s, %d decoded, %.1f s under ASan + UBSan\n", runs, what, accepted,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  EXPECT_GT(accepted, 0);  // some mutations leave a valid frame: the decoder's paths were run
  EXPECT_LT(accepted, runs);
}
}  // namespace

TEST(V2xFuzz, MutatedUperCams) { fuzzUper<its::Cam>("CAMs", 20261225); }
TEST(V2xFuzz, MutatedUperSpatems) { fuzzUper<its::Spatem>("SPATEMs", 20261226); }
TEST(V2xFuzz, MutatedUperMapems) { fuzzUper<its::Mapem>("MAPEMs", 20261227); }
TEST(V2xFuzz, MutatedUperLams) { fuzzUper<its::Lam>("LAMs (MAVEN)", 20261228); }

// GeoNetworking + BTP-B frames (geonet.hpp) around UPER CAMs: a frame that decodes has a
// payload length that is the frame's and encodes back to as many octets, and its payload goes
// on to the UPER decoder.
TEST(V2xFuzz, MutatedGeoNetworkingFrames) {
  namespace uper = coopdrive::v2x::uper;
  std::vector<std::vector<std::uint8_t>> seeds;
  for (std::uint64_t s = 1; s <= 32; ++s) {
    gn::Frame f;
    f.kind = s % 2 ? gn::Kind::kSingleHopBroadcast : gn::Kind::kGeoBroadcast;
    f.source.latitude = static_cast<std::int32_t>(s * 1000);
    f.payload = uper::encode(uper::random<its::Cam>(s));
    seeds.push_back(gn::encode(f));
  }
  int runs = 100000;
  if (const char* env = std::getenv("COOPDRIVE_FUZZ_RUNS")) runs = std::stoi(env);
  std::mt19937 rng(20261228);
  int frames = 0, cams = 0;
  for (int run = 0; run < runs; ++run) {
    std::vector<std::uint8_t> d = seeds[run % seeds.size()];
    const int mutations = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < mutations; ++k) {
      switch (rng() % 4) {
        case 0: if (!d.empty()) d[rng() % d.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8)); break;
        case 1: if (!d.empty()) d[rng() % 60 % d.size()] = static_cast<std::uint8_t>(rng()); break;  // the headers
        case 2: d.resize(rng() % (d.size() + 1)); break;
        default: d.resize(d.size() + rng() % 16, static_cast<std::uint8_t>(rng())); break;
      }
    }
    try {
      const gn::Frame f = gn::decode(d);
      ++frames;
      // Reserved bits are ignored on receipt: what was read encodes to a frame that reads the same.
      const std::vector<std::uint8_t> again = gn::encode(f);
      EXPECT_EQ(gn::encode(gn::decode(again)), again);
      EXPECT_EQ(again.size(), d.size());
      const its::Cam c = uper::decode<its::Cam>(f.payload);
      ++cams;
      EXPECT_EQ(uper::validate(c), "");
    } catch (const gn::DecodeError&) {
    } catch (const uper::DecodeError&) {
    }
  }
  std::printf("fuzz: %d mutated GN frames, %d decoded, %d with a CAM inside\n", runs, frames, cams);
  EXPECT_GT(cams, 0);
  EXPECT_LT(frames, runs);
}
