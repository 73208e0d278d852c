#pragma once
// The one place where the ROS messages of V2X (msg/Cam, PlatoonMessage,
// GlosaAdvice, LaneAdvice) and the v2x library's types convert into each
// other: v2x_interface (encoding, decoding) and tactical_decision (composing
// what it sends) both use it. A message's header stamp is the v2x type's
// timestamp.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <ros/time.h>

#include "coopdrive/Cam.h"
#include "coopdrive/GlosaAdvice.h"
#include "coopdrive/LaneAdvice.h"
#include "coopdrive/PlatoonMessage.h"
#include "coopdrive/v2x/messages.hpp"

namespace coopdrive {
namespace nodes {

inline v2x::Cam fromMsg(const coopdrive::Cam& m, const std::string& sender) {
  v2x::Cam c;
  c.timestamp = m.header.stamp.toSec();
  c.sender_id = sender;
  c.x = m.x;
  c.y = m.y;
  c.heading = std::atan2(std::sin(m.heading), std::cos(m.heading));  // the wire takes [-pi, pi]
  c.speed = m.speed;
  c.accel = m.accel;
  c.length = m.length;
  c.width = m.width;
  c.route_ahead = m.route_ahead;  // the sender cuts it to the wire's 16, the nearest first
  c.platoon_capable = m.platoon_capable;
  c.platoon_desire = m.platoon_desire;
  c.lane_change = static_cast<v2x::LaneChange>(m.lane_change);  // > 2: the sender refuses it
  return c;
}
inline coopdrive::Cam toMsg(const v2x::Cam& c) {
  coopdrive::Cam o;
  o.header.stamp = ros::Time(c.timestamp);
  o.sender_id = c.sender_id;
  o.x = c.x;
  o.y = c.y;
  o.heading = c.heading;
  o.speed = c.speed;
  o.accel = c.accel;
  o.length = c.length;
  o.width = c.width;
  o.route_ahead = c.route_ahead;
  o.platoon_capable = c.platoon_capable;
  o.platoon_desire = c.platoon_desire;
  o.lane_change = static_cast<std::uint8_t>(c.lane_change);
  return o;
}
/// @throws std::invalid_argument if the trajectory's two arrays differ in length
inline v2x::PlatoonMessage fromMsg(const coopdrive::PlatoonMessage& m, const std::string& sender) {
  if (m.trajectory_t.size() != m.trajectory_speed.size())
    throw std::invalid_argument("trajectory_t has " + std::to_string(m.trajectory_t.size()) +
                                " samples, trajectory_speed " + std::to_string(m.trajectory_speed.size()));
  v2x::PlatoonMessage p;
  p.timestamp = m.header.stamp.toSec();
  p.sender_id = sender;
  p.platoon_id = m.platoon_id;
  p.role = m.role;
  p.position = m.position;
  p.predecessor = m.predecessor;
  p.follower = m.follower;
  p.distance_state = m.distance_state;
  p.x = m.x;
  p.y = m.y;
  p.speed = m.speed;
  p.accel = m.accel;
  p.time_gap = m.time_gap;
  // The sender cuts it to the wire's 50 samples, the nearest first.
  for (std::size_t k = 0; k < m.trajectory_t.size(); ++k) p.trajectory.push_back({m.trajectory_t[k], m.trajectory_speed[k]});
  return p;
}
inline coopdrive::PlatoonMessage toMsg(const v2x::PlatoonMessage& p) {
  coopdrive::PlatoonMessage o;
  o.header.stamp = ros::Time(p.timestamp);
  o.sender_id = p.sender_id;
  o.platoon_id = p.platoon_id;
  o.role = p.role;
  o.position = p.position;
  o.predecessor = p.predecessor;
  o.follower = p.follower;
  o.distance_state = p.distance_state;
  o.x = p.x;
  o.y = p.y;
  o.speed = p.speed;
  o.accel = p.accel;
  o.time_gap = p.time_gap;
  for (const v2x::TrajectorySample& q : p.trajectory) {
    o.trajectory_t.push_back(q.t);
    o.trajectory_speed.push_back(q.speed);
  }
  return o;
}
inline coopdrive::GlosaAdvice toMsg(const v2x::GlosaAdvice& g) {
  coopdrive::GlosaAdvice o;
  o.header.stamp = ros::Time(g.timestamp);
  o.intersection_id = g.intersection_id;
  o.ingress_lane = g.ingress_lane;
  o.egress_lanes = g.egress_lanes;
  o.phase = static_cast<std::uint8_t>(g.phase);
  o.min_end_time = g.min_end_time;
  o.likely_end_time = g.likely_end_time;
  o.max_end_time = g.max_end_time;
  o.confidence = g.confidence;
  o.stop_line_x = g.stop_line_x;
  o.stop_line_y = g.stop_line_y;
  o.signer = g.signer;
  for (const auto& z : g.zones) {
    coopdrive::GlosaZone q;
    q.from = z.from;
    q.to = z.to;
    q.speed = z.speed;
    o.zones.push_back(q);
  }
  return o;
}
inline coopdrive::LaneAdvice toMsg(const v2x::LaneAdvice& l) {
  coopdrive::LaneAdvice o;
  o.header.stamp = ros::Time(l.timestamp);
  o.intersection_id = l.intersection_id;
  o.ingress_lane = l.ingress_lane;
  o.target_lane = l.target_lane;
  o.trigger_distance = l.trigger_distance;
  o.threshold_distance = l.threshold_distance;
  return o;
}

}  // namespace nodes
}  // namespace coopdrive
