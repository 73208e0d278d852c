#pragma once
// The SUMO net's own projection (issue 20, "Geography"): a net converted from geographic data
// carries <location netOffset="x,y" projParameter="+proj=utm ..."/>, its x / y being the
// projected coordinates plus netOffset. NetProjection converts through PROJ (Debian
// libproj-dev): WGS84 latitude / longitude <-> the projParameter's CRS, then the offset. A net
// without a projection (projParameter "!", or no location) gets the documented local tangent
// plane (map::LocalTangentPlane) at a configured origin (config/v2x.yaml its.origin_*).
// Thread-safe (one PROJ context per projection, calls serialised).

// STL
#include <memory>
#include <optional>
#include <string>

#include "coopdrive/map/geo.hpp"

namespace coopdrive {
namespace map {

struct NetLocation {
  Eigen::Vector2d net_offset{0.0, 0.0};  ///< [m] added to the projected coordinates
  std::string proj_parameter;            ///< "!" = none
};

/// The net's <location>, or nullopt if it has none.
/// @throws std::runtime_error naming the file: unreadable, not XML, a malformed netOffset
std::optional<NetLocation> readNetLocation(const std::string& net_file);

class NetProjection : public Projection {
 public:
  /// @throws std::invalid_argument naming the projParameter PROJ does not accept
  explicit NetProjection(const NetLocation& location);
  ~NetProjection() override;
  GeoPoint toGeo(const Eigen::Vector2d& xy) const override;
  Eigen::Vector2d toXY(const GeoPoint& g) const override;
  const NetLocation& location() const { return location_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  NetLocation location_;
};

/// The projection of `net_file`: its own (NetProjection), or, without one, the tangent plane at
/// `fallback_origin` (the net's (0, 0)). @throws what readNetLocation / NetProjection throw
std::shared_ptr<const Projection> netProjection(const std::string& net_file, const GeoPoint& fallback_origin);

}  // namespace map
}  // namespace coopdrive
