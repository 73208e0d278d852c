#include "coopdrive/common/reference_path.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coopdrive/common/yaml.hpp"

namespace coopdrive {
namespace common {

ReferencePath::ReferencePath(ArcLengthSpline centre, std::vector<double> stations,
                             std::vector<double> left, std::vector<double> right,
                             std::vector<double> limit)
    : centre_(std::move(centre)),
      stations_(std::move(stations)),
      left_(std::move(left)),
      right_(std::move(right)),
      limit_(std::move(limit)) {
  const std::size_t n = stations_.size();
  if (n == 0 || left_.size() != n || right_.size() != n || limit_.size() != n) {
    throw std::invalid_argument(
        "[ReferencePath::ReferencePath] stations, left, right and limit must be non-empty and of "
        "equal size");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && !(stations_[i] > stations_[i - 1]))
      throw std::invalid_argument("[ReferencePath::ReferencePath] stations must increase at index " +
                                  std::to_string(i));
    if (!(left_[i] > 0.0) || !std::isfinite(left_[i]))
      throw std::invalid_argument("[ReferencePath::ReferencePath] left must be > 0 at index " +
                                  std::to_string(i));
    if (!(right_[i] > 0.0) || !std::isfinite(right_[i]))
      throw std::invalid_argument("[ReferencePath::ReferencePath] right must be > 0 at index " +
                                  std::to_string(i));
    if (!(limit_[i] > 0.0) || !std::isfinite(limit_[i]))
      throw std::invalid_argument("[ReferencePath::ReferencePath] limit must be > 0 at index " +
                                  std::to_string(i));
  }
}

double ReferencePath::interpolate(const std::vector<double>& v, double s) const {
  if (stations_.size() == 1 || !(s > stations_.front())) return v.front();
  if (s >= stations_.back()) return v.back();
  const auto it = std::upper_bound(stations_.begin(), stations_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - stations_.begin()) - 1;
  const double w = (s - stations_[i]) / (stations_[i + 1] - stations_[i]);
  return (1.0 - w) * v[i] + w * v[i + 1];
}

ReferencePath loadRoadFile(const std::string& path, std::string* name) {
  const YAML::Node root = loadYamlFile(path);
  const std::string ctx = path;
  if (name != nullptr) *name = requireValue<std::string>(root, "name", ctx);
  const YAML::Node points = requireNode(root, "points", ctx);
  if (!points.IsSequence()) throw std::invalid_argument("[loadRoadFile] '" + ctx + ".points' is not a list");
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const YAML::Node p = points[i];
    if (!p.IsSequence() || p.size() != 2)
      throw std::invalid_argument("[loadRoadFile] '" + ctx + ".points[" + std::to_string(i) +
                                  "]' is not [x, y]");
    xs.push_back(p[0].as<double>());
    ys.push_back(p[1].as<double>());
  }
  const double left = requireValue<double>(root, "width_left", ctx);
  const double right = requireValue<double>(root, "width_right", ctx);
  const double limit = requireValue<double>(root, "speed_limit", ctx);
  ArcLengthSpline spline(xs, ys);
  const double len = spline.length();
  return ReferencePath(std::move(spline), {0.0, len}, {left, left}, {right, right},
                       {limit, limit});
}

double transitionOffset(double s, double s_start, double d0, double length) {
  const double x = std::clamp((s - s_start) / length, 0.0, 1.0);
  return d0 * (1.0 - x * x * x * (10.0 + x * (-15.0 + 6.0 * x)));
}

ReferencePath lateralTransition(const ReferencePath& target, double s_start, double d0, double length,
                                double resolution) {
  if (!std::isfinite(s_start) || !std::isfinite(d0) || !(length > 0.0) || !std::isfinite(length) ||
      !(resolution > 0.0))
    throw std::invalid_argument("[lateralTransition] s_start and d0 must be finite, length and resolution > 0");
  const ArcLengthSpline& c = target.centreLine();
  auto offset = [&](double s) { return transitionOffset(s, s_start, d0, length); };
  std::vector<double> xs, ys, st, left, right, limit;
  const int n = std::max(3, static_cast<int>(std::ceil(target.length() / resolution)));
  for (int k = 0; k <= n; ++k) {
    const double s = target.length() * k / n;
    const Eigen::Vector2d p = c.position(s);
    const double h = c.heading(s);
    const double d = offset(s);
    xs.push_back(p.x() - d * std::sin(h));
    ys.push_back(p.y() + d * std::cos(h));
    st.push_back(s);
    left.push_back(std::max(1e-3, target.leftBoundary(s) + std::max(0.0, d0) - d));
    right.push_back(std::max(1e-3, target.rightBoundary(s) + std::max(0.0, -d0) + d));
    limit.push_back(target.speedLimit(s));
  }
  return ReferencePath(ArcLengthSpline(xs, ys), st, left, right, limit);
}

}  // namespace common
}  // namespace coopdrive
