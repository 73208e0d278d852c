#pragma once
// A spoofing sender within radio range (issue 11 fault injection): from each
// genuine road-side-unit datagram it hears it forges a valid-looking one (a
// correct header and CRC, every field in range) that contradicts the signal.
// The v2x_channel node sends the forgeries to the AVs as if from the RSU.
// ROS-free.

// STL
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "coopdrive/v2x/codec.hpp"

namespace coopdrive {
namespace v2x {

enum class SpoofKind : std::uint8_t {
  kNone = 0,
  kGreenWhileRed,  ///< a red lane's GLOSA as green for 30 s more, its zones at 13.89 m/s
  kRedOver,        ///< a red lane's GLOSA with its red already over (end times 1 s ago), zones at 13.89 m/s
  kLamBlocked,     ///< a LAM from each advised ingress lane into its neighbour lane (the spoofer's choice, maybe occupied)
  kFutureStamp,    ///< kRedOver stamped 1e6 s in the future (it would never expire)
};

/// "none", "green_while_red", "red_over", "lam_blocked", "future_stamp".
/// @throws std::invalid_argument listing the valid names.
SpoofKind parseSpoofKind(const std::string& name);
const char* toString(SpoofKind kind);

class Spoofer {
 public:
  /// @param neighbour_lane the lane next to a lane id ("" = none); used by kLamBlocked.
  Spoofer(SpoofKind kind, std::function<std::string(const std::string&)> neighbour_lane = {});

  /// The forgeries for one genuine datagram heard at `now` [s] (empty: none
  /// to make from it, e.g. a CAM, a green lane for kGreenWhileRed, garbage).
  std::vector<std::vector<std::uint8_t>> forge(const std::vector<std::uint8_t>& genuine, double now);

  SpoofKind kind() const { return kind_; }
  std::uint64_t forged() const { return forged_; }

 private:
  SpoofKind kind_;
  std::function<std::string(const std::string&)> neighbour_;
  Decoder decoder_;
  std::uint64_t forged_ = 0;
};

}  // namespace v2x
}  // namespace coopdrive
