#pragma once

// STL
#include <string>
#include <vector>

#include "coopdrive/common/spline.hpp"

namespace coopdrive {
namespace common {

/// A reference path for the planner: the lane centre line as an arc-length
/// spline plus, by arc length, the lateral road boundaries and the speed limit.
/// Boundaries and limit are piecewise linear between samples.
class ReferencePath {
 public:
  /// @param centre   centre line
  /// @param stations arc lengths [m] of the samples below, increasing
  /// @param left     distance [m] from the centre line to the left road boundary (> 0)
  /// @param right    distance [m] from the centre line to the right road boundary (> 0)
  /// @param limit    speed limit [m/s] (> 0)
  /// @throws std::invalid_argument naming the field on bad input.
  ReferencePath(ArcLengthSpline centre, std::vector<double> stations, std::vector<double> left,
                std::vector<double> right, std::vector<double> limit);

  const ArcLengthSpline& centreLine() const { return centre_; }
  double length() const { return centre_.length(); }
  /// Distance to the left boundary [m] at s (positive).
  double leftBoundary(double s) const { return interpolate(left_, s); }
  /// Distance to the right boundary [m] at s (positive).
  double rightBoundary(double s) const { return interpolate(right_, s); }
  /// Speed limit [m/s] at s.
  double speedLimit(double s) const { return interpolate(limit_, s); }

 private:
  double interpolate(const std::vector<double>& v, double s) const;

  ArcLengthSpline centre_;
  std::vector<double> stations_, left_, right_, limit_;
};

/// The reference path of a lane change (D3.3 3.1.3.1): the centre line of
/// `target` shifted sideways by d(s) = d0 (1 - q((s - s_start) / length)),
/// q the C2 quintic smoothstep 6x^5 - 15x^4 + 10x^3, so it starts where the
/// car is (offset d0 [m] from the target centre line, left > 0) and joins the
/// target lane `length` metres later. At speed v the lateral acceleration of
/// following it peaks at 5.77 |d0| (v / length)^2. The boundaries are widened
/// to the union of the target lane and the strip the car comes from: left
/// target.left + max(0, d0) - d(s), right target.right + max(0, -d0) + d(s).
/// Speed limit as the target's; arc length is the target's up to the offset
/// curve's stretch (1 - kappa d).
/// @throws std::invalid_argument on non-finite input, length <= 0 or resolution <= 0.
ReferencePath lateralTransition(const ReferencePath& target, double s_start, double d0, double length,
                                double resolution);
/// The offset of that transition at s: d0 (1 - x^3 (10 - 15 x + 6 x^2)), x = (s - s_start) / length clamped to [0, 1].
double transitionOffset(double s, double s_start, double d0, double length);

/// Loads a road file (YAML): `name`, `points: [[x, y], ...]` [m], and constant
/// `width_left`, `width_right` [m] and `speed_limit` [m/s].
/// @throws std::invalid_argument / std::runtime_error naming file and key.
ReferencePath loadRoadFile(const std::string& path, std::string* name = nullptr);

}  // namespace common
}  // namespace coopdrive
