#pragma once

#include <string>

namespace coopdrive {
namespace model {

/// The vehicle's geometry as its URDF states it (base_link = centre of gravity).
struct VehicleGeometry {
  double lf = 0.0;           ///< CoG to front axle [m]
  double lr = 0.0;           ///< CoG to rear axle [m]
  double track = 0.0;        ///< between the front wheels [m]
  double length = 0.0;       ///< body [m]
  double width = 0.0;        ///< body [m]
  double front_offset = 0.0; ///< CoG to the front bumper [m]
  double max_steering = 0.0; ///< |road wheel angle| limit [rad]: the steering joints' <limit upper> (= -lower)
  double max_steering_rate = 0.0; ///< the steering actuator's rate [rad/s]: the joints' <limit velocity>
  double wheelbase() const { return lf + lr; }
};

/// Reads a URDF with urdfdom: joints base_link -> front_axle / rear_axle give
/// l_f and l_r; the revolute joints front_left_steering / front_right_steering
/// (front_axle -> front_*_wheel, axis z) the track and, by their <limit>, the
/// steering limit and rate; base_link's collision box the body.
/// @throws std::runtime_error naming the file and the missing link, joint, box or
///         limit (a steering joint that is not revolute about z, an asymmetric limit,
///         the two wheels' limits not the same).
VehicleGeometry loadVehicleGeometry(const std::string& urdf_path);

}  // namespace model
}  // namespace coopdrive
