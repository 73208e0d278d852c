#pragma once

// STL
#include <array>
#include <chrono>
#include <vector>

// Eigen
#include <Eigen/Core>

// Ipopt
#include <coin/IpTNLP.hpp>

#include "coopdrive/common/spline.hpp"
#include "coopdrive/model/vehicle_params.hpp"
#include "coopdrive/planning/ocp.hpp"
#include "coopdrive/planning/ocp_derivatives.hpp"

namespace coopdrive {
namespace planning {

/// Layout of the multiple-shooting decision vector
/// z = [x_0, u_0, x_1, u_1, ..., x_{N-1}, u_{N-1}, x_N]: 7 N + 5 values, so
/// that the KKT matrix is banded and one Ipopt iteration costs O(N).
struct ShootingLayout {
  static constexpr int kBlock = model::kStateDim + model::kInputDim;  // 7
  int steps = 0;                                                      // N
  int numVariables() const { return kBlock * steps + model::kStateDim; }
  /// Rows: the dynamics x_{k+1} - Phi_k (5 N), then the input steps
  /// u_k - u_{k-1} (2 N, rateRow), bounded by OcpInstance::rate_lower/upper.
  int numConstraints() const { return (model::kStateDim + model::kInputDim) * steps; }
  int numDynamics() const { return model::kStateDim * steps; }
  int rateRow(int k, int i) const { return numDynamics() + model::kInputDim * k + i; }
  int state(int k) const { return kBlock * k; }
  int input(int k) const { return kBlock * k + model::kStateDim; }
};

/// Ipopt's view of the OCP of eq. 2-15 with exact sparse first and second
/// derivatives from Eigen AutoDiff through the RK4 step of each interval:
///   min  sum_k L_k(x_k, u_k) + comfort(u) - W_s (s_N - s_0)        (eq. 7, 14, 15)
///   s.t. x_{k+1} - Phi(x_k, u_k) = 0, x_0 = measured state           (eq. 3, 11)
///        |delta| <= delta_max, F_min <= F_D <= F_max, 0 <= v <= v_max (eq. 5, 6)
///        rate_lower <= u_k - u_{k-1} <= rate_upper                       (comfort)
class OcpNlp : public Ipopt::TNLP {
 public:
  /// Warm start for the dual variables (sizes: constraints, variables, variables).
  struct Duals {
    std::vector<double> lambda, z_lower, z_upper;
  };

  /// All references must outlive the object. `start` is the primal start
  /// (size numVariables()); `duals` may be null for a cold start.
  OcpNlp(const model::VehicleParams& vehicle, const OcpParams& ocp,
         const common::ArcLengthSpline& line, const OcpInstance& instance,
         std::vector<double> start, const Duals* duals);

  /// Replaces the problem data (same N) so that one object serves repeated
  /// solves through Ipopt's ReOptimizeTNLP. Same contract as the constructor.
  void setProblem(const common::ArcLengthSpline& line, const OcpInstance& instance,
                  std::vector<double> start, const Duals* duals);

  /// Ipopt is asked to stop (User_Requested_Stop) at the first iteration that
  /// ends after this instant. Set before each solve.
  void setDeadline(std::chrono::steady_clock::time_point deadline) { deadline_ = deadline; }

  const ShootingLayout& layout() const { return layout_; }
  /// Primal solution (valid after finalize_solution).
  const std::vector<double>& solution() const { return solution_; }
  const Duals& solutionDuals() const { return solution_duals_; }
  double objective() const { return objective_; }
  Ipopt::SolverReturn status() const { return status_; }
  bool finalized() const { return finalized_; }

  // Ipopt::TNLP
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  /// Variable scaling: F_D [N] is scaled by 1/mass so that all variables are
  /// O(1..100) (essential for L-BFGS, neutral for the exact Hessian).
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n,
                              Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index m,
                              Ipopt::Number* g_scaling) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda,
              Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  using Jacobian = IntervalJacobian;
  // Evaluates every interval's [x_{k+1}, L_k] and their Jacobians at z (cached).
  bool updateFirstOrder(const Ipopt::Number* z);
  double comfortCost(const Ipopt::Number* z) const;

  const model::VehicleParams& vehicle_;
  const OcpParams& ocp_;
  const common::ArcLengthSpline* line_ = nullptr;
  const OcpInstance* instance_ = nullptr;
  ShootingLayout layout_;
  std::vector<double> start_;
  Duals start_duals_;
  bool has_start_duals_ = false;

  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
  std::vector<double> cached_z_;
  bool cache_valid_ = false;
  std::vector<std::array<double, 6>> values_;  // per interval
  std::vector<Jacobian> jacobians_;            // per interval, d[x_{k+1}, L_k]/d[x_k, u_k]

  std::vector<double> solution_;
  Duals solution_duals_;
  double objective_ = 0.0;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  bool finalized_ = false;
};

}  // namespace planning
}  // namespace coopdrive
