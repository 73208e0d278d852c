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
inline double sideSlip(double lr, double wheelbase, double delta) {
  return -std::atan(lr / wheelbase * std::tan(delta));
}
inline double sideSlip(const VehicleParams& p, double delta) { return sideSlip(p.lr, p.wheelbase(), delta); }

/// The yaw [rad] to start the model of eq. 11 from, for a car measured with yaw
/// psi [rad], body-frame velocity (v_x, v_y) [m/s] at the centre of gravity and
/// steering angle delta [rad]: the model's course angle psi - beta must be the
/// measured course psi + atan(v_y / v_x), so psi_model = course + beta(delta).
/// A real (dynamic) car slips less at its centre of gravity than the kinematic
/// relation says when it corners fast (its rear tyres carry the side force by a
/// slip angle of their own): given its yaw as is, the model predicts a path
/// that turns off by the difference (0.014 rad at 1.9 m/s^2 for the shipped
/// plant), and the planner and the tracker steer against it. Below
/// min_speed [m/s] the course is not measurable and psi is the course.
inline double modelYaw(double lr, double wheelbase, double psi, double vx, double vy, double delta,
                       double min_speed = 0.5) {
  const double course = psi + (vx > min_speed ? std::atan(vy / vx) : 0.0);
  return course + sideSlip(lr, wheelbase, delta);
}

/// Longitudinal resistance F_L [N] at speed v [m/s]: rolling + aerodynamic drag.
template <class T>
T resistance(const VehicleParams& p, const T& v) {
  return p.rolling * p.mass * p.gravity + 0.5 * p.air_density * p.drag_area * v * v;
}

/// The input-dependent factors of eq. 11, constant over a shooting interval
/// (the inputs are held), so the RK4 stages compute them once.
/// With t = tan(-beta) = l_r / L tan(delta): cos(beta) = 1 / sqrt(1 + t^2) and
/// sin(beta) = -t / sqrt(1 + t^2), so cos(psi - beta) and sin(psi - beta)
/// expand without atan (exact, and cheaper to differentiate).
template <class T>
struct InputTerms {
  T t;         ///< l_r / L tan(delta) [-]
  T cos_beta;  ///< 1 / sqrt(1 + t^2) [-]
  T yaw_gain;  ///< cos(beta) tan(delta) / L [1/m]
  T force;     ///< F_D [N]
};

template <class T>
InputTerms<T> inputTerms(const VehicleParams& p, const T* u) {
  using std::sqrt;
  using std::tan;
  InputTerms<T> in;
  const T tan_delta = tan(u[kDelta]);
  in.t = (p.lr / p.wheelbase()) * tan_delta;
  in.cos_beta = 1.0 / sqrt(1.0 + in.t * in.t);
  in.yaw_gain = in.cos_beta * tan_delta * (1.0 / p.wheelbase());
  in.force = u[kForce];
  return in;
}

/// Single-track model of eq. 11 with precomputed input terms.
template <class T>
void singleTrackDerivative(const VehicleParams& p, const T* x, const InputTerms<T>& in, T* dxdt) {
  using std::cos;
  using std::sin;
  const T c = cos(x[kPsi]), s = sin(x[kPsi]);
  const T v_cb = x[kV] * in.cos_beta;
  dxdt[kX] = v_cb * (c - in.t * s);
  dxdt[kY] = v_cb * (s + in.t * c);
  dxdt[kPsi] = x[kV] * in.yaw_gain;
  dxdt[kV] = (in.force - resistance(p, x[kV])) * (1.0 / p.mass);
  dxdt[kS] = x[kV];
}

/// Single-track model of eq. 11: writes dx/dt for state x (eq. 10) and input
/// u (eq. 9). Positions at the centre of gravity [m], psi [rad], v [m/s],
/// s [m]; delta [rad], F_D [N].
template <class T>
void singleTrackDerivative(const VehicleParams& p, const T* x, const T* u, T* dxdt) {
  singleTrackDerivative(p, x, inputTerms(p, u), dxdt);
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
