#include "coopdrive/model/vehicle_params.hpp"

// STL
#include <cmath>
#include <stdexcept>

namespace coopdrive {
namespace model {

namespace {
void requirePositive(double v, const char* field) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("[VehicleParams::validate] ") + field +
                                " must be > 0, got " + std::to_string(v));
}
void requireNonNegative(double v, const char* field) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("[VehicleParams::validate] ") + field +
                                " must be >= 0, got " + std::to_string(v));
}
}  // namespace

void VehicleParams::validate() const {
  requirePositive(lf, "lf");
  requirePositive(lr, "lr");
  requirePositive(mass, "mass");
  requirePositive(width, "width");
  requireNonNegative(drag_area, "drag_area");
  requireNonNegative(air_density, "air_density");
  requireNonNegative(rolling, "rolling");
  requirePositive(gravity, "gravity");
}

}  // namespace model
}  // namespace coopdrive
