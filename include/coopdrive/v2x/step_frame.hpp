#pragma once
// The step carrier between the run's processes (docs/v2x_wire_format.md "Step
// frames", docs/architecture.md §2.3): every datagram an AV's v2x_interface or
// the RSU sends to v2x_channel, and every one the channel releases to an AV,
// travels in a StepFrame tagged with the simulation step it belongs to and its
// index in that step. After the last datagram of a step the peer sends an end
// frame whose index is the number of data frames of that step. A receiver
// takes a step only once it has the end frame and every data frame, and takes
// the datagrams in index order, whatever order UDP brought them in. That is
// what makes V2X a part of the deterministic step: what a decision at step t
// reads does not depend on when a datagram arrived.
//
//   uint32 magic = 0x54534443 ("CDST")  uint8 version = 1  uint8 kind (0 data, 1 end)
//   uint16 reserved = 0  float64 step [s]  uint32 index  payload (data frames only)
// little-endian, 20 bytes of header. ROS-free.

// STL
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace coopdrive {
namespace v2x {

constexpr std::uint32_t kStepFrameMagic = 0x54534443u;
constexpr std::uint8_t kStepFrameVersion = 1;
constexpr std::size_t kStepFrameHeader = 20;  ///< [bytes]

enum class FrameKind : std::uint8_t { kData = 0, kEnd = 1 };

struct StepFrame {
  double step = 0.0;          ///< [s] the simulation step the datagram belongs to
  FrameKind kind = FrameKind::kData;
  std::uint32_t index = 0;    ///< data: its place in the step (0, 1, ...); end: the step's number of data frames
  std::vector<std::uint8_t> payload;  ///< the datagram (data frames); empty for an end frame
};

/// @throws std::invalid_argument if the step is not finite or an end frame has a payload
std::vector<std::uint8_t> encodeFrame(const StepFrame& f);
/// The frames of one step: its datagrams as data frames 0..n-1, then the end frame (n).
std::vector<std::vector<std::uint8_t>> encodeStep(double step, const std::vector<std::vector<std::uint8_t>>& datagrams);
/// Whether the bytes start with the frame magic (a datagram of the step carrier, not a bare one).
bool isStepFrame(const std::uint8_t* data, std::size_t size);
/// nullopt: not a frame, or a malformed one (short, wrong version or kind, non-finite step, an end frame with a payload).
std::optional<StepFrame> decodeFrame(const std::uint8_t* data, std::size_t size);

/// One peer's steps, put together from its frames in any arrival order.
/// Steps are taken in order; a frame of a step already taken is late and dropped.
class StepAssembler {
 public:
  enum class Added { kNew, kDuplicate, kLate };
  Added add(const StepFrame& f);
  /// Whether step `t` can be taken: its end frame and all of its data frames
  /// are here, or the peer has already ended a later step (then what is
  /// missing of `t` is lost: counted by take()).
  bool complete(double t) const;
  /// Step t's datagrams in index order (the ones that came), and forgets every
  /// step up to t. Missing data frames count as lost.
  std::vector<std::vector<std::uint8_t>> take(double t);
  /// The last step taken (-inf before the first).
  double taken() const { return taken_; }
  /// The earliest step not taken whose end frame is here (nullopt: none).
  std::optional<double> earliestEnded() const;
  /// Whether the peer has sent the end frame of `t` (complete or not).
  bool ended(double t) const;
  std::uint64_t lost() const { return lost_; }
  std::uint64_t late() const { return late_; }
  std::uint64_t duplicates() const { return duplicates_; }

 private:
  struct Step {
    double t = 0.0;  ///< [s] as the frames carry it
    std::map<std::uint32_t, std::vector<std::uint8_t>> data;
    std::optional<std::uint32_t> count;
  };
  static long long key(double t);  ///< the step in microseconds: equal steps, equal keys
  std::map<long long, Step> steps_;
  double taken_ = -1e300;
  std::uint64_t lost_ = 0, late_ = 0, duplicates_ = 0;
};

}  // namespace v2x
}  // namespace coopdrive
