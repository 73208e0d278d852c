#include "coopdrive/v2x/messages.hpp"

namespace coopdrive {
namespace v2x {

bool GlosaAdvice::operator==(const GlosaAdvice& o) const {
  return timestamp == o.timestamp && intersection_id == o.intersection_id && ingress_lane == o.ingress_lane &&
         egress_lanes == o.egress_lanes && phase == o.phase && min_end_time == o.min_end_time &&
         likely_end_time == o.likely_end_time && max_end_time == o.max_end_time && confidence == o.confidence &&
         stop_line_x == o.stop_line_x && stop_line_y == o.stop_line_y && zones == o.zones && signer == o.signer;
}
bool LaneAdvice::operator==(const LaneAdvice& o) const {
  return timestamp == o.timestamp && intersection_id == o.intersection_id && ingress_lane == o.ingress_lane &&
         target_lane == o.target_lane && trigger_distance == o.trigger_distance &&
         threshold_distance == o.threshold_distance;
}
bool PlatoonMessage::operator==(const PlatoonMessage& o) const {
  return timestamp == o.timestamp && sender_id == o.sender_id && platoon_id == o.platoon_id && role == o.role &&
         position == o.position && predecessor == o.predecessor && follower == o.follower &&
         distance_state == o.distance_state && x == o.x && y == o.y && speed == o.speed && accel == o.accel &&
         time_gap == o.time_gap && trajectory == o.trajectory;
}
bool Cam::operator==(const Cam& o) const {
  return timestamp == o.timestamp && sender_id == o.sender_id && x == o.x && y == o.y && heading == o.heading &&
         speed == o.speed && accel == o.accel && length == o.length && width == o.width &&
         route_ahead == o.route_ahead && platoon_capable == o.platoon_capable &&
         platoon_desire == o.platoon_desire && lane_change == o.lane_change;
}

}  // namespace v2x
}  // namespace coopdrive
