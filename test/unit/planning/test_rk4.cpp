#include <gtest/gtest.h>

#include <cmath>

#include "coopdrive/planning/rk4.hpp"

using coopdrive::planning::rk4Step;

namespace {
// Harmonic oscillator x'' = -x, x(0) = 1, x'(0) = 0: exact x(t) = cos t.
double errorAt(double t_end, int steps) {
  std::array<double, 2> x{1.0, 0.0};
  auto f = [](const double* z, double* dz) {
    dz[0] = z[1];
    dz[1] = -z[0];
  };
  const double h = t_end / steps;
  for (int i = 0; i < steps; ++i) x = rk4Step<double, 2>(f, x, h);
  return std::hypot(x[0] - std::cos(t_end), x[1] + std::sin(t_end));
}
}  // namespace

TEST(Rk4, FourthOrderConvergence) {
  // Halving the step divides the global error by 2^4 = 16.
  const double e1 = errorAt(5.0, 50), e2 = errorAt(5.0, 100), e3 = errorAt(5.0, 200);
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.1);
  EXPECT_NEAR(std::log2(e2 / e3), 4.0, 0.1);
}

TEST(Rk4, ExactForCubicInTime) {
  // dx/dt = 3 t^2 written autonomously with t as a state: RK4 integrates
  // polynomials up to degree 3 exactly, so x(2) = 8 in one step.
  std::array<double, 2> x{0.0, 0.0};  // [x, t]
  auto f = [](const double* z, double* dz) {
    dz[0] = 3.0 * z[1] * z[1];
    dz[1] = 1.0;
  };
  x = rk4Step<double, 2>(f, x, 2.0);
  EXPECT_NEAR(x[0], 8.0, 1e-12);
}
