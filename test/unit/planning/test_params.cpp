#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "coopdrive/planning/planner.hpp"
#include "../planning_support.hpp"

using namespace coopdrive::planning;

namespace {
std::string expectThrowMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no throw>";
}

// Writes config/planner.yaml with one line removed or replaced.
std::string variant(const std::string& key, const std::string& replacement) {
  std::ifstream in(std::string(COOPDRIVE_CONFIG_DIR) + "/planner.yaml");
  std::stringstream out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("  " + key + ":") == 0) {
      if (!replacement.empty()) out << "  " << key << ": " << replacement << "\n";
    } else {
      out << line << "\n";
    }
  }
  const std::string path = ::testing::TempDir() + "planner_" + key + ".yaml";
  std::ofstream(path) << out.str();
  return path;
}
}  // namespace

TEST(Params, ShippedConfigValidates) { EXPECT_NO_THROW(coopdrive::test::plannerConfig()); }

TEST(Params, MissingKeyIsNamedWithItsFile) {
  const std::string path = variant("w_velocity", "");
  const std::string msg = expectThrowMessage([&] { loadPlannerConfig(path, coopdrive::test::vehicleGeometry()); });
  EXPECT_NE(msg.find("ocp.w_velocity"), std::string::npos) << msg;
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST(Params, TheStopReachMarginIsRequired) {
  const std::string path = variant("stop_reach_margin", "");
  const std::string msg = expectThrowMessage([&] { loadPlannerConfig(path, coopdrive::test::vehicleGeometry()); });
  EXPECT_NE(msg.find("moving_horizon.stop_reach_margin"), std::string::npos) << msg;
}

TEST(Params, BadValueIsNamed) {
  const std::string path = variant("step", "-0.1");
  const std::string msg = expectThrowMessage([&] { loadPlannerConfig(path, coopdrive::test::vehicleGeometry()); });
  EXPECT_NE(msg.find("step"), std::string::npos) << msg;
  const std::string hess = variant("hessian", "newton");
  EXPECT_NE(expectThrowMessage([&] { loadPlannerConfig(hess, coopdrive::test::vehicleGeometry()); }).find("hessian"), std::string::npos);
}

TEST(Params, ValidateRejectsEachBadFieldByName) {
  const PlannerConfig good = coopdrive::test::plannerConfig();
  struct Case { const char* field; std::function<void(PlannerConfig&)> spoil; };
  const std::vector<Case> cases = {
      {"horizon_steps", [](PlannerConfig& c) { c.ocp.horizon_steps = 1; }},
      {"step", [](PlannerConfig& c) { c.ocp.step = 0.0; }},
      {"w_offset", [](PlannerConfig& c) { c.ocp.w_offset = -1.0; }},
      {"max_steering", [](PlannerConfig& c) { c.ocp.max_steering = 2.0; }},
      {"max_jerk", [](PlannerConfig& c) { c.ocp.max_jerk = 0.0; }},
      {"max_steering_rate", [](PlannerConfig& c) { c.ocp.max_steering_rate = INFINITY; }},
      {"min_drive_force", [](PlannerConfig& c) { c.ocp.min_drive_force = 10.0; }},
      {"max_speed", [](PlannerConfig& c) { c.ocp.max_speed = NAN; }},
      {"tolerance", [](PlannerConfig& c) { c.solver.tolerance = 0.0; }},
      {"cpu_budget", [](PlannerConfig& c) { c.solver.cpu_budget = -1.0; }},
      {"linear_solver", [](PlannerConfig& c) { c.solver.linear_solver.clear(); }},
      {"braking_deceleration", [](PlannerConfig& c) { c.moving_horizon.braking_deceleration = 0.0; }},
      {"stop_reach_margin", [](PlannerConfig& c) { c.moving_horizon.stop_reach_margin = 0.0; }},
      {"mass", [](PlannerConfig& c) { c.vehicle.mass = 0.0; }},
  };
  for (const Case& cs : cases) {
    PlannerConfig c = good;
    cs.spoil(c);
    const std::string msg = expectThrowMessage([&] { c.validate(); });
    EXPECT_NE(msg.find(cs.field), std::string::npos) << cs.field << ": " << msg;
  }
}

TEST(Params, TheBackendAndTheSqpKeysAreRequiredAndChecked) {
  const auto geo = coopdrive::test::vehicleGeometry();
  const std::string bad = variant("backend", "qpoases");
  const std::string msg = expectThrowMessage([&] { loadPlannerConfig(bad, geo); });
  EXPECT_NE(msg.find("solver.backend"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sqp_hpipm"), std::string::npos) << msg;
  const std::string missing = variant("backend", "");
  EXPECT_NE(expectThrowMessage([&] { loadPlannerConfig(missing, geo); }).find("solver.backend"), std::string::npos);
  // The SQP's keys sit one level deeper (4 spaces).
  const std::string no_reg = variant("  regularisation", "");
  const std::string m2 = expectThrowMessage([&] { loadPlannerConfig(no_reg, geo); });
  EXPECT_NE(m2.find("solver.sqp.regularisation"), std::string::npos) << m2;
  const std::string bad_armijo = variant("  armijo", "0.9");
  EXPECT_NE(expectThrowMessage([&] { loadPlannerConfig(bad_armijo, geo); }).find("armijo"), std::string::npos);
  const std::string ipopt = variant("backend", "ipopt");
  EXPECT_EQ(loadPlannerConfig(ipopt, geo).solver.backend, SolverBackend::kIpopt);
}

// A key the loader does not read is a mistake (a typo keeps the default of
// nothing: the value is simply not used): refused with the closest known key.
TEST(Params, AnUnknownKeyIsRefusedWithTheClosestKnownOne) {
  auto withExtra = [](const std::string& after, const std::string& extra, const std::string& name) {
    std::ifstream in(std::string(COOPDRIVE_CONFIG_DIR) + "/planner.yaml");
    std::stringstream out;
    std::string line;
    while (std::getline(in, line)) {
      out << line << "\n";
      if (line.find(after) == 0) out << extra << "\n";
    }
    const std::string path = ::testing::TempDir() + "planner_extra_" + name + ".yaml";
    std::ofstream(path) << out.str();
    return path;
  };
  const auto geometry = coopdrive::test::vehicleGeometry();
  std::string path = withExtra("ocp:", "  max_jerkk: 2.0", "ocp");
  std::string msg = expectThrowMessage([&] { loadPlannerConfig(path, geometry); });
  EXPECT_NE(msg.find(path + ":ocp: unknown key 'max_jerkk' (did you mean 'max_jerk'?)"), std::string::npos) << msg;
  path = withExtra("  sqp:", "    tolerence: 1.0e-8", "sqp");
  msg = expectThrowMessage([&] { loadPlannerConfig(path, geometry); });
  EXPECT_NE(msg.find(":solver.sqp: unknown key 'tolerence' (did you mean 'tolerance'?)"), std::string::npos) << msg;
  path = withExtra("moving_horizon:", "  hold_sped: 0.1", "mh");
  msg = expectThrowMessage([&] { loadPlannerConfig(path, geometry); });
  EXPECT_NE(msg.find("unknown key 'hold_sped' (did you mean 'hold_speed'?)"), std::string::npos) << msg;
  path = withExtra("ocp:", "", "none");  // a blank line changes nothing
  EXPECT_NO_THROW(loadPlannerConfig(path, geometry));
  // A section of its own that nothing reads.
  std::ofstream(::testing::TempDir() + "planner_extra_root.yaml")
      << std::ifstream(std::string(COOPDRIVE_CONFIG_DIR) + "/planner.yaml").rdbuf() << "solvr:\n  backend: ipopt\n";
  msg = expectThrowMessage([&] { loadPlannerConfig(::testing::TempDir() + "planner_extra_root.yaml", geometry); });
  EXPECT_NE(msg.find("unknown key 'solvr' (did you mean 'solver'?)"), std::string::npos) << msg;
}
