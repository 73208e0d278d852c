#include "coopdrive/planning/planner.hpp"

#include "coopdrive/common/angles.hpp"
#include "coopdrive/common/jerk_limited.hpp"

// STL
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

// Ipopt
#include <coin/IpSolveStatistics.hpp>

namespace coopdrive {
namespace planning {

namespace {

constexpr int kNx = model::kStateDim;
constexpr int kNu = model::kInputDim;
constexpr int kB = ShootingLayout::kBlock;

bool allFinite(const State& x) {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

// One step h [s] of a jerk-limited stop at speed v [m/s] and acceleration a
// [m/s^2]: the braking builds up at j [m/s^3] to at most a_brake [m/s^2], and is
// released at j once the speed left is what the release loses (a^2 / (2j)), so
// the car stands with zero acceleration. Returns the next acceleration.
double brakeAccelStep(double v, double a, double j, double a_brake, double h) {
  if (a < 0.0 && v <= a * a / (2.0 * j)) return std::min(0.0, a + j * h);
  return std::max(-a_brake, a - j * h);
}

// The shortest stop from speed v0 [m/s] and acceleration a0 [m/s^2] when the
// acceleration changes by at most j [m/s^3] and brakes by at most a_brake
// [m/s^2], ending at standstill with the brake released (zero acceleration, as
// the v >= 0 bound and the step bounds of the drive force require): distance [m]
// travelled, until standstill or for `duration` [s] if that ends first (a stop
// point that binds until then only).
double jerkLimitedStopDistance(double v0, double a0, double j, double a_brake,
                               double duration = std::numeric_limits<double>::infinity()) {
  const double h = 0.002;
  double v = v0, a = a0, s = 0.0;
  const long steps = std::isfinite(duration) ? static_cast<long>(std::ceil(duration / h)) : 1000000L;
  for (long i = 0; i < std::min(steps, 1000000L) && v > 0.0; ++i) {
    a = brakeAccelStep(v, a, j, a_brake, h);
    s += std::max(0.0, v * h + 0.5 * a * h * h);
    v += a * h;
  }
  return s;
}

// The braking that a jerk-limited stop from (v0, a0) needs to end within d [m]
// (at jerk j, between a_min and a_max [m/s^2]): its peak deceleration, by bisection
// on jerkLimitedStopDistance (decreasing in the peak). a_max if even that does not.
// The distance [m] braking at a_brake [m/s^2] from v0 [m/s] at once covers,
// until standstill or for `duration` [s] if that ends first.
double brakingDistance(double v0, double a_brake, double duration) {
  const double T = std::min(duration, v0 / a_brake);
  return std::max(0.0, v0 * T - 0.5 * a_brake * T * T);
}

// The same as the OCP can brake: its input is held over each step dt [s] and v >= 0 holds at
// the nodes, so a car that can stop within one step stops exactly at its end (deceleration
// v / dt: v dt / 2 covered), not where braking at a_brake would stop it (v^2 / (2 a_brake),
// shorter). A stop point between the two made the OCP infeasible near standstill: Bologna
// after a 300 s warm-up, behind a queue, 1.1 cm ahead at 0.29 m/s (HPIPM status 2, Ipopt
// "infeasible_problem_detected"), the plan falling back to the shifted previous one.
double nodeBrakingDistance(double v0, double a_brake, double dt, double duration) {
  double s = 0.0, v = v0, t = 0.0;
  for (int k = 0; v > 0.0 && t < duration - 1e-9 && k < 100000; ++k, t += dt) {
    if (v <= a_brake * dt) {
      s += 0.5 * v * dt;
      v = 0.0;
    } else {
      s += v * dt - 0.5 * a_brake * dt * dt;
      v -= a_brake * dt;
    }
  }
  return s;
}

double neededStopDeceleration(double v0, double a0, double j, double d, double a_min, double a_max) {
  if (jerkLimitedStopDistance(v0, a0, j, a_min) <= d) return a_min;
  if (jerkLimitedStopDistance(v0, a0, j, a_max) > d) return a_max;
  double lo = a_min, hi = a_max;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (lo + hi);
    (jerkLimitedStopDistance(v0, a0, j, mid) <= d ? hi : lo) = mid;
  }
  return hi;
}

// The speed [m/s] a jerk-limited stop passes with d [m] to go: braking builds up
// at j [m/s^3] to a [m/s^2] and holds it (the speed from which that stop needs
// exactly d: d = w^2 / (2a) + w T + a T^2 / 3 with T = a / j, v = w + a T / 2),
// never above sqrt(2 a d). As d grows it runs a^2 / (2 j) below sqrt(2 a d):
// a car that follows it starts braking that much earlier, by the ramp.
double jerkAwareStopSpeed(double d, double a, double j) {
  const double T = a / j;
  const double v = std::sqrt(2.0 * a * d + a * a * T * T / 3.0) - 0.5 * a * T;
  return std::min(std::max(0.0, v), std::sqrt(2.0 * a * std::max(0.0, d)));
}

}  // namespace

double jerkAwareApproachSpeed(double d, double v_target, double a, double j) {
  if (d <= 0.0) return v_target;
  const double T = a / j;
  // Full ramps: the root of v0^2 + a T v0 - (2 a d + v_target^2 - a T v_target) = 0.
  const double v_full = 0.5 * (-a * T + std::sqrt(a * a * T * T + 4.0 * (2.0 * a * d + v_target * v_target - a * T * v_target)));
  if (v_full - v_target >= a * T) return v_full;
  // Short ramps (common::jerkLimitedSlowDownDistance = d): with u = v0 - v_target,
  // g(u) = (u + 2 v_target)^2 u - j d^2 = 0, increasing and convex on u >= 0 and
  // > 0 at u = a T, so Newton from there falls monotonically onto the root (on
  // the planner's hot path: 40 bisection steps took 90 % of prepare()).
  double u = a * T;
  for (int i = 0; i < 50; ++i) {
    const double w = u + 2.0 * v_target;
    const double step = (w * w * u - j * d * d) / (w * (3.0 * u + 2.0 * v_target));
    u = std::max(0.0, u - step);
    if (std::abs(step) <= 1e-14 * (1.0 + u)) break;
  }
  return v_target + u;
}

namespace {

// One RK4 step of eq. 11 without the cost state.
State propagate(const model::VehicleParams& vp, const OcpParams& op, const State& x, const Input& u) {
  auto f = [&](const double* z, double* dz) { model::singleTrackDerivative(vp, z, u.data(), dz); };
  return rk4Step<double, kNx>(f, x, op.step);
}

}  // namespace

const char* toString(PlanSource source) {
  switch (source) {
    case PlanSource::kOptimal: return "optimal";
    case PlanSource::kShiftedPrevious: return "shifted_previous";
    case PlanSource::kBraking: return "braking";
    case PlanSource::kHold: return "hold";
  }
  return "unknown";
}

// ---------------------------------------------------------------- OcpSolver

const char* toString(SolverBackend backend) {
  return backend == SolverBackend::kIpopt ? "ipopt" : "sqp_hpipm";
}

OcpSolver::OcpSolver(const model::VehicleParams& vehicle, const OcpParams& ocp,
                     const SolverSettings& settings)
    : vehicle_(vehicle), ocp_(ocp), settings_(settings) {
  vehicle_.validate();
  ocp_.validate();
  settings_.validate();
  if (settings_.backend == SolverBackend::kSqpHpipm) {
    sqp_ = std::make_unique<SqpHpipmSolver>(vehicle_, ocp_, settings_.sqp);
  } else {
    cold_app_ = makeApplication(false);
    warm_app_ = makeApplication(true);
  }
}

SolveOutcome OcpSolver::solveSqp(const common::ArcLengthSpline& line, const OcpInstance& instance,
                                 const std::vector<double>& start, const OcpNlp::Duals* duals) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(settings_.cpu_budget));
  SqpResult r = sqp_->solve(line, instance, start, duals != nullptr ? &duals->lambda : nullptr, deadline);
  const auto t1 = std::chrono::steady_clock::now();
  SolveOutcome out;
  out.solve_time_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  out.iterations = r.iterations;
  out.qp_iterations = r.qp_iterations;
  out.status = r.converged ? "solve_succeeded" : r.status;
  const bool in_budget = out.solve_time_ms <= 1e3 * settings_.cpu_budget;
  if (r.converged && !in_budget) out.status = "wall_time_budget_exceeded";
  out.objective = r.objective;
  out.success = r.converged && in_budget && std::isfinite(r.objective) &&
                std::all_of(r.z.begin(), r.z.end(), [](double v) { return std::isfinite(v); });
  out.z = std::move(r.z);
  out.duals.lambda = std::move(r.lambda);
  out.duals.z_lower = std::move(r.z_lower);
  out.duals.z_upper = std::move(r.z_upper);
  return out;
}

Ipopt::SmartPtr<Ipopt::IpoptApplication> OcpSolver::makeApplication(bool warm) const {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  o.SetNumericValue("tol", settings_.tolerance);
  o.SetIntegerValue("max_iter", settings_.max_iterations);
  o.SetIntegerValue("print_level", settings_.print_level);
  o.SetStringValue("sb", "yes");
  o.SetStringValue("linear_solver", settings_.linear_solver);
  o.SetStringValue("hessian_approximation", settings_.exact_hessian ? "exact" : "limited-memory");
  // The budget is enforced as wall time through OcpNlp's intermediate
  // callback, not with Ipopt's max_cpu_time: Ipopt 3.11 keeps counting CPU
  // time across ReOptimizeTNLP calls, so every re-optimisation after the
  // first budget's worth of cycles stopped at once.
  o.SetStringValue("nlp_scaling_method", "user-scaling");
  for (const auto& [name, value] : settings_.ipopt_options) {
    char* end = nullptr;
    const long as_int = std::strtol(value.c_str(), &end, 10);
    bool ok;
    if (*end == '\0' && !value.empty()) {
      ok = o.SetIntegerValue(name, static_cast<Ipopt::Index>(as_int));
    } else {
      const double as_num = std::strtod(value.c_str(), &end);
      ok = (*end == '\0' && !value.empty()) ? o.SetNumericValue(name, as_num) : o.SetStringValue(name, value);
    }
    if (!ok)
      throw std::invalid_argument("[OcpSolver::OcpSolver] Ipopt rejected option " + name + " = " + value);
  }
  if (warm) {
    o.SetStringValue("warm_start_init_point", "yes");
    o.SetNumericValue("warm_start_bound_push", settings_.warm_bound_push);
    o.SetNumericValue("warm_start_mult_bound_push", settings_.warm_mult_bound_push);
    o.SetNumericValue("mu_init", settings_.warm_mu_init);
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw std::runtime_error("[OcpSolver::OcpSolver] Ipopt failed to initialise");
  return app;
}

void OcpSolver::setCpuBudget(double seconds) { settings_.cpu_budget = seconds; }

SolveOutcome OcpSolver::solve(const common::ArcLengthSpline& line, const OcpInstance& instance,
                              const std::vector<double>& start, const OcpNlp::Duals* duals) {
  if (sqp_) return solveSqp(line, instance, start, duals);
  const bool warm = duals != nullptr;
  Ipopt::ApplicationReturnStatus rs;
  Ipopt::SmartPtr<OcpNlp> nlp;
  const auto t0 = std::chrono::steady_clock::now();
  const auto deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(settings_.cpu_budget));
  if (warm && settings_.reuse_structure && warm_ready_) {
    nlp = warm_nlp_;
    nlp->setProblem(line, instance, start, duals);
    nlp->setDeadline(deadline);
    rs = warm_app_->ReOptimizeTNLP(Ipopt::GetRawPtr(nlp));
  } else {
    // Ipopt owns TNLPs through its reference-counting SmartPtr.
    nlp = new OcpNlp(vehicle_, ocp_, line, instance, start, duals);
    nlp->setDeadline(deadline);
    rs = (warm ? warm_app_ : cold_app_)->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
    if (warm && settings_.reuse_structure) {
      warm_nlp_ = nlp;
      warm_ready_ = true;
      warm_app_->Options()->SetStringValue("warm_start_same_structure", "yes");
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  // A broken run must not poison the next re-optimisation.
  if (warm && rs <= Ipopt::Not_Enough_Degrees_Of_Freedom) {
    warm_ready_ = false;
    warm_app_->Options()->SetStringValue("warm_start_same_structure", "no");
  }
  return collect(rs, std::chrono::duration<double, std::milli>(t1 - t0).count(), *nlp,
                 warm ? *warm_app_ : *cold_app_);
}

SolveOutcome OcpSolver::collect(Ipopt::ApplicationReturnStatus rs, double ms, const OcpNlp& nlp,
                                const Ipopt::IpoptApplication& app) const {
  SolveOutcome out;
  out.solve_time_ms = ms;
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = const_cast<Ipopt::IpoptApplication&>(app).Statistics();
  if (Ipopt::IsValid(stats)) out.iterations = stats->IterationCount();
  switch (rs) {
    case Ipopt::Solve_Succeeded: out.status = "solve_succeeded"; break;
    case Ipopt::Solved_To_Acceptable_Level: out.status = "solved_to_acceptable_level"; break;
    case Ipopt::Maximum_Iterations_Exceeded: out.status = "maximum_iterations_exceeded"; break;
    case Ipopt::Maximum_CpuTime_Exceeded: out.status = "maximum_cpu_time_exceeded"; break;
    case Ipopt::User_Requested_Stop: out.status = "time_budget_exceeded"; break;
    case Ipopt::Infeasible_Problem_Detected: out.status = "infeasible_problem_detected"; break;
    case Ipopt::Restoration_Failed: out.status = "restoration_failed"; break;
    case Ipopt::Invalid_Number_Detected: out.status = "invalid_number_detected"; break;
    default: out.status = "ipopt_status_" + std::to_string(static_cast<int>(rs)); break;
  }
  const bool converged = rs == Ipopt::Solve_Succeeded || rs == Ipopt::Solved_To_Acceptable_Level;
  const bool in_budget = out.solve_time_ms <= 1e3 * settings_.cpu_budget;
  if (converged && !in_budget) out.status = "wall_time_budget_exceeded";
  out.success = converged && in_budget && nlp.finalized();
  if (nlp.finalized()) {
    out.objective = nlp.objective();
    out.z = nlp.solution();
    out.duals = nlp.solutionDuals();
    out.success = out.success && std::all_of(out.z.begin(), out.z.end(),
                                             [](double v) { return std::isfinite(v); });
  }
  return out;
}

// ---------------------------------------------------------- free functions

void fillBoundaries(const common::ReferencePath& path, const model::VehicleParams& vehicle,
                    const OcpParams& ocp, const std::vector<double>& s, OcpInstance& instance) {
  const double inset = 0.5 * vehicle.width + ocp.boundary_margin;
  instance.rb_upper.resize(s.size());
  instance.rb_lower.resize(s.size());
  for (std::size_t k = 0; k < s.size(); ++k) {
    // A lane narrower than the car leaves a zero-width corridor on the centre line.
    instance.rb_upper[k] = std::max(0.0, path.leftBoundary(s[k]) - inset);
    instance.rb_lower[k] = -std::max(0.0, path.rightBoundary(s[k]) - inset);
  }
}

std::vector<double> initialSolution(const model::VehicleParams& vehicle, const OcpParams& ocp,
                                    const common::ReferencePath& path, const State& state,
                                    double desired_speed, double acceleration) {
  return initialSolution(vehicle, ocp, path, state, std::vector<double>(ocp.horizon_steps, desired_speed), acceleration,
                         acceleration);
}

std::vector<double> initialSolution(const model::VehicleParams& vehicle, const OcpParams& ocp,
                                    const common::ReferencePath& path, const State& state,
                                    const std::vector<double>& targets, double acceleration, double deceleration) {
  const ShootingLayout L{ocp.horizon_steps};
  if (static_cast<int>(targets.size()) != L.steps)
    throw std::invalid_argument("[initialSolution] targets needs N = " + std::to_string(L.steps) + " values, got " +
                                std::to_string(targets.size()));
  std::vector<double> z(L.numVariables(), 0.0);
  const common::ArcLengthSpline& line = path.centreLine();
  double s = state[model::kS], v = state[model::kV];
  for (int k = 0; k <= L.steps; ++k) {
    const double target = std::clamp(targets[static_cast<std::size_t>(std::min(k, L.steps - 1))], 0.0, ocp.max_speed);
    const double dv = std::clamp(target - v, -deceleration * ocp.step, acceleration * ocp.step);
    const double accel = dv / ocp.step;
    // Kinematic model (fig. 6): steady-state steering for the centre line's
    // curvature, drive force for the speed change plus resistance (eq. 8).
    const double delta = std::clamp(model::kinematicSteering(vehicle, line.curvature(s)),
                                    -ocp.max_steering, ocp.max_steering);
    const double force = std::clamp(model::kinematicDriveForce(vehicle, v, accel),
                                    ocp.min_drive_force, ocp.max_drive_force);
    const int xs = L.state(k);
    if (k == 0) {
      for (int i = 0; i < kNx; ++i) z[xs + i] = state[i];
    } else {
      const Eigen::Vector2d p = line.position(s);
      z[xs + model::kX] = p.x();
      z[xs + model::kY] = p.y();
      // Course angle psi - beta follows the centre line's heading (eq. 11).
      z[xs + model::kPsi] = line.heading(s) + model::sideSlip(vehicle, delta);
      z[xs + model::kV] = v;
      z[xs + model::kS] = s;
    }
    if (k < L.steps) {
      z[L.input(k) + model::kDelta] = delta;
      z[L.input(k) + model::kForce] = force;
    }
    s += ocp.step * (v + 0.5 * dv);
    v += dv;
  }
  // Keep psi continuous with the measured heading (no 2 pi jumps).
  for (int k = 1; k <= L.steps; ++k) {
    double& psi = z[L.state(k) + model::kPsi];
    const double prev = z[L.state(k - 1) + model::kPsi];
    psi = common::unwrapNear(psi, prev);
  }
  return z;
}

Trajectory brakingTrajectory(const model::VehicleParams& vehicle, const OcpParams& ocp,
                             const common::ReferencePath& path, const State& state, double t0,
                             double deceleration) {
  const common::ArcLengthSpline& line = path.centreLine();
  Trajectory traj(ocp.horizon_steps + 1);
  double s = state[model::kS], v = std::max(0.0, state[model::kV]);
  double psi_prev = state[model::kPsi];
  for (int k = 0; k <= ocp.horizon_steps; ++k) {
    TrajectoryPoint& p = traj[k];
    p.t = t0 + k * ocp.step;
    const double delta = std::clamp(model::kinematicSteering(vehicle, line.curvature(s)),
                                    -ocp.max_steering, ocp.max_steering);
    if (k == 0) {
      p.x = state;
    } else {
      const Eigen::Vector2d pos = line.position(s);
      const double psi = line.heading(s) + model::sideSlip(vehicle, delta);
      p.x = {pos.x(), pos.y(), common::unwrapNear(psi, psi_prev), v, s};
    }
    psi_prev = p.x[model::kPsi];
    const double dv = std::min(v, deceleration * ocp.step);
    const double force = v > 0.0 ? model::kinematicDriveForce(vehicle, v, -dv / ocp.step) : 0.0;
    p.u = {delta, std::max(force, ocp.min_drive_force)};
    s += ocp.step * (v - 0.5 * dv);
    v -= dv;
  }
  return traj;
}

// --------------------------------------------------- MovingHorizonPlanner

MovingHorizonPlanner::MovingHorizonPlanner(const PlannerConfig& config,
                                           std::shared_ptr<const common::ReferencePath> path)
    : config_(config),
      path_(std::move(path)),
      solver_(config.vehicle, config.ocp, config.solver) {
  config_.validate();
  if (!path_) throw std::invalid_argument("[MovingHorizonPlanner] reference path is null");
}

void MovingHorizonPlanner::reset() {
  has_previous_ = false;
  moved_stop_request_ = moved_stop_ = std::numeric_limits<double>::quiet_NaN();
  has_ramp_ = false;
  previous_trajectory_.clear();
  last_input_ = {0.0, 0.0};
}

void MovingHorizonPlanner::setReferencePath(std::shared_ptr<const common::ReferencePath> path) {
  if (!path) throw std::invalid_argument("[MovingHorizonPlanner::setReferencePath] null path");
  if (path == path_) return;
  path_ = std::move(path);
  reproject_start_ = true;
}

Trajectory MovingHorizonPlanner::toTrajectory(const std::vector<double>& z, double t0) const {
  const ShootingLayout L{config_.ocp.horizon_steps};
  Trajectory traj(L.steps + 1);
  for (int k = 0; k <= L.steps; ++k) {
    traj[k].t = t0 + k * config_.ocp.step;
    for (int i = 0; i < kNx; ++i) traj[k].x[i] = z[L.state(k) + i];
    const int ku = std::min(k, L.steps - 1);  // the last point holds the last input
    for (int i = 0; i < kNu; ++i) traj[k].u[i] = z[L.input(ku) + i];
  }
  return traj;
}

bool MovingHorizonPlanner::shiftedStart(double t, const State& x0, std::vector<double>& z,
                                        OcpNlp::Duals& duals) const {
  const ShootingLayout L{config_.ocp.horizon_steps};
  const int shift = static_cast<int>(std::lround((t - previous_time_) / config_.ocp.step));
  if (shift < 0 || shift >= L.steps) return false;
  const std::vector<double>& zp = previous_.z;
  const OcpNlp::Duals& dp = previous_.duals;
  z.assign(zp.size(), 0.0);
  duals.lambda.assign(dp.lambda.size(), 0.0);
  duals.z_lower.assign(dp.z_lower.size(), 0.0);
  duals.z_upper.assign(dp.z_upper.size(), 0.0);
  const int keep = L.steps - shift;  // intervals carried over
  // Primal and bound duals: blocks [x_k, u_k] move forward by `shift`.
  for (int k = 0; k < keep; ++k)
    for (int i = 0; i < kB; ++i) {
      z[L.state(k) + i] = zp[L.state(k + shift) + i];
      duals.z_lower[L.state(k) + i] = dp.z_lower[L.state(k + shift) + i];
      duals.z_upper[L.state(k) + i] = dp.z_upper[L.state(k + shift) + i];
    }
  for (int i = 0; i < kNx; ++i) {
    z[L.state(keep) + i] = zp[L.state(L.steps) + i];
    duals.z_lower[L.state(keep) + i] = dp.z_lower[L.state(L.steps) + i];
    duals.z_upper[L.state(keep) + i] = dp.z_upper[L.state(L.steps) + i];
  }
  for (int k = 0; k < keep; ++k)
    for (int i = 0; i < kNx; ++i)
      duals.lambda[kNx * k + i] = dp.lambda[kNx * (k + shift) + i];
  // The input-step rows' multipliers (after the 5 N dynamics rows) move with them;
  // the new tail holds its input (step 0: inactive).
  const bool has_rate_rows = static_cast<int>(dp.lambda.size()) == L.numConstraints();
  if (has_rate_rows)
    for (int k = 0; k < keep; ++k)
      for (int i = 0; i < kNu; ++i) duals.lambda[L.rateRow(k, i)] = dp.lambda[L.rateRow(k + shift, i)];
  // The new tail: hold the last input and propagate the model (eq. 11).
  Input ulast{zp[L.input(L.steps - 1)], zp[L.input(L.steps - 1) + 1]};
  for (int k = keep; k < L.steps; ++k) {
    State xk;
    for (int i = 0; i < kNx; ++i) xk[i] = z[L.state(k) + i];
    for (int i = 0; i < kNu; ++i) {
      z[L.input(k) + i] = ulast[i];
      duals.z_lower[L.input(k) + i] = dp.z_lower[L.input(L.steps - 1) + i];
      duals.z_upper[L.input(k) + i] = dp.z_upper[L.input(L.steps - 1) + i];
    }
    State xn = propagate(config_.vehicle, config_.ocp, xk, ulast);
    xn[model::kV] = std::max(0.0, xn[model::kV]);
    for (int i = 0; i < kNx; ++i) {
      z[L.state(k + 1) + i] = xn[i];
      duals.z_lower[L.state(k + 1) + i] = dp.z_lower[L.state(L.steps) + i];
      duals.z_upper[L.state(k + 1) + i] = dp.z_upper[L.state(L.steps) + i];
      duals.lambda[kNx * k + i] = dp.lambda[kNx * (L.steps - 1) + i];
    }
  }
  for (int i = 0; i < kNx; ++i) z[L.state(0) + i] = x0[i];
  return true;
}

PreparedOcp MovingHorizonPlanner::prepare(double t, const State& measured, double desired_speed,
                                          double stop_s, double stop_until) const {
  if (!allFinite(measured) || !std::isfinite(t))
    throw std::invalid_argument("[MovingHorizonPlanner::plan] measured state or time is not finite");
  if (!std::isfinite(desired_speed) || desired_speed < 0.0)
    throw std::invalid_argument("[MovingHorizonPlanner::plan] desired speed must be finite and >= 0, got " +
                                std::to_string(desired_speed));
  const OcpParams& op = config_.ocp;
  const ShootingLayout L{op.horizon_steps};

  // 1. The measured state on the map: s is the arc length of its projection.
  State x0 = measured;
  x0[model::kV] = std::max(0.0, x0[model::kV]);
  x0[model::kS] = path_->centreLine().project({x0[model::kX], x0[model::kY]});

  // 2. Start: shifted previous solution (warm) or the initial solution (cold).
  PreparedOcp p;
  p.warm = has_previous_ && shiftedStart(t, x0, p.start, p.duals);
  if (!p.warm) {
    p.start = initialSolution(config_.vehicle, op, *path_, x0, desired_speed,
                              config_.moving_horizon.initial_acceleration);
    // The lateral comfort below is placed at the start's arc lengths: a start at
    // v_des runs ahead of a plan that slows for a curve (15 m in 5 s into R = 50
    // m at 14 m/s), and the caps land on the wrong nodes. So the start follows
    // the v_des profile of its own caps, a few times to a consistent one.
    for (int it = 0; it < 3; ++it) {
      const LateralCaps c = lateralCaps(p.start, desired_speed);
      if (!c.any) break;
      std::vector<double> targets(c.approach);
      for (double& v : targets) v = std::min(v, desired_speed);
      p.start = initialSolution(config_.vehicle, op, *path_, x0, targets, config_.moving_horizon.initial_acceleration,
                                config_.moving_horizon.desired_speed_deceleration);
    }
    p.duals = OcpNlp::Duals{};
  } else {
    // psi of the start must not be 2 pi away from the warm start's.
    // After a reference path switch the previous solution's arc lengths
    // belong to the old path: re-project its positions onto the new one.
    if (reproject_start_)
      for (int k = 1; k <= L.steps; ++k)
        p.start[L.state(k) + model::kS] =
            path_->centreLine().project({p.start[L.state(k) + model::kX], p.start[L.state(k) + model::kY]});
    const double psi1 = p.start[L.state(1) + model::kPsi];
    p.start[model::kPsi] = common::unwrapNear(x0[model::kPsi], psi1);
    x0[model::kPsi] = p.start[model::kPsi];
  }

  // 3. The instance: boundaries at the start's arc lengths, v_des, last input,
  //    the stop point (the start is kept inside it).
  if (std::isnan(stop_s)) throw std::invalid_argument("[MovingHorizonPlanner::plan] stop_s is NaN");
  if (std::isnan(stop_until)) throw std::invalid_argument("[MovingHorizonPlanner::plan] stop_until is NaN");
  // A stop point that binds until stop_until only (a red light's latest end):
  // the nodes before it, and always the executed part of the plan (the
  // tactical holds the stop point until it sees green; its timing only lets
  // the plan look past it). Binding past the horizon, it is a stop.
  const int n_exec = std::max(1, static_cast<int>(std::lround(config_.moving_horizon.executed_portion / op.step)));
  if (std::isfinite(stop_s) && std::isfinite(stop_until)) {
    const double nodes = std::ceil((stop_until - t) / op.step - 1e-9);
    p.instance.max_s_nodes = std::max(n_exec, static_cast<int>(std::min<double>(nodes, L.steps)));
    if (p.instance.max_s_nodes >= L.steps) p.instance.max_s_nodes = std::numeric_limits<int>::max();
  }
  const bool timed_stop = std::isfinite(stop_s) && p.instance.max_s_nodes < L.steps;
  // How long the stop binds from now [s] (+inf: throughout).
  const double stop_binds_for =
      timed_stop ? p.instance.max_s_nodes * op.step : std::numeric_limits<double>::infinity();
  // A stop point the car can no longer keep (an object in the path appeared inside the
  // stopping distance) would make the OCP infeasible, and the shifted previous plan
  // would then drive on toward it: the stop goes to the nearest point the car can
  // reach at the OCP's hardest braking (min_drive_force; the resistances only shorten it).
  // Once moved, the stop stays where it was put while the same stop point is asked for
  // (moving it on by the margin every cycle let the car creep past it), unless the car
  // could not keep even that (a plant that braked less than planned).
  // Comfort (docs/planner.md "Comfort"): each input step is bounded, the
  // steering angle's by max_steering_rate, the drive force's by max_jerk (as
  // F_D / m). A standing car's brake holds it without decelerating it, so from
  // standstill the force steps from the one that balances the resistances.
  const model::VehicleParams& vp = config_.vehicle;
  Input previous_input = last_input_;
  if (x0[model::kV] <= config_.moving_horizon.hold_speed)
    previous_input[model::kForce] = std::max(previous_input[model::kForce], model::resistance(vp, 0.0));
  const double a0 = (previous_input[model::kForce] - model::resistance(vp, x0[model::kV])) / vp.mass;
  {
    const double d_delta = op.max_steering_rate * op.step, d_force = op.max_jerk * vp.mass * op.step;
    p.instance.rate_lower = {-d_delta, -d_force};
    p.instance.rate_upper = {d_delta, d_force};
    // Safety braking releases the force's step bounds: a stop point inside the
    // jerk-limited stopping distance, or a car braking too hard to release the
    // brake before it stands (the OCP would have no solution with them).
    // Only where it is clear: a plan that stops at its stop point ends on the
    // jerk-limited profile itself, and the measured state scatters around it (a
    // borderline case that is infeasible is caught by the retry in planCycle).
    // "Inside": even a jerk-limited stop at braking_deceleration (the braking
    // fallback's, firmer than the stop profile's) ends beyond it, so the comfort
    // envelope cannot stop there (a stop point that appears late: the
    // destination once the car ahead left the lane, a cut-in).
    const double a_max = config_.moving_horizon.braking_deceleration;
    const double tol = config_.moving_horizon.stop_reach_margin;
    const bool stop_inside =
        std::isfinite(stop_s) &&
        stop_s - x0[model::kS] < jerkLimitedStopDistance(x0[model::kV], a0, op.max_jerk, a_max, stop_binds_for) - tol;
    const bool cannot_release = a0 < 0.0 && x0[model::kV] > config_.moving_horizon.hold_speed &&
                                x0[model::kV] + tol < a0 * a0 / (2.0 * op.max_jerk);
    if (stop_inside || cannot_release) {
      p.instance.rate_lower[model::kForce] = -std::numeric_limits<double>::infinity();
      p.instance.rate_upper[model::kForce] = std::numeric_limits<double>::infinity();
      p.jerk_released = true;
      p.jerk_release_reason = stop_inside ? "the stop point is inside the jerk-limited stopping distance"
                                          : "braking too hard to release the brake before standstill";
    }
  }
  if (std::isfinite(stop_s)) {
    const double a_max = -op.min_drive_force / config_.vehicle.mass;
    const double reach = x0[model::kS] + std::max(brakingDistance(x0[model::kV], a_max, stop_binds_for),
                                                  nodeBrakingDistance(x0[model::kV], a_max, op.step, stop_binds_for));
    const bool moved_before = std::abs(stop_s - moved_stop_request_) <= 1e-6;
    double moved = stop_s;
    if (moved_before)
      moved = std::max(moved_stop_, reach + 1e-3);
    else if (stop_s < reach)
      moved = reach + config_.moving_horizon.stop_reach_margin;
    if (moved > stop_s) {
      stop_s = moved;
      p.stop_unreachable = true;
    }
  }
  p.instance.max_s = stop_s;
  // A lower v_des is approached along the horizon at desired_speed_deceleration
  // (a new AGLOSA zone or a slower car must not mean a braking jump). The ramp
  // starts from the previous cycle's ramp, never from above it, so an OCP that
  // settles above its v_des (the Mayer term) cannot drag the ramp upward.
  const double a_ramp = config_.moving_horizon.desired_speed_deceleration;
  const double ramp = rampSpeed(t, x0[model::kV], desired_speed);
  p.ramp_speed = ramp;
  if (ramp > desired_speed) {
    p.instance.desired_speeds.resize(L.steps);
    for (int k = 0; k < L.steps; ++k)
      p.instance.desired_speeds[k] = std::max(desired_speed, ramp - a_ramp * (k + 1) * op.step);
  }
  for (int k = 1; k <= L.steps; ++k)  // the start inside the stop point where it binds
    if (p.instance.stopBinds(k)) {
      double& s = p.start[L.state(k) + model::kS];
      s = std::min(s, std::max(stop_s, x0[model::kS]));
    }
  // A timed stop has no v_des profile: the plan may pass once it ends, and the
  // tactical's v_des (the advice) times the approach; the bound keeps it behind.
  if (std::isfinite(stop_s) && !timed_stop) {
    // v_des along the horizon follows a stop profile in the stop's distance (a
    // scalar v_des would only fall behind the car, cycle after cycle) that the
    // jerk bound can follow: jerkAwareStopSpeed, braking built up at max_jerk to
    // stop_deceleration. A car already above it (a stop point that appeared late:
    // the destination once the car ahead left the lane) gets instead the
    // jerk-limited stop from its own speed and acceleration that brakes no harder
    // than it must: chasing the profile, the plan braked at 3.8 m/s^2 where 2.9 do.
    const double a = config_.moving_horizon.stop_deceleration, j = op.max_jerk;
    if (p.instance.desired_speeds.empty()) p.instance.desired_speeds.assign(L.steps, desired_speed);
    const double room0 = std::max(0.0, stop_s - x0[model::kS]);
    const double v0 = x0[model::kV];
    // Released (safety braking): the constant deceleration that stops there from now.
    const double a_safety = p.jerk_released && room0 > 0.0 ? std::max(a, v0 * v0 / (2.0 * room0)) : 0.0;
    const double a_peak = a_safety == 0.0 && v0 > jerkAwareStopSpeed(room0, a, j)
                              ? neededStopDeceleration(v0, a0, j, room0, a, -op.min_drive_force / vp.mass)
                              : 0.0;
    std::vector<double> late_s, late_v;  // the late stop's v(s), from the car on
    if (a_peak > 0.0) {
      const double h = 0.01;
      double v = v0, acc = a0, s = 0.0;
      late_s.push_back(0.0);
      late_v.push_back(v);
      for (int i = 0; i < 100000 && v > 0.0 && s < room0; ++i) {
        acc = brakeAccelStep(v, acc, j, a_peak, h);
        s += std::max(0.0, v * h + 0.5 * acc * h * h);
        v = std::max(0.0, v + acc * h);
        late_s.push_back(s);
        late_v.push_back(v);
      }
    }
    for (int k = 0; k < L.steps; ++k) {
      const double sk = p.start[L.state(k + 1) + model::kS];
      const double room = std::max(0.0, stop_s - sk);
      double v_stop = a_safety > 0.0 ? std::sqrt(2.0 * a_safety * room) : jerkAwareStopSpeed(room, a, j);
      if (a_peak > 0.0) {
        const double ds = sk - x0[model::kS];
        const auto it = std::lower_bound(late_s.begin(), late_s.end(), ds);
        v_stop = it == late_s.end() ? 0.0 : late_v[static_cast<std::size_t>(it - late_s.begin())];
      }
      p.instance.desired_speeds[k] = std::min(p.instance.desired_speeds[k], v_stop);
    }
  }
  // Lateral comfort along the horizon (lateralCaps): at each node at most
  // sqrt(a / |kappa|) of the path within curvature_window of it, in v_des and as
  // a hard bound on v_k (a soft v_des alone let the car lag 0.5 m/s behind it
  // into an S-bend: 2.29 m/s^2 in Bologna), and v_des approaching the caps ahead.
  // The bound never asks for more than braking_deceleration from the measured
  // speed, so it stays feasible.
  {
    const LateralCaps c = lateralCaps(p.start, desired_speed);
    if (c.any) {
      if (p.instance.desired_speeds.empty()) p.instance.desired_speeds.assign(L.steps, desired_speed);
      p.instance.max_speeds.resize(L.steps);
      // The bound's floor: the speed at braking_deceleration, reached from the
      // acceleration now at 90 % of the jerk bound (the resistances and the
      // plan's own drive force make up the rest).
      const double b = config_.moving_horizon.braking_deceleration;
      std::vector<double> floor(static_cast<std::size_t>(L.steps));
      {
        const int sub = 10;
        const double h = op.step / sub, jf = 0.9 * op.max_jerk;
        double v = x0[model::kV], a = a0;
        for (int k = 0; k < L.steps; ++k) {
          for (int i = 0; i < sub; ++i) {
            a = a > -b ? std::max(-b, a - jf * h) : std::min(-b, a + jf * h);
            v += a * h;
          }
          floor[static_cast<std::size_t>(k)] = v;
        }
      }
      const double bound_factor = std::sqrt(1.0 + config_.moving_horizon.lateral_comfort_margin);
      for (int k = 0; k < L.steps; ++k) {
        p.instance.desired_speeds[k] = std::min(p.instance.desired_speeds[k], c.approach[k]);
        // The hard bound sits bound_margin above the soft cap: the v_des cap
        // keeps the plan below it and the bound stays inactive unless the car
        // lags (active bounds cost the warm start its advantage).
        p.instance.max_speeds[k] = std::max(c.cap[k] * bound_factor, floor[static_cast<std::size_t>(k)]);
      }
    }
  }
  p.instance.initial_state = x0;
  p.instance.previous_input = previous_input;
  p.instance.desired_speed = desired_speed;
  std::vector<double> s_nodes(L.steps);
  for (int k = 0; k < L.steps; ++k) s_nodes[k] = p.start[L.state(k) + model::kS];
  fillBoundaries(*path_, config_.vehicle, op, s_nodes, p.instance);
  return p;
}

MovingHorizonPlanner::LateralCaps MovingHorizonPlanner::lateralCaps(const std::vector<double>& start,
                                                                     double desired_speed) const {
  const OcpParams& op = config_.ocp;
  const ShootingLayout L{op.horizon_steps};
  const double a = config_.moving_horizon.lateral_comfort_accel;
  const auto& line = path_->centreLine();
  // Sampled every 0.5 m: at w / 4 (1 m) a narrow curvature peak was missed or
  // caught depending on where the node fell (curve_r50's clothoid join: the cap
  // 9.83 m/s at one node, 9.63 at the plan's own s 0.3 m on).
  const double w = config_.moving_horizon.curvature_window, w_step = std::min(0.5, w);
  LateralCaps c;
  c.cap.assign(L.steps, std::numeric_limits<double>::infinity());
  for (int k = 0; k < L.steps; ++k) {
    const double sk = start[L.state(k + 1) + model::kS];
    double kappa = 0.0;
    for (double ds = -w; ds <= w + 1e-9; ds += w_step)
      kappa = std::max(kappa, std::abs(line.curvature(std::clamp(sk + ds, 0.0, line.length()))));
    if (kappa > 1e-6) c.cap[k] = std::sqrt(a / kappa);
    c.any = c.any || c.cap[k] < desired_speed;
  }
  // v_des approaches each lower cap ahead by a jerk-limited slow-down at
  // desired_speed_deceleration (jerkAwareApproachSpeed): with the cap at its
  // own node only, the plan held speed until the corner was near, then braked
  // harder than the jerk bound can release in time (Bologna: 3.6 m/s^2 into
  // the corners of edge 69, and 2 m/s below the cap after the release).
  const double a_approach = config_.moving_horizon.desired_speed_deceleration;
  c.approach = c.cap;
  for (int jn = 0; jn < L.steps; ++jn) {
    if (!(c.cap[jn] < desired_speed)) continue;
    const double sj = start[L.state(jn + 1) + model::kS];
    for (int k = 0; k < jn; ++k) {
      if (c.cap[jn] >= c.approach[k]) continue;  // the approach speed is never below the cap it approaches
      const double d = sj - start[L.state(k + 1) + model::kS];
      c.approach[k] = std::min(c.approach[k], jerkAwareApproachSpeed(d, c.cap[jn], a_approach, op.max_jerk));
    }
  }
  return c;
}

void MovingHorizonPlanner::setFaults(const PlannerFaults& faults) {
  if (faults.fail_every < 0 || faults.overrun_every < 0)
    throw std::invalid_argument("[MovingHorizonPlanner::setFaults] fail_every and overrun_every must be >= 0 (0 = off), got " +
                                std::to_string(faults.fail_every) + ", " + std::to_string(faults.overrun_every));
  faults_ = faults;
}

PlanResult MovingHorizonPlanner::plan(double t, const State& measured, double desired_speed) {
  return plan(t, measured, desired_speed, std::numeric_limits<double>::infinity());
}

PlanResult MovingHorizonPlanner::plan(double t, const State& measured, double desired_speed, double stop_s,
                                      double stop_until) {
  PlanResult r = planCycle(t, measured, desired_speed, stop_s, stop_until);
  const std::size_t n = static_cast<std::size_t>(
      std::lround(config_.moving_horizon.executed_portion / config_.ocp.step)) + 1;
  r.executed.assign(r.trajectory.begin(), r.trajectory.begin() + std::min(n, r.trajectory.size()));
  return r;
}

double MovingHorizonPlanner::rampSpeed(double t, double v0, double desired_speed) const {
  if (!has_ramp_) return std::max(desired_speed, v0);  // the first cycle ramps from the measured speed
  if (desired_speed >= ramp_speed_) return desired_speed;  // no ramp for a higher v_des
  const double dt = std::max(0.0, t - ramp_time_);
  return std::max(desired_speed, std::min(v0, ramp_speed_) - config_.moving_horizon.desired_speed_deceleration * dt);
}

PlanResult MovingHorizonPlanner::planCycle(double t, const State& measured, double desired_speed,
                                           double stop_s, double stop_until) {
  const PreparedOcp p = prepare(t, measured, desired_speed, stop_s, stop_until);
  ramp_speed_ = p.ramp_speed;
  ramp_time_ = t;
  has_ramp_ = true;
  const OcpParams& op = config_.ocp;
  const State& x0 = p.instance.initial_state;
  PlanResult result;
  result.warm_started = p.warm;
  result.safety_braking = p.stop_unreachable || p.jerk_released;
  result.safety_reason = p.stop_unreachable ? "the stop point is closer than the car can stop; braking at the OCP's limit"
                                            : p.jerk_release_reason;
  moved_stop_request_ = p.stop_unreachable ? stop_s : std::numeric_limits<double>::quiet_NaN();
  moved_stop_ = p.stop_unreachable ? p.instance.max_s : std::numeric_limits<double>::quiet_NaN();

  // Standing at the stop point: hold where it is. The next solve (the stop
  // point lifted) starts cold from the initial solution (3.1.1), which
  // accelerates from standstill. (Without a hard stop point the OCP keeps an
  // interior at standstill and is solved as usual.)
  const MovingHorizonParams& mh = config_.moving_horizon;
  const bool at_stop = std::isfinite(stop_s) && stop_s - x0[model::kS] <= mh.hold_distance;
  if (x0[model::kV] <= mh.hold_speed && at_stop) {
    result.source = PlanSource::kHold;
    result.solve.status = "hold";
    result.safety_braking = false;  // standing still is not braking
    result.safety_reason.clear();
    moved_stop_request_ = moved_stop_ = std::numeric_limits<double>::quiet_NaN();
    result.trajectory = brakingTrajectory(config_.vehicle, op, *path_, x0, t, mh.braking_deceleration);
    has_previous_ = false;
    last_input_ = result.trajectory.front().u;
    return result;
  }

  // 4. Solve, then choose: optimum, shifted previous, or braking.
  result.solve = solver_.solve(path_->centreLine(), p.instance, p.start, p.warm ? &p.duals : nullptr);
  if (!result.solve.success && !result.solve.overrun && result.solve.status.find("budget") == std::string::npos &&
      std::isfinite(p.instance.rate_upper[model::kForce])) {
    // The OCP with the force's step bounds had no solution (a case the checks of
    // prepare() did not foresee): once more without them, as safety braking.
    OcpInstance released = p.instance;
    released.rate_lower[model::kForce] = -std::numeric_limits<double>::infinity();
    released.rate_upper[model::kForce] = std::numeric_limits<double>::infinity();
    SolveOutcome retry = solver_.solve(path_->centreLine(), released, p.start, p.warm ? &p.duals : nullptr);
    retry.solve_time_ms += result.solve.solve_time_ms;
    if (retry.success) {
      result.safety_reason = "the jerk-bounded OCP failed (" + result.solve.status + "); solved without the jerk bound";
      result.solve = std::move(retry);
      result.safety_braking = true;
    }
  }
  reproject_start_ = false;
  ++solves_;
  if (faults_.fail_every > 0 && solves_ % faults_.fail_every == 0) {
    result.solve.success = false;
    result.solve.status = "injected failure";
  } else if (faults_.overrun_every > 0 && solves_ % faults_.overrun_every == 0) {
    result.solve.success = false;
    result.solve.overrun = true;
    result.solve.status = "injected overrun";
  }
  if (result.solve.success) {
    result.source = PlanSource::kOptimal;
    result.trajectory = toTrajectory(result.solve.z, t);
    previous_ = result.solve;
    previous_time_ = t;
    previous_trajectory_ = result.trajectory;
    has_previous_ = true;
    last_input_ = result.trajectory.front().u;
    return result;
  }
  const bool fresh = has_previous_ && !previous_trajectory_.empty() &&
                     t - previous_time_ <= config_.moving_horizon.fallback_validity;
  if (fresh) {
    const int shift = static_cast<int>(std::floor((t - previous_time_) / op.step + 1e-9));
    if (shift >= 0 && shift + 1 < static_cast<int>(previous_trajectory_.size())) {
      const State& ref = previous_trajectory_[shift].x;
      const double dev = std::hypot(ref[model::kX] - x0[model::kX], ref[model::kY] - x0[model::kY]);
      if (dev <= config_.moving_horizon.max_deviation) {
        result.source = PlanSource::kShiftedPrevious;
        result.trajectory.assign(previous_trajectory_.begin() + shift, previous_trajectory_.end());
        last_input_ = result.trajectory.front().u;
        return result;
      }
    }
  }
  result.source = PlanSource::kBraking;
  // 3 m/s^2, stronger only when a stop point would otherwise be passed.
  double decel = config_.moving_horizon.braking_deceleration;
  const double room = stop_s - x0[model::kS];
  if (std::isfinite(stop_s) && room > 0.0)
    decel = std::max(decel, x0[model::kV] * x0[model::kV] / (2.0 * room));
  decel = std::min(decel, -op.min_drive_force / config_.vehicle.mass);
  result.trajectory = brakingTrajectory(config_.vehicle, op, *path_, x0, t, decel);
  has_previous_ = false;  // the next solve starts cold from the initial solution
  last_input_ = result.trajectory.front().u;
  return result;
}

}  // namespace planning
}  // namespace coopdrive
