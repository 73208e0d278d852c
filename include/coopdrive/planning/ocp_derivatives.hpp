#pragma once

// The OCP's per-interval values and exact derivatives, shared by both
// backends: Ipopt (planning::OcpNlp) and the structure-exploiting SQP
// (planning::SqpHpipmSolver). Nothing here knows a solver.

// STL
#include <array>

// Eigen
#include <Eigen/Core>

#include "coopdrive/common/spline.hpp"
#include "coopdrive/model/vehicle_params.hpp"
#include "coopdrive/planning/ocp.hpp"

namespace coopdrive {
namespace planning {

/// Variables of one interval: [x_k (5), u_k (2)].
constexpr int kIntervalVars = model::kStateDim + model::kInputDim;
using IntervalJacobian = Eigen::Matrix<double, 6, kIntervalVars, Eigen::RowMajor>;
using IntervalHessian = Eigen::Matrix<double, kIntervalVars, kIntervalVars>;

/// [x_{k+1} = Phi(x_k, u_k) (5), L_k] of interval k (shootInterval) and its
/// Jacobian w.r.t. [x_k, u_k], from one first-order AutoDiff pass.
/// `xu` points at [x_k, u_k]. Returns false on a non-finite value.
bool intervalFirstOrder(const model::VehicleParams& vp, const OcpParams& op,
                        const common::ArcLengthSpline& line, const OcpInstance& instance, int k,
                        const double* xu, std::array<double, 6>& value, IntervalJacobian& jacobian);

/// [x_{k+1}, L_k] of interval k without derivatives (line searches).
std::array<double, 6> intervalValue(const model::VehicleParams& vp, const OcpParams& op,
                                    const common::ArcLengthSpline& line, const OcpInstance& instance,
                                    int k, const double* xu);

/// Hessian of sigma L_k - lambda . Phi(x_k, u_k) w.r.t. [x_k, u_k] (7x7, full),
/// lambda the 5 multipliers of x_{k+1} - Phi = 0 (docs/planner.md, Derivatives).
IntervalHessian intervalHessian(const model::VehicleParams& vp, const OcpParams& op,
                                const common::ArcLengthSpline& line, const OcpInstance& instance, int k,
                                const double* xu, double sigma, const double* lambda);

/// intervalFirstOrder and intervalHessian in one pass (the values and the
/// Jacobian from the Hessian's jets; equal to intervalFirstOrder's to the
/// rounding). Returns false on a non-finite value.
bool intervalSecondOrder(const model::VehicleParams& vp, const OcpParams& op,
                         const common::ArcLengthSpline& line, const OcpInstance& instance, int k,
                         const double* xu, double sigma, const double* lambda, std::array<double, 6>& value,
                         IntervalJacobian& jacobian, IntervalHessian& hessian);

/// The comfort weights of the input-rate terms, a_i (u_k,i - u_{k-1},i)^2:
/// [W_ddelta / dt, W_da / (m^2 dt)].
inline std::array<double, 2> comfortWeights(const model::VehicleParams& vp, const OcpParams& op) {
  return {op.w_steering_rate / op.step, op.w_accel_rate / (vp.mass * vp.mass * op.step)};
}

}  // namespace planning
}  // namespace coopdrive
