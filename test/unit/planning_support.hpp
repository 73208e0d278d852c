#pragma once
// The planner's config as the node loads it, for the tests of coopdrive_planning
// (and the closed-loop test of control): test_support.hpp has the road and the vehicle.
#include <string>

#include "coopdrive/planning/planner.hpp"
#include "test_support.hpp"

namespace coopdrive {
namespace test {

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

}  // namespace test
}  // namespace coopdrive
