#pragma once
// The rate limit of one kind of outgoing V2X message (CAM, platoon message)
// in v2x_interface, in simulation time and by the messages' own stamps (so
// the order in which /clock and a message arrive does not matter): a message
// stamped within 1 / rate of the last one sent is skipped (the next replaces
// it), one older than 2 / rate by the clock is stale and skipped; the clock
// going back by more than 2 / rate (a new simulation) forgets the last one.
// ROS-free.

// STL
#include <cstdint>

namespace coopdrive {
namespace v2x {

enum class OutboxVerdict : std::uint8_t { kSend, kStale, kRate };

class Outbox {
 public:
  /// @param rate [Hz] (> 0, finite). @throws std::invalid_argument
  explicit Outbox(double rate);

  /// Whether a message stamped `stamp` [s] may go out at clock `now` [s];
  /// counts stale / skipped_rate. Call sent() when it went to the socket.
  OutboxVerdict admit(double stamp, double now);
  /// A message stamped `stamp` was encoded and handed to the socket: the rate
  /// counts from it; counted as sent if the socket took it (`ok`).
  void sent(double stamp, bool ok) {
    last_sent_ = stamp;
    if (ok) ++sent_;
  }
  /// A message admitted but not sent (its encoding refused): counted, the rate unchanged.
  void refused() { ++refused_; }

  double rate() const { return rate_; }
  double lastSent() const { return last_sent_; }
  std::uint64_t sentCount() const { return sent_; }  ///< the socket took them
  std::uint64_t stale() const { return stale_; }
  std::uint64_t skippedRate() const { return skipped_rate_; }
  std::uint64_t refusedCount() const { return refused_; }

 private:
  static constexpr double kNever = -1e9;  ///< [s] the last one sent: none yet
  double rate_;
  double last_sent_ = kNever;
  std::uint64_t sent_ = 0, stale_ = 0, skipped_rate_ = 0, refused_ = 0;
};

}  // namespace v2x
}  // namespace coopdrive
