// Seeded randomized fuzzing of the V2X decoder: 100k mutated datagrams in
// `make test`, COOPDRIVE_FUZZ_RUNS of them when set (`make fuzz`: 1e6).
// Built with AddressSanitizer and UndefinedBehaviorSanitizer (CMakeLists), so
// an out-of-bounds read or an undefined shift fails the run.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include <zlib.h>

#include "coopdrive/v2x/codec.hpp"

using namespace coopdrive::v2x;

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
  const std::vector<std::vector<std::uint8_t>> seeds = {
      encode(g), encode(LaneAdvice{2.0, "J1", "in_0", "in_1", 200.0, 40.0}),
      encode(PlatoonMessage{3.0, "av2", "p1", 2, 1, 5.0, 6.0, 12.0, -0.5, 1.5})};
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
    const auto m = dec.decode(d.data(), d.size());
    if (m) {
      ++accepted;
      // Whatever gets through is a valid message that encodes to these very bytes.
      EXPECT_EQ(validate(*m), "");
      EXPECT_EQ(encode(*m), d);
    }
  }
  std::printf("fuzz: %d mutated datagrams (GLOSA, LAM, platoon seeds), %d accepted, %.1f s under ASan + UBSan\n",
              kRuns, accepted, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  EXPECT_EQ(dec.accepted() + dec.droppedTotal(), static_cast<std::uint64_t>(kRuns));
  EXPECT_EQ(dec.accepted(), static_cast<std::uint64_t>(accepted));
  // Every kind of drop was reached by the mutations.
  for (int e = 0; e < static_cast<int>(DecodeError::kCount); ++e)
    EXPECT_GT(dec.dropped(static_cast<DecodeError>(e)), 0u) << toString(static_cast<DecodeError>(e));
}
