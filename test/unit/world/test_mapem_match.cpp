// The RSU's MAPEM built from the SUMO net (infra/mapem.hpp) and the AV's matching of its
// lanes to the HD map by geometry (world/mapem_match.hpp), on test/data/grid3x3.net.xml (5
// signalised junctions, two lanes an edge): the lanes come back as the lanes they were built
// from, also when the RSU's reference frame is shifted and rotated or lanes are dropped; a lane
// between two map lanes is ambiguous and one far off matches nothing, both reported, not used.
#include <gtest/gtest.h>

// STL
#include <cmath>
#include <random>
#include <string>

#include "coopdrive/infra/mapem.hpp"
#include "coopdrive/map/geo.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/v2x/uper.hpp"
#include "coopdrive/world/mapem_match.hpp"
#include "geo_fixtures.hpp"

using namespace coopdrive;
namespace its = v2x::its;
using Eigen::Vector2d;
using coopdrive::test::plane;
using coopdrive::test::Skewed;

namespace {
const map::HdMap& grid() {
  static const map::HdMap m = map::HdMap::fromNetFile(std::string(COOPDRIVE_TEST_DATA_DIR) + "/grid3x3.net.xml");
  return m;
}

/// The signal as the RSU serves it (infra::rsuSignal, what loadRsuLayout reads).
infra::RsuSignal signal(const std::string& id) { return infra::rsuSignal(grid(), id); }

void expectAllMatched(const infra::MapemLayout& built, const world::MapemMatch& got, std::size_t dropped = 0) {
  EXPECT_TRUE(got.problems.empty()) << got.problems.front();
  EXPECT_EQ(got.lanes.size() + dropped, built.lane_id.size());
  for (const auto& [lane, id] : built.lane_id) {
    const std::string back = got.laneOf(id);
    if (!back.empty()) {
      EXPECT_EQ(back, lane) << "MAPEM lane " << id;
    }
  }
}
}  // namespace

TEST(Geo, TheTangentPlaneRoundTripsWithinACentimetreAtTheMessagesResolution) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-2000.0, 2000.0);
  for (int i = 0; i < 1000; ++i) {
    const Vector2d p(u(rng), u(rng));
    const map::GeoPoint g = plane().toGeo(p);
    EXPECT_LT((plane().toXY(g) - p).norm(), 1e-6);
    // Through the messages' 0.1 micro-degree: within 1 cm.
    const map::GeoPoint q{map::fromTenthMicroDegree(map::toTenthMicroDegree(g.latitude)),
                          map::fromTenthMicroDegree(map::toTenthMicroDegree(g.longitude))};
    EXPECT_LT((plane().toXY(q) - p).norm(), 0.01);
  }
  // 1 km north is 0.008993 degrees of latitude at 44.5 N (WGS84 meridian radius 6.3676e6 m).
  EXPECT_NEAR(plane().toGeo(Vector2d(0.0, 1000.0)).latitude - 44.4949, 1000.0 / (6367600.0 * M_PI / 180.0), 2e-6);
}

TEST(Mapem, BuiltFromTheNetWithItsOwnLaneIdsAndSignalGroups) {
  for (const std::string tl : {"A1", "B0", "B1", "B2", "C1"}) {
    const infra::MapemLayout b = infra::buildMapem(grid(), signal(tl), plane(), {});
    its::Mapem m;
    m.header.messageID = its::ItsPduHeader::kMapem;
    m.map.intersections.emplace();
    m.map.intersections->items = {b.intersection};
    ASSERT_EQ(v2x::uper::validate(m), "") << tl;
    const its::Mapem back = v2x::uper::decode<its::Mapem>(v2x::uper::encode(m));
    ASSERT_EQ(back.map.intersections->items[0].laneSet.items.size(), b.lane_id.size());
    // Lane ids 1..n; signal groups 1..k, fewer than the links when links share their colours.
    int max_group = 0;
    for (const auto& [link, group] : b.signal_group_of_link) max_group = std::max(max_group, group);
    EXPECT_GE(max_group, 1);
    EXPECT_LE(max_group, static_cast<int>(b.signal_group_of_link.size()));
    for (const its::GenericLane& l : b.intersection.laneSet.items) {
      EXPECT_GE(l.laneID, 1);
      EXPECT_LE(l.laneID, static_cast<int>(b.lane_id.size()));
      if (l.connectsTo) {
        for (const its::Connection& c : l.connectsTo->items) {
          EXPECT_LE(c.signalGroup.value(), max_group);
        }
      }
    }
  }
}

TEST(MapemMatch, EveryLaneComesBackAsTheLaneItWasBuiltFrom) {
  for (const std::string tl : {"A1", "B0", "B1", "B2", "C1"}) {
    const infra::MapemLayout b = infra::buildMapem(grid(), signal(tl), plane(), {});
    const world::MapemMatch got = world::matchMapem(b.intersection, grid(), plane(), {});
    expectAllMatched(b, got);
    EXPECT_LT(std::abs(got.fit_rotation), 0.01);
    // The signal group of a connection, read through the match.
    for (const map::Connection& c : grid().connections()) {
      if (c.tl != tl || grid().edge(c.from_edge).internal) continue;
      const std::string from = grid().edge(c.from_edge).lanes.at(static_cast<std::size_t>(c.from_lane));
      const std::string to = grid().edge(c.to_edge).lanes.at(static_cast<std::size_t>(c.to_lane));
      EXPECT_EQ(got.signalGroup(b.intersection, from, to), b.signal_group_of_link.at(c.link_index)) << from << " -> " << to;
    }
  }
}

TEST(MapemMatch, AShiftedAndRotatedReferenceFrameStillMatches) {
  for (const auto& [deg, dx, dy] : std::vector<std::tuple<double, double, double>>{
           {3.0, 2.0, -1.5}, {-5.0, -2.5, 2.5}, {0.0, 1.6, 0.0}, {8.0, 0.0, 0.0}}) {
    const infra::RsuSignal s = signal("B1");
    const Skewed rsu(plane(), deg, Vector2d(dx, dy), *s.site);
    const infra::MapemLayout b = infra::buildMapem(grid(), s, rsu, {});
    const world::MapemMatch got = world::matchMapem(b.intersection, grid(), plane(), {});
    expectAllMatched(b, got);
    EXPECT_NEAR(got.fit_rotation, -deg, 0.2) << deg << " " << dx << " " << dy;
  }
}

TEST(MapemMatch, DroppedLanesLeaveTheOthersMatched) {
  infra::MapemLayout b = infra::buildMapem(grid(), signal("B1"), plane(), {});
  auto& lanes = b.intersection.laneSet.items;
  const std::size_t before = lanes.size();
  lanes.erase(lanes.begin() + 1);
  lanes.erase(lanes.begin() + 3);
  const world::MapemMatch got = world::matchMapem(b.intersection, grid(), plane(), {});
  expectAllMatched(b, got, 2);
  EXPECT_EQ(got.lanes.size(), before - 2);
}

TEST(MapemMatch, ALaneBetweenTwoMapLanesIsAmbiguousAndOneFarOffMatchesNothing) {
  infra::MapemLayout b = infra::buildMapem(grid(), signal("B1"), plane(), {});
  auto& lanes = b.intersection.laneSet.items;
  // An ingress lane moved half a lane (1.6 m) sideways: as near to its lane as to the neighbour.
  its::GenericLane between = lanes.front();
  const std::string source = b.intersection.laneSet.items.front().laneID == 1 ? b.lane_id.begin()->first : "";
  auto& first = std::get<its::NodeSetXY>(between.nodeList.value).items.front();
  const std::vector<Vector2d> pts = infra::lanePoints(lanes.front(), b.intersection.refPoint, plane());
  const Vector2d dir = (pts[1] - pts[0]).normalized();
  const Vector2d side(dir.y(), -dir.x());  // right of the upstream direction: toward lane _1, the left of traffic
  // The first node's offset moves the whole lane (the others are deltas).
  std::visit(
      [&](auto& d) {
        using D = std::decay_t<decltype(d)>;
        if constexpr (!std::is_same_v<D, its::NodeLLmD64b> && !std::is_same_v<D, its::RegionalExtension>) {
          const long x = d.x.value + std::lround(side.x() * 160.0), y = d.y.value + std::lround(side.y() * 160.0);
          first.delta.value = its::NodeXYOffset<-32768, 32767>{x, y};
        }
      },
      first.delta.value);
  between.laneID = 200;
  its::GenericLane far = lanes.back();
  auto& far_first = std::get<its::NodeSetXY>(far.nodeList.value).items.front();
  far_first.delta.value = its::NodeXYOffset<-32768, 32767>{5000, 5000};  // 50 m off
  far.laneID = 201;
  lanes.push_back(between);
  lanes.push_back(far);
  const world::MapemMatch got = world::matchMapem(b.intersection, grid(), plane(), {});
  ASSERT_EQ(got.problems.size(), 2u) << (got.problems.empty() ? "" : got.problems.front());
  EXPECT_NE(got.problems[0].find("lane 200: ambiguous"), std::string::npos) << got.problems[0];
  EXPECT_NE(got.problems[1].find("lane 201: matches no map lane"), std::string::npos) << got.problems[1];
  EXPECT_EQ(got.laneOf(200), "");
  EXPECT_EQ(got.laneOf(201), "");
  EXPECT_EQ(got.lanes.size(), b.lane_id.size());  // the others all matched
  (void)source;
}

// A real city: the seven signals of the public Bologna (Acosta) net, their MAPEMs built from
// RSU frames up to 9 degrees and 5.7 m off. Every lane is matched, each to the lane it came from.
TEST(MapemMatch, OnBolognasSignalsEveryLaneIsMatchedToItsOwn) {
  const map::HdMap m = map::HdMap::fromNetFile(std::string(COOPDRIVE_MAPS_DIR) + "/bologna_acosta/acosta_buslanes.net.xml");
  int signals = 0, lanes = 0;
  for (const auto& [deg, shift] : std::vector<std::pair<double, Vector2d>>{
           {0.0, Vector2d(0.0, 0.0)}, {2.0, Vector2d(1.0, -0.5)}, {-4.0, Vector2d(2.5, 1.0)}, {9.0, Vector2d(4.0, -4.0)}})
  for (const auto& [id, prog] : m.signalPrograms()) {
    const infra::RsuSignal s = infra::rsuSignal(m, id);
    if (!s.site) continue;
    const Skewed rsu(plane(), deg, shift, *s.site);
    const infra::MapemLayout b = infra::buildMapem(m, s, rsu, {});
    const world::MapemMatch got = world::matchMapem(b.intersection, m, plane(), {});
    EXPECT_TRUE(got.problems.empty()) << id << " at " << deg << " degrees: " << got.problems.front();
    for (const auto& [lane, lid] : b.lane_id) EXPECT_EQ(got.laneOf(lid), lane) << id << " lane " << lid << " at " << deg;
    ++signals;
    lanes += static_cast<int>(b.lane_id.size());
  }
  EXPECT_EQ(signals, 4 * 7);
  EXPECT_EQ(lanes, 4 * 135);
}

// A frame off by more than the fit searches (12 degrees, 8 m): no guess, nothing matched.
TEST(MapemMatch, AMapemThatDoesNotFitIsRefusedWhole) {
  const infra::RsuSignal s = signal("B1");
  const Skewed rsu(plane(), 12.0, Vector2d(8.0, 0.0), *s.site);
  const infra::MapemLayout b = infra::buildMapem(grid(), s, rsu, {});
  const world::MapemMatch got = world::matchMapem(b.intersection, grid(), plane(), {});
  EXPECT_TRUE(got.lanes.empty());
  ASSERT_EQ(got.problems.size(), 1u);
  EXPECT_NE(got.problems[0].find("the MAPEM does not fit the map"), std::string::npos) << got.problems[0];
}

// A junction of one ingress and one egress lane (maps/griesheim_track's signal): both lanes
// agreeing is a fit; one lane alone never is (a shift of a lane width would fit it as well).
TEST(MapemMatch, ATwoLaneJunctionMatchesAndOneLaneAloneDoesNot) {
  const map::HdMap m = map::HdMap::fromNetFile(std::string(COOPDRIVE_MAPS_DIR) + "/griesheim_track/track.net.xml");
  ASSERT_EQ(m.signalPrograms().size(), 1u);
  const infra::RsuSignal s = infra::rsuSignal(m, m.signalPrograms().begin()->first);
  const Skewed rsu(plane(), 3.0, Vector2d(1.5, -1.0), *s.site);
  infra::MapemLayout b = infra::buildMapem(m, s, rsu, {});
  ASSERT_EQ(b.lane_id.size(), 2u);
  expectAllMatched(b, world::matchMapem(b.intersection, m, plane(), {}));
  b.intersection.laneSet.items.resize(1);
  const world::MapemMatch one = world::matchMapem(b.intersection, m, plane(), {});
  EXPECT_TRUE(one.lanes.empty());
  ASSERT_FALSE(one.problems.empty());
}
