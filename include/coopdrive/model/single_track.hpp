#pragma once

// STL
#include <cmath>

#include "coopdrive/model/vehicle_params.hpp"

namespace coopdrive {
namespace model {

/// State indices of eq. 10: x = [x, y, psi, v, s].
enum StateIndex { kX = 0, kY = 1, kPsi = 2, kV = 3, kS = 4, kStateDim = 5 };
/// Input indices of eq. 9: u = [delta, F_D].
enum InputIndex { kDelta = 0, kForce = 1, kInputDim = 2 };

/// Side-slip angle beta [rad] from the steering angle by the kinematic
/// relation. Eq. 11 writes the course angle as psi - beta, so beta is counted
/// positive to the right: beta = -atan(l_r / (l_f + l_r) * tan(delta)).
inline double sideSlip(const VehicleParams& p, double delta) {
  return -std::atan(p.lr / p.wheelbase() * std::tan(delta));
}

/// Longitudinal resistance F_L [N] at speed v [m/s]: rolling + aerodynamic drag.
template <class T>
T resistance(const VehicleParams& p, const T& v) {
  return p.rolling * p.mass * p.gravity + 0.5 * p.air_density * p.drag_area * v * v;
}

/// Single-track model of eq. 11: writes dx/dt for state x (eq. 10) and input
/// u (eq. 9). Positions at the centre of gravity [m], psi [rad], v [m/s],
/// s [m]; delta [rad], F_D [N].
template <class T>
void singleTrackDerivative(const VehicleParams& p, const T* x, const T* u, T* dxdt) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  using std::tan;
  // With t = tan(-beta) = l_r / L tan(delta): cos(beta) = 1 / sqrt(1 + t^2),
  // sin(beta) = -t / sqrt(1 + t^2), so cos(psi - beta) and sin(psi - beta)
  // expand without atan (exact, and cheaper to differentiate).
  const T tan_delta = tan(u[kDelta]);
  const T t = (p.lr / p.wheelbase()) * tan_delta;
  const T inv_norm = 1.0 / sqrt(1.0 + t * t);  // cos(beta)
  const T c = cos(x[kPsi]), s = sin(x[kPsi]);
  dxdt[kX] = x[kV] * (c - t * s) * inv_norm;
  dxdt[kY] = x[kV] * (s + t * c) * inv_norm;
  dxdt[kPsi] = x[kV] * inv_norm * tan_delta / p.wheelbase();
  dxdt[kV] = (u[kForce] - resistance(p, x[kV])) / p.mass;
  dxdt[kS] = x[kV];
}

/// Kinematic model of fig. 6 (rear-axle reference, no slip): the steering
/// angle that drives a path of curvature kappa [1/m]: delta = atan(L * kappa).
inline double kinematicSteering(const VehicleParams& p, double curvature) {
  return std::atan(p.wheelbase() * curvature);
}

/// Drive force [N] that yields longitudinal acceleration a [m/s^2] at speed v.
inline double kinematicDriveForce(const VehicleParams& p, double v, double accel) {
  return p.mass * accel + resistance(p, v);
}

}  // namespace model
}  // namespace coopdrive
