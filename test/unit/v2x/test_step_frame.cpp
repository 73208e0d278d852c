// The step carrier (include/coopdrive/v2x/step_frame.hpp) and the radio in the
// run's step (stepped_channel.hpp): what a step releases depends on the frames
// sent, not on the order or the moment they arrived.
#include <gtest/gtest.h>

// STL
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "coopdrive/v2x/step_frame.hpp"
#include "coopdrive/v2x/stepped_channel.hpp"

using namespace coopdrive::v2x;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes datagram(std::uint8_t sender, std::uint8_t k) { return {0x43, 0x44, 0x56, 0x58, sender, k}; }

StepFrame decoded(const Bytes& b) {
  const auto f = decodeFrame(b.data(), b.size());
  EXPECT_TRUE(f.has_value());
  return f.value_or(StepFrame{});
}

ChannelParams lossyParams() {
  ChannelParams p;
  p.range = 300.0;
  p.latency = 0.02;
  p.jitter = 0.04;
  p.loss = 0.3;
  p.duplicate = 0.2;
  p.reorder = 0.2;
  p.reorder_delay = 0.15;
  p.seed = 7;
  return p;
}

WorldStep worldStep(double t, double spread = 100.0) {
  WorldStep s;
  s.t = t;
  for (std::size_t i = 0; i < 3; ++i) s.avs.push_back({i, ChannelPoint{spread * static_cast<double>(i) + t, 0.0}});
  return s;
}

/// What each sender (RSU = -1, AVs 0..2) sends in step `step` (k: the step's number).
std::vector<std::pair<int, Bytes>> sent(int k) {
  std::vector<std::pair<int, Bytes>> out;
  for (int s = -1; s < 3; ++s) {
    const int n = (s + 2 + k) % 3;  // 0, 1 or 2 datagrams
    std::vector<Bytes> d;
    for (int j = 0; j < n; ++j) d.push_back(datagram(static_cast<std::uint8_t>(s + 1), static_cast<std::uint8_t>(10 * k + j)));
    for (const Bytes& f : encodeStep(0.1 * k, d)) out.push_back({s, f});
  }
  return out;
}

/// Runs 20 steps; each step's frames arrive in an order drawn from `order_seed`
/// (0: as sent), some before the bridge's step message. Returns every release.
std::vector<StepRelease> run(unsigned order_seed) {
  SteppedChannel ch(Channel(lossyParams(), {true, true, true}), 3, true, 0.1);
  std::mt19937 shuffle(order_seed);
  std::vector<StepRelease> releases;
  for (int k = 0; k < 20; ++k) {
    auto frames = sent(k - 1);  // step k - 1's frames come during the wait for step k
    if (order_seed != 0) std::shuffle(frames.begin(), frames.end(), shuffle);
    const std::size_t early = order_seed == 0 ? 0 : frames.size() / 2;
    if (k > 0)
      for (std::size_t j = 0; j < early; ++j) ch.frame(frames[j].first, decoded(frames[j].second));
    EXPECT_TRUE(ch.step(worldStep(0.1 * k)));
    if (k > 0)
      for (std::size_t j = early; j < frames.size(); ++j) {
        // nothing is released before the last frame is in
        EXPECT_FALSE(ch.release().has_value()) << "step " << k << " frame " << j;
        ch.frame(frames[j].first, decoded(frames[j].second));
      }
    auto r = ch.release();
    EXPECT_TRUE(r.has_value()) << "step " << k;
    if (r) releases.push_back(*r);
  }
  return releases;
}

}  // namespace

TEST(StepFrame, RoundTripAndRefusals) {
  const Bytes payload = datagram(1, 2);
  const Bytes b = encodeFrame({12.3, FrameKind::kData, 4, payload});
  ASSERT_EQ(b.size(), kStepFrameHeader + payload.size());
  EXPECT_TRUE(isStepFrame(b.data(), b.size()));
  const StepFrame f = decoded(b);
  EXPECT_EQ(f.step, 12.3);
  EXPECT_EQ(f.kind, FrameKind::kData);
  EXPECT_EQ(f.index, 4u);
  EXPECT_EQ(f.payload, payload);

  // a bare codec datagram ("CDVX") is not a frame
  EXPECT_FALSE(isStepFrame(payload.data(), payload.size()));
  EXPECT_FALSE(decodeFrame(payload.data(), payload.size()).has_value());
  Bytes shorter(b.begin(), b.begin() + kStepFrameHeader - 1);
  EXPECT_FALSE(decodeFrame(shorter.data(), shorter.size()).has_value());
  Bytes version = b;
  version[4] = 2;
  EXPECT_FALSE(decodeFrame(version.data(), version.size()).has_value());
  Bytes kind = b;
  kind[5] = 7;
  EXPECT_FALSE(decodeFrame(kind.data(), kind.size()).has_value());
  Bytes end = encodeFrame({1.0, FrameKind::kEnd, 3, {}});
  EXPECT_EQ(decoded(end).index, 3u);
  end.push_back(0);  // an end frame with a payload
  EXPECT_FALSE(decodeFrame(end.data(), end.size()).has_value());
  Bytes nan = b;
  const double q = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(nan.data() + 8, &q, 8);
  EXPECT_FALSE(decodeFrame(nan.data(), nan.size()).has_value());
  EXPECT_THROW(encodeFrame({q, FrameKind::kData, 0, payload}), std::invalid_argument);
  EXPECT_THROW(encodeFrame({1.0, FrameKind::kEnd, 0, payload}), std::invalid_argument);
}

TEST(StepAssembler, CompleteOnlyWithEveryFrameAndInIndexOrder) {
  StepAssembler a;
  auto frames = encodeStep(0.5, {datagram(0, 0), datagram(0, 1), datagram(0, 2)});
  std::reverse(frames.begin(), frames.end());  // the end frame first
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_FALSE(a.complete(0.5)) << i;
    EXPECT_EQ(a.add(decoded(frames[i])), StepAssembler::Added::kNew);
  }
  EXPECT_TRUE(a.complete(0.5));
  EXPECT_EQ(a.add(decoded(frames[1])), StepAssembler::Added::kDuplicate);
  const auto got = a.take(0.5);
  ASSERT_EQ(got.size(), 3u);
  for (std::uint8_t k = 0; k < 3; ++k) EXPECT_EQ(got[k], datagram(0, k));
  EXPECT_EQ(a.taken(), 0.5);
  EXPECT_EQ(a.add(decoded(frames[2])), StepAssembler::Added::kLate);
  EXPECT_EQ(a.late(), 1u);
  EXPECT_EQ(a.duplicates(), 1u);
  EXPECT_EQ(a.lost(), 0u);
}

TEST(StepAssembler, ALaterEndFrameClosesAStepWithAFrameLost) {
  StepAssembler a;
  const auto s1 = encodeStep(0.1, {datagram(0, 0), datagram(0, 1)});
  a.add(decoded(s1[0]));  // frame 1 of step 0.1 never comes
  a.add(decoded(s1[2]));
  EXPECT_FALSE(a.complete(0.1));
  EXPECT_TRUE(a.ended(0.1));
  const auto s2 = encodeStep(0.2, {});
  a.add(decoded(s2[0]));
  EXPECT_TRUE(a.complete(0.1));
  EXPECT_EQ(a.take(0.1).size(), 1u);
  EXPECT_EQ(a.lost(), 1u);
  EXPECT_TRUE(a.complete(0.2));
  EXPECT_TRUE(a.take(0.2).empty());
}

TEST(SteppedChannel, TheSameReleasesWhateverTheArrivalOrder) {
  const std::vector<StepRelease> base = run(0);
  ASSERT_EQ(base.size(), 20u);
  std::size_t delivered = 0;
  for (const StepRelease& r : base) {
    ASSERT_EQ(r.receivers.size(), 3u);
    for (const auto& [i, list] : r.receivers) delivered += list.size();
  }
  EXPECT_GT(delivered, 20u);  // the lossy channel still delivers, so the comparison has something to compare
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    const std::vector<StepRelease> other = run(seed);
    ASSERT_EQ(other.size(), base.size()) << seed;
    for (std::size_t k = 0; k < base.size(); ++k) {
      EXPECT_EQ(other[k].step, base[k].step);
      EXPECT_EQ(other[k].receivers, base[k].receivers) << "seed " << seed << " step " << k;
    }
  }
}

TEST(SteppedChannel, AStepWaitsForEverySenderOfTheStepBefore) {
  ChannelParams p;
  p.range = 300.0;
  SteppedChannel ch(Channel(p, {true, true, true}), 3, true, 0.1);
  ASSERT_TRUE(ch.step(worldStep(0.0)));
  auto first = ch.release();  // the first step: nothing was sent before it
  ASSERT_TRUE(first.has_value());
  ASSERT_EQ(first->receivers.size(), 3u);
  for (const auto& [i, list] : first->receivers) EXPECT_TRUE(list.empty());
  EXPECT_FALSE(ch.release().has_value());  // released once
  EXPECT_FALSE(ch.step(worldStep(0.0)));   // the bridge republishing the step
  ASSERT_TRUE(ch.last().has_value());

  ASSERT_TRUE(ch.step(worldStep(0.1)));
  for (int s : {-1, 0}) ch.frame(s, decoded(encodeStep(0.0, {datagram(static_cast<std::uint8_t>(s + 1), 0)}).back()));
  // RSU and av0 ended step 0.0 with one datagram each, whose data frames are not here; av1, av2 not at all
  EXPECT_EQ(ch.waitingFor(), (std::vector<int>{-1, 0, 1, 2}));
  for (int s : {-1, 0}) ch.frame(s, decoded(encodeStep(0.0, {datagram(static_cast<std::uint8_t>(s + 1), 0)}).front()));
  EXPECT_EQ(ch.waitingFor(), (std::vector<int>{1, 2}));
  EXPECT_FALSE(ch.release().has_value());
  ch.frame(1, decoded(encodeStep(0.0, {}).back()));
  ch.frame(2, decoded(encodeStep(0.0, {}).back()));
  const auto r = ch.release();
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->step, 0.1);
  // av0 (at 0 m) hears the RSU; av1 (100 m) the RSU and av0; av2 (200 m) the RSU and av0. RSU first.
  ASSERT_EQ(r->receivers.size(), 3u);
  EXPECT_EQ(r->receivers[0].second, (std::vector<Bytes>{datagram(0, 0)}));
  EXPECT_EQ(r->receivers[1].second, (std::vector<Bytes>{datagram(0, 0), datagram(1, 0)}));
  EXPECT_EQ(r->receivers[2].second, (std::vector<Bytes>{datagram(0, 0), datagram(1, 0)}));
  // a frame of a released step is late
  ch.frame(0, decoded(encodeStep(0.0, {datagram(1, 9)}).front()));
  EXPECT_EQ(ch.counters().late, 1u);
}

TEST(SteppedChannel, PositionsAreTheSendingStepsAndGoneReceiversGetNothing) {
  ChannelParams p;
  p.range = 300.0;
  p.latency = 0.15;  // due one step after the next
  SteppedChannel ch(Channel(p, {true, true, true}), 3, false, 0.1);
  WorldStep s0;
  s0.t = 0.0;
  s0.avs = {{0, {0.0, 0.0}}, {1, {200.0, 0.0}}, {2, {1000.0, 0.0}}};
  ch.step(s0);
  ch.release();
  WorldStep s1 = s0;
  s1.t = 0.1;
  s1.avs = {{0, {0.0, 0.0}}, {1, {200.0, 0.0}}, {2, {100.0, 0.0}}};  // av2 comes into range only now
  ch.step(s1);
  for (const Bytes& f : encodeStep(0.0, {datagram(1, 1)})) ch.frame(0, decoded(f));
  for (int s : {1, 2}) ch.frame(s, decoded(encodeStep(0.0, {}).back()));
  auto r1 = ch.release();
  ASSERT_TRUE(r1.has_value());
  for (const auto& [i, list] : r1->receivers) EXPECT_TRUE(list.empty()) << i;  // 0.15 s latency: not yet due
  WorldStep s2 = s1;
  s2.t = 0.2;
  s2.avs = {{0, {0.0, 0.0}}, {2, {100.0, 0.0}}};  // av1 arrives in the step from 0.1 to 0.2
  ch.step(s2);
  for (int s : {0, 1, 2}) ch.frame(s, decoded(encodeStep(0.1, {}).back()));
  auto r2 = ch.release();  // step 0.2: to the AVs in the world at 0.1, the sending step
  ASSERT_TRUE(r2.has_value());
  EXPECT_EQ(r2->step, 0.2);
  ASSERT_EQ(r2->receivers.size(), 3u);
  EXPECT_TRUE(r2->receivers[0].second.empty());  // its own datagram
  EXPECT_EQ(r2->receivers[1].second, (std::vector<Bytes>{datagram(1, 1)}));  // in range at step 0.0
  EXPECT_TRUE(r2->receivers[2].second.empty());  // out of range at step 0.0, when it was sent
  EXPECT_EQ(ch.counters().receiver_gone, 0u);
  // step 0.3 waits for the senders of step 0.2 only: av1 is no longer one
  ch.frame(0, decoded(encodeStep(0.2, {}).back()));
  EXPECT_EQ(ch.waitingFor(), (std::vector<int>{2}));
  ch.frame(2, decoded(encodeStep(0.2, {}).back()));
  const auto r3 = ch.release();
  ASSERT_TRUE(r3.has_value());
  ASSERT_EQ(r3->receivers.size(), 2u);
  EXPECT_EQ(r3->receivers[1].first, 2u);
}

TEST(SteppedChannel, AStepIsReleasedAsSoonAsItsSendersAreDoneBeforeTheBridgesNextStep) {
  ChannelParams p;
  p.range = 300.0;
  SteppedChannel ch(Channel(p, {true, true}), 2, true, 0.1);
  WorldStep s0;
  s0.t = 4.0;
  s0.avs = {{0, {0.0, 0.0}}, {1, {50.0, 0.0}}};
  ch.step(s0);
  ASSERT_TRUE(ch.release().has_value());
  for (const Bytes& f : encodeStep(4.0, {datagram(0, 7)})) ch.frame(-1, decoded(f));
  for (int s : {0, 1}) ch.frame(s, decoded(encodeStep(4.0, {}).back()));
  const auto r = ch.release();  // no step(4.1) yet: the AVs find it waiting when the bridge gets there
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->step, 4.1, 1e-9);
  EXPECT_EQ(r->receivers[0].second, (std::vector<Bytes>{datagram(0, 7)}));
  EXPECT_EQ(r->receivers[1].second, (std::vector<Bytes>{datagram(0, 7)}));
  EXPECT_FALSE(ch.release().has_value());
  EXPECT_THROW(SteppedChannel(Channel(p, {true}), 1, false, 0.0), std::invalid_argument);
}

TEST(SteppedChannel, ForceReleasesWithoutAFrameThatNeverCame) {
  ChannelParams p;
  p.range = 300.0;
  SteppedChannel ch(Channel(p, {true, true, true}), 3, false, 0.1);
  ch.step(worldStep(0.0));
  ch.release();
  ch.step(worldStep(0.1));
  const auto av0 = encodeStep(0.0, {datagram(1, 0), datagram(1, 1)});
  ch.frame(0, decoded(av0[0]));  // frame 1 is lost
  ch.frame(0, decoded(av0[2]));
  ch.frame(1, decoded(encodeStep(0.0, {}).back()));
  EXPECT_EQ(ch.incomplete(), (std::vector<int>{0}));  // av0 ended the step short of a frame ...
  EXPECT_FALSE(ch.release(true).has_value());          // ... but av2 has not ended it: forcing does not help
  ch.frame(2, decoded(encodeStep(0.0, {}).back()));
  EXPECT_EQ(ch.incomplete(), (std::vector<int>{0}));
  EXPECT_FALSE(ch.release().has_value());  // not without force
  const auto r = ch.release(true);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->receivers[1].second, (std::vector<Bytes>{datagram(1, 0)}));
  EXPECT_EQ(ch.counters().lost, 1u);
}

// An AV that enters the world later (scenario.yaml depart) gets an empty
// release for its first step, whether that step was released already or not.
TEST(SteppedChannel, AnAvThatEntersLaterGetsItsFirstStepsReleaseEmpty) {
  ChannelParams p;
  p.range = 300.0;
  SteppedChannel ch(Channel(p, {true, true, true}), 3, false, 0.1);
  WorldStep s0;
  s0.t = 0.0;
  s0.avs = {{0, {0.0, 0.0}}};
  ch.step(s0);
  ASSERT_TRUE(ch.release().has_value());
  // Step 0.1 released before the bridge's step 0.1 comes: av1 enters at 0.1.
  for (const Bytes& f : encodeStep(0.0, {datagram(0, 1)})) ch.frame(0, decoded(f));
  auto r1 = ch.release();
  ASSERT_TRUE(r1.has_value());
  ASSERT_EQ(r1->receivers.size(), 1u);
  WorldStep s1 = s0;
  s1.t = 0.1;
  s1.avs = {{0, {0.0, 0.0}}, {1, {50.0, 0.0}}};
  ASSERT_TRUE(ch.step(s1));
  auto again = ch.release();  // 0.1 once more, av1 added with nothing
  ASSERT_TRUE(again.has_value());
  EXPECT_NEAR(again->step, 0.1, 1e-9);
  ASSERT_EQ(again->receivers.size(), 2u);
  EXPECT_EQ(again->receivers[1].first, 1u);
  EXPECT_TRUE(again->receivers[1].second.empty());  // av0's datagram was sent before av1 was there
  EXPECT_FALSE(ch.release().has_value());
  EXPECT_EQ(ch.last()->receivers.size(), 2u);  // a republish reaches av1 too
  // Step 0.2 with av2 new, before the senders of 0.1 are done: 0.2's release names it.
  WorldStep s2 = s1;
  s2.t = 0.2;
  s2.avs = {{0, {0.0, 0.0}}, {1, {50.0, 0.0}}, {2, {80.0, 0.0}}};
  ASSERT_TRUE(ch.step(s2));
  EXPECT_FALSE(ch.release().has_value());  // av0 and av1 have not ended 0.1
  for (int s : {0, 1}) ch.frame(s, decoded(encodeStep(0.1, {}).back()));
  auto r2 = ch.release();
  ASSERT_TRUE(r2.has_value());
  EXPECT_NEAR(r2->step, 0.2, 1e-9);
  ASSERT_EQ(r2->receivers.size(), 3u);
  EXPECT_EQ(r2->receivers[2].first, 2u);
  EXPECT_EQ(ch.waitingFor(), (std::vector<int>{0, 1, 2}));  // step 0.3 waits for av2 as well
}
