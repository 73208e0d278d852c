#include "coopdrive/planning/ocp_nlp.hpp"

// STL
#include <algorithm>
#include <cmath>

#include "coopdrive/planning/ocp_derivatives.hpp"

namespace coopdrive {
namespace planning {

namespace {

constexpr int kB = ShootingLayout::kBlock;
constexpr double kInf = 1e20;  // Ipopt's default nlp_upper_bound_inf

}  // namespace

OcpNlp::OcpNlp(const model::VehicleParams& vehicle, const OcpParams& ocp,
               const common::ArcLengthSpline& line, const OcpInstance& instance,
               std::vector<double> start, const Duals* duals)
    : vehicle_(vehicle), ocp_(ocp) {
  layout_.steps = ocp.horizon_steps;
  values_.resize(layout_.steps);
  jacobians_.resize(layout_.steps);
  cached_z_.assign(layout_.numVariables(), 0.0);
  setProblem(line, instance, std::move(start), duals);
}

void OcpNlp::setProblem(const common::ArcLengthSpline& line, const OcpInstance& instance,
                        std::vector<double> start, const Duals* duals) {
  if (static_cast<int>(start.size()) != layout_.numVariables())
    throw std::invalid_argument("[OcpNlp::setProblem] start has " + std::to_string(start.size()) +
                                " values, expected " + std::to_string(layout_.numVariables()));
  if (!instance.desired_speeds.empty() && static_cast<int>(instance.desired_speeds.size()) != layout_.steps)
    throw std::invalid_argument("[OcpNlp::setProblem] desired_speeds needs one value per interval");
  if (!instance.max_speeds.empty() && static_cast<int>(instance.max_speeds.size()) != layout_.steps)
    throw std::invalid_argument("[OcpNlp::setProblem] max_speeds needs one value per node 1..N");
  if (static_cast<int>(instance.rb_upper.size()) != layout_.steps ||
      static_cast<int>(instance.rb_lower.size()) != layout_.steps)
    throw std::invalid_argument("[OcpNlp::setProblem] rb_upper / rb_lower need one value per interval");
  line_ = &line;
  instance_ = &instance;
  start_ = std::move(start);
  has_start_duals_ = false;
  if (duals != nullptr && static_cast<int>(duals->lambda.size()) == layout_.numConstraints() &&
      static_cast<int>(duals->z_lower.size()) == layout_.numVariables() &&
      static_cast<int>(duals->z_upper.size()) == layout_.numVariables()) {
    start_duals_ = *duals;
    has_start_duals_ = true;
  }
  cache_valid_ = false;
  finalized_ = false;
  status_ = Ipopt::INTERNAL_ERROR;
}

bool OcpNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                          Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  const int N = layout_.steps;
  n = layout_.numVariables();
  m = layout_.numConstraints();
  nnz_jac_g = N * (model::kStateDim * kB + model::kStateDim) + model::kInputDim * (2 * N - 1);
  nnz_h_lag = N * (kB * (kB + 1) / 2) + 2 * (N - 1);
  index_style = C_STYLE;
  return true;
}

bool OcpNlp::get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u,
                             Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  std::fill(x_l, x_l + n, -kInf);
  std::fill(x_u, x_u + n, kInf);
  for (int k = 0; k <= layout_.steps; ++k) {
    const int xs = layout_.state(k);
    if (k == 0) {  // x_0 = measured state (fixed variables)
      for (int i = 0; i < model::kStateDim; ++i) x_l[xs + i] = x_u[xs + i] = instance_->initial_state[i];
    } else {
      x_l[xs + model::kV] = 0.0;
      x_u[xs + model::kV] = ocp_.max_speed;
      if (!instance_->max_speeds.empty())
        x_u[xs + model::kV] = std::min(ocp_.max_speed, instance_->max_speeds[static_cast<std::size_t>(k - 1)]);
      // A red light's stop point (3.1.3): never beyond it.
      if (instance_->stopBinds(k)) x_u[xs + model::kS] = std::max(instance_->max_s, instance_->initial_state[model::kS]);
    }
    if (k < layout_.steps) {
      const int us = layout_.input(k);
      x_l[us + model::kDelta] = -ocp_.max_steering;
      x_u[us + model::kDelta] = ocp_.max_steering;
      x_l[us + model::kForce] = ocp_.min_drive_force;
      x_u[us + model::kForce] = ocp_.max_drive_force;
    }
  }
  std::fill(g_l, g_l + m, 0.0);
  std::fill(g_u, g_u + m, 0.0);
  for (int k = 0; k < layout_.steps; ++k)
    for (int i = 0; i < model::kInputDim; ++i) {
      const double lo = instance_->rate_lower[i], hi = instance_->rate_upper[i];
      g_l[layout_.rateRow(k, i)] = std::isfinite(lo) ? lo : -kInf;
      g_u[layout_.rateRow(k, i)] = std::isfinite(hi) ? hi : kInf;
    }
  return true;
}

bool OcpNlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                                Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                                bool init_lambda, Ipopt::Number* lambda) {
  if (init_x) std::copy(start_.begin(), start_.end(), x);
  if (init_z || init_lambda) {
    if (!has_start_duals_) {
      if (init_z) {
        std::fill(z_L, z_L + n, 0.0);
        std::fill(z_U, z_U + n, 0.0);
      }
      if (init_lambda) std::fill(lambda, lambda + m, 0.0);
      return true;
    }
    if (init_z) {
      std::copy(start_duals_.z_lower.begin(), start_duals_.z_lower.end(), z_L);
      std::copy(start_duals_.z_upper.begin(), start_duals_.z_upper.end(), z_U);
    }
    if (init_lambda) std::copy(start_duals_.lambda.begin(), start_duals_.lambda.end(), lambda);
  }
  return true;
}

bool OcpNlp::get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling,
                                    Ipopt::Index n, Ipopt::Number* x_scaling, bool& use_g_scaling,
                                    Ipopt::Index m, Ipopt::Number* g_scaling) {
  obj_scaling = 1.0;
  use_x_scaling = true;
  use_g_scaling = true;
  std::fill(x_scaling, x_scaling + n, 1.0);
  for (int k = 0; k < layout_.steps; ++k) x_scaling[layout_.input(k) + model::kForce] = 1.0 / vehicle_.mass;
  std::fill(g_scaling, g_scaling + m, 1.0);
  for (int k = 0; k < layout_.steps; ++k) g_scaling[layout_.rateRow(k, model::kForce)] = 1.0 / vehicle_.mass;
  return true;
}

bool OcpNlp::updateFirstOrder(const Ipopt::Number* z) {
  const int n = layout_.numVariables();
  if (cache_valid_ && std::equal(z, z + n, cached_z_.begin())) return true;
  for (int k = 0; k < layout_.steps; ++k)
    if (!intervalFirstOrder(vehicle_, ocp_, *line_, *instance_, k, z + layout_.state(k), values_[k],
                            jacobians_[k]))
      return false;
  std::copy(z, z + n, cached_z_.begin());
  cache_valid_ = true;
  return true;
}

double OcpNlp::comfortCost(const Ipopt::Number* z) const {
  const double a_delta = ocp_.w_steering_rate / ocp_.step;
  const double a_force = ocp_.w_accel_rate / (vehicle_.mass * vehicle_.mass * ocp_.step);
  double cost = 0.0;
  for (int k = 0; k < layout_.steps; ++k) {
    const int us = layout_.input(k);
    const double pd = k == 0 ? instance_->previous_input[0] : z[layout_.input(k - 1)];
    const double pf = k == 0 ? instance_->previous_input[1] : z[layout_.input(k - 1) + 1];
    const double dd = z[us] - pd, df = z[us + 1] - pf;
    cost += a_delta * dd * dd + a_force * df * df;
  }
  return cost;
}

bool OcpNlp::eval_f(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Number& obj) {
  if (!updateFirstOrder(z)) return false;
  double lagrange = 0.0;
  for (const auto& v : values_) lagrange += v[5];
  const int sN = layout_.state(layout_.steps) + model::kS;
  const double mayer = -ocp_.w_distance * (z[sN] - z[model::kS]);  // eq. 14
  obj = lagrange + comfortCost(z) + mayer;
  return std::isfinite(obj);
}

bool OcpNlp::eval_grad_f(Ipopt::Index n, const Ipopt::Number* z, bool, Ipopt::Number* grad) {
  if (!updateFirstOrder(z)) return false;
  std::fill(grad, grad + n, 0.0);
  for (int k = 0; k < layout_.steps; ++k) {
    const int base = layout_.state(k);
    for (int i = 0; i < kB; ++i) grad[base + i] += jacobians_[k](5, i);
  }
  const double a_delta = ocp_.w_steering_rate / ocp_.step;
  const double a_force = ocp_.w_accel_rate / (vehicle_.mass * vehicle_.mass * ocp_.step);
  for (int k = 0; k < layout_.steps; ++k) {
    const int us = layout_.input(k);
    const double pd = k == 0 ? instance_->previous_input[0] : z[layout_.input(k - 1)];
    const double pf = k == 0 ? instance_->previous_input[1] : z[layout_.input(k - 1) + 1];
    const double gd = 2.0 * a_delta * (z[us] - pd), gf = 2.0 * a_force * (z[us + 1] - pf);
    grad[us] += gd;
    grad[us + 1] += gf;
    if (k > 0) {
      grad[layout_.input(k - 1)] -= gd;
      grad[layout_.input(k - 1) + 1] -= gf;
    }
  }
  grad[layout_.state(layout_.steps) + model::kS] -= ocp_.w_distance;
  grad[model::kS] += ocp_.w_distance;
  return true;
}

bool OcpNlp::eval_g(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Index, Ipopt::Number* g) {
  if (!updateFirstOrder(z)) return false;
  for (int k = 0; k < layout_.steps; ++k) {
    const int next = layout_.state(k + 1);
    for (int i = 0; i < model::kStateDim; ++i)
      g[model::kStateDim * k + i] = z[next + i] - values_[k][i];
  }
  for (int k = 0; k < layout_.steps; ++k)
    for (int i = 0; i < model::kInputDim; ++i) {
      const double prev = k == 0 ? instance_->previous_input[i] : z[layout_.input(k - 1) + i];
      g[layout_.rateRow(k, i)] = z[layout_.input(k) + i] - prev;
    }
  return true;
}

bool OcpNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Index, Ipopt::Index,
                        Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  constexpr int nx = model::kStateDim;
  if (values == nullptr) {
    int e = 0;
    for (int k = 0; k < layout_.steps; ++k) {
      for (int r = 0; r < nx; ++r) {
        for (int c = 0; c < kB; ++c) {
          iRow[e] = nx * k + r;
          jCol[e] = layout_.state(k) + c;
          ++e;
        }
        iRow[e] = nx * k + r;
        jCol[e] = layout_.state(k + 1) + r;
        ++e;
      }
    }
    for (int k = 0; k < layout_.steps; ++k)  // the input steps (linear)
      for (int i = 0; i < model::kInputDim; ++i) {
        iRow[e] = layout_.rateRow(k, i);
        jCol[e] = layout_.input(k) + i;
        ++e;
        if (k > 0) {
          iRow[e] = layout_.rateRow(k, i);
          jCol[e] = layout_.input(k - 1) + i;
          ++e;
        }
      }
    return true;
  }
  if (!updateFirstOrder(z)) return false;
  int e = 0;
  for (int k = 0; k < layout_.steps; ++k) {
    for (int r = 0; r < nx; ++r) {
      for (int c = 0; c < kB; ++c) values[e++] = -jacobians_[k](r, c);
      values[e++] = 1.0;
    }
  }
  for (int k = 0; k < layout_.steps; ++k)
    for (int i = 0; i < model::kInputDim; ++i) {
      values[e++] = 1.0;
      if (k > 0) values[e++] = -1.0;
    }
  return true;
}

bool OcpNlp::eval_h(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Number sigma, Ipopt::Index,
                    const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* iRow,
                    Ipopt::Index* jCol, Ipopt::Number* values) {
  const int N = layout_.steps;
  if (values == nullptr) {
    int e = 0;
    for (int k = 0; k < N; ++k) {
      const int base = layout_.state(k);
      for (int r = 0; r < kB; ++r)
        for (int c = 0; c <= r; ++c) {
          iRow[e] = base + r;
          jCol[e] = base + c;
          ++e;
        }
    }
    for (int k = 1; k < N; ++k)
      for (int i = 0; i < model::kInputDim; ++i) {
        iRow[e] = layout_.input(k) + i;
        jCol[e] = layout_.input(k - 1) + i;
        ++e;
      }
    return true;
  }
  // Lagrangian of interval k: sigma L_k - lambda_k . Phi(x_k, u_k) (g = x_{k+1} - Phi).
  int e = 0;
  for (int k = 0; k < N; ++k) {
    const IntervalHessian H = intervalHessian(vehicle_, ocp_, *line_, *instance_, k, z + layout_.state(k),
                                              sigma, lambda + model::kStateDim * k);
    for (int r = 0; r < kB; ++r)
      for (int c = 0; c <= r; ++c) values[e++] = H(r, c);
  }
  for (int k = 1; k < N; ++k)
    for (int i = 0; i < model::kInputDim; ++i) values[e++] = 0.0;
  // Comfort terms (quadratic): diagonal of u_k and the coupling u_k / u_{k-1}.
  const double a[2] = {ocp_.w_steering_rate / ocp_.step,
                       ocp_.w_accel_rate / (vehicle_.mass * vehicle_.mass * ocp_.step)};
  const int tri = kB * (kB + 1) / 2;
  auto diagIndex = [&](int k, int local) { return k * tri + local * (local + 1) / 2 + local; };
  for (int k = 0; k < N; ++k)
    for (int i = 0; i < model::kInputDim; ++i) {
      const int local = model::kStateDim + i;
      values[diagIndex(k, local)] += sigma * 2.0 * a[i] * (k + 1 < N ? 2.0 : 1.0);
      if (k > 0) values[N * tri + 2 * (k - 1) + i] = -sigma * 2.0 * a[i];
    }
  for (int i = 0; i < e; ++i)
    if (!std::isfinite(values[i])) return false;
  return true;
}

bool OcpNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number,
                                   Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                   Ipopt::Number, Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                                   Ipopt::IpoptCalculatedQuantities*) {
  return std::chrono::steady_clock::now() < deadline_;
}

void OcpNlp::finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                               const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                               const Ipopt::Number*, const Ipopt::Number* lambda,
                               Ipopt::Number obj_value, const Ipopt::IpoptData*,
                               Ipopt::IpoptCalculatedQuantities*) {
  status_ = status;
  solution_.assign(x, x + n);
  objective_ = obj_value;
  solution_duals_.lambda.assign(lambda, lambda + m);
  solution_duals_.z_lower.assign(z_L, z_L + n);
  solution_duals_.z_upper.assign(z_U, z_U + n);
  finalized_ = true;
}

}  // namespace planning
}  // namespace coopdrive
