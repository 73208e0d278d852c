#include "coopdrive/model/urdf_frames.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

// urdfdom
#include <urdf_parser/urdf_parser.h>

namespace coopdrive {
namespace model {

namespace {

/// The URDF's joints of one kind (fixed or revolute) as frames, prefixed like base_frame.
template <class Frame>
std::vector<Frame> loadFrames(const std::string& path, const std::string& base_frame, decltype(urdf::Joint::type) kind,
                              const char* who) {
  auto fail = [&](const std::string& what) { throw std::runtime_error(std::string("[") + who + "] URDF '" + path + "': " + what); };
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  if (!model) fail("cannot read or parse it");
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) fail("no root link");
  const std::string& r = root->name;
  if (base_frame.size() < r.size() || base_frame.compare(base_frame.size() - r.size(), r.size(), r) != 0)
    fail("~base_frame '" + base_frame + "' does not end in the root link's name '" + r + "'");
  const std::string prefix = base_frame.substr(0, base_frame.size() - r.size());
  // urdfdom keeps the joints in a map: by joint name.
  std::vector<Frame> out;
  for (const auto& [name, j] : model->joints_) {
    if (!j || j->type != kind) continue;
    const urdf::Pose& o = j->parent_to_joint_origin_transform;
    Frame f;
    f.joint = name;
    f.parent_frame = prefix + j->parent_link_name;
    f.child_frame = prefix + j->child_link_name;
    f.xyz = {o.position.x, o.position.y, o.position.z};
    f.quaternion = {o.rotation.x, o.rotation.y, o.rotation.z, o.rotation.w};
    if (!std::all_of(f.xyz.begin(), f.xyz.end(), [](double v) { return std::isfinite(v); }) ||
        !std::all_of(f.quaternion.begin(), f.quaternion.end(), [](double v) { return std::isfinite(v); }))
      fail("joint '" + name + "': origin is not finite");
    if constexpr (std::is_same_v<Frame, RevoluteFrame>) {
      const double n = std::sqrt(j->axis.x * j->axis.x + j->axis.y * j->axis.y + j->axis.z * j->axis.z);
      if (!(n > 0.0) || !std::isfinite(n)) fail("joint '" + name + "': its axis has no direction");
      f.axis = {j->axis.x / n, j->axis.y / n, j->axis.z / n};
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace

std::vector<StaticFrame> loadStaticFrames(const std::string& path, const std::string& base_frame) {
  return loadFrames<StaticFrame>(path, base_frame, urdf::Joint::FIXED, "loadStaticFrames");
}

std::vector<RevoluteFrame> loadRevoluteFrames(const std::string& path, const std::string& base_frame) {
  return loadFrames<RevoluteFrame>(path, base_frame, urdf::Joint::REVOLUTE, "loadRevoluteFrames");
}

std::array<double, 4> RevoluteFrame::rotationAt(double q) const {
  const double s = std::sin(0.5 * q);
  const std::array<double, 4> r = {axis[0] * s, axis[1] * s, axis[2] * s, std::cos(0.5 * q)};
  const std::array<double, 4>& o = quaternion;  // o * r (Hamilton product, x y z w)
  return {o[3] * r[0] + o[0] * r[3] + o[1] * r[2] - o[2] * r[1],
          o[3] * r[1] - o[0] * r[2] + o[1] * r[3] + o[2] * r[0],
          o[3] * r[2] + o[0] * r[1] - o[1] * r[0] + o[2] * r[3],
          o[3] * r[3] - o[0] * r[0] - o[1] * r[1] - o[2] * r[2]};
}

}  // namespace model
}  // namespace coopdrive
