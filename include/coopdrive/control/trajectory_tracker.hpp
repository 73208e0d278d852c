#pragma once

// STL
#include <string>
#include <vector>

#include "coopdrive/model/vehicle_geometry.hpp"

namespace coopdrive {
namespace control {

/// Gains and limits of the tracking controller (config/controller.yaml).
struct TrackerParams {
  double lateral_gain = 0.0;        ///< steering per metre of lateral error [rad/m] (>= 0)
  double heading_gain = 0.0;        ///< steering per radian of heading error [-] (>= 0)
  double speed_gain = 0.0;          ///< acceleration per m/s of speed error [1/s] (>= 0)
  double feedforward_preview = 0.0; ///< the planned drive force taken this far ahead, against its lag [s] (>= 0)
  double steering_preview = 0.0;    ///< the planned steering taken this far ahead: actuator lag + yaw build-up [s] (>= 0)
  /// The understeer the controller expects of the car: the planned (kinematic)
  /// steering is scaled by 1 + v^2 / v_ch^2 [m/s] (> 0; 1e9: none).
  double characteristic_speed = 0.0;
  double max_steering = 0.0;        ///< |steering command| [rad] (> 0)
  double min_force = 0.0;           ///< drive force command [N] (< 0)
  double max_force = 0.0;           ///< [N] (> 0)
  double mass = 0.0;                ///< turns the speed loop's acceleration into force [kg] (> 0)
  double fallback_deceleration = 0.0;  ///< braking without a usable trajectory [m/s^2] (> 0)

  /// @throws std::invalid_argument "[TrackerParams::validate] <field> ...".
  void validate() const;
};

/// Reads config/controller.yaml (section `controller`), validates it. The steering
/// clamp is the URDF's steering limit (model::loadVehicleGeometry).
TrackerParams loadTrackerParams(const std::string& path, const model::VehicleGeometry& geometry);

/// One point of the trajectory to track (the planner's output).
struct ReferencePoint {
  double t = 0.0;             ///< [s]
  double x = 0.0, y = 0.0;    ///< centre of gravity [m]
  double psi = 0.0;           ///< yaw [rad]
  double v = 0.0;             ///< [m/s]
  double steering = 0.0;      ///< planned input held from t [rad]
  double force = 0.0;         ///< planned drive force held from t [N]
};

/// Measured vehicle state.
struct TrackedState {
  double x = 0.0, y = 0.0, psi = 0.0, v = 0.0;
};

/// Output of one control step.
struct Command {
  double steering = 0.0;       ///< [rad]
  double force = 0.0;          ///< [N]
  double lateral_error = 0.0;  ///< vehicle left of the reference [m]
  double heading_error = 0.0;  ///< vehicle yaw minus reference yaw [rad]
  double speed_error = 0.0;    ///< reference speed minus vehicle speed [m/s]
};

/// Closed-loop trajectory tracking (D3.3 2.1 "Vehicle control"): the planned
/// inputs as feedforward plus feedback on lateral, heading and speed error
/// against the reference interpolated at the current time.
class TrajectoryTracker {
 public:
  /// @throws std::invalid_argument if params do not validate.
  explicit TrajectoryTracker(const TrackerParams& params);

  /// The command at time t [s] for the measured state.
  /// @throws std::invalid_argument if the trajectory has fewer than 2 points,
  ///         is not increasing in time, or any input is not finite.
  Command compute(const std::vector<ReferencePoint>& trajectory, double t, const TrackedState& state) const;
  /// Without a usable trajectory: straight wheels, braking at fallback_deceleration
  /// (mass x deceleration, within min_force).
  Command fallback() const;

 private:
  TrackerParams p_;
};

}  // namespace control
}  // namespace coopdrive
