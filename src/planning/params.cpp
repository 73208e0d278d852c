#include <cmath>
#include <stdexcept>
#include <string>

#include "coopdrive/common/vehicle_config.hpp"
#include "coopdrive/common/yaml.hpp"
#include "coopdrive/common/param_check.hpp"
#include "coopdrive/planning/planner.hpp"

namespace coopdrive {
namespace planning {

void OcpParams::validate() const {
  const common::ParamCheck check("OcpParams");
  check(horizon_steps >= 2, "horizon_steps", "must be >= 2", horizon_steps);
  check(step > 0.0 && std::isfinite(step), "step", "must be > 0", step);
  check(w_centre_line >= 0.0 && std::isfinite(w_centre_line), "w_centre_line", "must be >= 0", w_centre_line);
  check(w_offset >= 0.0 && std::isfinite(w_offset), "w_offset", "must be >= 0", w_offset);
  check(w_velocity >= 0.0 && std::isfinite(w_velocity), "w_velocity", "must be >= 0", w_velocity);
  check(w_distance >= 0.0 && std::isfinite(w_distance), "w_distance", "must be >= 0", w_distance);
  check(w_steering_rate >= 0.0 && std::isfinite(w_steering_rate), "w_steering_rate", "must be >= 0", w_steering_rate);
  check(w_accel_rate >= 0.0 && std::isfinite(w_accel_rate), "w_accel_rate", "must be >= 0", w_accel_rate);
  check(max_jerk > 0.0 && std::isfinite(max_jerk), "max_jerk", "must be > 0", max_jerk);
  check(max_steering_rate > 0.0 && std::isfinite(max_steering_rate), "max_steering_rate", "must be > 0",
        max_steering_rate);
  check(max_steering > 0.0 && max_steering < M_PI / 2.0, "max_steering", "must be in (0, pi/2)", max_steering);
  check(min_drive_force < 0.0 && std::isfinite(min_drive_force), "min_drive_force", "must be < 0", min_drive_force);
  check(max_drive_force > 0.0 && std::isfinite(max_drive_force), "max_drive_force", "must be > 0", max_drive_force);
  check(max_speed > 0.0 && std::isfinite(max_speed), "max_speed", "must be > 0", max_speed);
  check(boundary_margin >= 0.0 && std::isfinite(boundary_margin), "boundary_margin", "must be >= 0", boundary_margin);
}

void SolverSettings::validate() const {
  const common::ParamCheck check("SolverSettings");
  check(tolerance > 0.0 && std::isfinite(tolerance), "tolerance", "must be > 0", tolerance);
  check(max_iterations >= 1, "max_iterations", "must be >= 1", max_iterations);
  if (linear_solver.empty()) throw std::invalid_argument("[SolverSettings::validate] linear_solver must not be empty");
  check(cpu_budget > 0.0 && std::isfinite(cpu_budget), "cpu_budget", "must be > 0", cpu_budget);
  check(warm_bound_push > 0.0, "warm_bound_push", "must be > 0", warm_bound_push);
  check(warm_mult_bound_push > 0.0, "warm_mult_bound_push", "must be > 0", warm_mult_bound_push);
  check(warm_mu_init > 0.0, "warm_mu_init", "must be > 0", warm_mu_init);
  check(print_level >= 0 && print_level <= 12, "print_level", "must be in [0, 12]", print_level);
  if (backend == SolverBackend::kSqpHpipm) sqp.validate();
}

void MovingHorizonParams::validate() const {
  const common::ParamCheck check("MovingHorizonParams");
  check(fallback_validity > 0.0, "fallback_validity", "must be > 0", fallback_validity);
  check(max_deviation > 0.0, "max_deviation", "must be > 0", max_deviation);
  check(braking_deceleration > 0.0, "braking_deceleration", "must be > 0", braking_deceleration);
  check(initial_acceleration > 0.0, "initial_acceleration", "must be > 0", initial_acceleration);
  check(stop_deceleration > 0.0, "stop_deceleration", "must be > 0", stop_deceleration);
  check(desired_speed_deceleration > 0.0, "desired_speed_deceleration", "must be > 0", desired_speed_deceleration);
  check(hold_speed > 0.0, "hold_speed", "must be > 0", hold_speed);
  check(lateral_comfort_accel > 0.0, "lateral_comfort_accel", "must be > 0", lateral_comfort_accel);
  check(lateral_comfort_margin >= 0.0, "lateral_comfort_margin", "must be >= 0", lateral_comfort_margin);
  check(curvature_window >= 0.0, "curvature_window", "must be >= 0", curvature_window);
  check(hold_distance >= 0.0, "hold_distance", "must be >= 0", hold_distance);
  check(stop_reach_margin > 0.0 && std::isfinite(stop_reach_margin), "stop_reach_margin", "must be > 0",
        stop_reach_margin);
  check(executed_portion > 0.0 && std::isfinite(executed_portion), "executed_portion", "must be > 0",
        executed_portion);
}

void PlannerConfig::validate() const {
  vehicle.validate();
  ocp.validate();
  solver.validate();
  moving_horizon.validate();
  const double steps = moving_horizon.executed_portion / ocp.step;
  if (std::abs(steps - std::round(steps)) > 1e-6 || std::round(steps) >= ocp.horizon_steps)
    throw std::invalid_argument("[PlannerConfig::validate] moving_horizon.executed_portion must be a multiple of "
                                "ocp.step below the horizon, got " + std::to_string(moving_horizon.executed_portion));
}

PlannerConfig loadPlannerConfig(const std::string& path, const model::VehicleGeometry& geometry) {
  using common::requireNode;
  using common::requireValue;
  const YAML::Node root = common::loadYamlFile(path);
  common::KnownKeys root_keys(root, path);  // each section's and the file's keys: a key not read is refused
  PlannerConfig c;
  const std::string f = path + ":";
  // The model of the car and the limits other layers share: vehicle.yaml beside this file;
  // its geometry and steering limit: the URDF's.
  const common::VehicleConfig vc = common::vehicleConfigBeside(path);
  c.vehicle.lf = geometry.lf;
  c.vehicle.lr = geometry.lr;
  c.vehicle.width = geometry.width;
  c.vehicle.mass = vc.model.mass;
  c.vehicle.drag_area = vc.model.drag_area;
  c.vehicle.air_density = vc.model.air_density;
  c.vehicle.rolling = vc.model.rolling;
  c.vehicle.gravity = vc.model.gravity;
  {
    const std::string ctx = f + "ocp";
    const YAML::Node n = requireNode(root, "ocp", path);
    common::KnownKeys known(n, ctx);
    c.ocp.horizon_steps = requireValue<int>(n, "horizon_steps", ctx);
    c.ocp.step = requireValue<double>(n, "step", ctx);
    c.ocp.w_centre_line = requireValue<double>(n, "w_centre_line", ctx);
    c.ocp.w_offset = requireValue<double>(n, "w_offset", ctx);
    c.ocp.w_velocity = requireValue<double>(n, "w_velocity", ctx);
    c.ocp.w_distance = requireValue<double>(n, "w_distance", ctx);
    c.ocp.w_steering_rate = requireValue<double>(n, "w_steering_rate", ctx);
    c.ocp.w_accel_rate = requireValue<double>(n, "w_accel_rate", ctx);
    c.ocp.max_jerk = vc.limits.jerk;
    c.ocp.max_steering_rate = requireValue<double>(n, "max_steering_rate", ctx);
    c.ocp.max_steering = geometry.max_steering;  // the URDF's steering joints' limit (eq. 6)
    if (c.ocp.max_steering_rate > geometry.max_steering_rate)
      throw std::invalid_argument("[loadPlannerConfig] key '" + ctx + ".max_steering_rate' (" +
                                  std::to_string(c.ocp.max_steering_rate) +
                                  " rad/s) exceeds the steering actuator's rate in the URDF (" +
                                  std::to_string(geometry.max_steering_rate) + " rad/s)");
    c.ocp.min_drive_force = vc.model.min_drive_force;
    c.ocp.max_drive_force = vc.model.max_drive_force;
    c.ocp.max_speed = requireValue<double>(n, "max_speed", ctx);
    c.ocp.boundary_margin = requireValue<double>(n, "boundary_margin", ctx);
    known.check();
  }
  {
    const std::string ctx = f + "solver";
    const YAML::Node n = requireNode(root, "solver", path);
    common::KnownKeys known(n, ctx);
    const std::string backend = requireValue<std::string>(n, "backend", ctx);
    if (backend != "sqp_hpipm" && backend != "ipopt")
      throw std::invalid_argument("[loadPlannerConfig] key '" + ctx +
                                  ".backend' must be 'sqp_hpipm' or 'ipopt', got '" + backend + "'");
    c.solver.backend = backend == "ipopt" ? SolverBackend::kIpopt : SolverBackend::kSqpHpipm;
    {
      const std::string sctx = ctx + ".sqp";
      const YAML::Node q = requireNode(n, "sqp", ctx);
      common::KnownKeys sqp_keys(q, sctx);
      c.solver.sqp.max_iterations = requireValue<int>(q, "max_iterations", sctx);
      c.solver.sqp.tolerance = requireValue<double>(q, "tolerance", sctx);
      c.solver.sqp.regularisation = requireValue<double>(q, "regularisation", sctx);
      c.solver.sqp.armijo = requireValue<double>(q, "armijo", sctx);
      c.solver.sqp.backtracking = requireValue<double>(q, "backtracking", sctx);
      c.solver.sqp.line_search_trials = requireValue<int>(q, "line_search_trials", sctx);
      c.solver.sqp.merit_noise = requireValue<double>(q, "merit_noise", sctx);
      c.solver.sqp.qp_max_iterations = requireValue<int>(q, "qp_max_iterations", sctx);
      c.solver.sqp.qp_tolerance = requireValue<double>(q, "qp_tolerance", sctx);
      c.solver.sqp.qp_condensing = requireValue<int>(q, "qp_condensing", sctx);
      sqp_keys.check();
    }
    c.solver.tolerance = requireValue<double>(n, "tolerance", ctx);
    c.solver.max_iterations = requireValue<int>(n, "max_iterations", ctx);
    const std::string hess = requireValue<std::string>(n, "hessian", ctx);
    if (hess != "exact" && hess != "lbfgs")
      throw std::invalid_argument("[loadPlannerConfig] key '" + ctx +
                                  ".hessian' must be 'exact' or 'lbfgs', got '" + hess + "'");
    c.solver.exact_hessian = hess == "exact";
    c.solver.linear_solver = requireValue<std::string>(n, "linear_solver", ctx);
    c.solver.cpu_budget = requireValue<double>(n, "cpu_budget", ctx);
    c.solver.warm_bound_push = requireValue<double>(n, "warm_bound_push", ctx);
    c.solver.warm_mult_bound_push = requireValue<double>(n, "warm_mult_bound_push", ctx);
    c.solver.warm_mu_init = requireValue<double>(n, "warm_mu_init", ctx);
    c.solver.print_level = requireValue<int>(n, "print_level", ctx);
    c.solver.reuse_structure = requireValue<bool>(n, "reuse_structure", ctx);
    const YAML::Node extra = requireNode(n, "ipopt_options", ctx);
    if (!extra.IsMap())
      throw std::invalid_argument("[loadPlannerConfig] key '" + ctx + ".ipopt_options' must be a mapping");
    for (const auto& kv : extra) c.solver.ipopt_options[kv.first.as<std::string>()] = kv.second.as<std::string>();
    known.check();  // ipopt_options itself holds Ipopt's own option names
  }
  {
    const std::string ctx = f + "moving_horizon";
    const YAML::Node n = requireNode(root, "moving_horizon", path);
    common::KnownKeys known(n, ctx);
    c.moving_horizon.fallback_validity = requireValue<double>(n, "fallback_validity", ctx);
    c.moving_horizon.max_deviation = requireValue<double>(n, "max_deviation", ctx);
    c.moving_horizon.braking_deceleration = vc.limits.braking_decel;
    c.moving_horizon.initial_acceleration = requireValue<double>(n, "initial_acceleration", ctx);
    c.moving_horizon.executed_portion = requireValue<double>(n, "executed_portion", ctx);
    c.moving_horizon.stop_deceleration = vc.limits.stop_decel;
    c.moving_horizon.desired_speed_deceleration = requireValue<double>(n, "desired_speed_deceleration", ctx);
    c.moving_horizon.hold_speed = requireValue<double>(n, "hold_speed", ctx);
    c.moving_horizon.lateral_comfort_accel = vc.limits.lateral_accel;
    c.moving_horizon.lateral_comfort_margin = requireValue<double>(n, "lateral_comfort_margin", ctx);
    c.moving_horizon.curvature_window = requireValue<double>(n, "curvature_window", ctx);
    c.moving_horizon.hold_distance = requireValue<double>(n, "hold_distance", ctx);
    c.moving_horizon.stop_reach_margin = requireValue<double>(n, "stop_reach_margin", ctx);
    known.check();
  }
  root_keys.check();
  return common::validatedFrom(path, c);
}

}  // namespace planning
}  // namespace coopdrive
