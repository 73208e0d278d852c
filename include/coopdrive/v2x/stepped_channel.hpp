#pragma once
// The radio in the run's step (docs/architecture.md §2.3): v2x::Channel driven
// by the bridge's steps and the senders' step frames instead of by arrival
// time. What the AVs and the RSU send during step t (tagged t) is offered to
// the receivers when every sender in the world at t has ended step t, at the
// positions of step t, in a fixed order (the RSU first, then the AVs by index,
// each sender's datagrams by their index in the step); what is then due at
// the next step t + dt (latency, jitter, faults: the channel's seeded draws)
// is released at once to each AV in the world at t, tagged t + dt: while the
// bridge still steps SUMO, off the step's critical path. The same inputs give
// the same releases whatever the processes' timing. An AV that enters the
// world at step t (a later depart) gets an empty release for t (nothing was
// sent to it before). ROS-free; v2x_channel feeds it.

// STL
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "coopdrive/v2x/channel.hpp"
#include "coopdrive/v2x/step_frame.hpp"

namespace coopdrive {
namespace v2x {

/// The bridge's step: its time and the AVs in the world then (their index in
/// the port block and position [m], map frame).
struct WorldStep {
  double t = 0.0;  ///< [s]
  std::vector<std::pair<std::size_t, ChannelPoint>> avs;
};

/// What the channel releases at a step: every AV in the world at that step,
/// ascending, with its datagrams in delivery order (possibly none).
struct StepRelease {
  double step = 0.0;  ///< [s]
  std::vector<std::pair<std::size_t, std::vector<std::vector<std::uint8_t>>>> receivers;
};

struct SteppedCounters {
  std::uint64_t bare = 0;        ///< datagrams from a known sender without a step frame: dropped
  std::uint64_t late = 0;        ///< frames of a step already released: dropped
  std::uint64_t lost = 0;        ///< data frames an end frame announced that never came
  std::uint64_t bad_fcs = 0;     ///< deliveries the receiving radio's FCS dropped (the corrupt fault)
  std::uint64_t receiver_gone = 0;  ///< deliveries due at an AV that was not in the world at the sending step
  std::uint64_t steps = 0;       ///< steps released
};

class SteppedChannel {
 public:
  /// Forged datagrams to offer, heard like the RSU, for each datagram the RSU sends (the spoofing fault).
  using Forger = std::function<std::vector<std::vector<std::uint8_t>>(const std::vector<std::uint8_t>&, double)>;

  /// @param av_slots  the AV indices of the port block (positions beyond are ignored)
  /// @param rsu_sends whether an RSU takes part: then every step waits for its end frame too
  /// @param dt        [s] the run's step length (> 0)
  /// @throws std::invalid_argument if dt is not > 0
  SteppedChannel(Channel channel, std::size_t av_slots, bool rsu_sends, double dt, Forger forge = {});

  /// A frame from `sender` (an AV index or Channel::kRsu).
  void frame(int sender, const StepFrame& f);
  /// A datagram from a known sender that is not a step frame: counted, dropped.
  void bare() { counters_.bare++; }
  /// A datagram from no sender of the run: counted by the channel as unknown, dropped.
  void unknown(const std::vector<std::uint8_t>& d) { channel_.submit(Channel::kUnknown, d, last_step_.value_or(0.0)); }

  /// The bridge's step. true: a new step (later than the last one); false: the
  /// last one again (the bridge republishing) or an older one (ignored).
  bool step(const WorldStep& s);

  /// The next release: the first step's at once (nothing was sent before it),
  /// then step t + dt's once every sender in the world at step t has ended t.
  /// An AV new in the world at step t is a receiver of t's release with nothing
  /// for it: when t was released already, that release comes again with it added.
  /// nullopt while it waits (call it until it gives nullopt: one release per call).
  /// With `force`, a sender that has sent the step's end frame but not all of
  /// its data frames counts as done (the missing ones lost): the way out when a
  /// frame was dropped by a full socket buffer, instead of waiting for ever.
  std::optional<StepRelease> release(bool force = false);
  /// The last release (nullopt before the first).
  const std::optional<StepRelease>& last() const { return last_; }
  /// The senders the next release still waits for (Channel::kRsu, AV indices).
  std::vector<int> waitingFor() const;
  /// Of waitingFor(), the senders that have ended their step but miss some of its frames.
  std::vector<int> incomplete() const;
  /// The last step of the bridge (nullopt before the first).
  std::optional<double> current() const;

  const Channel& channel() const { return channel_; }
  const SteppedCounters& counters() const { return counters_; }

 private:
  StepAssembler& peer(int sender);
  std::vector<int> senders(const WorldStep& s) const;
  StepRelease deliver(double t, const WorldStep& receivers);

  Channel channel_;
  std::size_t av_slots_;
  bool rsu_sends_;
  double dt_;
  Forger forge_;
  std::map<int, StepAssembler> peers_;
  std::optional<double> last_step_;       ///< the bridge's last step
  std::optional<WorldStep> first_;        ///< the first step, to release at once
  std::deque<WorldStep> sending_;         ///< steps whose senders' frames are awaited, oldest first
  std::optional<StepRelease> last_;
  SteppedCounters counters_;
  std::set<std::size_t> world_;                            ///< the AVs in the world at the last step
  std::map<long long, std::vector<std::size_t>> joining_;  ///< [us] step -> AVs new then, its release to come
  bool again_ = false;                                     ///< last_ gained a new AV: release it once more
};

}  // namespace v2x
}  // namespace coopdrive
