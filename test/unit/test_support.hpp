#pragma once
// Loads the very files the demo and the benchmark use (docs/architecture.md §5.8: tests
// load the same config file the node does).
#include <memory>
#include <string>

#include "coopdrive/common/reference_path.hpp"
#include "coopdrive/model/vehicle_geometry.hpp"
#include "coopdrive/planning/planner.hpp"

namespace coopdrive {
namespace test {

inline model::VehicleGeometry vehicleGeometry() {
  return model::loadVehicleGeometry(std::string(COOPDRIVE_URDF_DIR) + "/vehicle.urdf");
}

inline planning::PlannerConfig plannerConfig() {
  return planning::loadPlannerConfig(std::string(COOPDRIVE_CONFIG_DIR) + "/planner.yaml", vehicleGeometry());
}

/// The shipped config with a generous CPU budget: behaviour tests must not
/// depend on how loaded the machine is (timing lives in bench/).
inline planning::PlannerConfig behaviourConfig() {
  planning::PlannerConfig c = plannerConfig();
  c.solver.cpu_budget = 10.0;
  return c;
}

inline std::shared_ptr<const common::ReferencePath> road(const std::string& name) {
  return std::make_shared<const common::ReferencePath>(
      common::loadRoadFile(std::string(COOPDRIVE_MAPS_DIR) + "/demo_roads/" + name + ".yaml"));
}

}  // namespace test
}  // namespace coopdrive
