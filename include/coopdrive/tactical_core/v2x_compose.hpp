#pragma once
// What the tactical decision sends over V2X each cycle (docs/platoon.md):
// the AV's CAM and, while it is FORMING, IN_PLATOON or LEAVING, its platoon
// message with its planned speed profile. ROS-free; the tactical_decision node
// copies them into msg/Cam.msg and msg/PlatoonMessage.msg, and v2x_interface
// decides which CAMs go out (v2x::CamTrigger).

// STL
#include <optional>
#include <string>
#include <vector>

#include "coopdrive/dmm/state.hpp"
#include "coopdrive/platoon/platoon.hpp"
#include "coopdrive/v2x/messages.hpp"

namespace coopdrive {
namespace tactical {

/// The ego's state this cycle (msg/VehicleState.msg).
struct EgoKinematics {
  double t = 0.0;           ///< [s] simulation time (the messages' timestamp)
  double x = 0.0, y = 0.0;  ///< [m] map frame
  double yaw = 0.0;         ///< [rad]
  double speed = 0.0;       ///< [m/s]
  double long_accel = 0.0;  ///< [m/s^2]
};

/// The ego's route edges ahead for its CAM (`route_ahead`): from the edge of
/// the lane it is on; on a junction's internal lane (not a route edge) from
/// the route edge after the last one it was on. Stateful (that last edge).
class RouteAhead {
 public:
  /// @param max_edges at most this many (tactical.yaml platoon.route_ahead_edges; [1, 16], the wire's limit)
  /// @throws std::invalid_argument if max_edges is outside [1, 16]
  RouteAhead(std::vector<std::string> route_edges, int max_edges);
  std::vector<std::string> from(const std::string& lane);

 private:
  std::vector<std::string> route_;
  int max_edges_;
  std::string last_edge_;
};

/// What the CAM says beyond the kinematics.
struct CamIdentity {
  std::string id;
  double length = 0.0;  ///< [m]
  double width = 0.0;   ///< [m]
  bool capable = false, desire = false;
};

/// The AV's CAM this cycle: its kinematics (speed >= 0; heading = yaw as is:
/// v2x_interface wraps it for the wire), the route ahead, the platoon flags
/// and the turn signal of a DMM lane change.
v2x::Cam composeCam(const EgoKinematics& s, const CamIdentity& who, std::vector<std::string> route_ahead,
                    dmm::State manoeuvre);

/// Its planned speed profile from `now` on: the finite samples at or after
/// now, at most `max_samples` of them evenly picked (the first and the last
/// kept), speeds clamped at >= 0.
std::vector<v2x::TrajectorySample> trajectoryAhead(const std::vector<v2x::TrajectorySample>& planned, double now,
                                                   int max_samples);

/// The AV's platoon message this cycle, none while NOT_IN_PLATOON; with the
/// planned speed profile (trajectoryAhead) when po.message is
/// PLATOON_WITH_TRAJECTORY. Speed >= 0, time gap = the headway target.
std::optional<v2x::PlatoonMessage> composePlatoonMessage(const EgoKinematics& s, const std::string& id,
                                                         const platoon::Output& po,
                                                         const std::vector<v2x::TrajectorySample>& planned,
                                                         int max_samples);

}  // namespace tactical
}  // namespace coopdrive
