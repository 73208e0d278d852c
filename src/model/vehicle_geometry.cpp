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
  auto fail = [&](const std::string& what) { throw std::runtime_error("[loadVehicleGeometry] '" + path + "': " + what); };
  auto jointOf = [&](const std::string& name) {
    const urdf::JointConstSharedPtr j = model->getJoint(name);
    if (!j) fail("has no joint '" + name + "'");
    return j;
  };
  auto joint = [&](const std::string& name) { return jointOf(name)->parent_to_joint_origin_transform.position; };
  // The steered wheels: revolute about z, limit lower = -upper, both wheels alike.
  auto steering = [&](const std::string& name) {
    const urdf::JointConstSharedPtr j = jointOf(name);
    if (j->type != urdf::Joint::REVOLUTE || std::abs(j->axis.z - 1.0) > 1e-9)
      fail("joint '" + name + "' must be revolute about z (<axis xyz=\"0 0 1\"/>): it steers the wheel");
    if (!j->limits || !(j->limits->upper > 0.0) || std::abs(j->limits->lower + j->limits->upper) > 1e-9 ||
        !(j->limits->velocity > 0.0))
      fail("joint '" + name + "' needs <limit lower=\"-a\" upper=\"a\" velocity=\"r\"/> with a, r > 0 "
           "(the steering limit [rad] and rate [rad/s])");
    return j;
  };
  VehicleGeometry g;
  g.lf = joint("base_to_front_axle").x;
  g.lr = -joint("base_to_rear_axle").x;
  const urdf::JointConstSharedPtr left = steering("front_left_steering"), right = steering("front_right_steering");
  g.track = left->parent_to_joint_origin_transform.position.y - right->parent_to_joint_origin_transform.position.y;
  if (left->limits->upper != right->limits->upper || left->limits->velocity != right->limits->velocity)
    fail("front_left_steering and front_right_steering have different limits: the single-track model has one");
  g.max_steering = left->limits->upper;
  g.max_steering_rate = left->limits->velocity;
  if (!(g.max_steering < M_PI / 2.0)) fail("the steering limit must be below pi/2 rad");
  const urdf::LinkConstSharedPtr base = model->getLink("base_link");
  if (!base || !base->collision || !base->collision->geometry || base->collision->geometry->type != urdf::Geometry::BOX)
    throw std::runtime_error("[loadVehicleGeometry] '" + path + "': base_link needs a collision box (the body)");
  const auto box = std::static_pointer_cast<const urdf::Box>(base->collision->geometry);
  g.length = box->dim.x;
  g.width = box->dim.y;
  g.front_offset = base->collision->origin.position.x + 0.5 * g.length;
  if (!(g.lf > 0.0) || !(g.lr > 0.0) || !(g.track > 0.0) || !(g.length > 0.0) || !(g.width > 0.0) ||
      !(g.front_offset > g.lf))
    fail("implausible geometry (l_f, l_r, track, body)");
  return g;
}

}  // namespace model
}  // namespace coopdrive
