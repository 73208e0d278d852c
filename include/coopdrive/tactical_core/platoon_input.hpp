#pragma once
// What the platoon logic (coopdrive/platoon) takes each cycle, built from the
// world model and the V2V messages received (ROS-free; the tactical_decision
// node copies its messages into the structs below). The geometry -- the gap
// along the ego's route, the same lane, the route shared ahead -- comes from
// the ego's own map and sensors, not from what the other vehicle says.

// STL
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "coopdrive/platoon/platoon.hpp"
#include "coopdrive/world/world_model.hpp"

namespace coopdrive {
namespace tactical {

/// A received CAM (msg/Cam.msg).
struct CamInfo {
  std::string id;
  double stamp = 0.0;  ///< [s] the sender's timestamp
  bool capable = false, desire = false;
  double speed = 0.0, accel = 0.0;
  std::vector<std::string> route_ahead;  ///< edges from its current edge on
};

/// A received platoon message (msg/PlatoonMessage.msg).
struct PlatoonInfo {
  std::string id;
  double stamp = 0.0;  ///< [s]
  std::string platoon_id, predecessor, follower;
  platoon::Role role = platoon::Role::kNone;
  std::uint8_t position = 0;
  platoon::DistanceState distance = platoon::DistanceState::kNormal;
  std::vector<platoon::TrajectorySample> trajectory;
};

/// The ego's own part of the input.
struct PlatoonEgo {
  std::string id;
  bool capable = false, desire = false;
  bool has_trajectory = false;
  double merge_margin = 0.0;  ///< [m] a merger up to this far beyond the predecessor's rear still counts
};

/// The edge a lane id belongs to (SUMO: "<edge>_<index>"; internal ":<junction>_<i>_<j>").
std::string edgeOfLane(const std::string& lane);

/// The platoon logic's Input for this cycle, on the route variant `route_lane`
/// the ego follows: a Peer per fresh CAM (its gap from the object the sensors
/// see with the same id, NaN if none), the mergers (a non-member on the
/// neighbouring lane blinking towards the ego's lane ahead of the ego, or a
/// non-member already in the lane between the ego and its predecessor).
platoon::Input buildPlatoonInput(world::WorldModel& w, const std::string& route_lane, const PlatoonEgo& ego,
                                 const std::map<std::string, CamInfo>& cams,
                                 const std::map<std::string, PlatoonInfo>& messages,
                                 const std::string& predecessor);

/// [m] of route the ego and a vehicle with `route_ahead` share, from the
/// farther of the two along the ego's route (`ego_s`, `other_s`), to the end
/// of the last common edge (capped by the ego's route end); 0 if the other's
/// current edge is not on the ego's route ahead.
double commonRoute(const map::Route& ego_route, double ego_s, double other_s,
                   const std::vector<std::string>& route_ahead);

}  // namespace tactical
}  // namespace coopdrive
