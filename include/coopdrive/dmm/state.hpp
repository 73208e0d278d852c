#pragma once
// The DMM's states (D3.3 3.2.1, fig. 19) and the LAM status (3.2.2.1).
// The numeric values are fixed: they are the constants of msg/Manoeuvre.msg.

// STL
#include <cstdint>

namespace coopdrive {
namespace dmm {

/// The manoeuvre decided by the rule-based state machine (fig. 19).
enum class State : std::uint8_t {
  kLaneKeep = 0,
  kDistanceKeep = 1,
  kStopAndGo = 2,
  kLeftLaneChange = 3,
  kRightLaneChange = 4,
  kDestination = 5,
};

/// UPPER_SNAKE name ("LANE_KEEP", ...).
const char* toString(State s);

/// +1 for LEFT_LANE_CHANGE, -1 for RIGHT_LANE_CHANGE, 0 otherwise.
int changeSide(State s);

/// The status of a LAM lane-change request (3.2.2.1), as msg/Manoeuvre.msg.
enum class LamStatus : std::uint8_t {
  kNone = 0,      ///< no request for the ego's lane
  kPending = 1,   ///< requested, no safe gap yet: retried every cycle
  kAccepted = 2,  ///< T12 / T16 (...T18) condition 1 fired for it: the change runs
  kRefused = 3,   ///< the threshold distance came without a safe gap: refused for good
  kDone = 4,      ///< the change for it completed
  kAborted = 5,   ///< the change for it aborted (retried after retry_after_abort)
};

/// UPPER_SNAKE name ("NONE", "PENDING", ...).
const char* toString(LamStatus s);

}  // namespace dmm
}  // namespace coopdrive
