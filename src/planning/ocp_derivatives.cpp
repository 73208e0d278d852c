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

// The stage cost g(X, Y, S, V) = w_c alpha^2 + w_o boundaryPenalty(alpha) +
// w_v (V - v_des)^2 with its gradient and Hessian in (X, Y, S, V), in closed
// form. alpha = P(X, Y, S) / |c'(S)| with P = (Y - c_y) c_x' - (X - c_x) c_y'
// (lateralDeviation) is linear in X and Y, so only S needs the spline's
// derivatives, up to c''' (the same polynomial as ArcLengthSpline's, to the
// rounding). As jets in 4 variables it was ~1/3 of the Hessian's time.
J4 stageCost(const common::ArcLengthSpline& line, const OcpParams& op, double X, double Y, double S, double V,
             double rb_upper, double rb_lower, double v_des) {
  const std::size_t i = line.segmentIndex(S);
  const double h = S - line.knots()[i];
  const auto& cx = line.coeffsX()[i];
  const auto& cy = line.coeffsY()[i];
  const double px = cx.a + h * (cx.b + h * (cx.c + h * cx.d));
  const double py = cy.a + h * (cy.b + h * (cy.c + h * cy.d));
  const double dx = cx.b + h * (2.0 * cx.c + h * (3.0 * cx.d)), dy = cy.b + h * (2.0 * cy.c + h * (3.0 * cy.d));
  const double dx1 = 2.0 * cx.c + h * (6.0 * cx.d), dy1 = 2.0 * cy.c + h * (6.0 * cy.d);
  const double dx2 = 6.0 * cx.d, dy2 = 6.0 * cy.d;
  const double ex = X - px, ey = Y - py;
  // P and its derivatives (P_XX = P_YY = P_XY = 0; c_x' = dx cancels in P_S).
  const double P = ey * dx - ex * dy;
  const double PX = -dy, PY = dx, PS = ey * dx1 - ex * dy1;
  const double PXS = -dy1, PYS = dx1, PSS = -dy * dx1 + ey * dx2 + dx * dy1 - ex * dy2;
  // m = 1 / |c'| as a function of S.
  const double n2 = dx * dx + dy * dy, n = std::sqrt(n2), m = 1.0 / n, m3 = m / n2;
  const double qq = dx * dx1 + dy * dy1, dq = dx1 * dx1 + dx * dx2 + dy1 * dy1 + dy * dy2;
  const double mS = -qq * m3, mSS = -dq * m3 + 3.0 * qq * qq * m3 / n2;
  // alpha = P m: gradient a[] and Hessian A in (X, Y, S).
  const double alpha = P * m;
  const double a[3] = {PX * m, PY * m, PS * m + P * mS};
  const double AXS = PXS * m + PX * mS, AYS = PYS * m + PY * mS;
  const double ASS = PSS * m + 2.0 * PS * mS + P * mSS;
  // phi(alpha) = w_c alpha^2 + w_o boundaryPenalty(alpha) and its derivatives.
  double phi = op.w_centre_line * alpha * alpha, d1 = 2.0 * op.w_centre_line * alpha, d2 = 2.0 * op.w_centre_line;
  if (alpha > rb_upper) {
    const double e = alpha - rb_upper;
    phi += op.w_offset * e * e * e;
    d1 += 3.0 * op.w_offset * e * e;
    d2 += 6.0 * op.w_offset * e;
  } else if (alpha < rb_lower) {
    const double e = rb_lower - alpha;
    phi += op.w_offset * e * e * e;
    d1 -= 3.0 * op.w_offset * e * e;
    d2 += 6.0 * op.w_offset * e;
  }
  const double dv = V - v_des;
  J4 g(phi + op.w_velocity * dv * dv);
  for (int r = 0; r < 3; ++r) g.g[r] = d1 * a[r];
  g.g[3] = 2.0 * op.w_velocity * dv;
  // Packed lower triangle (row-major): (0,0) (1,0) (1,1) (2,0) (2,1) (2,2) (3,0..3).
  const double A[3][3] = {{0.0, 0.0, AXS}, {0.0, 0.0, AYS}, {AXS, AYS, ASS}};
  int t = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c <= r; ++c, ++t) g.h[t] = d2 * a[r] * a[c] + d1 * A[r][c];
  g.h[t + 3] = 2.0 * op.w_velocity;  // (3,3); (3,0..2) stay 0
  return g;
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
    const J4 g = stageCost(line, op, z[model::kX] + st[0].v, z[model::kY] + st[1].v, z[model::kS] + st[4].v,
                           st[3].v, rb_upper, rb_lower, v_des);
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
