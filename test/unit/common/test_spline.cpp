#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "coopdrive/common/reference_path.hpp"
#include "coopdrive/common/spline.hpp"
#include "../test_support.hpp"

using coopdrive::common::ArcLengthSpline;

namespace {

ArcLengthSpline circle(double r, double spacing, double angle) {
  std::vector<double> xs, ys;
  const int n = static_cast<int>(std::round(r * angle / spacing));
  for (int i = 0; i <= n; ++i) {
    const double a = angle * i / n;
    xs.push_back(r * std::sin(a));
    ys.push_back(r - r * std::cos(a));
  }
  return ArcLengthSpline(xs, ys);
}

}  // namespace

TEST(ArcLengthSpline, CircleHasArcLengthHeadingAndCurvature) {
  const double r = 50.0;
  const ArcLengthSpline sp = circle(r, 2.5, M_PI / 2);
  // Quarter circle length = pi r / 2 = 78.54 m.
  EXPECT_NEAR(sp.length(), M_PI * r / 2.0, 1e-3);
  for (double s = 10.0; s < 70.0; s += 7.3) {
    // Away from the natural ends: heading = s / r, curvature = 1 / r.
    EXPECT_NEAR(sp.heading(s), s / r, 1e-4) << "s=" << s;
    EXPECT_NEAR(sp.curvature(s), 1.0 / r, 2e-4) << "s=" << s;
    const Eigen::Vector2d p = sp.position(s);
    EXPECT_NEAR(p.x(), r * std::sin(s / r), 1e-3);
    // Parameter is arc length: |dp/ds| = 1 up to the interpolation error of a
    // cubic through points 2.5 m apart on R = 50 m (~(h/R)^4 / 4 = 1.6e-6 at
    // the knots, ~1e-5 between them).
    const auto c = sp.evaluate(s);
    EXPECT_NEAR(std::hypot(c.dx, c.dy), 1.0, 3e-5);
  }
}

TEST(ArcLengthSpline, IsC2AcrossKnots) {
  const ArcLengthSpline sp = circle(30.0, 3.0, M_PI);
  for (std::size_t i = 1; i + 1 < sp.knots().size(); ++i) {
    const double s = sp.knots()[i];
    const auto a = sp.evaluate(s - 1e-9), b = sp.evaluate(s + 1e-9);
    EXPECT_NEAR(a.x, b.x, 1e-7);
    EXPECT_NEAR(a.dx, b.dx, 1e-7);
    EXPECT_NEAR(a.ddx, b.ddx, 1e-6);
    EXPECT_NEAR(a.ddy, b.ddy, 1e-6);
  }
}

TEST(ArcLengthSpline, ProjectGivesArcLengthAndSignedOffset) {
  const double r = 50.0;
  const ArcLengthSpline sp = circle(r, 2.5, M_PI / 2);
  // A point 1 m inside the circle (left of the curve, which turns left) at s = 40.
  const double s = 40.0, a = s / r;
  const Eigen::Vector2d q((r - 1.0) * std::sin(a), r - (r - 1.0) * std::cos(a));
  double lat = 0.0;
  EXPECT_NEAR(sp.project(q, &lat), s, 1e-3);
  EXPECT_NEAR(lat, 1.0, 1e-3);
}

TEST(ArcLengthSpline, RejectsBadPoints) {
  EXPECT_THROW(ArcLengthSpline({0, 1}, {0, 1}), std::invalid_argument);
  EXPECT_THROW(ArcLengthSpline({0, 1, 2}, {0, NAN, 2}), std::invalid_argument);
  EXPECT_THROW(ArcLengthSpline({0, 1, 1}, {0, 0, 0}), std::invalid_argument);
}

TEST(ReferencePath, LoadsShippedRoadsAndRejectsMissingKeys) {
  const auto road = coopdrive::test::road("s_curve");
  // 60 m + 2 quarter arcs of R = 50 (78.54 m each) + 200 m.
  EXPECT_NEAR(road->length(), 60.0 + M_PI * 50.0 + 200.0, 0.05);
  EXPECT_DOUBLE_EQ(road->speedLimit(100.0), 13.89);
  EXPECT_THROW(coopdrive::common::loadRoadFile("/nonexistent/road.yaml"), std::runtime_error);
}
