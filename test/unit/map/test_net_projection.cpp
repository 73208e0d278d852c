// The SUMO net's own projection through PROJ (map/net_projection.hpp): on the public Bologna net
// (UTM zone 32, netOffset) its x / y lie in Bologna and round-trip through WGS84 within 1 cm,
// also through the messages' 0.1 micro-degree; a net without a projection gets the tangent plane
// at the fallback origin; a projParameter PROJ refuses and a bad netOffset are named.
#include <gtest/gtest.h>

// STL
#include <filesystem>
#include <fstream>
#include <random>
#include <unistd.h>

#include "coopdrive/map/net_projection.hpp"

using namespace coopdrive;
using Eigen::Vector2d;
namespace fs = std::filesystem;

namespace {
const std::string kBologna = std::string(COOPDRIVE_MAPS_DIR) + "/bologna_acosta/acosta_buslanes.net.xml";
std::string writeNet(const std::string& name, const std::string& location) {
  const std::string p = (fs::temp_directory_path() / ("coopdrive_proj_" + std::to_string(::getpid()) + name)).string();
  std::ofstream(p) << "<?xml version=\"1.0\"?>\n<net version=\"1.9\">\n  " << location << "\n</net>\n";
  return p;
}
}  // namespace

TEST(NetProjection, BolognasUtmNetLiesInBolognaAndRoundTripsWithinACentimetre) {
  const auto loc = map::readNetLocation(kBologna);
  ASSERT_TRUE(loc.has_value());
  EXPECT_NE(loc->proj_parameter.find("+proj=utm +zone=32"), std::string::npos);
  EXPECT_DOUBLE_EQ(loc->net_offset.x(), -683542.41);
  const auto p = map::netProjection(kBologna, {0.0, 0.0});
  ASSERT_NE(dynamic_cast<const map::NetProjection*>(p.get()), nullptr);
  // Via Andrea Costa, Bologna: the net's corners within the city (44.45..44.55 N, 11.25..11.35 E).
  for (const Vector2d& c : {Vector2d(0.0, 0.0), Vector2d(1817.58, 1350.19)}) {
    const map::GeoPoint g = p->toGeo(c);
    EXPECT_GT(g.latitude, 44.45);
    EXPECT_LT(g.latitude, 44.55);
    EXPECT_GT(g.longitude, 11.25);
    EXPECT_LT(g.longitude, 11.35);
  }
  // 1817.58 m east of (0, 0) is about that far on the ellipsoid (UTM scale ~0.9996..1.0004).
  const map::GeoPoint a = p->toGeo({0.0, 0.0}), b = p->toGeo({1817.58, 0.0});
  const double east = (b.longitude - a.longitude) * M_PI / 180.0 * 6378137.0 * std::cos(a.latitude * M_PI / 180.0);
  EXPECT_NEAR(east, 1817.58, 0.01 * 1817.58);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-200.0, 2000.0), uy(-200.0, 1500.0);
  for (int i = 0; i < 2000; ++i) {
    const Vector2d q(ux(rng), uy(rng));
    const map::GeoPoint g = p->toGeo(q);
    EXPECT_LT((p->toXY(g) - q).norm(), 1e-6);
    const map::GeoPoint r{map::fromTenthMicroDegree(map::toTenthMicroDegree(g.latitude)),
                          map::fromTenthMicroDegree(map::toTenthMicroDegree(g.longitude))};
    EXPECT_LT((p->toXY(r) - q).norm(), 0.01);
  }
}

TEST(NetProjection, ANetWithoutAProjectionGetsTheTangentPlaneAtTheFallbackOrigin) {
  const std::string net = std::string(COOPDRIVE_TEST_DATA_DIR) + "/grid3x3.net.xml";
  const auto p = map::netProjection(net, {44.4949, 11.3426});
  const auto* plane = dynamic_cast<const map::LocalTangentPlane*>(p.get());
  ASSERT_NE(plane, nullptr);
  EXPECT_DOUBLE_EQ(plane->origin().latitude, 44.4949);
  EXPECT_LT((p->toXY(p->toGeo({250.0, -40.0})) - Vector2d(250.0, -40.0)).norm(), 1e-6);
  const std::string none = writeNet("none.net.xml", "");
  EXPECT_FALSE(map::readNetLocation(none).has_value());
  EXPECT_NE(dynamic_cast<const map::LocalTangentPlane*>(map::netProjection(none, {1.0, 2.0}).get()), nullptr);
  fs::remove(none);
}

TEST(NetProjection, BadLocationsAreNamed) {
  const std::string bad_proj = writeNet("badproj.net.xml", "<location netOffset=\"0,0\" projParameter=\"+proj=nonsense\"/>");
  try {
    map::netProjection(bad_proj, {0.0, 0.0});
    FAIL() << "a projParameter PROJ does not know was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("+proj=nonsense"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(bad_proj), std::string::npos) << e.what();
  }
  const std::string bad_off = writeNet("badoff.net.xml", "<location netOffset=\"12;x\" projParameter=\"!\"/>");
  try {
    map::readNetLocation(bad_off);
    FAIL() << "a bad netOffset was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("netOffset '12;x'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(map::readNetLocation("/nonexistent/x.net.xml"), std::runtime_error);
  fs::remove(bad_proj);
  fs::remove(bad_off);
}
