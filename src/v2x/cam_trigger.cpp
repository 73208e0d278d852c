#include "coopdrive/v2x/cam_trigger.hpp"

// STL
#include <cmath>
#include <stdexcept>
#include <string>

namespace coopdrive {
namespace v2x {

namespace {
[[noreturn]] void bad(const std::string& what, double value) {
  throw std::invalid_argument("[CamTriggerParams::validate] " + what + ": " + std::to_string(value));
}
// [s] stamps are sums of cycle periods: 0.1 s after the last CAM may come out as 0.0999999.
constexpr double kTimeTolerance = 1e-6;
constexpr double kPi = 3.14159265358979323846;
}  // namespace

void CamTriggerParams::validate() const {
  if (!std::isfinite(heading_deg) || !(heading_deg > 0.0)) bad("heading_deg must be > 0 [deg]", heading_deg);
  if (!std::isfinite(position_m) || !(position_m > 0.0)) bad("position_m must be > 0 [m]", position_m);
  if (!std::isfinite(speed_mps) || !(speed_mps > 0.0)) bad("speed_mps must be > 0 [m/s]", speed_mps);
  if (!std::isfinite(min_interval_s) || !(min_interval_s > 0.0)) bad("min_interval_s must be > 0 [s]", min_interval_s);
  if (!std::isfinite(max_interval_s) || !(max_interval_s >= min_interval_s))
    bad("max_interval_s must be >= min_interval_s [s]", max_interval_s);
}

const char* toString(CamReason r) {
  switch (r) {
    case CamReason::kNone: return "none";
    case CamReason::kFirst: return "first";
    case CamReason::kHeading: return "heading";
    case CamReason::kPosition: return "position";
    case CamReason::kSpeed: return "speed";
    case CamReason::kMaxInterval: return "max_interval";
    case CamReason::kPlatoon: return "platoon";
    case CamReason::kCount: break;
  }
  return "?";
}

CamTrigger::CamTrigger(const CamTriggerParams& params) : p_(params) { p_.validate(); }

CamReason CamTrigger::check(const CamSample& s, bool platooning) const {
  if (!last_) return CamReason::kFirst;
  const double dt = s.t - last_->t;
  if (dt < -kTimeTolerance) return CamReason::kFirst;  // the clock went back: a new simulation
  if (dt < p_.min_interval_s - kTimeTolerance) return CamReason::kNone;
  if (platooning) return CamReason::kPlatoon;
  const double dh = std::remainder(s.heading - last_->heading, 2.0 * kPi);  // [-pi, pi]
  if (std::abs(dh) > p_.heading_deg * kPi / 180.0) return CamReason::kHeading;
  if (std::hypot(s.x - last_->x, s.y - last_->y) > p_.position_m) return CamReason::kPosition;
  if (std::abs(s.speed - last_->speed) > p_.speed_mps) return CamReason::kSpeed;
  if (dt >= p_.max_interval_s - kTimeTolerance) return CamReason::kMaxInterval;
  return CamReason::kNone;
}

CamReason CamTrigger::update(const CamSample& s, bool platooning) {
  const CamReason r = check(s, platooning);
  if (r != CamReason::kNone) generated(s);
  return r;
}

}  // namespace v2x
}  // namespace coopdrive
