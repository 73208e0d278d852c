#include "coopdrive/model/urdf_frames.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>

// urdfdom
#include <urdf_parser/urdf_parser.h>

namespace coopdrive {
namespace model {

std::vector<StaticFrame> loadStaticFrames(const std::string& path, const std::string& base_frame) {
  auto fail = [&](const std::string& what) { throw std::runtime_error("[loadStaticFrames] URDF '" + path + "': " + what); };
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(path);
  if (!model) fail("cannot read or parse it");
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) fail("no root link");
  const std::string& r = root->name;
  if (base_frame.size() < r.size() || base_frame.compare(base_frame.size() - r.size(), r.size(), r) != 0)
    fail("~base_frame '" + base_frame + "' does not end in the root link's name '" + r + "'");
  const std::string prefix = base_frame.substr(0, base_frame.size() - r.size());
  // urdfdom keeps the joints in a map: by joint name.
  std::vector<StaticFrame> out;
  for (const auto& [name, j] : model->joints_) {
    if (!j || j->type != urdf::Joint::FIXED) continue;  // a moving joint: not static
    const urdf::Pose& o = j->parent_to_joint_origin_transform;
    StaticFrame f;
    f.joint = name;
    f.parent_frame = prefix + j->parent_link_name;
    f.child_frame = prefix + j->child_link_name;
    f.xyz = {o.position.x, o.position.y, o.position.z};
    f.quaternion = {o.rotation.x, o.rotation.y, o.rotation.z, o.rotation.w};
    if (!std::all_of(f.xyz.begin(), f.xyz.end(), [](double v) { return std::isfinite(v); }) ||
        !std::all_of(f.quaternion.begin(), f.quaternion.end(), [](double v) { return std::isfinite(v); }))
      fail("joint '" + name + "': origin is not finite");
    out.push_back(f);
  }
  return out;
}

}  // namespace model
}  // namespace coopdrive
