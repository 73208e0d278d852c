#pragma once
// The distance of a jerk-limited slow-down, shared by the tactical's amber
// decision and the planner's approach profiles (planning::jerkAwareApproachSpeed
// is its inverse in v0).

// STL
#include <cmath>

namespace coopdrive {
namespace common {

/// Distance [m] of slowing from v0 to v_target [m/s] (v0 >= v_target >= 0) with
/// the deceleration built up at j [m/s^3] to at most a [m/s^2] and released at j
/// again, ending with zero acceleration. Full ramps (v0 - v_target >= a^2 / j):
/// (v0^2 - v_target^2) / (2a) + (v0 + v_target) a / (2j); shorter ones peak at
/// sqrt(j (v0 - v_target)): (v0 + v_target) sqrt((v0 - v_target) / j).
inline double jerkLimitedSlowDownDistance(double v0, double v_target, double a, double j) {
  const double dv = v0 - v_target, T = a / j;
  if (dv <= 0.0) return 0.0;
  if (dv >= a * T) return (v0 * v0 - v_target * v_target) / (2.0 * a) + 0.5 * (v0 + v_target) * T;
  return (v0 + v_target) * std::sqrt(dv / j);
}

}  // namespace common
}  // namespace coopdrive
