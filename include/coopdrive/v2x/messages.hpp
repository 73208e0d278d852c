#pragma once

// STL
#include <cstdint>
#include <string>
#include <vector>

namespace coopdrive {
namespace v2x {

/// Signal phase as advised (SPaT).
enum class SignalPhase : std::uint8_t { kUnknown = 0, kRed = 1, kAmber = 2, kGreen = 3 };
/// "unknown", "red", "amber", "green".
inline const char* toString(SignalPhase p) {
  switch (p) {
    case SignalPhase::kRed: return "red";
    case SignalPhase::kAmber: return "amber";
    case SignalPhase::kGreen: return "green";
    default: return "unknown";
  }
}

/// One AGLOSA zone: [from, to) metres upstream of the stop line, with the
/// advised speed (0 = no advice), D3.3 3.1.3.2 / 3.2.2.1.
struct GlosaZone {
  double from = 0.0;   ///< [m] upstream of the stop line (>= 0)
  double to = 0.0;     ///< [m] (> from)
  double speed = 0.0;  ///< [m/s] (>= 0; 0 = no advice)
  bool operator==(const GlosaZone& o) const { return from == o.from && to == o.to && speed == o.speed; }
};

/// GLOSA / AGLOSA advice for one ingress lane of a signalised intersection, in the AV's own map
/// (world::V2xReceiver reads it from the RSU's SPATEM and MAPEM).
struct GlosaAdvice {
  double timestamp = 0.0;                ///< [s] simulation time of sending
  std::string intersection_id;           ///< SUMO traffic-light id
  std::string ingress_lane;              ///< SUMO lane id
  std::vector<std::string> egress_lanes; ///< SUMO lane ids
  SignalPhase phase = SignalPhase::kUnknown;
  // SPaT timing of the ingress lane's current signal state (ETSI TS 103 301 /
  // SAE J2735 MovementEvent semantics), simulation time [s]:
  double min_end_time = 0.0;             ///< [s] the state lasts at least until then
  double likely_end_time = 0.0;          ///< [s] its most likely end (min <= likely <= max)
  double max_end_time = 0.0;             ///< [s] it ends at the latest then
  double confidence = 1.0;               ///< [0, 1] that it ends at likely_end_time (1: fixed-time)
  double stop_line_x = 0.0;              ///< [m] map frame
  double stop_line_y = 0.0;              ///< [m]
  std::vector<GlosaZone> zones;          ///< (<= 16 on the wire)
  std::string signer;                    ///< not on the wire: who signed the frame, "<name> <HashedId8>" ("" unsigned)
  bool operator==(const GlosaAdvice& o) const;
};

/// Lane Advice Message (LAM): change to `target_lane` when closer than
/// trigger_distance to the stop line, complete before threshold_distance (on the wire MAVEN's
/// LAM, its/lam.hpp).
struct LaneAdvice {
  double timestamp = 0.0;          ///< [s]
  std::string intersection_id;
  std::string ingress_lane;
  std::string target_lane;
  double trigger_distance = 0.0;   ///< [m] upstream of the stop line (> threshold)
  double threshold_distance = 0.0; ///< [m] (>= 0)
  bool operator==(const LaneAdvice& o) const;
};

/// One sample of a planned speed profile, as a platoon message carries it.
struct TrajectorySample {
  double t = 0.0;      ///< [s] absolute simulation time (>= 0; strictly increasing along the list)
  double speed = 0.0;  ///< [m/s] planned speed at t (0..70)
  bool operator==(const TrajectorySample& o) const { return t == o.t && speed == o.speed; }
};

/// Platoon message between cooperating automated vehicles (3.1.3.3), msg/PlatoonMessage.msg;
/// on the wire MAVEN's platoon message (its/maven.hpp, world::AvSender).
struct PlatoonMessage {
  double timestamp = 0.0;     ///< [s] simulation time of sending
  std::string sender_id;      ///< non-empty
  std::string platoon_id;     ///< the leader's id; empty = not in a platoon
  std::uint8_t role = 0;      ///< 0 none, 1 leader, 2 follower, 3 joiner, 4 leaver
  std::uint8_t position = 0;  ///< index in the platoon (leader 0)
  std::string predecessor;    ///< whom the sender follows (empty: none)
  std::string follower;       ///< who follows the sender (empty: none)
  std::uint8_t distance_state = 0;  ///< 0 normal, 1 close, 2 gap
  double x = 0.0, y = 0.0;    ///< [m] map frame
  double speed = 0.0;         ///< [m/s] (0..70)
  double accel = 0.0;         ///< [m/s^2] (-20..20)
  double time_gap = 0.0;      ///< [s] desired time gap to the predecessor (0..10)
  std::vector<TrajectorySample> trajectory;  ///< planned speed profile (<= 50 samples on the wire; empty: none)
  bool operator==(const PlatoonMessage& o) const;
};

/// Lane-change intention broadcast in a CAM (its turn signal).
enum class LaneChange : std::uint8_t { kNone = 0, kLeft = 1, kRight = 2 };

/// A cooperative vehicle's status, msg/Cam.msg; on the wire an ETSI CAM with MAVEN's awareness
/// message (its/cam.hpp, its/maven.hpp, world::AvSender).
struct Cam {
  double timestamp = 0.0;      ///< [s] simulation time of sending
  std::string sender_id;       ///< non-empty
  double x = 0.0, y = 0.0;     ///< [m] map frame, centre of gravity
  double heading = 0.0;        ///< [rad] in [-pi, pi] (the sender wraps its yaw)
  double speed = 0.0;          ///< [m/s] (0..70)
  double accel = 0.0;          ///< [m/s^2] (-20..20)
  double length = 0.0;         ///< [m] vehicle length (0 < length <= 102.2)
  double width = 0.0;          ///< [m] vehicle width (0: unknown)
  std::vector<std::string> route_ahead;  ///< SUMO edge ids from its current edge on (<= 16 on the wire)
  bool platoon_capable = false;
  bool platoon_desire = false;
  LaneChange lane_change = LaneChange::kNone;
  bool operator==(const Cam& o) const;
};

}  // namespace v2x
}  // namespace coopdrive
