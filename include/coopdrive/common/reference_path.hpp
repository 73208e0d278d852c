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

/// Loads a road file (YAML): `name`, `points: [[x, y], ...]` [m], and constant
/// `width_left`, `width_right` [m] and `speed_limit` [m/s].
/// @throws std::invalid_argument / std::runtime_error naming file and key.
ReferencePath loadRoadFile(const std::string& path, std::string* name = nullptr);

}  // namespace common
}  // namespace coopdrive
