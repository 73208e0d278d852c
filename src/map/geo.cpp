#include "coopdrive/map/geo.hpp"

// STL
#include <cmath>
#include <stdexcept>

namespace coopdrive {
namespace map {

namespace {
constexpr double kA = 6378137.0;                 // WGS84 semi-major axis [m]
constexpr double kF = 1.0 / 298.257223563;       // flattening
constexpr double kE2 = kF * (2.0 - kF);          // first eccentricity squared
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}  // namespace

LocalTangentPlane::LocalTangentPlane(GeoPoint origin, Eigen::Vector2d origin_xy) : origin_(origin), origin_xy_(origin_xy) {
  if (!(std::abs(origin.latitude) < 89.0) || !(std::abs(origin.longitude) <= 180.0))
    throw std::invalid_argument("[LocalTangentPlane] origin outside |latitude| < 89, |longitude| <= 180 degree");
  const double s = std::sin(origin.latitude * kDeg);
  const double w = std::sqrt(1.0 - kE2 * s * s);
  const double meridian = kA * (1.0 - kE2) / (w * w * w);  // M
  const double prime = kA / w;                            // N
  m_per_deg_lat_ = meridian * kDeg;
  m_per_deg_lon_ = prime * std::cos(origin.latitude * kDeg) * kDeg;
}

GeoPoint LocalTangentPlane::toGeo(const Eigen::Vector2d& xy) const {
  const Eigen::Vector2d d = xy - origin_xy_;
  return {origin_.latitude + d.y() / m_per_deg_lat_, origin_.longitude + d.x() / m_per_deg_lon_};
}

Eigen::Vector2d LocalTangentPlane::toXY(const GeoPoint& g) const {
  return origin_xy_ + Eigen::Vector2d((g.longitude - origin_.longitude) * m_per_deg_lon_,
                                      (g.latitude - origin_.latitude) * m_per_deg_lat_);
}

}  // namespace map
}  // namespace coopdrive
