#include "coopdrive/tactical_core/v2x_compose.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "coopdrive/tactical_core/platoon_input.hpp"

namespace coopdrive {
namespace tactical {

RouteAhead::RouteAhead(std::vector<std::string> route_edges, int max_edges)
    : route_(std::move(route_edges)), max_edges_(max_edges) {
  if (max_edges < 1 || max_edges > 16)
    throw std::invalid_argument("[RouteAhead] max_edges must be in [1, 16] (the wire format's limit): " +
                                std::to_string(max_edges));
}

std::vector<std::string> RouteAhead::from(const std::string& lane) {
  std::vector<std::string> out;
  const std::string edge = edgeOfLane(lane);
  auto it = std::find(route_.begin(), route_.end(), edge);
  if (it == route_.end()) {
    // An internal lane: the route edge after the last one passed.
    it = std::find(route_.begin(), route_.end(), last_edge_);
    if (it != route_.end()) ++it;
  } else {
    last_edge_ = edge;
  }
  for (; it != route_.end() && static_cast<int>(out.size()) < max_edges_; ++it) out.push_back(*it);
  return out;
}

v2x::Cam composeCam(const EgoKinematics& s, const CamIdentity& who, std::vector<std::string> route_ahead,
                    dmm::State manoeuvre) {
  v2x::Cam c;
  c.timestamp = s.t;
  c.sender_id = who.id;
  c.x = s.x;
  c.y = s.y;
  c.heading = s.yaw;
  c.speed = std::max(0.0, s.speed);
  c.accel = s.long_accel;
  c.length = who.length;
  c.width = who.width;
  c.route_ahead = std::move(route_ahead);
  c.platoon_capable = who.capable;
  c.platoon_desire = who.desire;
  c.lane_change = manoeuvre == dmm::State::kLeftLaneChange    ? v2x::LaneChange::kLeft
                  : manoeuvre == dmm::State::kRightLaneChange ? v2x::LaneChange::kRight
                                                              : v2x::LaneChange::kNone;
  return c;
}

std::vector<v2x::TrajectorySample> trajectoryAhead(const std::vector<v2x::TrajectorySample>& planned, double now,
                                                   int max_samples) {
  std::vector<std::size_t> ahead;
  for (std::size_t i = 0; i < planned.size(); ++i)
    if (planned[i].t >= now && std::isfinite(planned[i].t) && std::isfinite(planned[i].speed)) ahead.push_back(i);
  const std::size_t n = std::min<std::size_t>(ahead.size(), static_cast<std::size_t>(std::max(0, max_samples)));
  std::vector<v2x::TrajectorySample> out;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = ahead[n == 1 ? 0 : k * (ahead.size() - 1) / (n - 1)];
    out.push_back({planned[i].t, std::max(0.0, planned[i].speed)});
  }
  return out;
}

std::optional<v2x::PlatoonMessage> composePlatoonMessage(const EgoKinematics& s, const std::string& id,
                                                         const platoon::Output& po,
                                                         const std::vector<v2x::TrajectorySample>& planned,
                                                         int max_samples) {
  if (po.platooning == platoon::PlatooningState::kNotInPlatoon) return std::nullopt;
  v2x::PlatoonMessage pm;
  pm.timestamp = s.t;
  pm.sender_id = id;
  pm.platoon_id = po.platoon_id;
  pm.role = static_cast<std::uint8_t>(po.role);
  pm.position = po.position;
  pm.predecessor = po.predecessor;
  pm.follower = po.follower;
  pm.distance_state = static_cast<std::uint8_t>(po.distance);
  pm.x = s.x;
  pm.y = s.y;
  pm.speed = std::max(0.0, s.speed);
  pm.accel = s.long_accel;
  pm.time_gap = po.headway_target;
  if (po.message == platoon::MessageState::kPlatoonWithTrajectory)
    pm.trajectory = trajectoryAhead(planned, s.t, max_samples);
  return pm;
}

}  // namespace tactical
}  // namespace coopdrive
