#include "coopdrive/v2x/outbox.hpp"

// STL
#include <cmath>
#include <stdexcept>
#include <string>

namespace coopdrive {
namespace v2x {

Outbox::Outbox(double rate) : rate_(rate) {
  if (!std::isfinite(rate) || !(rate > 0.0))
    throw std::invalid_argument("[Outbox] rate must be > 0 [Hz]: " + std::to_string(rate));
}

OutboxVerdict Outbox::admit(double stamp, double now) {
  if (now < last_sent_ - 2.0 / rate_) last_sent_ = kNever;  // the clock went back (a new simulation)
  if (now - stamp > 2.0 / rate_) {
    ++stale_;
    return OutboxVerdict::kStale;
  }
  if (stamp - last_sent_ < 1.0 / rate_ - 1e-6) {
    ++skipped_rate_;
    return OutboxVerdict::kRate;
  }
  return OutboxVerdict::kSend;
}

}  // namespace v2x
}  // namespace coopdrive
