#pragma once
// A fault stage on a stream of stamped messages (issue 11, docs/faults.md):
// the consumer sees each message `delay` [s] late (the content of the newest
// message at least `delay` old, when a new one arrives) and no new content
// while the drop window [drop_at, drop_at + drop_for) lasts. The consumer is in
// the run's lockstep and fires once per stamp, so it gets something for every
// message: before any is `delay` old, the first one (held); in the drop
// window, the last content it got before the window (frozen). Both count as
// held. Simulation time, so a fault means the same at any real-time factor.
// ROS-free; the input_fault node uses it.

// STL
#include <cmath>
#include <cstdint>
#include <deque>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace coopdrive {
namespace common {

template <class T>
class DelayDropStage {
 public:
  /// @param delay    [s] >= 0
  /// @param drop_at  [s] the drop window's start (< 0: never)
  /// @param drop_for [s] its length (>= 0)
  /// @throws std::invalid_argument naming the bad value
  DelayDropStage(double delay, double drop_at, double drop_for) : delay_(delay), drop_at_(drop_at), drop_for_(drop_for) {
    if (!std::isfinite(delay) || delay < 0.0) throw std::invalid_argument("[DelayDropStage] delay must be >= 0 [s]: " + std::to_string(delay));
    if (!std::isfinite(drop_at)) throw std::invalid_argument("[DelayDropStage] drop_at must be finite [s]");
    if (!std::isfinite(drop_for) || drop_for < 0.0)
      throw std::invalid_argument("[DelayDropStage] drop_for must be >= 0 [s]: " + std::to_string(drop_for));
  }

  /// A message stamped `t` arrived: the content the consumer gets now, under
  /// stamp t (never none: see above). Stamps going back (a new simulation)
  /// restart the stage.
  T push(double t, const T& msg) {
    if (!buffer_.empty() && t < buffer_.back().first) {
      buffer_.clear();
      last_.reset();
    }
    buffer_.emplace_back(t, msg);
    // Keep the newest message at least `delay` old and everything after it.
    while (buffer_.size() > 1 && buffer_[1].first <= t - delay_ + 1e-9) buffer_.pop_front();
    if (drop_at_ >= 0.0 && t >= drop_at_ - 1e-9 && t < drop_at_ + drop_for_ - 1e-9) {
      held_++;
      if (!last_) last_ = buffer_.front().second;  // nothing handed out before the window: the oldest
      return *last_;
    }
    if (buffer_.front().first > t - delay_ + 1e-9) held_++;  // none old enough yet (the first `delay` seconds)
    else passed_++;
    last_ = buffer_.front().second;
    return *last_;
  }

  std::uint64_t passed() const { return passed_; }  ///< as the rule says (`delay` old)
  std::uint64_t held() const { return held_; }      ///< an older one: at the start, in the drop window

 private:
  double delay_, drop_at_, drop_for_;
  std::deque<std::pair<double, T>> buffer_;  ///< (stamp, message), oldest first
  std::optional<T> last_;                    ///< what the consumer got last
  std::uint64_t passed_ = 0, held_ = 0;
};

}  // namespace common
}  // namespace coopdrive
