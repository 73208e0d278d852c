#include "coopdrive/model/vehicle_geometry.hpp"

// STL
#include <cmath>
#include <stdexcept>

// urdfdom
#include <urdf_parser/urdf_parser.h>

namespace coopdrive {
namespace model {

VehicleGeometry loadVehicleGeometry(const std::string& path) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  if (!model) throw std::runtime_error("[loadVehicleGeometry] cannot parse URDF '" + path + "'");
  auto joint = [&](const std::string& name) {
    const urdf::JointConstSharedPtr j = model->getJoint(name);
    if (!j) throw std::runtime_error("[loadVehicleGeometry] '" + path + "' has no joint '" + name + "'");
    return j->parent_to_joint_origin_transform.position;
  };
  VehicleGeometry g;
  g.lf = joint("base_to_front_axle").x;
  g.lr = -joint("base_to_rear_axle").x;
  g.track = joint("front_axle_to_left_wheel").y - joint("front_axle_to_right_wheel").y;
  const urdf::LinkConstSharedPtr base = model->getLink("base_link");
  if (!base || !base->collision || !base->collision->geometry || base->collision->geometry->type != urdf::Geometry::BOX)
    throw std::runtime_error("[loadVehicleGeometry] '" + path + "': base_link needs a collision box (the body)");
  const auto box = std::static_pointer_cast<const urdf::Box>(base->collision->geometry);
  g.length = box->dim.x;
  g.width = box->dim.y;
  g.front_offset = base->collision->origin.position.x + 0.5 * g.length;
  if (!(g.lf > 0.0) || !(g.lr > 0.0) || !(g.track > 0.0) || !(g.length > 0.0) || !(g.width > 0.0) ||
      !(g.front_offset > g.lf))
    throw std::runtime_error("[loadVehicleGeometry] '" + path + "': implausible geometry (l_f, l_r, track, body)");
  return g;
}

}  // namespace model
}  // namespace coopdrive
