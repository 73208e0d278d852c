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
  double wheelbase() const { return lf + lr; }
};

/// Reads a URDF with urdfdom: joints base_link -> front_axle / rear_axle give
/// l_f and l_r, front_axle -> front_left_wheel / front_right_wheel the track,
/// base_link's collision box the body.
/// @throws std::runtime_error naming the file and the missing link, joint or box.
VehicleGeometry loadVehicleGeometry(const std::string& urdf_path);

}  // namespace model
}  // namespace coopdrive
