#include "coopdrive/common/vehicle_config.hpp"

// STL
#include <filesystem>

// ours
#include "coopdrive/common/param_check.hpp"
#include "coopdrive/common/yaml.hpp"

namespace coopdrive {
namespace common {

namespace {
const ParamCheck check("VehicleConfig");
}  // namespace

void VehicleConfig::validate() const {
  check(model.mass > 0.0, "model.mass", "must be > 0", model.mass);
  check(model.drag_area >= 0.0, "model.drag_area", "must be >= 0", model.drag_area);
  check(model.air_density >= 0.0, "model.air_density", "must be >= 0", model.air_density);
  check(model.rolling >= 0.0, "model.rolling", "must be >= 0", model.rolling);
  check(model.gravity > 0.0, "model.gravity", "must be > 0", model.gravity);
  check(model.min_drive_force < 0.0, "model.min_drive_force", "must be < 0", model.min_drive_force);
  check(model.max_drive_force > 0.0, "model.max_drive_force", "must be > 0", model.max_drive_force);
  check(limits.lateral_accel > 0.0, "limits.lateral_accel", "must be > 0", limits.lateral_accel);
  check(limits.jerk > 0.0, "limits.jerk", "must be > 0", limits.jerk);
  check(limits.stop_decel > 0.0, "limits.stop_decel", "must be > 0", limits.stop_decel);
  check(limits.braking_decel > 0.0, "limits.braking_decel", "must be > 0", limits.braking_decel);
}

std::string vehicleConfigPathBeside(const std::string& config_file) {
  return (std::filesystem::path(config_file).parent_path() / "vehicle.yaml").string();
}

VehicleConfig loadVehicleConfig(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  KnownKeys root_keys(root, path);
  VehicleConfig c;
  {
    const std::string ctx = path + ":model";
    const YAML::Node n = requireNode(root, "model", path);
    KnownKeys known(n, ctx);
    c.model.mass = requireValue<double>(n, "mass", ctx);
    c.model.drag_area = requireValue<double>(n, "drag_area", ctx);
    c.model.air_density = requireValue<double>(n, "air_density", ctx);
    c.model.rolling = requireValue<double>(n, "rolling", ctx);
    c.model.gravity = requireValue<double>(n, "gravity", ctx);
    c.model.min_drive_force = requireValue<double>(n, "min_drive_force", ctx);
    c.model.max_drive_force = requireValue<double>(n, "max_drive_force", ctx);
    known.check();
  }
  {
    const std::string ctx = path + ":limits";
    const YAML::Node n = requireNode(root, "limits", path);
    KnownKeys known(n, ctx);
    c.limits.lateral_accel = requireValue<double>(n, "lateral_accel", ctx);
    c.limits.jerk = requireValue<double>(n, "jerk", ctx);
    c.limits.stop_decel = requireValue<double>(n, "stop_decel", ctx);
    c.limits.braking_decel = requireValue<double>(n, "braking_decel", ctx);
    known.check();
  }
  root_keys.check();
  return validatedFrom(path, c);
}

VehicleConfig vehicleConfigBeside(const std::string& config_file) {
  return loadVehicleConfig(vehicleConfigPathBeside(config_file));
}

}  // namespace common
}  // namespace coopdrive
