// The radio channel core (include/coopdrive/v2x/channel.hpp): range, RSU
// reach, latency and jitter in simulation time, seeded loss, ordering; and
// the run's UDP port block (src/nodes/v2x_ports.hpp).
#include <gtest/gtest.h>

// STL
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

#include "coopdrive/v2x/channel.hpp"
// The port block's arithmetic (ROS-free, header-only; the nodes' one place for it).
#include "coopdrive/v2x/ports.hpp"

using namespace coopdrive::v2x;

namespace {

using Positions = std::vector<std::optional<ChannelPoint>>;

// Three AVs on a line: av0 at 0 m, av1 at 250 m, av2 at 400 m. With a 300 m
// range av0 hears av1 (250 m) but not av2 (400 m); av1 hears both (250, 150 m).
const Positions kLine = {ChannelPoint{0.0, 0.0}, ChannelPoint{250.0, 0.0}, ChannelPoint{400.0, 0.0}};

ChannelParams params(double latency = 0.0, double jitter = 0.0, double loss = 0.0, std::uint64_t seed = 1) {
  ChannelParams p;
  p.range = 300.0;
  p.rsu_range = 0.0;
  p.latency = latency;
  p.jitter = jitter;
  p.loss = loss;
  p.seed = seed;
  return p;
}

std::vector<std::uint8_t> bytes(std::uint8_t tag) { return {0x43, 0x44, tag}; }

std::set<std::size_t> receivers(const std::vector<Delivery>& d) {
  std::set<std::size_t> r;
  for (const Delivery& x : d) r.insert(x.receiver);
  return r;
}

// Which of n datagrams from av0 reach av1 (true = delivered).
std::vector<bool> pattern(const ChannelParams& p, int n) {
  Channel ch(p, {true, true});
  std::vector<bool> got;
  for (int i = 0; i < n; ++i) {
    ch.submit(0, bytes(0), 1.0 * i, kLine);
    got.push_back(!ch.due(1.0 * i + 10.0).empty());
  }
  return got;
}

}  // namespace

TEST(ChannelParams, ValidateNamesTheField) {
  EXPECT_NO_THROW(params().validate());
  auto expectThrow = [](ChannelParams p, const std::string& field) {
    try {
      p.validate();
      ADD_FAILURE() << field << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  ChannelParams p = params();
  p.range = 0.0;
  expectThrow(p, "range");
  p = params();
  p.rsu_range = std::numeric_limits<double>::quiet_NaN();
  expectThrow(p, "rsu_range");
  p = params();
  p.latency = -0.1;
  expectThrow(p, "latency");
  p = params();
  p.jitter = -1e-3;
  expectThrow(p, "jitter");
  p = params();
  p.loss = 1.5;
  expectThrow(p, "loss");
  p.loss = std::numeric_limits<double>::quiet_NaN();
  expectThrow(p, "loss");
  // The RSU's range needs somewhere to measure it from.
  p = params();
  p.rsu_range = 200.0;
  EXPECT_THROW(Channel(p, {true}), std::invalid_argument);
  EXPECT_NO_THROW(Channel(p, {true}, {ChannelPoint{0.0, 0.0}}));
}

TEST(Channel, RangeFiltersAndNeverEchoesTheSender) {
  Channel ch(params(), {true, true, true});
  ch.submit(0, bytes(1), 5.0, kLine);
  EXPECT_EQ(receivers(ch.due(5.0)), (std::set<std::size_t>{1}));  // 400 m > 300 m: av2 does not hear av0
  ch.submit(1, bytes(2), 5.0, kLine);
  EXPECT_EQ(receivers(ch.due(5.0)), (std::set<std::size_t>{0, 2}));  // 250 m and 150 m; not itself
  const ChannelCounters& c = ch.counters();
  EXPECT_EQ(c.received, 2u);
  EXPECT_EQ(c.delivered, 3u);
  EXPECT_EQ(c.dropped_range, 1u);
  EXPECT_EQ(c.dropped_loss, 0u);
  // Exactly at the range still hears (<=): av0 to an AV at 300 m.
  ch.submit(0, bytes(3), 6.0, {ChannelPoint{0.0, 0.0}, ChannelPoint{180.0, 240.0}, std::nullopt});  // 3-4-5: 300 m
  EXPECT_EQ(receivers(ch.due(6.0)), (std::set<std::size_t>{1}));
  // An AV without a position yet (nullopt) is out of range; so is everyone for
  // a sender without one; a short positions vector leaves the rest unknown.
  EXPECT_EQ(ch.counters().dropped_range, 2u);
  ch.submit(2, bytes(4), 7.0, {ChannelPoint{0.0, 0.0}, ChannelPoint{10.0, 0.0}});
  EXPECT_TRUE(ch.due(7.0).empty());
  EXPECT_EQ(ch.counters().dropped_range, 4u);
}

TEST(Channel, TheRsuReachesEveryoneOrItsRange) {
  Channel all(params(), {true, true, true});
  all.submit(Channel::kRsu, bytes(1), 0.0, {std::nullopt, std::nullopt, std::nullopt});  // positions not needed
  const auto d = all.due(0.0);
  EXPECT_EQ(receivers(d), (std::set<std::size_t>{0, 1, 2}));
  for (const Delivery& x : d) EXPECT_EQ(x.sender, Channel::kRsu);
  // rsu_range 200 m around a site at 380 m: av2 (20 m) and av1 (130 m), not av0 (380 m).
  ChannelParams p = params();
  p.rsu_range = 200.0;
  Channel ranged(p, {true, true, true}, {ChannelPoint{380.0, 0.0}});
  ranged.submit(Channel::kRsu, bytes(2), 0.0, kLine);
  EXPECT_EQ(receivers(ranged.due(0.0)), (std::set<std::size_t>{1, 2}));
  EXPECT_EQ(ranged.counters().dropped_range, 1u);
}

TEST(Channel, UnknownAndInactiveSendersAreCountedAndDropped) {
  Channel ch(params(), {true, false, true});  // av1 is not driven in this run
  ch.submit(Channel::kUnknown, bytes(1), 0.0, kLine);
  ch.submit(1, bytes(2), 0.0, kLine);
  ch.submit(7, bytes(3), 0.0, kLine);
  EXPECT_TRUE(ch.due(100.0).empty());
  EXPECT_EQ(ch.counters().received, 3u);
  EXPECT_EQ(ch.counters().unknown_sender, 3u);
  // ... and an inactive AV never receives: the RSU reaches av0 and av2 only.
  ch.submit(Channel::kRsu, bytes(4), 0.0, kLine);
  EXPECT_EQ(receivers(ch.due(0.0)), (std::set<std::size_t>{0, 2}));
  EXPECT_THROW(ch.submit(0, bytes(5), std::nan(""), kLine), std::invalid_argument);
}

TEST(Channel, LatencyIsExactWithoutJitter) {
  Channel ch(params(0.25), {true, true});
  ch.submit(0, bytes(1), 10.0, kLine);
  EXPECT_TRUE(ch.due(10.0).empty());
  EXPECT_TRUE(ch.due(10.2).empty());  // 10.2 < 10.25
  EXPECT_EQ(ch.pending(), 1u);
  const auto d = ch.due(10.25);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_DOUBLE_EQ(d[0].time, 10.25);  // 10 + 0.25
  EXPECT_EQ(d[0].data, bytes(1));
  EXPECT_EQ(ch.pending(), 0u);
  EXPECT_EQ(ch.counters().delivered, 1u);
}

TEST(Channel, JitterStaysWithinItsBoundsAndNeverBeforeSending) {
  // latency 0.1 +- 0.05: every delay in [0.05, 0.15], and it does vary.
  Channel ch(params(0.1, 0.05, 0.0, 42), {true, true});
  for (int i = 0; i < 2000; ++i) ch.submit(0, bytes(0), 0.0, kLine);
  const auto d = ch.due(1.0);
  ASSERT_EQ(d.size(), 2000u);
  double lo = 1e9, hi = -1e9;
  for (const Delivery& x : d) {
    lo = std::min(lo, x.time);
    hi = std::max(hi, x.time);
  }
  EXPECT_GE(lo, 0.05 - 1e-12);
  EXPECT_LE(hi, 0.15 + 1e-12);
  EXPECT_LT(lo, 0.06);  // 2000 uniform draws come within 1% of both ends
  EXPECT_GT(hi, 0.14);
  // Jitter above the latency: clamped at the sending time, never earlier.
  Channel early(params(0.01, 0.1, 0.0, 3), {true, true});
  for (int i = 0; i < 500; ++i) early.submit(0, bytes(0), 5.0, kLine);
  const auto e = early.due(6.0);
  ASSERT_EQ(e.size(), 500u);
  int at_send = 0;
  for (const Delivery& x : e) {
    EXPECT_GE(x.time, 5.0);
    at_send += x.time == 5.0 ? 1 : 0;
  }
  EXPECT_GT(at_send, 100);  // P(delay < 0) = (0.1 - 0.01) / 0.2 = 0.45 -> ~225 of 500
}

TEST(Channel, LossRateIsPWithinABinomialBound) {
  // 10000 datagrams, p = 0.3: mean 3000 drops, sd = sqrt(10000 * 0.3 * 0.7) = 45.8;
  // 5 sd = 229 (seeded, so this is a check of the draw, not a flaky bound).
  Channel ch(params(0.0, 0.0, 0.3, 2026), {true, true});
  for (int i = 0; i < 10000; ++i) ch.submit(0, bytes(0), 0.001 * i, kLine);
  const auto d = ch.due(100.0);
  EXPECT_NEAR(static_cast<double>(ch.counters().dropped_loss), 3000.0, 229.0);
  EXPECT_EQ(d.size() + ch.counters().dropped_loss, 10000u);
  // loss 0 never drops, loss 1 always does.
  Channel none(params(0.0, 0.0, 0.0, 5), {true, true});
  Channel all(params(0.0, 0.0, 1.0, 5), {true, true});
  for (int i = 0; i < 1000; ++i) {
    none.submit(0, bytes(0), 0.0, kLine);
    all.submit(0, bytes(0), 0.0, kLine);
  }
  EXPECT_EQ(none.due(0.0).size(), 1000u);
  EXPECT_TRUE(all.due(0.0).empty());
  EXPECT_EQ(all.counters().dropped_loss, 1000u);
}

TEST(Channel, TheSeedDecidesTheDrops) {
  const auto a = pattern(params(0.0, 0.0, 0.5, 11), 200);
  const auto b = pattern(params(0.0, 0.0, 0.5, 11), 200);
  const auto c = pattern(params(0.0, 0.0, 0.5, 12), 200);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);  // two seeds agreeing on 200 fair draws: 2^-200
}

TEST(Channel, DueReturnsTimeOrderStableForEqualTimes) {
  Channel ch(params(0.5), {true, true});
  ch.submit(0, bytes(1), 2.0, kLine);  // due 2.5
  ch.submit(0, bytes(2), 1.0, kLine);  // due 1.5
  ch.submit(0, bytes(3), 1.0, kLine);  // due 1.5, after #2
  ch.submit(0, bytes(4), 1.5, kLine);  // due 2.0
  EXPECT_TRUE(ch.due(1.4).empty());
  auto d = ch.due(2.0);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].data, bytes(2));
  EXPECT_EQ(d[1].data, bytes(3));
  EXPECT_EQ(d[2].data, bytes(4));
  d = ch.due(3.0);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].data, bytes(1));
  EXPECT_EQ(ch.counters().delivered, 4u);
}

// --- faults (issue 11): duplication, reordering, corruption ---

TEST(ChannelParams, FaultFieldsAreValidated) {
  ChannelParams p = params();
  p.duplicate = 1.5;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = params();
  p.reorder = -0.1;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = params();
  p.reorder_delay = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = params();
  p.corrupt = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(Channel, FaultsOffDrawExactlyAsBefore) {
  // The same seed with and without explicit zero faults: the same drops and delays.
  ChannelParams a = params(0.1, 0.05, 0.3, 11), b = a;
  b.duplicate = b.reorder = b.corrupt = 0.0;
  Channel ca(a, {true, true, true}), cb(b, {true, true, true});
  for (int k = 0; k < 200; ++k) {
    ca.submit(k % 3, bytes(static_cast<std::uint8_t>(k)), 0.1 * k, kLine);
    cb.submit(k % 3, bytes(static_cast<std::uint8_t>(k)), 0.1 * k, kLine);
  }
  const auto da = ca.due(100.0), db = cb.due(100.0);
  ASSERT_EQ(da.size(), db.size());
  for (std::size_t i = 0; i < da.size(); ++i) {
    EXPECT_EQ(da[i].time, db[i].time);
    EXPECT_EQ(da[i].data, db[i].data);
  }
  EXPECT_EQ(ca.counters().duplicated + ca.counters().reordered + ca.counters().corrupted, 0u);
}

TEST(Channel, DuplicateDeliversTwiceTheDelayApart) {
  ChannelParams p = params(0.1);
  p.duplicate = 1.0;
  p.duplicate_delay = 0.05;
  Channel c(p, {true, true});
  c.submit(Channel::kRsu, bytes(7), 1.0, {});
  const auto d = c.due(10.0);
  ASSERT_EQ(d.size(), 4u);  // two AVs, each twice
  EXPECT_EQ(c.counters().duplicated, 2u);
  std::multiset<double> times;
  for (const auto& x : d) {
    times.insert(x.time);
    EXPECT_EQ(x.data, bytes(7));
  }
  EXPECT_EQ(std::count_if(times.begin(), times.end(), [](double t) { return std::abs(t - 1.1) < 1e-12; }), 2);
  EXPECT_NEAR(*times.rbegin(), 1.15, 1e-12);
}

TEST(Channel, ReorderLetsALaterDatagramOvertake) {
  ChannelParams p = params(0.0);
  p.reorder = 0.5;
  p.reorder_delay = 0.3;
  Channel c(p, {true, true});
  // One datagram per 0.1 s to AV 1; held-back ones arrive after later ones.
  for (int k = 0; k < 100; ++k) c.submit(0, bytes(static_cast<std::uint8_t>(k)), 0.1 * k, kLine);
  const auto d = c.due(100.0);
  ASSERT_EQ(d.size(), 100u);
  int inversions = 0;
  for (std::size_t i = 1; i < d.size(); ++i) inversions += d[i].data[2] < d[i - 1].data[2] ? 1 : 0;
  EXPECT_GT(c.counters().reordered, 20u);
  EXPECT_LT(c.counters().reordered, 80u);
  EXPECT_GT(inversions, 10);
}

TEST(Channel, CorruptFlipsExactlyOneBit) {
  ChannelParams p = params(0.0);
  p.corrupt = 1.0;
  Channel c(p, {true, true});
  const std::vector<std::uint8_t> original(40, 0xA5);
  for (int k = 0; k < 50; ++k) c.submit(0, original, 0.1 * k, kLine);
  const auto d = c.due(100.0);
  ASSERT_EQ(d.size(), 50u);
  EXPECT_EQ(c.counters().corrupted, 50u);
  std::set<std::size_t> where;
  for (const auto& x : d) {
    ASSERT_EQ(x.data.size(), original.size());
    int flipped = 0;
    for (std::size_t i = 0; i < x.data.size(); ++i) {
      std::uint8_t diff = x.data[i] ^ original[i];
      if (diff) where.insert(i);
      for (; diff; diff &= diff - 1) ++flipped;
    }
    EXPECT_EQ(flipped, 1);
    // The sender's FCS no longer matches: the receiving radio drops it (an intact delivery passes).
    EXPECT_EQ(x.fcs, frameCheck(original));
    EXPECT_FALSE(x.fcsOk());
  }
  EXPECT_GT(where.size(), 10u);  // spread over the datagram
  Delivery intact{0, 0, 0.0, original, frameCheck(original)};
  EXPECT_TRUE(intact.fcsOk());
}

// ------------------------------------------------ the spatial index (issue 18)

namespace {

// The receivers of a datagram from `sender` by brute force: every other active AV within range.
std::set<std::size_t> bruteForce(const Positions& pos, const std::vector<bool>& active, std::size_t sender,
                                 double range) {
  std::set<std::size_t> r;
  if (!pos[sender]) return r;
  for (std::size_t i = 0; i < pos.size(); ++i)
    if (i != sender && active[i] && pos[i] && std::hypot(pos[i]->x - pos[sender]->x, pos[i]->y - pos[sender]->y) <= range)
      r.insert(i);
  return r;
}

// n AVs uniformly in a w x h box (some unknown, some inactive when asked).
Positions randomLayout(std::mt19937_64& rng, std::size_t n, double w, double h, double unknown_share) {
  std::uniform_real_distribution<double> ux(-0.5 * w, 0.5 * w), uy(-0.5 * h, 0.5 * h), u(0.0, 1.0);
  Positions p(n);
  for (auto& q : p)
    if (u(rng) >= unknown_share) q = ChannelPoint{ux(rng), uy(rng)};
  return p;
}

}  // namespace

TEST(SpatialGrid, WithinIsBruteForceOnRandomLayouts) {
  std::mt19937_64 rng(7);
  for (int layout = 0; layout < 200; ++layout) {
    const double cell = 50.0 + 10.0 * (layout % 30);
    SpatialGrid g(cell);
    const Positions pos = randomLayout(rng, 1 + static_cast<std::size_t>(layout % 60), 4000.0, 1500.0, 0.1);
    for (std::size_t i = 0; i < pos.size(); ++i) g.set(i, pos[i]);
    std::uniform_real_distribution<double> ux(-2500.0, 2500.0), ur(0.0, 3.0 * cell);
    for (int q = 0; q < 20; ++q) {
      const ChannelPoint c{ux(rng), ux(rng) * 0.4};
      const double radius = ur(rng);
      std::vector<std::size_t> expected;
      for (std::size_t i = 0; i < pos.size(); ++i)
        if (pos[i] && std::hypot(pos[i]->x - c.x, pos[i]->y - c.y) <= radius) expected.push_back(i);
      EXPECT_EQ(g.within(c, radius), expected) << "layout " << layout << " query " << q;
    }
  }
  EXPECT_THROW(SpatialGrid(0.0), std::invalid_argument);
  EXPECT_THROW(SpatialGrid(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(SpatialGrid, AnAvMovesBetweenCellsAndLeavesWhenUnknown) {
  SpatialGrid g(100.0);
  g.set(0, ChannelPoint{10.0, 10.0});
  g.set(1, ChannelPoint{20.0, 10.0});
  EXPECT_EQ(g.size(), 2u);
  EXPECT_EQ(g.within({0.0, 0.0}, 50.0), (std::vector<std::size_t>{0, 1}));
  g.set(1, ChannelPoint{1020.0, 10.0});  // far away now: found there, not at its old cell
  EXPECT_EQ(g.within({0.0, 0.0}, 50.0), (std::vector<std::size_t>{0}));
  EXPECT_EQ(g.within({1000.0, 0.0}, 50.0), (std::vector<std::size_t>{1}));
  g.set(1, ChannelPoint{1030.0, 10.0});  // within its cell
  EXPECT_EQ(g.within({1000.0, 0.0}, 50.0), (std::vector<std::size_t>{1}));
  g.set(0, std::nullopt);  // unknown: gone
  g.set(1, ChannelPoint{std::numeric_limits<double>::infinity(), 0.0});  // not finite: unknown too
  EXPECT_EQ(g.size(), 0u);
  EXPECT_TRUE(g.within({0.0, 0.0}, 1e6).empty());
  EXPECT_FALSE(g.position(0).has_value());
  EXPECT_FALSE(g.position(5).has_value());
  // Negative coordinates and cell borders: -0.5 and 0.5 are in different cells, 1 m apart.
  g.set(2, ChannelPoint{-0.5, 0.0});
  g.set(3, ChannelPoint{0.5, 0.0});
  EXPECT_EQ(g.within({0.0, 0.0}, 1.0), (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(g.within({-100.0, 0.0}, 99.5), (std::vector<std::size_t>{2}));
}

TEST(Channel, TheGridFindsTheBruteForceReceiversOnRandomLayouts) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int layout = 0; layout < 100; ++layout) {
    const std::size_t n = 2 + static_cast<std::size_t>(layout % 40);
    std::vector<bool> active(n);
    for (std::size_t i = 0; i < n; ++i) active[i] = u(rng) > 0.15;
    const Positions pos = randomLayout(rng, n, 3000.0, 800.0, 0.1);
    Channel ch(params(), active);
    std::uint64_t expected_sends = 0;
    for (std::size_t s = 0; s < n; ++s) {
      ch.submit(static_cast<int>(s), bytes(static_cast<std::uint8_t>(s)), 1.0, pos);
      const std::vector<Delivery> d = ch.due(1.0);
      if (!active[s]) {
        EXPECT_TRUE(d.empty());
        continue;
      }
      const std::set<std::size_t> expected = bruteForce(pos, active, s, 300.0);
      EXPECT_EQ(receivers(d), expected) << "layout " << layout << " sender " << s;
      EXPECT_EQ(d.size(), expected.size()) << "one datagram per receiver in range";
      expected_sends += expected.size();
    }
    const ChannelCounters& c = ch.counters();
    EXPECT_EQ(c.scheduled, expected_sends);
    EXPECT_EQ(c.delivered, expected_sends);
    // Every (datagram, other active AV) pair is delivered or out of range.
    const std::uint64_t n_active = static_cast<std::uint64_t>(std::count(active.begin(), active.end(), true));
    EXPECT_EQ(c.delivered + c.dropped_range, n_active * (n_active - 1)) << "layout " << layout;
  }
}

TEST(Channel, AFleetAlongARoadIsNotNSquared) {
  // 20 AVs 100 m apart along a 2 km road, range 300 m: each hears at most 6
  // (3 each way), so 20 CAMs make at most 20 x 6 deliveries, not 20 x 19, and
  // the grid computes the distances of the neighbouring cells' AVs only.
  const std::size_t n = 20;
  Channel ch(params(), std::vector<bool>(n, true));
  for (std::size_t i = 0; i < n; ++i) ch.setPosition(i, ChannelPoint{100.0 * static_cast<double>(i), 3.5});
  for (std::size_t s = 0; s < n; ++s) ch.submit(static_cast<int>(s), bytes(1), 2.0);
  const std::vector<Delivery> d = ch.due(2.0);
  // Ends hear 3, the next 4, 5, then 6: 2 x (3 + 4 + 5) + 14 x 6 = 108.
  EXPECT_EQ(d.size(), 108u);
  EXPECT_EQ(ch.counters().scheduled, 108u);
  EXPECT_EQ(ch.counters().dropped_range, n * (n - 1) - 108u);
  // A sender in cell k looks at cells k-1..k+1 (3 cells of 3 AVs): <= 9 per datagram, 180 in all, vs 380 brute force.
  EXPECT_LE(ch.counters().range_checks, 9u * n);
  EXPECT_LT(ch.counters().range_checks, n * (n - 1));
  // RSU with a range: the grid again, around its site.
  ChannelParams p = params();
  p.rsu_range = 150.0;
  Channel rsu(p, std::vector<bool>(n, true), {ChannelPoint{1000.0, 0.0}});
  for (std::size_t i = 0; i < n; ++i) rsu.setPosition(i, ChannelPoint{100.0 * static_cast<double>(i), 3.5});
  rsu.submit(Channel::kRsu, bytes(2), 0.0);
  EXPECT_EQ(receivers(rsu.due(0.0)), (std::set<std::size_t>{9, 10, 11}));
  EXPECT_EQ(rsu.counters().dropped_range, n - 3);
  EXPECT_LE(rsu.counters().range_checks, 3u * 3u) << "only the AVs whose 3 x 3 cells hold the site look at it";
}

TEST(Channel, TheRsuReachesTheBruteForceAvsOnRandomLayouts) {
  // Many sites (a city's signals), rsu_range 200 m: an AV hears the RSU iff a site is within 200 m.
  std::mt19937_64 rng(3);
  for (int layout = 0; layout < 50; ++layout) {
    const std::size_t n = 1 + static_cast<std::size_t>(layout % 25);
    const Positions pos = randomLayout(rng, n, 4000.0, 3000.0, 0.1);
    std::vector<ChannelPoint> sites;
    for (const auto& q : randomLayout(rng, 5 + static_cast<std::size_t>(layout % 40), 4000.0, 3000.0, 0.0))
      sites.push_back(*q);
    ChannelParams p = params();
    p.rsu_range = 200.0;
    Channel ch(p, std::vector<bool>(n, true), sites);
    ch.submit(Channel::kRsu, bytes(9), 0.0, pos);
    std::set<std::size_t> expected;
    for (std::size_t i = 0; i < n; ++i)
      for (const ChannelPoint& s : sites)
        if (pos[i] && std::hypot(pos[i]->x - s.x, pos[i]->y - s.y) <= 200.0) expected.insert(i);
    const std::vector<Delivery> d = ch.due(0.0);
    EXPECT_EQ(receivers(d), expected) << "layout " << layout;
    EXPECT_EQ(d.size(), expected.size());
    EXPECT_EQ(ch.counters().dropped_range, n - expected.size());
    // The work: per AV the sites of its 3 x 3 cells, not every site.
    EXPECT_LE(ch.counters().range_checks, n * sites.size());
  }
}

TEST(V2xPorts, TheBlockIsBasePlusOffsetThenChannelRsuAvs) {
  using coopdrive::v2x::V2xPorts;
  const V2xPorts p(47100, 30);  // block 47130
  EXPECT_EQ(p.channel(), 47130);
  EXPECT_EQ(p.rsu(), 47131);
  EXPECT_EQ(p.av(0), 47132);
  EXPECT_EQ(p.av(2), 47134);
  EXPECT_EQ(p.senderOf(47131, 3), V2xPorts::kRsuSender);
  EXPECT_EQ(p.senderOf(47132, 3), 0);
  EXPECT_EQ(p.senderOf(47134, 3), 2);
  EXPECT_FALSE(p.senderOf(47135, 3).has_value());  // a fourth AV the scenario does not have
  EXPECT_FALSE(p.senderOf(47130, 3).has_value());  // the channel's own port
  EXPECT_FALSE(p.senderOf(12345, 3).has_value());
  // Past 65535: a clear error, not a wrapped port.
  EXPECT_THROW(V2xPorts(65000, 600), std::invalid_argument);
  EXPECT_THROW(V2xPorts(47100, -47100), std::invalid_argument);
  const V2xPorts edge(65533, 0);
  EXPECT_EQ(edge.av(0), 65535);
  EXPECT_THROW(edge.av(1), std::invalid_argument);
}

