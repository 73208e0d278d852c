#pragma once

// STL
#include <array>

namespace coopdrive {
namespace planning {

/// One step of the classical explicit Runge-Kutta method (order 4) for
/// dx/dt = f(x), with f(const T* x, T* dxdt). Templated on the scalar so the
/// OCP differentiates through it with AutoDiff.
template <class T, int N, class F>
std::array<T, N> rk4Step(F&& f, const std::array<T, N>& x, double dt) {
  std::array<T, N> k1, k2, k3, k4, tmp;
  f(x.data(), k1.data());
  for (int i = 0; i < N; ++i) tmp[i] = x[i] + (0.5 * dt) * k1[i];
  f(tmp.data(), k2.data());
  for (int i = 0; i < N; ++i) tmp[i] = x[i] + (0.5 * dt) * k2[i];
  f(tmp.data(), k3.data());
  for (int i = 0; i < N; ++i) tmp[i] = x[i] + dt * k3[i];
  f(tmp.data(), k4.data());
  std::array<T, N> out;
  for (int i = 0; i < N; ++i) out[i] = x[i] + (dt / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return out;
}

}  // namespace planning
}  // namespace coopdrive
