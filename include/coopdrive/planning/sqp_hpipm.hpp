#pragma once

// The planner's structure-exploiting backend: sequential quadratic
// programming on the OCP of eq. 2-15 (the very NLP planning::OcpNlp gives
// Ipopt), each QP solved by HPIPM's Riccati-based interior point method on
// BLASFEO. docs/planner.md, "SQP backend", says what it does and why.

// STL
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "coopdrive/common/spline.hpp"
#include "coopdrive/model/vehicle_params.hpp"
#include "coopdrive/planning/ocp.hpp"

namespace coopdrive {
namespace planning {

/// config/planner.yaml, `solver.sqp`.
struct SqpSettings {
  int max_iterations = 0;        ///< SQP iterations (QPs) per solve [-] (>= 1)
  /// Converged when the full step (F_D in F_D / m) and every dynamics defect
  /// are below this [-] (> 0).
  double tolerance = 0.0;
  /// Eigenvalue floor of each interval's 7x7 Hessian block (F_D scaled by
  /// 1 / m) [-] (> 0): the exact Hessian of the Lagrangian projected onto
  /// the positive definite matrices, so every QP is convex.
  double regularisation = 0.0;
  double armijo = 0.0;           ///< sufficient decrease of the l1 merit function [-] (0, 0.5)
  double backtracking = 0.0;     ///< line-search step factor per trial [-] (0, 1)
  int line_search_trials = 0;    ///< trials before a step is refused [-] (>= 1)
  /// A refused full step is taken all the same when it raises the merit by at
  /// most this, relative to 1 + |merit| (rounding and QP tolerance near the
  /// solution) [-] [0, 1e-3)
  double merit_noise = 0.0;
  int qp_max_iterations = 0;     ///< HPIPM interior-point iterations per QP [-] (>= 1)
  double qp_tolerance = 0.0;     ///< HPIPM's stationarity / equality / inequality / complementarity tolerance [-] (> 0)
  /// Partial condensing: stages per block of the QP HPIPM's IPM solves [-]
  /// (>= 0; 0 or 1: none, the QP of N stages itself)
  int qp_condensing = 0;
  /// @throws std::invalid_argument "[SqpSettings::validate] <field> ...".
  void validate() const;
};

/// What one SQP solve returns (ShootingLayout vectors, Ipopt's conventions
/// for the multipliers so that either backend warm-starts from the other).
struct SqpResult {
  bool converged = false;
  std::string status;            ///< "converged", "max_iterations", "time_budget_exceeded", "qp_failed: ...", ...
  int iterations = 0;            ///< SQP iterations (QPs solved)
  int qp_iterations = 0;         ///< HPIPM iterations, all QPs together
  double objective = 0.0;
  std::vector<double> z;         ///< primal solution
  std::vector<double> lambda;    ///< multipliers of x_{k+1} - Phi(x_k, u_k) = 0 (Ipopt's sign)
  std::vector<double> z_lower, z_upper;  ///< bound multipliers (>= 0)
};

class SqpHpipmSolver {
 public:
  /// The references are copied. @throws std::invalid_argument on bad settings.
  SqpHpipmSolver(const model::VehicleParams& vehicle, const OcpParams& ocp, const SqpSettings& settings);
  ~SqpHpipmSolver();
  SqpHpipmSolver(const SqpHpipmSolver&) = delete;
  SqpHpipmSolver& operator=(const SqpHpipmSolver&) = delete;

  /// Solves from the primal start (ShootingLayout; projected into the bounds)
  /// and, when given, the dynamics multipliers `lambda` (a warm start: the
  /// first Hessian includes the dynamics' curvature). Stops after `deadline`
  /// at the end of an iteration (status "time_budget_exceeded").
  SqpResult solve(const common::ArcLengthSpline& line, const OcpInstance& instance,
                  const std::vector<double>& start, const std::vector<double>* lambda,
                  std::chrono::steady_clock::time_point deadline);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace planning
}  // namespace coopdrive
