#pragma once

// STL
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "coopdrive/common/spline.hpp"
#include "coopdrive/model/single_track.hpp"
#include "coopdrive/planning/rk4.hpp"

namespace coopdrive {
namespace planning {

using State = std::array<double, model::kStateDim>;  ///< [x, y, psi, v, s] (eq. 10)
using Input = std::array<double, model::kInputDim>;  ///< [delta, F_D] (eq. 9)

/// Weights and shape of the OCP of eq. 2-15 (config/planner.yaml, `ocp`).
struct OcpParams {
  int horizon_steps = 0;          ///< N: shooting intervals in the horizon [-] (>= 2)
  double step = 0.0;              ///< dt: interval length [s] (> 0); tau = N * dt
  double w_centre_line = 0.0;     ///< W_cl, eq. 12 [1/(m^2 s)] (>= 0)
  double w_offset = 0.0;          ///< W_offs, eq. 12 [1/(m^3 s)] (>= 0)
  double w_velocity = 0.0;        ///< W_v, eq. 13 [s/m^2] (>= 0)
  double w_distance = 0.0;        ///< W_s, eq. 14 [1/m] (>= 0)
  double w_steering_rate = 0.0;   ///< comfort: penalty on (d delta/dt)^2 [s/rad^2] (>= 0)
  double w_accel_rate = 0.0;      ///< comfort: penalty on (d(F_D/m)/dt)^2 [s^5/m^2] (>= 0)
  double max_jerk = 0.0;          ///< comfort: hard bound |d(F_D/m)/dt| [m/s^3] (> 0; the planner may release it)
  double max_steering_rate = 0.0; ///< comfort: hard bound |d delta/dt| [rad/s] (> 0)
  double max_steering = 0.0;      ///< |delta| bound [rad] (> 0, < pi/2)
  double min_drive_force = 0.0;   ///< lower F_D bound [N] (< 0: braking)
  double max_drive_force = 0.0;   ///< upper F_D bound [N] (> 0)
  double max_speed = 0.0;         ///< upper v bound [m/s] (> 0); lower bound is v >= 0
  double boundary_margin = 0.0;   ///< kept between car body and road boundary [m] (>= 0)

  double horizon() const { return horizon_steps * step; }
  /// @throws std::invalid_argument "[OcpParams::validate] <field> ...".
  void validate() const;
};

/// Everything that changes from one solve to the next: the measured state,
/// the last applied input, v_des from the tactical decision (eq. 13), and the
/// road boundaries per interval, rb_u > 0 left, rb_l < 0 right of the centre
/// line, already reduced by half the car width and the margin (eq. 12).
struct OcpInstance {
  State initial_state{};
  Input previous_input{};
  double desired_speed = 0.0;      ///< v_des [m/s] of eq. 13
  /// Optional v_des per interval [m/s] (N values; empty = desired_speed
  /// everywhere): a stop point's braking profile along the horizon.
  std::vector<double> desired_speeds;
  double desiredSpeed(int k) const { return desired_speeds.empty() ? desired_speed : desired_speeds[k]; }
  std::vector<double> rb_upper;    ///< N values [m]
  std::vector<double> rb_lower;    ///< N values [m]
  double max_s = std::numeric_limits<double>::infinity();  ///< hard stop point: s_k <= max_s [m]
  /// The stop point binds the nodes k = 1..max_s_nodes only [-]: a red light
  /// whose latest end (SPaT maxEndTime) falls inside the horizon may be
  /// crossed after it (docs/planner.md, "A timed stop point"). Default: every node.
  int max_s_nodes = std::numeric_limits<int>::max();
  /// Whether s_k <= max_s holds at node k (1..N).
  bool stopBinds(int k) const { return std::isfinite(max_s) && k <= max_s_nodes; }
  /// Per node k = 1..N (index k - 1): v_k <= max_speeds[k - 1] [m/s], on top
  /// of OcpParams::max_speed; empty = none (the lateral comfort bound).
  std::vector<double> max_speeds;
  /// Hard bounds on the input steps u_k - u_{k-1}, k = 0..N-1 with
  /// u_{-1} = previous_input: rate_lower <= u_k - u_{k-1} <= rate_upper
  /// [rad, N] (comfort: the rates of the steering angle and of the drive force,
  /// docs/planner.md "Comfort"). +-infinity = no bound on that side.
  Input rate_lower{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  Input rate_upper{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  bool rateBounded() const {
    return std::isfinite(rate_lower[0]) || std::isfinite(rate_lower[1]) || std::isfinite(rate_upper[0]) ||
           std::isfinite(rate_upper[1]);
  }
};

/// Signed lateral distance alpha [m] of (x, y) from the centre line at the
/// state s (positive = left), eq. 12: alpha = (p - c(s)) . n(s).
template <class T>
T lateralDeviation(const common::ArcLengthSpline& line, const T& x, const T& y, const T& s) {
  using std::sqrt;
  T cx, cy, dx, dy;
  line.evaluateTangent(s, cx, cy, dx, dy);
  const T norm = sqrt(dx * dx + dy * dy);
  return ((y - cy) * dx - (x - cx) * dy) / norm;
}

/// The twice-differentiable boundary penalty d^2 of eq. 12: with the
/// violation e = max(0, alpha - rb_u) + max(0, rb_l - alpha) we take
/// d = e^(3/2), so d^2 = e^3 has a continuous second derivative at e = 0.
template <class T>
T boundaryPenalty(const T& alpha, double rb_upper, double rb_lower) {
  if (common::valueOf(alpha) > rb_upper) {
    const T e = alpha - rb_upper;
    return e * e * e;
  }
  if (common::valueOf(alpha) < rb_lower) {
    const T e = rb_lower - alpha;
    return e * e * e;
  }
  return T(0.0);
}

/// One shooting interval k: integrates eq. 11 together with the Lagrange
/// integrand of eq. 12 and 13 as a sixth state (eq. 7) by one RK4 step of dt.
/// Returns [x_{k+1} (5), L_k] where L_k is the interval's Lagrange cost.
template <class T>
std::array<T, 6> shootInterval(const model::VehicleParams& vp, const OcpParams& op,
                               const common::ArcLengthSpline& line, double rb_upper,
                               double rb_lower, double v_des, const T* x, const T* u) {
  const model::InputTerms<T> in = model::inputTerms(vp, u);  // held over the interval
  auto f = [&](const T* z, T* dz) {
    model::singleTrackDerivative(vp, z, in, dz);
    const T alpha = lateralDeviation(line, z[model::kX], z[model::kY], z[model::kS]);
    const T dv = z[model::kV] - v_des;
    dz[5] = op.w_centre_line * alpha * alpha +                        // eq. 12, centre line
            op.w_offset * boundaryPenalty(alpha, rb_upper, rb_lower) +  // eq. 12, boundaries
            op.w_velocity * dv * dv;                                   // eq. 13
  };
  std::array<T, 6> z0;
  for (int i = 0; i < 5; ++i) z0[i] = x[i];
  z0[5] = T(0.0);
  return rk4Step<T, 6>(f, z0, op.step);
}

}  // namespace planning
}  // namespace coopdrive
