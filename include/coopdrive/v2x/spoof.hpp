#pragma once
// A spoofing sender within radio range (issue 11 fault injection): from each
// genuine road-side-unit frame it hears (GeoNetworking + BTP-B, issue 20) it
// forges a valid-looking one (the RSU's GN header, a SPATEM or LAM that encodes
// and decodes, every field in range) that contradicts the signal. It learns the
// junctions' lanes from the RSU's MAPEMs. The v2x_channel node sends the
// forgeries to the AVs as if from the RSU. ROS-free.

// STL
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "coopdrive/v2x/its/spat_timing.hpp"

namespace coopdrive {
namespace v2x {

enum class SpoofKind : std::uint8_t {
  kNone = 0,
  kGreenWhileRed,  ///< a SPATEM with each red signal group green for 30 s more, its zones at 13.89 m/s
  kRedOver,        ///< a SPATEM with each red group's red already over (end times 1 s ago), zones at 13.89 m/s
  kLamBlocked,     ///< for each SPATEM a LAM from every ingress lane into its neighbour of the same approach
                   ///< (the MAPEM's next lane id, else the one before: the spoofer's choice, maybe occupied)
  kFutureStamp,    ///< kRedOver stamped 1e6 s in the future (it would never expire)
};

/// "none", "green_while_red", "red_over", "lam_blocked", "future_stamp".
/// @throws std::invalid_argument listing the valid names.
SpoofKind parseSpoofKind(const std::string& name);
const char* toString(SpoofKind kind);

class Spoofer {
 public:
  /// @param clock the run's UTC clock (the forged TimeMarks and stamps)
  explicit Spoofer(SpoofKind kind, its::SpatClock clock = {});

  /// The forgeries (GN frames) for one genuine frame heard at `now` [s] (empty: none to make
  /// from it, e.g. a CAM, a MAPEM (learnt), a SPATEM without a red group for kGreenWhileRed, garbage).
  std::vector<std::vector<std::uint8_t>> forge(const std::vector<std::uint8_t>& genuine, double now);

  SpoofKind kind() const { return kind_; }
  std::uint64_t forged() const { return forged_; }

 private:
  SpoofKind kind_;
  its::SpatClock clock_;
  /// (region, id) -> ingress lanes -> their approach, from the MAPEMs heard
  std::map<std::pair<int, int>, std::map<int, int>> ingress_;
  std::uint64_t forged_ = 0;
};

}  // namespace v2x
}  // namespace coopdrive
