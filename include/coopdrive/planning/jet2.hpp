#pragma once

// STL
#include <array>
#include <cmath>

namespace coopdrive {
namespace planning {

/// Second-order forward-mode AD number in D variables: value, gradient and
/// the packed lower triangle of the Hessian (row-major, D (D + 1) / 2).
///
/// Why not nested Eigen::AutoDiffScalar: on the OCP's RK4 interval nested
/// AutoDiff took ~40 us per 7x7 Hessian block, 50x its first-order pass,
/// because every operation materialises vectors of inner AutoDiff
/// expressions; this flat type does the same algebra several times faster.
/// It implements just the operations the planner's models use.
template <int D>
struct Jet2 {
  static constexpr int kTri = D * (D + 1) / 2;
  double v = 0.0;
  std::array<double, D> g{};
  std::array<double, kTri> h{};

  Jet2() = default;
  Jet2(double value) : v(value) {}  // NOLINT: constants mix freely with variables
  /// The independent variable number i with value x.
  static Jet2 variable(double x, int i) {
    Jet2 r(x);
    r.g[i] = 1.0;
    return r;
  }
  double value() const { return v; }
  /// Hessian entry (r, c), r >= c.
  double hessian(int r, int c) const { return h[r * (r + 1) / 2 + c]; }

  Jet2& operator+=(const Jet2& b) {
    v += b.v;
    for (int i = 0; i < D; ++i) g[i] += b.g[i];
    for (int i = 0; i < kTri; ++i) h[i] += b.h[i];
    return *this;
  }
  Jet2& operator-=(const Jet2& b) {
    v -= b.v;
    for (int i = 0; i < D; ++i) g[i] -= b.g[i];
    for (int i = 0; i < kTri; ++i) h[i] -= b.h[i];
    return *this;
  }
  Jet2& operator*=(double s) {
    v *= s;
    for (int i = 0; i < D; ++i) g[i] *= s;
    for (int i = 0; i < kTri; ++i) h[i] *= s;
    return *this;
  }
};

template <int D>
Jet2<D> operator-(Jet2<D> a) {
  a *= -1.0;
  return a;
}
template <int D>
Jet2<D> operator+(Jet2<D> a, const Jet2<D>& b) {
  return a += b;
}
template <int D>
Jet2<D> operator-(Jet2<D> a, const Jet2<D>& b) {
  return a -= b;
}
template <int D>
Jet2<D> operator+(Jet2<D> a, double b) {
  a.v += b;
  return a;
}
template <int D>
Jet2<D> operator+(double b, Jet2<D> a) {
  a.v += b;
  return a;
}
template <int D>
Jet2<D> operator-(Jet2<D> a, double b) {
  a.v -= b;
  return a;
}
template <int D>
Jet2<D> operator-(double b, Jet2<D> a) {
  a *= -1.0;
  a.v += b;
  return a;
}
template <int D>
Jet2<D> operator*(Jet2<D> a, double s) {
  return a *= s;
}
template <int D>
Jet2<D> operator*(double s, Jet2<D> a) {
  return a *= s;
}
template <int D>
Jet2<D> operator*(const Jet2<D>& a, const Jet2<D>& b) {
  Jet2<D> r;
  r.v = a.v * b.v;
  for (int i = 0; i < D; ++i) r.g[i] = a.v * b.g[i] + b.v * a.g[i];
  // Contiguous part first (vectorises), then the symmetric outer product.
  for (int k = 0; k < Jet2<D>::kTri; ++k) r.h[k] = a.v * b.h[k] + b.v * a.h[k];
  int k = 0;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j <= i; ++j, ++k) r.h[k] += a.g[i] * b.g[j] + a.g[j] * b.g[i];
  return r;
}

/// f(a) by the chain rule, given f(a.v), f'(a.v), f''(a.v).
template <int D>
Jet2<D> chain(const Jet2<D>& a, double f, double df, double ddf) {
  Jet2<D> r;
  r.v = f;
  for (int i = 0; i < D; ++i) r.g[i] = df * a.g[i];
  for (int k = 0; k < Jet2<D>::kTri; ++k) r.h[k] = df * a.h[k];
  int k = 0;
  for (int i = 0; i < D; ++i) {
    const double gi = ddf * a.g[i];
    for (int j = 0; j <= i; ++j, ++k) r.h[k] += gi * a.g[j];
  }
  return r;
}

template <int D>
Jet2<D> operator/(double s, const Jet2<D>& b) {
  const double inv = 1.0 / b.v;
  return chain(b, s * inv, -s * inv * inv, 2.0 * s * inv * inv * inv);
}
template <int D>
Jet2<D> operator/(const Jet2<D>& a, const Jet2<D>& b) {
  return a * (1.0 / b);
}
template <int D>
Jet2<D> operator/(Jet2<D> a, double s) {
  return a *= 1.0 / s;
}
template <int D>
Jet2<D> sin(const Jet2<D>& a) {
  const double s = std::sin(a.v);
  return chain(a, s, std::cos(a.v), -s);
}
template <int D>
Jet2<D> cos(const Jet2<D>& a) {
  const double c = std::cos(a.v);
  return chain(a, c, -std::sin(a.v), -c);
}
template <int D>
Jet2<D> tan(const Jet2<D>& a) {
  const double t = std::tan(a.v), d = 1.0 + t * t;
  return chain(a, t, d, 2.0 * t * d);
}
template <int D>
Jet2<D> sqrt(const Jet2<D>& a) {
  const double s = std::sqrt(a.v);
  return chain(a, s, 0.5 / s, -0.25 / (s * a.v));
}

}  // namespace planning
}  // namespace coopdrive
