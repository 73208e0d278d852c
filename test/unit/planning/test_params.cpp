#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "coopdrive/planning/planner.hpp"
#include "../planning_support.hpp"

using namespace coopdrive::planning;

namespace {
// loadPlannerConfig reads the vehicle.yaml beside its planner.yaml: the variants written to
// TempDir get the fixture's.
const bool kVehicleBeside = [] {
  std::ifstream in(std::string(COOPDRIVE_CONFIG_DIR) + "/vehicle.yaml");
  std::ofstream(::testing::TempDir() + "vehicle.yaml") << in.rdbuf();
  return true;
}();

/// A config folder of its own: the fixture's planner.yaml and its vehicle.yaml with `from` -> `to`.
std::string folderWithVehicle(const std::string& name, const std::string& from, const std::string& to) {
  const std::string dir = ::testing::TempDir() + name + "/";
  std::filesystem::create_directories(dir);
  std::ifstream p(std::string(COOPDRIVE_CONFIG_DIR) + "/planner.yaml");
  std::ofstream(dir + "planner.yaml") << p.rdbuf();
  std::ifstream v(std::string(COOPDRIVE_CONFIG_DIR) + "/vehicle.yaml");
  std::string text((std::istreambuf_iterator<char>(v)), std::istreambuf_iterator<char>());
  if (!from.empty()) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  std::ofstream(dir + "vehicle.yaml") << text;
  return dir;
}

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
  std::string path = withExtra("ocp:", "  max_speedd: 2.0", "ocp");
  std::string msg = expectThrowMessage([&] { loadPlannerConfig(path, geometry); });
  EXPECT_NE(msg.find(path + ":ocp: unknown key 'max_speedd' (did you mean 'max_speed'?)"), std::string::npos) << msg;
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
  // The steering limit is the URDF's: planner.yaml has no max_steering of its own any more ...
  path = withExtra("ocp:", "  max_steering: 0.5", "steer");
  msg = expectThrowMessage([&] { loadPlannerConfig(path, geometry); });
  EXPECT_NE(msg.find("unknown key 'max_steering'"), std::string::npos) << msg;
  // ... and its comfort rate may not exceed the actuator's (the URDF's joint velocity).
  auto slow = geometry;
  slow.max_steering_rate = 0.25;
  msg = expectThrowMessage([&] { loadPlannerConfig(std::string(COOPDRIVE_CONFIG_DIR) + "/planner.yaml", slow); });
  EXPECT_NE(msg.find("max_steering_rate' (0.5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("steering actuator's rate in the URDF (0.25"), std::string::npos) << msg;
}

// The model of the car and the limits the tactical decision and the controller share are read
// from the vehicle.yaml beside planner.yaml, and nowhere else: a value changed there is the
// planner's, a typo there names vehicle.yaml, and without the file the planner does not start.
TEST(Params, TheModelAndTheSharedLimitsAreTheVehicleFilesBesideIt) {
  const auto geometry = coopdrive::test::vehicleGeometry();
  const std::string base = folderWithVehicle("vehicle_base", "", "");
  const PlannerConfig c0 = loadPlannerConfig(base + "planner.yaml", geometry);
  auto changed = [&](const std::string& name, const std::string& from, const std::string& to) {
    return loadPlannerConfig(folderWithVehicle(name, from, to) + "planner.yaml", geometry);
  };
  EXPECT_DOUBLE_EQ(changed("v_lat", "lateral_accel: 2.0", "lateral_accel: 1.5").moving_horizon.lateral_comfort_accel,
                   1.5);
  EXPECT_DOUBLE_EQ(changed("v_jerk", "jerk: 2.5", "jerk: 1.75").ocp.max_jerk, 1.75);
  EXPECT_DOUBLE_EQ(changed("v_stop", "stop_decel: 2.0", "stop_decel: 1.25").moving_horizon.stop_deceleration, 1.25);
  EXPECT_DOUBLE_EQ(changed("v_brake", "braking_decel: 3.0", "braking_decel: 3.5").moving_horizon.braking_deceleration,
                   3.5);
  EXPECT_DOUBLE_EQ(changed("v_mass", "mass: 1500.0", "mass: 1625.0").vehicle.mass, 1625.0);
  EXPECT_DOUBLE_EQ(changed("v_fmin", "min_drive_force: -12000.0", "min_drive_force: -9000.0").ocp.min_drive_force,
                   -9000.0);
  EXPECT_NE(c0.moving_horizon.lateral_comfort_accel, 1.5);  // the base is not what the changes read
  // A key nothing reads names the file, the section and the closest key; a missing one its path.
  const std::string missing = folderWithVehicle("v_missing", "  jerk: 2.5", "");
  std::string msg = expectThrowMessage([&] { loadPlannerConfig(missing + "planner.yaml", geometry); });
  EXPECT_NE(msg.find("missing key '" + missing + "vehicle.yaml:limits.jerk'"), std::string::npos) << msg;
  const std::string typo = folderWithVehicle("v_typo", "  jerk: 2.5", "  jerk: 2.5\n  jerkk: 2.5");
  msg = expectThrowMessage([&] { loadPlannerConfig(typo + "planner.yaml", geometry); });
  EXPECT_NE(msg.find(typo + "vehicle.yaml:limits: unknown key 'jerkk' (did you mean 'jerk'?)"), std::string::npos)
      << msg;
  // A value out of range names the file and the field.
  const std::string neg = folderWithVehicle("v_neg", "lateral_accel: 2.0", "lateral_accel: -1.0");
  msg = expectThrowMessage([&] { loadPlannerConfig(neg + "planner.yaml", geometry); });
  EXPECT_NE(msg.find(neg + "vehicle.yaml: [VehicleConfig::validate] limits.lateral_accel must be > 0"),
            std::string::npos)
      << msg;
  // Without a vehicle.yaml beside it: refused, naming the path it looked for.
  const std::string alone = ::testing::TempDir() + "v_alone/";
  std::filesystem::create_directories(alone);
  std::ifstream p(std::string(COOPDRIVE_CONFIG_DIR) + "/planner.yaml");
  std::ofstream(alone + "planner.yaml") << p.rdbuf();
  try {
    loadPlannerConfig(alone + "planner.yaml", geometry);
    ADD_FAILURE() << "a planner.yaml without vehicle.yaml was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(alone + "vehicle.yaml"), std::string::npos) << e.what();
  }
}
