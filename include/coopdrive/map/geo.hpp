#pragma once
// Map x / y [m] <-> WGS84 latitude / longitude (issue 20, "Geography"). The V2X messages carry
// WGS84 positions (CAM reference position, MAPEM reference point); the stack plans in the SUMO
// net's x / y. A Projection converts between the two.
//
// LocalTangentPlane is the documented plane for a net without a projection (SUMO's
// projParameter "!") and the east / north frame of a MAPEM's node offsets around its reference
// point: x east and y north of an origin on the WGS84 ellipsoid, scaled by the meridian and
// prime-vertical radii of curvature at the origin's latitude (an equirectangular plane). Its
// round trip is exact; against the ellipsoid it is within 1 cm up to about 1 km from the
// origin. The SUMO net's own projection (PROJ, e.g. UTM) is map::NetProjection (net_projection.hpp).

// Eigen
#include <Eigen/Core>

namespace coopdrive {
namespace map {

struct GeoPoint {
  double latitude = 0.0;   ///< [degree] north positive
  double longitude = 0.0;  ///< [degree] east positive
};

class Projection {
 public:
  virtual ~Projection() = default;
  virtual GeoPoint toGeo(const Eigen::Vector2d& xy) const = 0;
  virtual Eigen::Vector2d toXY(const GeoPoint& g) const = 0;
};

class LocalTangentPlane : public Projection {
 public:
  /// x / y [m] east / north of `origin`, which is at `origin_xy` in the map frame.
  explicit LocalTangentPlane(GeoPoint origin, Eigen::Vector2d origin_xy = Eigen::Vector2d::Zero());
  GeoPoint toGeo(const Eigen::Vector2d& xy) const override;
  Eigen::Vector2d toXY(const GeoPoint& g) const override;
  const GeoPoint& origin() const { return origin_; }

 private:
  GeoPoint origin_;
  Eigen::Vector2d origin_xy_;
  double m_per_deg_lat_ = 0.0, m_per_deg_lon_ = 0.0;
};

/// Latitude / longitude as the ETSI messages carry them: 0.1 micro-degree.
inline long toTenthMicroDegree(double degree) { return static_cast<long>(degree * 1e7 + (degree >= 0 ? 0.5 : -0.5)); }
inline double fromTenthMicroDegree(long v) { return static_cast<double>(v) * 1e-7; }

}  // namespace map
}  // namespace coopdrive
