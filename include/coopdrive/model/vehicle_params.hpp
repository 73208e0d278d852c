#pragma once

#include <string>

namespace coopdrive {
namespace model {

/// Physical parameters of the vehicle shared by the planner's models.
/// (The URDF becomes their single source with the ROS stack; until then they
/// are read from config/planner.yaml, section `vehicle`.)
struct VehicleParams {
  double lf = 0.0;          ///< centre of gravity to front axle [m] (> 0)
  double lr = 0.0;          ///< centre of gravity to rear axle [m] (> 0)
  double mass = 0.0;        ///< vehicle mass [kg] (> 0)
  double width = 0.0;       ///< body width [m] (> 0)
  double drag_area = 0.0;   ///< aerodynamic c_w * A [m^2] (>= 0)
  double air_density = 0.0; ///< rho [kg/m^3] (>= 0)
  double rolling = 0.0;     ///< rolling resistance coefficient c_r [-] (>= 0)
  double gravity = 9.81;    ///< g [m/s^2] (> 0)

  /// Wheelbase l_f + l_r [m].
  double wheelbase() const { return lf + lr; }
  /// @throws std::invalid_argument "[VehicleParams::validate] <field> ...".
  void validate() const;
};

}  // namespace model
}  // namespace coopdrive
