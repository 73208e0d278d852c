#include "coopdrive/control/trajectory_tracker.hpp"
#include "coopdrive/common/vehicle_config.hpp"
#include "coopdrive/common/param_check.hpp"

#include "coopdrive/common/angles.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coopdrive/common/yaml.hpp"

namespace coopdrive {
namespace control {

namespace {
const common::ParamCheck check("TrackerParams");
}  // namespace

void TrackerParams::validate() const {
  check(lateral_gain >= 0.0 && std::isfinite(lateral_gain), "lateral_gain", "must be >= 0", lateral_gain);
  check(heading_gain >= 0.0 && std::isfinite(heading_gain), "heading_gain", "must be >= 0", heading_gain);
  check(speed_gain >= 0.0 && std::isfinite(speed_gain), "speed_gain", "must be >= 0", speed_gain);
  check(feedforward_preview >= 0.0 && std::isfinite(feedforward_preview), "feedforward_preview", "must be >= 0",
        feedforward_preview);
  check(steering_preview >= 0.0 && std::isfinite(steering_preview), "steering_preview", "must be >= 0",
        steering_preview);
  check(characteristic_speed > 0.0 && std::isfinite(characteristic_speed), "characteristic_speed", "must be > 0",
        characteristic_speed);
  check(max_steering > 0.0 && std::isfinite(max_steering), "max_steering", "must be > 0", max_steering);
  check(min_force < 0.0 && std::isfinite(min_force), "min_force", "must be < 0", min_force);
  check(max_force > 0.0 && std::isfinite(max_force), "max_force", "must be > 0", max_force);
  check(mass > 0.0 && std::isfinite(mass), "mass", "must be > 0", mass);
  check(fallback_deceleration > 0.0 && std::isfinite(fallback_deceleration), "fallback_deceleration", "must be > 0",
        fallback_deceleration);
}

TrackerParams loadTrackerParams(const std::string& path, const model::VehicleGeometry& geometry) {
  using common::requireValue;
  const YAML::Node n = common::requireNode(common::loadYamlFile(path), "controller", path);
  const std::string ctx = path + ":controller";
  common::KnownKeys known(n, ctx);  // a key not read below is refused (did you mean ...)
  TrackerParams p;
  p.lateral_gain = requireValue<double>(n, "lateral_gain", ctx);
  p.heading_gain = requireValue<double>(n, "heading_gain", ctx);
  p.speed_gain = requireValue<double>(n, "speed_gain", ctx);
  p.feedforward_preview = requireValue<double>(n, "feedforward_preview", ctx);
  p.steering_preview = requireValue<double>(n, "steering_preview", ctx);
  p.characteristic_speed = requireValue<double>(n, "characteristic_speed", ctx);
  p.max_steering = geometry.max_steering;  // the URDF's steering joints' limit
  // The model of the car and the braking fallback the planner shares: vehicle.yaml beside this file.
  const common::VehicleConfig vc = common::vehicleConfigBeside(path);
  p.min_force = vc.model.min_drive_force;
  p.max_force = vc.model.max_drive_force;
  p.mass = vc.model.mass;
  p.fallback_deceleration = vc.limits.braking_decel;
  known.check();
  return common::validatedFrom(path, p);
}

TrajectoryTracker::TrajectoryTracker(const TrackerParams& params) : p_(params) { p_.validate(); }

Command TrajectoryTracker::compute(const std::vector<ReferencePoint>& tr, double t, const TrackedState& st) const {
  if (tr.size() < 2) throw std::invalid_argument("[TrajectoryTracker::compute] trajectory needs >= 2 points");
  for (std::size_t i = 0; i < tr.size(); ++i) {
    const ReferencePoint& p = tr[i];
    if (!std::isfinite(p.t) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.psi) ||
        !std::isfinite(p.v) || !std::isfinite(p.steering) || !std::isfinite(p.force))
      throw std::invalid_argument("[TrajectoryTracker::compute] non-finite trajectory point " + std::to_string(i));
    if (i > 0 && !(p.t > tr[i - 1].t))
      throw std::invalid_argument("[TrajectoryTracker::compute] trajectory times must increase");
  }
  if (!std::isfinite(t) || !std::isfinite(st.x) || !std::isfinite(st.y) || !std::isfinite(st.psi) ||
      !std::isfinite(st.v))
    throw std::invalid_argument("[TrajectoryTracker::compute] non-finite time or state");

  // The reference state interpolated at t (clamped to the trajectory).
  const double tc = std::clamp(t, tr.front().t, tr.back().t);
  std::size_t i = static_cast<std::size_t>(
      std::upper_bound(tr.begin(), tr.end(), tc, [](double v, const ReferencePoint& p) { return v < p.t; }) -
      tr.begin());
  i = std::clamp<std::size_t>(i, 1, tr.size() - 1);
  const ReferencePoint& a = tr[i - 1];
  const ReferencePoint& b = tr[i];
  const double w = (tc - a.t) / (b.t - a.t);
  const double xr = a.x + w * (b.x - a.x), yr = a.y + w * (b.y - a.y), vr = a.v + w * (b.v - a.v);
  const double psir = a.psi + w * common::wrapAngle(b.psi - a.psi);
  // Feedforward: the planned inputs (zero-order hold), taken ahead by the preview.
  auto heldAt = [&tr](double when) {  // the index of the input held at `when`
    const double tf = std::clamp(when, tr.front().t, tr.back().t);
    std::size_t k = static_cast<std::size_t>(
        std::upper_bound(tr.begin(), tr.end(), tf, [](double v, const ReferencePoint& p) { return v < p.t; }) -
        tr.begin());
    return std::clamp<std::size_t>(k, 1, tr.size()) - 1;
  };
  const std::size_t j = heldAt(t + p_.feedforward_preview), js = heldAt(t + p_.steering_preview);

  Command c;
  c.lateral_error = -std::sin(psir) * (st.x - xr) + std::cos(psir) * (st.y - yr);
  c.heading_error = common::wrapAngle(st.psi - psir);
  c.speed_error = vr - st.v;
  // The plan's steering is the kinematic model's; an understeering car needs
  // (1 + v^2 / v_ch^2) of it for the same curvature (steady state, linear tyres).
  const double vs = tr[js].v;
  const double understeer = 1.0 + vs * vs / (p_.characteristic_speed * p_.characteristic_speed);
  c.steering = std::clamp(understeer * tr[js].steering - p_.lateral_gain * c.lateral_error -
                              p_.heading_gain * c.heading_error,
                          -p_.max_steering, p_.max_steering);
  c.force = std::clamp(tr[j].force + p_.mass * p_.speed_gain * c.speed_error, p_.min_force, p_.max_force);
  return c;
}

Command TrajectoryTracker::fallback() const {
  Command c;
  c.steering = 0.0;
  c.force = std::max(-p_.mass * p_.fallback_deceleration, p_.min_force);
  return c;
}

}  // namespace control
}  // namespace coopdrive
