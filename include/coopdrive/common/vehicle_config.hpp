#pragma once
// config/vehicle.yaml: the AV as the stack models it and how hard it drives, each value that
// more than one layer uses in this one place (docs/architecture.md §5.4). The planner, the
// tactical decision and the controller read the vehicle.yaml beside their own config file (the
// same config_dir): vehicleConfigBeside("<dir>/planner.yaml") reads "<dir>/vehicle.yaml". The
// car's geometry and steering limit are its URDF's (model::loadVehicleGeometry); the car the
// simulation drives is plant.yaml's, different on purpose.

// STL
#include <string>

namespace coopdrive {
namespace common {

/// Section `model`: the planner's single-track model (eq. 11) and the controller's feed-forward.
struct VehicleModelConfig {
  double mass = 0.0;             ///< [kg] (> 0)
  double drag_area = 0.0;        ///< c_w A [m^2] (>= 0)
  double air_density = 0.0;      ///< [kg/m^3] (>= 0)
  double rolling = 0.0;          ///< rolling resistance coefficient [-] (>= 0)
  double gravity = 0.0;          ///< [m/s^2] (> 0)
  double min_drive_force = 0.0;  ///< F_D lower bound [N] (< 0): the OCP's bound, the controller's clamp
  double max_drive_force = 0.0;  ///< F_D upper bound [N] (> 0)
};

/// Section `limits`: how hard the AV is driven, where several layers apply the same limit.
struct DrivingLimits {
  double lateral_accel = 0.0;  ///< lateral comfort [m/s^2] (> 0), D3.3 3.1.3.2: 2
  double jerk = 0.0;           ///< longitudinal comfort jerk [m/s^3] (> 0)
  double stop_decel = 0.0;     ///< a stop point's speed profile sqrt(2 a d) [m/s^2] (> 0)
  double braking_decel = 0.0;  ///< braking without a usable plan [m/s^2] (> 0)
};

struct VehicleConfig {
  VehicleModelConfig model;
  DrivingLimits limits;
  /// @throws std::invalid_argument "[VehicleConfig::validate] <field> ...".
  void validate() const;
};

/// "<folder of config_file>/vehicle.yaml".
std::string vehicleConfigPathBeside(const std::string& config_file);

/// Reads and validates a vehicle.yaml. An unknown key is refused (did you mean ...).
/// @throws std::runtime_error / std::invalid_argument naming the file and the key.
VehicleConfig loadVehicleConfig(const std::string& path);

/// loadVehicleConfig(vehicleConfigPathBeside(config_file)).
VehicleConfig vehicleConfigBeside(const std::string& config_file);

}  // namespace common
}  // namespace coopdrive
