#pragma once
// The URDF's fixed joints as static transforms between its link frames, the
// frames prefixed like the AV's base frame ("av1/base_link" -> "av1/front_axle"),
// so RViz draws every AV's body from its robot_description. Read with urdfdom
// (the one URDF parser, as loadVehicleGeometry). ROS-free: the vehicle_sim
// node turns them into tf2 static transforms.

// STL
#include <array>
#include <string>
#include <vector>

namespace coopdrive {
namespace model {

/// One fixed joint: the child frame's pose in the parent frame.
struct StaticFrame {
  std::string joint;
  std::string parent_frame, child_frame;  ///< prefixed
  std::array<double, 3> xyz{0.0, 0.0, 0.0};        ///< [m]
  std::array<double, 4> quaternion{0.0, 0.0, 0.0, 1.0};  ///< x, y, z, w (URDF rpy: fixed axes roll, pitch, yaw)
};

/// The fixed joints of the URDF at `urdf_path` (moving joints are not
/// static: left out), by joint name, with frames named
/// `base_frame` minus the root link's name plus the link's.
/// @throws std::runtime_error naming the file and what is wrong (unreadable
///         or not a valid URDF, a non-finite origin, a base_frame that does
///         not end in the root link's name).
std::vector<StaticFrame> loadStaticFrames(const std::string& urdf_path, const std::string& base_frame);

/// One revolute joint (the steered wheels): the child frame's pose in the parent
/// frame at angle q is the origin's, then a rotation by q about `axis`.
struct RevoluteFrame : StaticFrame {
  std::array<double, 3> axis{0.0, 0.0, 1.0};  ///< unit, in the joint frame
  /// The child's orientation at angle q [rad]: quaternion (x, y, z, w) = origin * rot(axis, q).
  std::array<double, 4> rotationAt(double q) const;
};

/// The revolute joints of the URDF at `urdf_path`, framed like loadStaticFrames.
/// @throws std::runtime_error as loadStaticFrames, and for an axis of zero length.
std::vector<RevoluteFrame> loadRevoluteFrames(const std::string& urdf_path, const std::string& base_frame);

}  // namespace model
}  // namespace coopdrive
