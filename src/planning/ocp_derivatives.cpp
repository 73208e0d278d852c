#include "coopdrive/planning/ocp_derivatives.hpp"

// STL
#include <cmath>

// Eigen
#include <unsupported/Eigen/AutoDiff>

#include "coopdrive/planning/jet2.hpp"

namespace coopdrive {
namespace planning {

namespace {

constexpr int kB = kIntervalVars;
using Vec7 = Eigen::Matrix<double, kB, 1>;
using AD1 = Eigen::AutoDiffScalar<Vec7>;  // first order
using J4 = Jet2<4>;
using Mat7 = IntervalHessian;
using Mat4 = Eigen::Matrix<double, 4, 4>;
// The model's right-hand side does not depend on the position (x, y, s):
// q = (psi, v, delta, F_D) carries all of the dynamics' curvature, and the
// position enters only additively in the stage positions that the cost
// reads. So the Hessian of an interval's Lagrangian is built from
// second-order jets in 4 variables (dynamics) and in the 4 cost inputs
// (X, Y, S, V), chained by hand: ~2.5x less work than jets in all 7.
constexpr int kQ[4] = {model::kPsi, model::kV, model::kStateDim + model::kDelta,
                       model::kStateDim + model::kForce};

Mat4 unpack(const J4& j) {
  Mat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c <= r; ++c) m(r, c) = m(c, r) = j.hessian(r, c);
  return m;
}

}  // namespace

IntervalHessian intervalHessian(const model::VehicleParams& vp, const OcpParams& op,
                                const common::ArcLengthSpline& line, const OcpInstance& instance, int k,
                                const double* z, double sigma, const double* lambda) {
  const double rb_upper = instance.rb_upper[static_cast<std::size_t>(k)];
  const double rb_lower = instance.rb_lower[static_cast<std::size_t>(k)];
  const double v_des = instance.desiredSpeed(k);
  const double dt = op.step;
  const J4 u[2] = {J4::variable(z[model::kStateDim + model::kDelta], 2),
                   J4::variable(z[model::kStateDim + model::kForce], 3)};
  const model::InputTerms<J4> in = model::inputTerms(vp, u);
  // Stage states relative to the interval's start position: [dX, dY, psi, v, dS].
  std::array<J4, 5> st1{J4(0.0), J4(0.0), J4::variable(z[model::kPsi], 0),
                        J4::variable(z[model::kV], 1), J4(0.0)};
  auto f = [&](const std::array<J4, 5>& x) {
    std::array<J4, 5> d;
    model::singleTrackDerivative(vp, x.data(), in, d.data());
    return d;
  };
  auto add = [](const std::array<J4, 5>& a, double h, const std::array<J4, 5>& k) {
    std::array<J4, 5> r;
    for (int i = 0; i < 5; ++i) r[i] = a[i] + h * k[i];
    return r;
  };
  const std::array<J4, 5> k1 = f(st1);
  const std::array<J4, 5> st2 = add(st1, 0.5 * dt, k1);
  const std::array<J4, 5> k2 = f(st2);
  const std::array<J4, 5> st3 = add(st1, 0.5 * dt, k2);
  const std::array<J4, 5> k3 = f(st3);
  const std::array<J4, 5> st4 = add(st1, dt, k3);
  const std::array<J4, 5> k4 = f(st4);

  Mat7 H = Mat7::Zero();
  // Dynamics: -lambda . Phi; Phi = start + dt/6 (k1 + 2 k2 + 2 k3 + k4), the
  // start part being linear.
  Mat4 Hq = Mat4::Zero();
  for (int i = 0; i < 5; ++i) {
    const J4 phi = (dt / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) + st1[i];
    Hq -= lambda[i] * unpack(phi);
  }
  // Cost: sigma dt/6 sum_j w_j g(x + dX_j, y + dY_j, s + dS_j, v_j) (eq. 12, 13).
  const std::array<J4, 5>* stages[4] = {&st1, &st2, &st3, &st4};
  const double w[4] = {1.0, 2.0, 2.0, 1.0};
  const int posIndex[3] = {model::kX, model::kY, model::kS};
  for (int j = 0; j < 4; ++j) {
    const std::array<J4, 5>& st = *stages[j];
    const J4* wq[4] = {&st[0], &st[1], &st[4], &st[3]};  // dX, dY, dS, v as functions of q
    const J4 X = J4::variable(z[model::kX] + st[0].v, 0), Y = J4::variable(z[model::kY] + st[1].v, 1),
             S = J4::variable(z[model::kS] + st[4].v, 2), V = J4::variable(st[3].v, 3);
    const J4 alpha = lateralDeviation(line, X, Y, S);
    const J4 dv = V - v_des;
    const J4 g = op.w_centre_line * alpha * alpha + op.w_offset * boundaryPenalty(alpha, rb_upper, rb_lower) +
                 op.w_velocity * dv * dv;
    const double scale = sigma * w[j] * dt / 6.0;
    // Jacobian of (X, Y, S, V) w.r.t. the 7 variables.
    Eigen::Matrix<double, 4, kB> Jw = Eigen::Matrix<double, 4, kB>::Zero();
    for (int r = 0; r < 4; ++r) {
      if (r < 3) Jw(r, posIndex[r]) = 1.0;
      for (int c = 0; c < 4; ++c) Jw(r, kQ[c]) = wq[r]->g[c];
    }
    const Mat4 G = unpack(g);
    H.noalias() += scale * (Jw.transpose() * G * Jw);
    for (int r = 0; r < 4; ++r) Hq += (scale * g.g[r]) * unpack(*wq[r]);
  }
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) H(kQ[r], kQ[c]) += Hq(r, c);
  return H;
}


bool intervalFirstOrder(const model::VehicleParams& vp, const OcpParams& op,
                        const common::ArcLengthSpline& line, const OcpInstance& instance, int k,
                        const double* xu, std::array<double, 6>& value, IntervalJacobian& jacobian) {
  std::array<AD1, kB> v;
  for (int i = 0; i < kB; ++i) v[i] = AD1(xu[i], kB, i);
  const std::size_t kk = static_cast<std::size_t>(k);
  const std::array<AD1, 6> out = shootInterval<AD1>(vp, op, line, instance.rb_upper[kk], instance.rb_lower[kk],
                                                    instance.desiredSpeed(k), v.data(),
                                                    v.data() + model::kStateDim);
  for (int r = 0; r < 6; ++r) {
    value[r] = out[r].value();
    if (!std::isfinite(value[r])) return false;
    jacobian.row(r) = out[r].derivatives().transpose();
  }
  return true;
}

std::array<double, 6> intervalValue(const model::VehicleParams& vp, const OcpParams& op,
                                    const common::ArcLengthSpline& line, const OcpInstance& instance,
                                    int k, const double* xu) {
  const std::size_t kk = static_cast<std::size_t>(k);
  return shootInterval<double>(vp, op, line, instance.rb_upper[kk], instance.rb_lower[kk],
                               instance.desiredSpeed(k), xu, xu + model::kStateDim);
}

}  // namespace planning
}  // namespace coopdrive
