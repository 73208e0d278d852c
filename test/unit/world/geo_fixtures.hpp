#pragma once
// What the MAPEM / V2X receiver tests share: the AV's tangent plane for a net without a
// projection, and an RSU frame that is off (a survey of its own).
#include <cmath>

#include "coopdrive/map/geo.hpp"

namespace coopdrive {
namespace test {

/// The RSU's own frame: the AV's projection of (R p + shift), a survey that is off.
class Skewed : public map::Projection {
 public:
  Skewed(const map::Projection& base, double degrees, Eigen::Vector2d shift, Eigen::Vector2d centre)
      : base_(base), a_(degrees * M_PI / 180.0), shift_(shift), centre_(centre) {}
  map::GeoPoint toGeo(const Eigen::Vector2d& p) const override {
    const Eigen::Vector2d d = p - centre_;
    return base_.toGeo(centre_ + Eigen::Vector2d(std::cos(a_) * d.x() - std::sin(a_) * d.y(),
                                          std::sin(a_) * d.x() + std::cos(a_) * d.y()) + shift_);
  }
  Eigen::Vector2d toXY(const map::GeoPoint& g) const override {
    const Eigen::Vector2d d = base_.toXY(g) - shift_ - centre_;
    return centre_ + Eigen::Vector2d(std::cos(-a_) * d.x() - std::sin(-a_) * d.y(), std::sin(-a_) * d.x() + std::cos(-a_) * d.y());
  }

 private:
  const map::Projection& base_;
  double a_;
  Eigen::Vector2d shift_, centre_;
};

inline const map::LocalTangentPlane& plane() {  // grid3x3 has no projection: a tangent plane in Bologna
  static const map::LocalTangentPlane p({44.4949, 11.3426});
  return p;
}

}  // namespace test
}  // namespace coopdrive
