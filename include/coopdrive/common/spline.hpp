#pragma once

// STL
#include <cmath>
#include <cstddef>
#include <vector>

// Eigen
#include <Eigen/Core>

namespace coopdrive {
namespace common {

/// Value of a plain double or of an (possibly nested) Eigen AutoDiffScalar.
inline double valueOf(double x) { return x; }
template <class T>
double valueOf(const T& x) {
  return valueOf(x.value());
}

/// Point of a centre line at arc length s: position [m], first and second
/// derivative of position by s (unit-free, 1/m).
template <class T>
struct CurvePoint {
  T x, y;    ///< position [m]
  T dx, dy;  ///< d(position)/ds [-]
  T ddx, ddy;  ///< d2(position)/ds2 [1/m]
  T dddx, dddy;  ///< d3(position)/ds3 [1/m^2] (constant per segment)
};

/// A planar C2 curve parameterised by arc length: a natural cubic spline in
/// x(s) and y(s) through discrete centre-line points (D3.3 3.1.1), whose
/// parameter is refined from chord length to true arc length.
///
/// Position is C2 in s, heading C1, curvature C0. Outside [0, length()] the
/// end segments are extrapolated (a straight continuation of a natural
/// spline). Evaluation is templated so that the OCP differentiates through it.
class ArcLengthSpline {
 public:
  /// Builds the spline through points (x_p, y_p) [m].
  /// @throws std::invalid_argument if fewer than 3 points, a non-finite point,
  ///         or two consecutive points closer than 1 mm.
  ArcLengthSpline(const std::vector<double>& xs, const std::vector<double>& ys);

  /// Total arc length [m].
  double length() const { return knots_.back(); }
  /// Arc-length knots [m], one per input point.
  const std::vector<double>& knots() const { return knots_; }

  /// Index of the segment holding s (clamped to the end segments).
  std::size_t segmentIndex(double s) const;

  /// Position and derivatives at arc length s [m]; works for double and for
  /// Eigen AutoDiff scalars (the segment is chosen by the value of s).
  template <class T>
  CurvePoint<T> evaluate(const T& s) const {
    const std::size_t i = segmentIndex(valueOf(s));
    const T h = s - knots_[i];
    const Coeffs& cx = cx_[i];
    const Coeffs& cy = cy_[i];
    CurvePoint<T> p;
    p.x = cx.a + h * (cx.b + h * (cx.c + h * cx.d));
    p.y = cy.a + h * (cy.b + h * (cy.c + h * cy.d));
    p.dx = cx.b + h * (2.0 * cx.c + h * (3.0 * cx.d));
    p.dy = cy.b + h * (2.0 * cy.c + h * (3.0 * cy.d));
    p.ddx = 2.0 * cx.c + h * (6.0 * cx.d);
    p.ddy = 2.0 * cy.c + h * (6.0 * cy.d);
    p.dddx = T(6.0 * cx.d);
    p.dddy = T(6.0 * cy.d);
    return p;
  }

  /// Position (x, y) [m] and tangent (dx, dy) = dp/ds [-] at s [m] only; the
  /// OCP's inner loop (no second derivatives, powers of h shared).
  template <class T>
  void evaluateTangent(const T& s, T& x, T& y, T& dx, T& dy) const {
    const std::size_t i = segmentIndex(valueOf(s));
    const T h = s - knots_[i];
    const T h2 = h * h;
    const T h3 = h2 * h;
    const Coeffs& cx = cx_[i];
    const Coeffs& cy = cy_[i];
    x = cx.a + cx.b * h + cx.c * h2 + cx.d * h3;
    y = cy.a + cy.b * h + cy.c * h2 + cy.d * h3;
    dx = cx.b + (2.0 * cx.c) * h + (3.0 * cx.d) * h2;
    dy = cy.b + (2.0 * cy.c) * h + (3.0 * cy.d) * h2;
  }

  /// Position [m] at arc length s [m].
  Eigen::Vector2d position(double s) const;
  /// Heading of the tangent [rad] at s [m].
  double heading(double s) const;
  /// Signed curvature [1/m] at s [m] (positive = turning left).
  double curvature(double s) const;

  /// Closest point of the curve to p: returns its arc length [m] and writes the
  /// signed lateral offset [m] (positive = left of the curve) to `lateral`.
  double project(const Eigen::Vector2d& p, double* lateral = nullptr) const;

  /// Cubic coefficients of one segment: v(h) = a + b h + c h^2 + d h^3.
  struct Coeffs {
    double a, b, c, d;
  };
  /// Per-segment coefficients of x(s) and y(s) (segment i starts at knots()[i]).
  const std::vector<Coeffs>& coeffsX() const { return cx_; }
  const std::vector<Coeffs>& coeffsY() const { return cy_; }

 private:
  void fit(const std::vector<double>& xs, const std::vector<double>& ys);

  std::vector<double> knots_;
  std::vector<Coeffs> cx_, cy_;
};

}  // namespace common
}  // namespace coopdrive
