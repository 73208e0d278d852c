#include "coopdrive/common/spline.hpp"

// STL
#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace coopdrive {
namespace common {

namespace {

// Natural cubic spline through (t_i, v_i): returns per-segment coefficients.
// Tridiagonal system for the second derivatives (Thomas algorithm).
std::vector<ArcLengthSpline::Coeffs> naturalSpline(const std::vector<double>& t,
                                                   const std::vector<double>& v) {
  const std::size_t n = t.size();
  std::vector<double> h(n - 1), m(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) h[i] = t[i + 1] - t[i];
  // Interior equations: h_{i-1} m_{i-1} + 2(h_{i-1}+h_i) m_i + h_i m_{i+1} = rhs_i.
  std::vector<double> diag(n, 1.0), upper(n, 0.0), lower(n, 0.0), rhs(n, 0.0);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    lower[i] = h[i - 1];
    diag[i] = 2.0 * (h[i - 1] + h[i]);
    upper[i] = h[i];
    rhs[i] = 6.0 * ((v[i + 1] - v[i]) / h[i] - (v[i] - v[i - 1]) / h[i - 1]);
  }
  for (std::size_t i = 1; i < n; ++i) {
    const double w = lower[i] / diag[i - 1];
    diag[i] -= w * upper[i - 1];
    rhs[i] -= w * rhs[i - 1];
  }
  m[n - 1] = rhs[n - 1] / diag[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) m[i] = (rhs[i] - upper[i] * m[i + 1]) / diag[i];
  std::vector<ArcLengthSpline::Coeffs> c(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    c[i].a = v[i];
    c[i].b = (v[i + 1] - v[i]) / h[i] - h[i] * (2.0 * m[i] + m[i + 1]) / 6.0;
    c[i].c = m[i] / 2.0;
    c[i].d = (m[i + 1] - m[i]) / (6.0 * h[i]);
  }
  return c;
}

}  // namespace

ArcLengthSpline::ArcLengthSpline(const std::vector<double>& xs, const std::vector<double>& ys) {
  if (xs.size() != ys.size() || xs.size() < 3) {
    std::ostringstream os;
    os << "[ArcLengthSpline::ArcLengthSpline] need >= 3 points with x and y of equal size, got "
       << xs.size() << " x and " << ys.size() << " y";
    throw std::invalid_argument(os.str());
  }
  knots_.assign(xs.size(), 0.0);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) {
      throw std::invalid_argument("[ArcLengthSpline::ArcLengthSpline] non-finite point at index " +
                                  std::to_string(i));
    }
    if (i > 0) {
      const double chord = std::hypot(xs[i] - xs[i - 1], ys[i] - ys[i - 1]);
      if (chord < 1e-3) {
        throw std::invalid_argument(
            "[ArcLengthSpline::ArcLengthSpline] points closer than 1 mm at index " +
            std::to_string(i));
      }
      knots_[i] = knots_[i - 1] + chord;
    }
  }
  fit(xs, ys);
  // Refine the parameter from chord length to arc length: measure each
  // segment's length with 5-point Gauss-Legendre and refit. Two passes bring
  // |dp/ds| to 1 within ~1e-6 for centre lines sampled at a few metres.
  static const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
                               0.5384693101056831, 0.9061798459386640};
  static const double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<double> refined(knots_.size(), 0.0);
    for (std::size_t i = 0; i + 1 < knots_.size(); ++i) {
      const double h = knots_[i + 1] - knots_[i];
      double len = 0.0;
      for (int q = 0; q < 5; ++q) {
        const double s = knots_[i] + 0.5 * h * (gx[q] + 1.0);
        const CurvePoint<double> p = evaluate(s);
        len += 0.5 * h * gw[q] * std::hypot(p.dx, p.dy);
      }
      refined[i + 1] = refined[i] + len;
    }
    knots_ = refined;
    fit(xs, ys);
  }
}

void ArcLengthSpline::fit(const std::vector<double>& xs, const std::vector<double>& ys) {
  cx_ = naturalSpline(knots_, xs);
  cy_ = naturalSpline(knots_, ys);
}

std::size_t ArcLengthSpline::segmentIndex(double s) const {
  if (!(s > knots_.front())) return 0;  // also catches NaN
  const auto it = std::upper_bound(knots_.begin(), knots_.end(), s);
  const std::size_t idx = static_cast<std::size_t>(it - knots_.begin());
  return std::min(idx - 1, cx_.size() - 1);
}

Eigen::Vector2d ArcLengthSpline::position(double s) const {
  const CurvePoint<double> p = evaluate(s);
  return {p.x, p.y};
}

double ArcLengthSpline::heading(double s) const {
  const CurvePoint<double> p = evaluate(s);
  return std::atan2(p.dy, p.dx);
}

double ArcLengthSpline::curvature(double s) const {
  const CurvePoint<double> p = evaluate(s);
  const double n = std::hypot(p.dx, p.dy);
  return (p.dx * p.ddy - p.dy * p.ddx) / (n * n * n);
}

double ArcLengthSpline::project(const Eigen::Vector2d& q, double* lateral) const {
  // Coarse: nearest knot; fine: Newton on (p(s)-q).p'(s) = 0 within the
  // neighbouring segments, clamped to the curve's range.
  std::size_t best = 0;
  double bestDist = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < knots_.size(); ++i) {
    const double d = (position(knots_[i]) - q).squaredNorm();
    if (d < bestDist) {
      bestDist = d;
      best = i;
    }
  }
  double s = knots_[best];
  const double lo = knots_.front(), hi = knots_.back();
  for (int it = 0; it < 20; ++it) {
    const CurvePoint<double> p = evaluate(s);
    const double ex = p.x - q.x(), ey = p.y - q.y();
    const double g = ex * p.dx + ey * p.dy;
    const double hess = p.dx * p.dx + p.dy * p.dy + ex * p.ddx + ey * p.ddy;
    const double step = hess > 1e-9 ? g / hess : g;
    s = std::clamp(s - step, lo, hi);
    if (std::abs(step) < 1e-9) break;
  }
  if (lateral != nullptr) {
    const CurvePoint<double> p = evaluate(s);
    const double n = std::hypot(p.dx, p.dy);
    *lateral = ((q.x() - p.x) * -p.dy + (q.y() - p.y) * p.dx) / n;
  }
  return s;
}

}  // namespace common
}  // namespace coopdrive
