#pragma once

// STL
#include <array>
#include <memory>
#include <string>

#include "coopdrive/model/vehicle_geometry.hpp"

namespace coopdrive {
namespace sim {

/// Parameters of the "real vehicle" (config/plant.yaml). On purpose richer
/// than the planner's eq. 11: tyre side slip with linear cornering
/// stiffness, yaw inertia, first-order actuator lags (docs/architecture.md §2.1).
struct PlantParams {
  double mass = 0.0;               ///< [kg] (> 0)
  double yaw_inertia = 0.0;        ///< I_z [kg m^2] (> 0)
  double lf = 0.0;                 ///< CoG to front axle [m] (> 0)
  double lr = 0.0;                 ///< CoG to rear axle [m] (> 0)
  double cornering_front = 0.0;    ///< C_f, axle cornering stiffness [N/rad] (> 0)
  double cornering_rear = 0.0;     ///< C_r [N/rad] (> 0)
  double steering_lag = 0.0;       ///< time constant of the steering actuator [s] (> 0)
  double force_lag = 0.0;          ///< time constant of drive / brake force [s] (> 0)
  double max_steering = 0.0;       ///< actuator saturation |delta| [rad] (> 0)
  double rolling = 0.0;            ///< rolling resistance coefficient [-] (>= 0)
  double drag_area = 0.0;          ///< c_w A [m^2] (>= 0)
  double air_density = 0.0;        ///< [kg/m^3] (>= 0)
  double gravity = 9.81;           ///< [m/s^2] (> 0)
  double kinematic_speed = 0.0;    ///< from it down to half of it the tyre model blends into the
                                   ///< kinematic one, below that it is kinematic [m/s] (> 0)
  double relative_tolerance = 0.0; ///< ARKODE rtol [-] (> 0)
  double absolute_tolerance = 0.0; ///< ARKODE atol [-] (> 0)

  /// @throws std::invalid_argument "[PlantParams::validate] <field> ...".
  void validate() const;
};

/// Reads config/plant.yaml (section `plant`); l_f, l_r and the steering saturation are
/// the URDF's (model::loadVehicleGeometry). Validates it.
/// @throws std::invalid_argument naming the file and the key.
PlantParams loadPlantParams(const std::string& path, const model::VehicleGeometry& geometry);

/// Plant state at the centre of gravity, map frame.
struct PlantState {
  double x = 0.0, y = 0.0;  ///< [m]
  double psi = 0.0;         ///< yaw [rad]
  double vx = 0.0;          ///< longitudinal speed, body frame [m/s] (>= 0)
  double vy = 0.0;          ///< lateral speed, body frame [m/s]
  double yaw_rate = 0.0;    ///< [rad/s]
  double delta = 0.0;       ///< actual steering angle [rad]
  double force = 0.0;       ///< actual drive force [N]
};

/// Dynamic single-track vehicle with linear tyres and actuator lags,
/// integrated with SUNDIALS ARKODE (explicit adaptive Runge-Kutta, ERKStep).
/// Below `kinematic_speed` the slip dynamics blend into the kinematic
/// bicycle (a tyre model is singular at standstill); the car does not roll
/// backwards (braking holds it at v = 0).
class VehiclePlant {
 public:
  /// @throws std::invalid_argument if params do not validate or the state is not finite;
  ///         std::runtime_error if ARKODE cannot be set up.
  /// The plant starts in `initial` at time `t0` [s] (time()).
  VehiclePlant(const PlantParams& params, const PlantState& initial, double t0 = 0.0);
  ~VehiclePlant();
  VehiclePlant(const VehiclePlant&) = delete;
  VehiclePlant& operator=(const VehiclePlant&) = delete;

  /// Integrates dt [s] (> 0) with the commanded steering angle [rad] and drive
  /// force [N] held. @throws std::invalid_argument on non-finite commands or dt;
  /// std::runtime_error if ARKODE fails.
  void step(double dt, double steering_command, double force_command);

  const PlantState& state() const { return state_; }
  double time() const { return time_; }
  /// Speed over ground [m/s].
  double speed() const;
  /// Longitudinal and lateral acceleration in the body frame [m/s^2] at the current state.
  std::array<double, 2> acceleration() const;

  /// Right-hand side (exposed for tests): d/dt of [x, y, psi, vx, vy, r, delta, F].
  void derivative(const double* z, double steering_command, double force_command, double* dz) const;

 private:
  struct Impl;
  PlantParams p_;
  PlantState state_;
  double time_ = 0.0;
  double cmd_delta_ = 0.0, cmd_force_ = 0.0;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sim
}  // namespace coopdrive
