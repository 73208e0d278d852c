#pragma once
// The road and vehicle files the demo and the benchmark use (docs/architecture.md §5.8: tests
// load the same config file the node does).
#include <memory>
#include <string>

#include "coopdrive/common/reference_path.hpp"
#include "coopdrive/model/vehicle_geometry.hpp"

namespace coopdrive {
namespace test {

inline model::VehicleGeometry vehicleGeometry() {
  return model::loadVehicleGeometry(std::string(COOPDRIVE_URDF_DIR) + "/vehicle.urdf");
}

inline std::shared_ptr<const common::ReferencePath> road(const std::string& name) {
  return std::make_shared<const common::ReferencePath>(
      common::loadRoadFile(std::string(COOPDRIVE_MAPS_DIR) + "/demo_roads/" + name + ".yaml"));
}

}  // namespace test
}  // namespace coopdrive
