#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coopdrive/eval/contact.hpp"

using namespace coopdrive;
using eval::Footprint;

namespace {
constexpr double kPi = 3.14159265358979323846;
// A 4.5 x 1.8 m car whose box centre is (cx, cy), heading yaw.
Footprint car(const std::string& id, double cx, double cy, double yaw, double length = 4.5, double width = 1.8) {
  return {id, cx + 0.5 * length * std::cos(yaw), cy + 0.5 * length * std::sin(yaw), yaw, length, width};
}
// Brute force: does any corner of one box lie inside the other, or do edges cross? (dense sampling of the outline)
bool sampledOverlap(const Footprint& p, const Footprint& q) {
  auto inside = [](const Footprint& f, double x, double y) {
    const double cx = f.front_x - 0.5 * f.length * std::cos(f.yaw), cy = f.front_y - 0.5 * f.length * std::sin(f.yaw);
    const double dx = x - cx, dy = y - cy;
    const double u = dx * std::cos(f.yaw) + dy * std::sin(f.yaw), v = -dx * std::sin(f.yaw) + dy * std::cos(f.yaw);
    return std::abs(u) < 0.5 * f.length && std::abs(v) < 0.5 * f.width;
  };
  for (const auto& [a, b] : {std::make_pair(p, q), std::make_pair(q, p)}) {
    const double cx = a.front_x - 0.5 * a.length * std::cos(a.yaw), cy = a.front_y - 0.5 * a.length * std::sin(a.yaw);
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j <= 40; ++j) {
        const double u = (i / 40.0 - 0.5) * a.length, v = (j / 40.0 - 0.5) * a.width;
        if (inside(b, cx + u * std::cos(a.yaw) - v * std::sin(a.yaw), cy + u * std::sin(a.yaw) + v * std::cos(a.yaw)))
          return true;
      }
  }
  return false;
}
}  // namespace

TEST(Contact, SideBySideInTheirLanesIsNoContactButASwingOf40DegreesIs) {
  // Two cars side by side in 3.2 m lanes, centres 3.2 m apart: 1.4 m clear.
  const Footprint left = car("av2", 0.0, 3.2, 0.0);
  EXPECT_FALSE(eval::overlaps(car("av1", 0.0, 0.0, 0.0), left));
  // The case: av1 yawed about 40 deg off its lane's direction inside a junction.
  double depth = 0.0;
  EXPECT_TRUE(eval::overlaps(car("av1", 0.5, 0.4, 40.0 * kPi / 180.0), left, 0.0, &depth));
  EXPECT_GT(depth, 0.0);
  // Nose to tail 0.2 m apart: none; 0.3 m into each other: 0.3 m deep.
  EXPECT_FALSE(eval::overlaps(car("a", 0.0, 0.0, 0.0), car("b", 4.7, 0.0, 0.0)));
  ASSERT_TRUE(eval::overlaps(car("a", 0.0, 0.0, 0.0), car("b", 4.2, 0.0, 0.0), 0.0, &depth));
  EXPECT_NEAR(depth, 0.3, 1e-9);
  // The tolerance: 0.3 m deep is no contact with a 0.5 m tolerance.
  EXPECT_FALSE(eval::overlaps(car("a", 0.0, 0.0, 0.0), car("b", 4.2, 0.0, 0.0), 0.5));
}

TEST(Contact, AgreesWithASampledOutlineOnRandomPairs) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-4.0, 4.0), yaw(-kPi, kPi);
  int hits = 0;
  for (int i = 0; i < 400; ++i) {
    const Footprint p = car("p", 0.0, 0.0, yaw(rng)), q = car("q", pos(rng), pos(rng), yaw(rng));
    double depth = 0.0;
    const bool sat = eval::overlaps(p, q, 0.0, &depth);
    if (depth > 0.05 || depth == 0.0) {  // grazing cases are below the sampling's resolution
      EXPECT_EQ(sat, sampledOverlap(p, q)) << i;
    }
    hits += sat ? 1 : 0;
  }
  EXPECT_GT(hits, 50);
  EXPECT_LT(hits, 350);
}

TEST(Contact, OnlyPairsNearAnAvAreFoundSortedAndEachOnce) {
  std::vector<Footprint> v = {car("av1", 0.0, 0.0, 0.0), car("x", 3.0, 0.5, 0.2),  // x hits av1
                              car("far1", 500.0, 0.0, 0.0), car("far2", 502.0, 0.0, 0.0),  // overlap, no AV near
                              car("y", 1.0, 2.5, kPi / 2), car("av1", 99.0, 99.0, 0.0)};    // y hits av1 and x; av1 again
  const auto c = eval::findContacts(v, {"av1"}, 100.0);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].a + "-" + c[0].b, "av1-x");
  EXPECT_EQ(c[1].a + "-" + c[1].b, "av1-y");
  EXPECT_EQ(c[2].a + "-" + c[2].b, "x-y");  // both near av1: a contact between two other vehicles is seen too
  EXPECT_TRUE(eval::findContacts(v, {}, 100.0).empty());
  EXPECT_EQ(eval::findContacts(v, {"far1"}, 10.0).size(), 1u);
}

TEST(Contact, BadInputIsRefusedWithTheVehicleNamed) {
  try {
    eval::overlaps(car("a", 0.0, 0.0, 0.0), car("b", NAN, 0.0, 0.0));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'b'"), std::string::npos);
  }
  EXPECT_THROW(eval::overlaps(car("a", 0.0, 0.0, 0.0), car("b", 5.0, 0.0, 0.0, 0.0)), std::invalid_argument);
  EXPECT_THROW(eval::findContacts({}, {}, -1.0), std::invalid_argument);
}

TEST(ContactTracker, APairCountsOncePerEpisodeAndSumoAndBoxesAreOneEpisode) {
  eval::ContactTracker tr;
  const eval::Contact av1_x{"av1", "x", 0.2};
  EXPECT_EQ(tr.step(1.0, {av1_x}, {}).size(), 1u);
  EXPECT_TRUE(tr.step(1.1, {av1_x}, {{"x", "av1"}}).empty());  // goes on; SUMO sees it now too
  ASSERT_EQ(tr.episodes().size(), 1u);
  EXPECT_TRUE(tr.episodes()[0].box);
  EXPECT_TRUE(tr.episodes()[0].sumo);
  EXPECT_DOUBLE_EQ(tr.episodes()[0].t_begin, 1.0);
  EXPECT_TRUE(tr.step(1.2, {}, {}).empty());  // apart
  const auto again = tr.step(1.3, {}, {{"x", "av1"}});  // SUMO only: a new episode, the pair ordered
  ASSERT_EQ(again.size(), 1u);
  EXPECT_EQ(again[0].a, "av1");
  EXPECT_FALSE(again[0].box);
  EXPECT_TRUE(again[0].sumo);
  EXPECT_EQ(tr.episodes().size(), 2u);
}
