#pragma once

// STL
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "coopdrive/common/reference_path.hpp"
#include "coopdrive/model/vehicle_geometry.hpp"
#include "coopdrive/model/vehicle_params.hpp"
#include "coopdrive/planning/ocp.hpp"
#include "coopdrive/planning/ocp_nlp.hpp"
#include "coopdrive/planning/sqp_hpipm.hpp"

// Ipopt
#include <coin/IpIpoptApplication.hpp>

namespace coopdrive {
namespace planning {

/// Which solver solves the OCP (config/planner.yaml, `solver.backend`).
enum class SolverBackend {
  kSqpHpipm,  ///< "sqp_hpipm": SQP, each QP by HPIPM's Riccati interior point (sqp_hpipm.hpp)
  kIpopt,     ///< "ipopt": the reference (OcpNlp)
};
const char* toString(SolverBackend backend);

/// Solver settings (config/planner.yaml, `solver`): the backend, the SQP's
/// and Ipopt's own.
struct SolverSettings {
  SolverBackend backend = SolverBackend::kSqpHpipm;
  SqpSettings sqp;                  ///< `solver.sqp` (used by sqp_hpipm)
  double tolerance = 0.0;           ///< Ipopt `tol` [-] (> 0)
  int max_iterations = 0;           ///< Ipopt `max_iter` [-] (>= 1)
  bool exact_hessian = true;        ///< true: exact Hessian; false: L-BFGS
  std::string linear_solver;        ///< Ipopt `linear_solver`, e.g. "mumps"
  double cpu_budget = 0.0;          ///< per solve [s] (> 0), wall time: Ipopt stops at the first
                                    ///< iteration past it; a later convergence is refused too
  double warm_bound_push = 0.0;     ///< Ipopt `warm_start_bound_push` [-] (> 0)
  double warm_mult_bound_push = 0.0;///< Ipopt `warm_start_mult_bound_push` [-] (> 0)
  double warm_mu_init = 0.0;        ///< Ipopt `mu_init` on warm starts [-] (> 0)
  int print_level = 0;              ///< Ipopt `print_level` [0..12]
  /// Further Ipopt options by name (e.g. mumps_scaling), applied as integer,
  /// number or string by what the value parses as; the benchmark hands the
  /// same to its peer.
  std::map<std::string, std::string> ipopt_options;
  bool reuse_structure = true;      ///< warm solves reuse Ipopt's objects and MUMPS's symbolic
                                    ///< factorization (ReOptimizeTNLP, warm_start_same_structure)

  /// @throws std::invalid_argument "[SolverSettings::validate] <field> ...".
  void validate() const;
};

/// Moving-horizon settings (config/planner.yaml, `moving_horizon`).
struct MovingHorizonParams {
  double fallback_validity = 0.0;      ///< a previous trajectory may be reused this long [s] (> 0)
  double max_deviation = 0.0;          ///< ... while the car is this close to it [m] (> 0)
  double braking_deceleration = 0.0;   ///< braking fallback deceleration [m/s^2] (> 0), D3.3: 3
  double initial_acceleration = 0.0;   ///< speed change of the initial solution [m/s^2] (> 0)
  double stop_deceleration = 0.0;      ///< v_des profile toward a stop point, sqrt(2 a d) [m/s^2] (> 0)
  double desired_speed_deceleration = 0.0; ///< a lower v_des is ramped to along the horizon [m/s^2] (> 0)
  /// v_des at each horizon node is capped by sqrt(a / |kappa|) of the path at
  /// that node (the curvature the plan will drive, not the tactical's scalar
  /// v_des at the car: behind it the car reached a tight turn too fast) [m/s^2] (> 0)
  double lateral_comfort_accel = 0.0;
  /// The hard bound on v_k allows lateral_comfort_accel (1 + this) [-] (>= 0)
  double lateral_comfort_margin = 0.0;
  /// kappa at a node is the largest within +- this of its s (the car's own
  /// path deviates from the centre line) [m] (>= 0)
  double curvature_window = 0.0;
  double hold_speed = 0.0;     ///< slower than this the car is held ... [m/s] (> 0)
  double hold_distance = 0.0;  ///< ... when the stop point is at most this far ahead [m] (>= 0)
  /// A stop point closer than the car can stop at the OCP's hardest braking
  /// (min_drive_force) is moved to that reach plus this [m] (> 0): the OCP stays
  /// feasible and brakes at its limit (safety braking, counted in kpi.json).
  double stop_reach_margin = 0.0;
  double executed_portion = 0.0;       ///< xi of fig. 3: the part handed to the controller
                                       ///< before the next plan [s] (a multiple of dt, < tau)

  /// @throws std::invalid_argument "[MovingHorizonParams::validate] <field> ...".
  void validate() const;
};

/// The planner's whole configuration, as one file holds it.
struct PlannerConfig {
  model::VehicleParams vehicle;
  OcpParams ocp;
  SolverSettings solver;
  MovingHorizonParams moving_horizon;
  void validate() const;
};

/// Reads config/planner.yaml (sections vehicle, ocp, solver, moving_horizon);
/// l_f, l_r and the body width come from the vehicle's URDF geometry.
/// Validates it. @throws std::invalid_argument naming the file and the key.
PlannerConfig loadPlannerConfig(const std::string& path, const model::VehicleGeometry& geometry);

/// One point of a planned trajectory.
struct TrajectoryPoint {
  double t = 0.0;  ///< time [s]
  State x{};       ///< [x, y, psi, v, s]
  Input u{};       ///< [delta, F_D] applied from t to the next point
};
using Trajectory = std::vector<TrajectoryPoint>;

/// Where a plan came from (docs/architecture.md §3.9).
/// kHold: standing at a stop point, the car is held where it is without an OCP (not a fallback: at v = 0 against s <= stop_s the OCP has
/// no interior, and Ipopt took 20-100 ms there and failed).
enum class PlanSource { kOptimal, kShiftedPrevious, kBraking, kHold };
const char* toString(PlanSource source);

/// Outcome of one solve (either backend).
struct SolveOutcome {
  bool success = false;          ///< converged (optimal or acceptable) within the budget
  std::string status;            ///< the backend's status in words
  int iterations = 0;            ///< Ipopt iterations, or SQP iterations (QPs)
  int qp_iterations = 0;         ///< SQP: HPIPM interior-point iterations, all QPs together (Ipopt: 0)
  double solve_time_ms = 0.0;    ///< wall time of the solve [ms]
  bool overrun = false;          ///< an injected overrun (PlannerFaults): too late to use, a deadline miss
  double objective = 0.0;
  std::vector<double> z;         ///< primal solution (ShootingLayout)
  OcpNlp::Duals duals;
};

/// Solves the OCP with the configured backend: the SQP (one HPIPM workspace)
/// or Ipopt (one application that lives as long as the solver).
class OcpSolver {
 public:
  OcpSolver(const model::VehicleParams& vehicle, const OcpParams& ocp,
            const SolverSettings& settings);
  OcpSolver(const OcpSolver&) = delete;
  OcpSolver& operator=(const OcpSolver&) = delete;

  /// Solves from primal start `start` (ShootingLayout); `duals` non-null = warm start.
  SolveOutcome solve(const common::ArcLengthSpline& line, const OcpInstance& instance,
                     const std::vector<double>& start, const OcpNlp::Duals* duals);

  /// Overrides the CPU budget [s] (used by tests to force an overrun).
  void setCpuBudget(double seconds);

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> makeApplication(bool warm) const;
  SolveOutcome collect(Ipopt::ApplicationReturnStatus rs, double ms, const OcpNlp& nlp,
                       const Ipopt::IpoptApplication& app) const;

  model::VehicleParams vehicle_;
  OcpParams ocp_;
  SolverSettings settings_;
  // Cold starts: a fresh Ipopt run each time (default initialisation of the
  // multipliers). Warm starts: one application and one TNLP re-optimised.
  Ipopt::SmartPtr<Ipopt::IpoptApplication> cold_app_, warm_app_;
  Ipopt::SmartPtr<OcpNlp> warm_nlp_;
  bool warm_ready_ = false;
  std::unique_ptr<SqpHpipmSolver> sqp_;  ///< backend sqp_hpipm
  SolveOutcome solveSqp(const common::ArcLengthSpline& line, const OcpInstance& instance,
                        const std::vector<double>& start, const OcpNlp::Duals* duals);
};

/// Road boundaries per interval for eq. 12 at the arc lengths `s` (N values),
/// reduced by half the car width and the margin.
void fillBoundaries(const common::ReferencePath& path, const model::VehicleParams& vehicle,
                    const OcpParams& ocp, const std::vector<double>& s, OcpInstance& instance);

/// The initial solution planner of D3.3 3.1.1: states on the lane centre line
/// with a speed profile from v_0 toward v_des, and inputs
/// u_init = [delta_init, F_D_init] (eq. 8) from the kinematic model of fig. 6.
/// Returns a primal start in ShootingLayout with x_0 = `state`.
std::vector<double> initialSolution(const model::VehicleParams& vehicle, const OcpParams& ocp,
                                    const common::ReferencePath& path, const State& state,
                                    double desired_speed, double acceleration);
/// The same toward a target speed per interval (N values [m/s]), slowing by at
/// most `deceleration` [m/s^2] (the moving horizon's cold start follows the
/// lateral comfort's v_des profile with it).
std::vector<double> initialSolution(const model::VehicleParams& vehicle, const OcpParams& ocp,
                                    const common::ReferencePath& path, const State& state,
                                    const std::vector<double>& targets, double acceleration, double deceleration);

/// The highest speed [m/s] from which a jerk-limited slow-down reaches v_target
/// [m/s] within d [m]: the inverse in v0 of common::jerkLimitedSlowDownDistance
/// (deceleration built up at j [m/s^3] to at most a [m/s^2], released at j,
/// ending at v_target with zero acceleration). The lateral comfort's v_des
/// along the horizon approaches each node's cap by it.
double jerkAwareApproachSpeed(double d, double v_target, double a, double j);

/// Braking profile along the lane centre line from `state` at `deceleration`
/// [m/s^2] until standstill, N + 1 points from time t0.
Trajectory brakingTrajectory(const model::VehicleParams& vehicle, const OcpParams& ocp,
                             const common::ReferencePath& path, const State& state, double t0,
                             double deceleration);

/// Injected solver faults (issue 11, docs/faults.md; 0 = off): every k-th
/// solve of the planner fails, or overruns its budget; either way the cycle
/// falls back (shifted previous, else braking) as on a real failure.
struct PlannerFaults {
  int fail_every = 0;     ///< the solves k, 2k, ... fail (>= 0)
  int overrun_every = 0;  ///< the solves k, 2k, ... overrun (>= 0; a solve both fails)
};

/// Result of one moving-horizon cycle.
struct PlanResult {
  Trajectory trajectory;
  PlanSource source = PlanSource::kBraking;
  SolveOutcome solve;      ///< the attempt of this cycle (also when it fell back)
  /// Braking for safety: the stop point was closer than the car can stop, the OCP
  /// braked at its limit to the nearest reachable stop (PreparedOcp::stop_unreachable),
  /// or the jerk bound was released (PreparedOcp::jerk_released, or the solve with it failed).
  bool safety_braking = false;
  std::string safety_reason;  ///< why it is safety braking (the log's text; empty when not)
  bool warm_started = false;
  /// xi of fig. 3: the first points of `trajectory`, covering executed_portion
  /// (round(xi / dt) intervals, their inputs to apply in turn).
  Trajectory executed;
};

/// One cycle's OCP, ready for OcpSolver::solve: the instance, the primal
/// start and (on a warm start) the dual start.
struct PreparedOcp {
  OcpInstance instance;
  std::vector<double> start;
  OcpNlp::Duals duals;
  bool warm = false;  ///< start and duals are the shifted previous solution
  /// The stop point asked for was closer than the car can stop: instance.max_s is
  /// the nearest reachable one (MovingHorizonParams::stop_reach_margin).
  bool stop_unreachable = false;
  /// The drive force's step bounds (OcpParams::max_jerk) are released for this
  /// cycle: the stop point lies inside the jerk-limited stopping distance, or the
  /// car brakes too hard to release the brake before it stands (safety braking).
  bool jerk_released = false;
  std::string jerk_release_reason;  ///< why, for the log (empty when not released)
  double ramp_speed = 0.0;  ///< [m/s] v_des ramp value at this cycle (internal)
};

/// The moving horizon of fig. 3: each call plans from the measured state,
/// warm-started from the shifted previous solution (primal and dual), and
/// never returns without a trajectory: the optimum, else the shifted previous
/// trajectory while valid, else a braking profile along the centre line.
class MovingHorizonPlanner {
 public:
  /// @throws std::invalid_argument if the configuration does not validate.
  MovingHorizonPlanner(const PlannerConfig& config, std::shared_ptr<const common::ReferencePath> path);

  /// Plans at time t [s] from the measured state (its s is replaced by the
  /// projection onto the centre line) with desired speed v_des [m/s] (eq. 13).
  /// @throws std::invalid_argument if the state or v_des is not finite.
  PlanResult plan(double t, const State& measured, double desired_speed);
  /// The same with a hard stop point: the plan's s never exceeds stop_s [m]
  /// (+inf = none); the braking fallback stops before it when it can (> 3 m/s^2
  /// only when it must). stop_until [s, the clock of t]: the stop point binds the
  /// plan until then only (a red light's latest end, SPaT maxEndTime; +inf =
  /// throughout); the executed part of the plan is always bound by it.
  PlanResult plan(double t, const State& measured, double desired_speed, double stop_s,
                  double stop_until = std::numeric_limits<double>::infinity());

  /// Steps 1-3 of plan(): the OCP of this cycle without solving it (used by
  /// the benchmark to time the solve alone). Same preconditions as plan().
  PreparedOcp prepare(double t, const State& measured, double desired_speed,
                      double stop_s = std::numeric_limits<double>::infinity(),
                      double stop_until = std::numeric_limits<double>::infinity()) const;

  /// Turns on injected solver faults. @throws std::invalid_argument on a negative k.
  void setFaults(const PlannerFaults& faults);

  /// Forgets the previous solution (the next plan is a cold start).
  void reset();
  /// Follows another reference path from the next plan on (a lane change of
  /// D3.3 3.1.3.1 switches to a common::lateralTransition onto the target
  /// lane, with its widened boundaries). The previous solution
  /// stays the warm start, its arc lengths re-projected onto the new path, and
  /// the previous trajectory stays the fallback. @throws on a null path.
  void setReferencePath(std::shared_ptr<const common::ReferencePath> path);

  OcpSolver& solver() { return solver_; }
  const PlannerConfig& config() const { return config_; }
  const common::ReferencePath& path() const { return *path_; }

  /// The states and inputs of a ShootingLayout vector as a trajectory from t0.
  Trajectory toTrajectory(const std::vector<double>& z, double t0) const;

 private:
  bool shiftedStart(double t, const State& x0, std::vector<double>& z, OcpNlp::Duals& duals) const;
  PlanResult planCycle(double t, const State& measured, double desired_speed, double stop_s, double stop_until);
  double rampSpeed(double t, double v0, double desired_speed) const;
  /// The lateral comfort along the horizon at the start's arc lengths: per
  /// node 1..N the cap sqrt(a / |kappa|) and v_des approaching the caps ahead
  /// (jerkAwareApproachSpeed), both +inf where nothing limits; `any` when some
  /// cap is below desired_speed.
  struct LateralCaps {
    std::vector<double> cap, approach;
    bool any = false;
  };
  LateralCaps lateralCaps(const std::vector<double>& start, double desired_speed) const;

  PlannerConfig config_;
  PlannerFaults faults_;
  long solves_ = 0;  ///< OCP solves so far (the faults' count)
  std::shared_ptr<const common::ReferencePath> path_;
  bool reproject_start_ = false;  ///< the warm start's s are on the previous path
  OcpSolver solver_;
  Input last_input_{};
  double ramp_speed_ = 0.0, ramp_time_ = 0.0;
  bool has_ramp_ = false;
  /// The stop point asked for last cycle and where it was moved to (safety braking):
  /// kept while the same one is asked for, so the stop does not creep ahead by the
  /// margin every cycle. NaN: none moved.
  double moved_stop_request_ = std::numeric_limits<double>::quiet_NaN();
  double moved_stop_ = std::numeric_limits<double>::quiet_NaN();
  bool has_previous_ = false;
  double previous_time_ = 0.0;
  SolveOutcome previous_;
  Trajectory previous_trajectory_;
};

}  // namespace planning
}  // namespace coopdrive
