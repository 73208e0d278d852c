#include "coopdrive/planning/ocp_derivatives.hpp"

// STL
#include <cmath>
#include <limits>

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
// The model's right-hand side does not depend on the position (x, y, s):
// q = (psi, v, delta, F_D) carries all of the dynamics' curvature, and the
// position enters only additively in the stage positions that the cost
// reads. So the Hessian of an interval's Lagrangian is built from
// second-order jets in 4 variables (dynamics) and in the 4 cost inputs
// (X, Y, S, V), chained by hand: ~2.5x less work than jets in all 7.
constexpr int kQ[4] = {model::kPsi, model::kV, model::kStateDim + model::kDelta,
                       model::kStateDim + model::kForce};

// The stage cost g(X, Y, S, V) = phi(alpha) + w_v (V - v_des)^2, phi(alpha) =
// w_c alpha^2 + w_o boundaryPenalty(alpha), with its derivatives in closed
// form. alpha = P(X, Y, S) / |c'(S)| with P = (Y - c_y) c_x' - (X - c_x) c_y'
// (lateralDeviation) is linear in X and Y, so only S needs the spline's
// derivatives, up to c''' (ArcLengthSpline::evaluate). As jets in 4 variables
// it was ~1/3 of the Hessian's time.
struct StageCost {
  double a[3];           // d alpha / d(X, Y, S)
  double AXS, AYS, ASS;  // the non-zero second derivatives of alpha (XX = YY = XY = 0)
  double d1, d2;         // phi'(alpha), phi''(alpha)
  double gV, gVV;        // dg / dV, d^2 g / dV^2
  double value;          // g
};

StageCost stageCost(const common::ArcLengthSpline& line, const OcpParams& op, double X, double Y, double S,
                    double V, double rb_upper, double rb_lower, double v_des) {
  const common::CurvePoint<double> c3 = line.evaluate(S);
  const double dx = c3.dx, dy = c3.dy, dx1 = c3.ddx, dy1 = c3.ddy, dx2 = c3.dddx, dy2 = c3.dddy;
  const double ex = X - c3.x, ey = Y - c3.y;
  // P and its derivatives (P_XX = P_YY = P_XY = 0; c_x' = dx cancels in P_S).
  const double P = ey * dx - ex * dy;
  const double PX = -dy, PY = dx, PS = ey * dx1 - ex * dy1;
  const double PXS = -dy1, PYS = dx1, PSS = -dy * dx1 + ey * dx2 + dx * dy1 - ex * dy2;
  // m = 1 / |c'| as a function of S.
  const double n2 = dx * dx + dy * dy, n = std::sqrt(n2), m = 1.0 / n, m3 = m / n2;
  const double qq = dx * dx1 + dy * dy1, dq = dx1 * dx1 + dx * dx2 + dy1 * dy1 + dy * dy2;
  const double mS = -qq * m3, mSS = -dq * m3 + 3.0 * qq * qq * m3 / n2;
  StageCost c;
  const double alpha = P * m;
  c.a[0] = PX * m;
  c.a[1] = PY * m;
  c.a[2] = PS * m + P * mS;
  c.AXS = PXS * m + PX * mS;
  c.AYS = PYS * m + PY * mS;
  c.ASS = PSS * m + 2.0 * PS * mS + P * mSS;
  c.value = op.w_centre_line * alpha * alpha;
  c.d1 = 2.0 * op.w_centre_line * alpha;
  c.d2 = 2.0 * op.w_centre_line;
  if (alpha > rb_upper) {
    const double e = alpha - rb_upper;
    c.value += op.w_offset * e * e * e;
    c.d1 += 3.0 * op.w_offset * e * e;
    c.d2 += 6.0 * op.w_offset * e;
  } else if (alpha < rb_lower) {
    const double e = rb_lower - alpha;
    c.value += op.w_offset * e * e * e;
    c.d1 -= 3.0 * op.w_offset * e * e;
    c.d2 += 6.0 * op.w_offset * e;
  }
  c.gV = 2.0 * op.w_velocity * (V - v_des);
  c.gVV = 2.0 * op.w_velocity;
  c.value += op.w_velocity * (V - v_des) * (V - v_des);
  return c;
}

// Symmetric updates of the lower triangle of a 7x7 block:
// H += c x x' (symRank1), H += c (x y' + y x') (symRank2).
inline void symRank1(Mat7& H, double c, const double* x) {
  for (int col = 0; col < kB; ++col) {
    const double cx = c * x[col];
    for (int row = col; row < kB; ++row) H(row, col) += cx * x[row];
  }
}
inline void symRank2(Mat7& H, double c, const double* x, const double* y) {
  for (int col = 0; col < kB; ++col) {
    const double cx = c * x[col], cy = c * y[col];
    for (int row = col; row < kB; ++row) H(row, col) += cx * y[row] + cy * x[row];
  }
}

// The Hessian (intervalHessian), and with value != nullptr also the values
// and the Jacobian of intervalFirstOrder from the same jets.
IntervalHessian secondOrder(const model::VehicleParams& vp, const OcpParams& op,
                            const common::ArcLengthSpline& line, const OcpInstance& instance, int k,
                            const double* z, double sigma, const double* lambda, std::array<double, 6>* value,
                            IntervalJacobian* jacobian) {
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

  // Built in its lower triangle (symRank*), mirrored at the end.
  Mat7 H = Mat7::Zero();
  // Dynamics: -lambda . Phi; Phi = start + dt/6 (k1 + 2 k2 + 2 k3 + k4), the
  // start part being linear. hq: the packed lower triangle in q.
  std::array<J4, 5> phi;
  std::array<double, J4::kTri> hq{};
  for (int i = 0; i < 5; ++i) {
    phi[i] = (dt / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) + st1[i];
    for (int t = 0; t < J4::kTri; ++t) hq[t] -= lambda[i] * phi[i].h[t];
  }
  // Cost: sigma dt/6 sum_j w_j g(x + dX_j, y + dY_j, s + dS_j, v_j) (eq. 12, 13).
  // With w = (X, Y, S, V) and its Jacobian J in the 7 variables (rows J_X, J_Y,
  // J_S: the start position's unit vector plus the stage's q-gradient; J_V:
  // the q-gradient only), the chain rule gives
  //   J' G J = phi'' ga ga' + phi' (J_S n' + n J_S') + g_VV J_V J_V'
  // with ga = sum_r a_r J_r (alpha's gradient), n = A_XS J_X + A_YS J_Y +
  // A_SS / 2 J_S; the stages' own curvature adds sum_r dg/dw_r hess(w_r) in q.
  const std::array<J4, 5>* stages[4] = {&st1, &st2, &st3, &st4};
  const double w[4] = {1.0, 2.0, 2.0, 1.0};
  const int posIndex[3] = {model::kX, model::kY, model::kS};
  double l_value = 0.0, l_grad[kB] = {};  // L_k and its gradient (value != nullptr)
  for (int j = 0; j < 4; ++j) {
    const std::array<J4, 5>& st = *stages[j];
    const J4* wq[4] = {&st[0], &st[1], &st[4], &st[3]};  // dX, dY, dS, v as functions of q
    const StageCost g = stageCost(line, op, z[model::kX] + st[0].v, z[model::kY] + st[1].v,
                                  z[model::kS] + st[4].v, st[3].v, rb_upper, rb_lower, v_des);
    const double scale = sigma * w[j] * dt / 6.0;
    double J[4][kB] = {};
    for (int r = 0; r < 4; ++r) {
      if (r < 3) J[r][posIndex[r]] = 1.0;
      for (int c = 0; c < 4; ++c) J[r][kQ[c]] = wq[r]->g[c];
    }
    double ga[kB], nv[kB];
    for (int c = 0; c < kB; ++c) {
      ga[c] = g.a[0] * J[0][c] + g.a[1] * J[1][c] + g.a[2] * J[2][c];
      nv[c] = g.AXS * J[0][c] + g.AYS * J[1][c] + 0.5 * g.ASS * J[2][c];
    }
    symRank1(H, scale * g.d2, ga);
    symRank2(H, scale * g.d1, J[2], nv);
    symRank1(H, scale * g.gVV, J[3]);
    const double gw[4] = {g.d1 * g.a[0], g.d1 * g.a[1], g.d1 * g.a[2], g.gV};
    if (value != nullptr) {
      const double wl = w[j] * dt / 6.0;
      l_value += wl * g.value;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < kB; ++c) l_grad[c] += wl * gw[r] * J[r][c];
    }
    for (int r = 0; r < 4; ++r) {
      const double c = scale * gw[r];
      for (int t = 0; t < J4::kTri; ++t) hq[t] += c * wq[r]->h[t];
    }
  }
  if (value != nullptr) {
    // Phi: the start's positions enter with unit derivative, psi and v
    // through st1's jets.
    jacobian->setZero();
    for (int i = 0; i < 5; ++i) {
      (*value)[static_cast<std::size_t>(i)] = phi[i].v;
      for (int c = 0; c < 4; ++c) (*jacobian)(i, kQ[c]) = phi[i].g[c];
    }
    for (int r = 0; r < 3; ++r) {
      (*value)[static_cast<std::size_t>(posIndex[r])] += z[posIndex[r]];
      (*jacobian)(posIndex[r], posIndex[r]) = 1.0;
    }
    (*value)[5] = l_value;
    for (int c = 0; c < kB; ++c) (*jacobian)(5, c) = l_grad[c];
    for (double v : *value)
      if (!std::isfinite(v)) (*value)[5] = std::numeric_limits<double>::quiet_NaN();
  }
  // hq into the q rows and columns (kQ ascending: its lower triangle stays lower).
  int t = 0;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c <= r; ++c, ++t) H(kQ[r], kQ[c]) += hq[t];
  H.triangularView<Eigen::StrictlyUpper>() = H.transpose();
  return H;
}

}  // namespace

IntervalHessian intervalHessian(const model::VehicleParams& vp, const OcpParams& op,
                                const common::ArcLengthSpline& line, const OcpInstance& instance, int k,
                                const double* z, double sigma, const double* lambda) {
  return secondOrder(vp, op, line, instance, k, z, sigma, lambda, nullptr, nullptr);
}

bool intervalSecondOrder(const model::VehicleParams& vp, const OcpParams& op,
                         const common::ArcLengthSpline& line, const OcpInstance& instance, int k,
                         const double* xu, double sigma, const double* lambda, std::array<double, 6>& value,
                         IntervalJacobian& jacobian, IntervalHessian& hessian) {
  hessian = secondOrder(vp, op, line, instance, k, xu, sigma, lambda, &value, &jacobian);
  return std::isfinite(value[5]);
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
