// Seeded randomized fuzzing of the V2X decoders (GeoNetworking + BTP-B, the UPER of every message
// type): 100k mutated frames per type in `make test`, COOPDRIVE_FUZZ_RUNS of them when set
// (`make fuzz`: 1e6).
// Built with AddressSanitizer and UndefinedBehaviorSanitizer (CMakeLists), so
// an out-of-bounds read or an undefined shift fails the run.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/its/cam.hpp"
#include "coopdrive/v2x/its/lam.hpp"
#include "coopdrive/v2x/its/mapem.hpp"
#include "coopdrive/v2x/its/maven.hpp"
#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/oer.hpp"
#include "coopdrive/v2x/sec/ieee1609dot2.hpp"
#include "coopdrive/v2x/uper.hpp"

using namespace coopdrive::v2x;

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
TEST(V2xFuzz, MutatedUperMavenAwareness) { fuzzUper<its::MavenAwareness>("awareness messages (MAVEN)", 20261229); }
TEST(V2xFuzz, MutatedUperMavenPlatoon) { fuzzUper<its::MavenPlatoon>("platoon messages (MAVEN)", 20261230); }

// The COER decoder (oer.hpp) on mutated IEEE 1609.2 structures: what decodes is inside every
// constraint and encodes back to the same octets (COER is canonical: one encoding per value).
namespace {
template <class T>
void fuzzOer(const char* what, std::uint32_t seed) {
  namespace oer = coopdrive::v2x::oer;
  namespace uper = coopdrive::v2x::uper;
  std::vector<std::vector<std::uint8_t>> seeds;
  for (std::uint64_t s = 1; s <= 64; ++s) seeds.push_back(oer::encode(uper::random<T>(s)));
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
      oer::Reader r(d.data(), d.size());
      oer::Decoder dec(r);
      T m{};
      dec.decode(m);
      if (r.remaining() > 0) continue;  // trailing octets: oer::decode refuses them
      ++accepted;
      if (dec.skippedExtensions() == 0) {
        EXPECT_EQ(oer::encode(m), d);  // one encoding per value
      }
    } catch (const uper::DecodeError&) {
    }
  }
  std::printf("fuzz: %d mutated COER %s, %d decoded, %.1f s under ASan + UBSan\n", runs, what, accepted,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  EXPECT_GT(accepted, 0);
  EXPECT_LT(accepted, runs);
}
}  // namespace

TEST(V2xFuzz, MutatedCoerSecuredData) { fuzzOer<sec::Ieee1609Dot2Data>("IEEE 1609.2 secured data", 20261231); }
TEST(V2xFuzz, MutatedCoerCertificates) { fuzzOer<sec::Certificate>("IEEE 1609.2 certificates", 20261232); }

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
