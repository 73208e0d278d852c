#include "coopdrive/sim/vehicle_plant.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

// SUNDIALS
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "coopdrive/common/yaml.hpp"

namespace coopdrive {
namespace sim {

namespace {
constexpr int kN = 8;  // x, y, psi, vx, vy, r, delta, F

void positive(double v, const char* f) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("[PlantParams::validate] ") + f + " must be > 0, got " + std::to_string(v));
}
void nonNegative(double v, const char* f) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string("[PlantParams::validate] ") + f + " must be >= 0, got " + std::to_string(v));
}
}  // namespace

void PlantParams::validate() const {
  positive(mass, "mass");
  positive(yaw_inertia, "yaw_inertia");
  positive(lf, "lf");
  positive(lr, "lr");
  positive(cornering_front, "cornering_front");
  positive(cornering_rear, "cornering_rear");
  positive(steering_lag, "steering_lag");
  positive(force_lag, "force_lag");
  positive(max_steering, "max_steering");
  nonNegative(rolling, "rolling");
  nonNegative(drag_area, "drag_area");
  nonNegative(air_density, "air_density");
  positive(gravity, "gravity");
  positive(kinematic_speed, "kinematic_speed");
  positive(relative_tolerance, "relative_tolerance");
  positive(absolute_tolerance, "absolute_tolerance");
}

PlantParams loadPlantParams(const std::string& path, const model::VehicleGeometry& geometry) {
  using common::requireValue;
  const YAML::Node n = common::requireNode(common::loadYamlFile(path), "plant", path);
  const std::string ctx = path + ":plant";
  common::KnownKeys known(n, ctx);  // a key not read below is refused (did you mean ...)
  PlantParams p;
  p.mass = requireValue<double>(n, "mass", ctx);
  p.yaw_inertia = requireValue<double>(n, "yaw_inertia", ctx);
  p.lf = geometry.lf;
  p.lr = geometry.lr;
  p.cornering_front = requireValue<double>(n, "cornering_front", ctx);
  p.cornering_rear = requireValue<double>(n, "cornering_rear", ctx);
  p.steering_lag = requireValue<double>(n, "steering_lag", ctx);
  p.force_lag = requireValue<double>(n, "force_lag", ctx);
  p.max_steering = geometry.max_steering;  // the URDF's steering joints' limit
  p.rolling = requireValue<double>(n, "rolling", ctx);
  p.drag_area = requireValue<double>(n, "drag_area", ctx);
  p.air_density = requireValue<double>(n, "air_density", ctx);
  p.gravity = requireValue<double>(n, "gravity", ctx);
  p.kinematic_speed = requireValue<double>(n, "kinematic_speed", ctx);
  p.relative_tolerance = requireValue<double>(n, "relative_tolerance", ctx);
  p.absolute_tolerance = requireValue<double>(n, "absolute_tolerance", ctx);
  known.check();
  return common::validatedFrom(path, p);
}

struct VehiclePlant::Impl {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  ~Impl() {
    if (mem != nullptr) ERKStepFree(&mem);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }
};


void VehiclePlant::derivative(const double* z, double steering_command, double force_command, double* dz) const {
  const double psi = z[2], vx = std::max(0.0, z[3]), vy = z[4], r = z[5], delta = z[6], force = z[7];
  const double L = p_.lf + p_.lr;
  const double c = std::cos(psi), s = std::sin(psi);
  dz[0] = vx * c - vy * s;
  dz[1] = vx * s + vy * c;
  // Actuators: first-order lags toward the (saturated) commands.
  const double cmd = std::clamp(steering_command, -p_.max_steering, p_.max_steering);
  dz[6] = (cmd - delta) / p_.steering_lag;
  dz[7] = (force_command - force) / p_.force_lag;
  const double resist = (vx > 0.0 ? p_.rolling * p_.mass * p_.gravity : 0.0) +
                        0.5 * p_.air_density * p_.drag_area * vx * vx;
  // Dynamic single track with linear tyres (small-angle slip).
  const double vxs = std::max(vx, 0.5 * p_.kinematic_speed);
  const double alpha_f = delta - std::atan2(vy + p_.lf * r, vxs);
  const double alpha_r = -std::atan2(vy - p_.lr * r, vxs);
  const double Fyf = p_.cornering_front * alpha_f, Fyr = p_.cornering_rear * alpha_r;
  // 0 (kinematic) below half of kinematic_speed, 1 (dynamic) from kinematic_speed on.
  const double w = std::clamp(2.0 * vx / p_.kinematic_speed - 1.0, 0.0, 1.0);
  // The front tyre's lateral force brakes the car along its axis (Fyf sin delta) only where
  // the tyre model holds. Below it the car rolls as the kinematic bicycle, whose wheels do
  // not slip: at standstill with the wheels turned, alpha_f = delta (vx clamped to half of
  // kinematic_speed) made Fyf sin delta larger than any drive force, and a car stopped on a
  // curve never started again (maps/doerpfeldstr: av1 stood on a 7 m radius for 130 s).
  double ax = (force - w * Fyf * std::sin(delta)) / p_.mass + vy * r;
  const double ay_dyn = (Fyf * std::cos(delta) + Fyr) / p_.mass - vx * r;
  const double r_dot_dyn = (p_.lf * Fyf * std::cos(delta) - p_.lr * Fyr) / p_.yaw_inertia;
  // Kinematic bicycle targets for vy and r: relax toward them at low speed.
  const double beta = std::atan(p_.lr / L * std::tan(delta));
  const double vy_kin = vx * std::tan(beta), r_kin = vx * std::tan(delta) / L;
  constexpr double kRelax = 0.05;  // [s] time constant of the kinematic blend
  ax -= resist / p_.mass;
  // Braking holds the car, it does not roll back: a net deceleration fades out
  // over the last 5 cm/s (continuous, so the adaptive integrator does not chatter).
  constexpr double kHoldSpeed = 0.05;  // [m/s]
  if (ax < 0.0) ax *= std::clamp(vx / kHoldSpeed, 0.0, 1.0);
  dz[3] = ax;
  dz[4] = w * ay_dyn + (1.0 - w) * (vy_kin - vy) / kRelax;
  dz[5] = w * r_dot_dyn + (1.0 - w) * (r_kin - r) / kRelax;
  dz[2] = r;
}

namespace {
struct RhsData {
  const VehiclePlant* plant;
  double delta_cmd, force_cmd;
};
int plantRhs(realtype, N_Vector y, N_Vector ydot, void* user) {
  const auto* d = static_cast<const RhsData*>(user);
  d->plant->derivative(N_VGetArrayPointer(y), d->delta_cmd, d->force_cmd, N_VGetArrayPointer(ydot));
  for (int i = 0; i < kN; ++i)
    if (!std::isfinite(N_VGetArrayPointer(ydot)[i])) return 1;  // recoverable: ARKODE retries smaller
  return 0;
}
}  // namespace

VehiclePlant::VehiclePlant(const PlantParams& params, const PlantState& initial, double t0)
    : p_(params), state_(initial), time_(t0), impl_(std::make_unique<Impl>()) {
  p_.validate();
  if (!std::isfinite(t0)) throw std::invalid_argument("[VehiclePlant::VehiclePlant] start time is not finite");
  const double init[kN] = {initial.x, initial.y, initial.psi, initial.vx, initial.vy,
                           initial.yaw_rate, initial.delta, initial.force};
  for (double v : init)
    if (!std::isfinite(v)) throw std::invalid_argument("[VehiclePlant::VehiclePlant] initial state is not finite");
  if (SUNContext_Create(nullptr, &impl_->ctx) != 0) throw std::runtime_error("[VehiclePlant] SUNContext_Create failed");
  impl_->y = N_VNew_Serial(kN, impl_->ctx);
  if (impl_->y == nullptr) throw std::runtime_error("[VehiclePlant] N_VNew_Serial failed");
  std::copy(init, init + kN, N_VGetArrayPointer(impl_->y));
  impl_->mem = ERKStepCreate(plantRhs, time_, impl_->y, impl_->ctx);
  if (impl_->mem == nullptr) throw std::runtime_error("[VehiclePlant] ERKStepCreate failed");
  if (ERKStepSStolerances(impl_->mem, p_.relative_tolerance, p_.absolute_tolerance) != ARK_SUCCESS ||
      ERKStepSetMaxNumSteps(impl_->mem, 100000) != ARK_SUCCESS)
    throw std::runtime_error("[VehiclePlant] ERKStep configuration failed");
}

VehiclePlant::~VehiclePlant() = default;

void VehiclePlant::step(double dt, double steering_command, double force_command) {
  if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(steering_command) || !std::isfinite(force_command))
    throw std::invalid_argument("[VehiclePlant::step] dt must be > 0 and the commands finite");
  RhsData data{this, steering_command, force_command};
  double* y = N_VGetArrayPointer(impl_->y);
  const double state[kN] = {state_.x, state_.y, state_.psi, state_.vx, state_.vy,
                            state_.yaw_rate, state_.delta, state_.force};
  std::copy(state, state + kN, y);
  // The commands change at every step: restart the integrator there.
  if (ERKStepReInit(impl_->mem, plantRhs, time_, impl_->y) != ARK_SUCCESS)
    throw std::runtime_error("[VehiclePlant::step] ERKStepReInit failed");
  ERKStepSetUserData(impl_->mem, &data);
  realtype t = time_;
  const int flag = ERKStepEvolve(impl_->mem, time_ + dt, impl_->y, &t, ARK_NORMAL);
  if (flag < 0) throw std::runtime_error("[VehiclePlant::step] ARKODE failed with flag " + std::to_string(flag));
  time_ = t;
  state_ = {y[0], y[1], y[2], std::max(0.0, y[3]), y[4], y[5], y[6], y[7]};
  cmd_delta_ = steering_command;
  cmd_force_ = force_command;
}

double VehiclePlant::speed() const { return std::hypot(state_.vx, state_.vy); }

std::array<double, 2> VehiclePlant::acceleration() const {
  const double z[kN] = {state_.x, state_.y, state_.psi, state_.vx, state_.vy,
                        state_.yaw_rate, state_.delta, state_.force};
  double dz[kN];
  derivative(z, cmd_delta_, cmd_force_, dz);
  // Body-frame accelerations: a_x = dvx/dt - vy r, a_y = dvy/dt + vx r.
  return {dz[3] - state_.vy * state_.yaw_rate, dz[4] + state_.vx * state_.yaw_rate};
}

}  // namespace sim
}  // namespace coopdrive
