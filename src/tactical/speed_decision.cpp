#include "coopdrive/tactical/speed_decision.hpp"
#include "coopdrive/common/vehicle_config.hpp"
#include "coopdrive/common/param_check.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coopdrive/common/jerk_limited.hpp"
#include "coopdrive/common/yaml.hpp"

namespace coopdrive {
namespace tactical {

namespace {
const common::ParamCheck check("SpeedParams");
}  // namespace

void SpeedParams::validate() const {
  check(max_lateral_accel > 0.0, "max_lateral_accel", "must be > 0", max_lateral_accel);
  check(curvature_lookahead >= 0.0, "curvature_lookahead", "must be >= 0", curvature_lookahead);
  check(curvature_step > 0.0, "curvature_step", "must be > 0", curvature_step);
  check(comfort_decel > 0.0, "comfort_decel", "must be > 0", comfort_decel);
  check(time_headway > 0.0, "time_headway", "must be > 0", time_headway);
  check(standstill_gap >= 0.0, "standstill_gap", "must be >= 0", standstill_gap);
  check(headway_gain > 0.0, "headway_gain", "must be > 0", headway_gain);
  check(lane_half_width > 0.0, "lane_half_width", "must be > 0", lane_half_width);
  check(front_range > 0.0, "front_range", "must be > 0", front_range);
  check(stop_decel > 0.0, "stop_decel", "must be > 0", stop_decel);
  check(max_stop_decel >= stop_decel, "max_stop_decel", "must be >= stop_decel", max_stop_decel);
  check(stop_jerk > 0.0, "stop_jerk", "must be > 0", stop_jerk);
  check(stop_margin >= 0.0, "stop_margin", "must be >= 0", stop_margin);
  check(advice_timeout > 0.0, "advice_timeout", "must be > 0", advice_timeout);
  check(red_end_margin >= 0.0 && red_end_margin < advice_timeout, "red_end_margin", "must be >= 0 and < advice_timeout",
        red_end_margin);
  check(glosa_arrival_margin > 0.0, "glosa_arrival_margin", "must be > 0", glosa_arrival_margin);
  check(leader_decel > 0.0, "leader_decel", "must be > 0", leader_decel);
  check(follow_stop_decel > 0.0, "follow_stop_decel", "must be > 0", follow_stop_decel);
}

SpeedParams loadSpeedParams(const std::string& path) {
  using common::requireValue;
  const YAML::Node n = common::requireNode(common::loadYamlFile(path), "speed", path);
  const std::string c = path + ":speed";
  common::KnownKeys known(n, c);  // a key not read below is refused (did you mean ...)
  SpeedParams p;
  // The limits the planner applies as well: vehicle.yaml beside this file.
  const common::DrivingLimits limits = common::vehicleConfigBeside(path).limits;
  p.max_lateral_accel = limits.lateral_accel;
  p.curvature_lookahead = requireValue<double>(n, "curvature_lookahead", c);
  p.curvature_step = requireValue<double>(n, "curvature_step", c);
  p.comfort_decel = requireValue<double>(n, "comfort_decel", c);
  p.time_headway = requireValue<double>(n, "time_headway", c);
  p.standstill_gap = requireValue<double>(n, "standstill_gap", c);
  p.headway_gain = requireValue<double>(n, "headway_gain", c);
  p.lane_half_width = requireValue<double>(n, "lane_half_width", c);
  p.front_range = requireValue<double>(n, "front_range", c);
  p.stop_decel = limits.stop_decel;
  p.max_stop_decel = requireValue<double>(n, "max_stop_decel", c);
  p.stop_jerk = limits.jerk;
  p.stop_margin = requireValue<double>(n, "stop_margin", c);
  p.advice_timeout = requireValue<double>(n, "advice_timeout", c);
  p.glosa_arrival_margin = requireValue<double>(n, "glosa_arrival_margin", c);
  p.red_end_margin = requireValue<double>(n, "red_end_margin", c);
  p.leader_decel = requireValue<double>(n, "leader_decel", c);
  p.follow_stop_decel = requireValue<double>(n, "follow_stop_decel", c);
  known.check();
  return common::validatedFrom(path, p);
}

bool CrossingMemory::update(const std::string& line_key, double line_s, double front_s, bool observed_red) {
  if (line_key != key_) {
    key_ = line_key;
    crossed_ = on_green_ = false;
  }
  if (!crossed_ && front_s >= line_s) {
    crossed_ = true;
    on_green_ = !observed_red;
  }
  if (front_s < line_s) crossed_ = on_green_ = false;  // back behind it (a new approach)
  return crossed_ && on_green_;
}

const char* toString(SpeedSource s) {
  switch (s) {
    case SpeedSource::kSpeedLimit: return "speed_limit";
    case SpeedSource::kAglosa: return "aglosa";
    case SpeedSource::kLateralComfort: return "lateral_comfort";
    case SpeedSource::kHeadway: return "headway";
    case SpeedSource::kMerging: return "merging";
    case SpeedSource::kPlatoon: return "platoon";
    case SpeedSource::kStopPoint: return "stop_point";
    case SpeedSource::kObstacleStop: return "obstacle_stop";
    case SpeedSource::kDestination: return "destination";
  }
  return "?";
}

SpeedDecider::SpeedDecider(const SpeedParams& params) : p_(params) { p_.validate(); }

SpeedDecision SpeedDecider::decide(const common::ReferencePath& path, double ego_s, double ego_speed,
                                   double ego_length, const std::vector<RouteObject>& objects,
                                   double front_offset, const StopLineInput* stop,
                                   const CooperativeSpeeds& coop, const ManoeuvreStop& manoeuvre) const {
  SpeedDecision d;
  d.speed_limit = path.speedLimit(ego_s);
  // Lateral comfort (3.1.3.2): v^2 |kappa| <= a_lat at every point ahead,
  // reachable from here with the comfortable deceleration.
  d.comfort_speed = d.speed_limit;
  for (double ds = 0.0; ds <= p_.curvature_lookahead; ds += p_.curvature_step) {
    const double s = std::min(ego_s + ds, path.length());
    const double k = std::abs(path.centreLine().curvature(s));
    if (k < 1e-6) continue;
    const double v_curve = std::sqrt(p_.max_lateral_accel / k);
    d.comfort_speed = std::min(d.comfort_speed, std::sqrt(v_curve * v_curve + 2.0 * p_.comfort_decel * ds));
  }
  // Front vehicle in the ego lane: keep the time headway (gap = s0 + T v).
  double best_gap = p_.front_range;
  const RouteObject* front = nullptr;
  for (const RouteObject& o : objects) {
    if (std::abs(o.d) > p_.lane_half_width) continue;
    const double gap = (o.s - 0.5 * o.length) - (ego_s + 0.5 * ego_length);
    if (gap < -0.5 * (o.length + ego_length) || gap > best_gap) continue;  // behind us, or too far
    best_gap = gap;
    front = &o;
  }
  if (front != nullptr) {
    d.front_id = front->id;
    d.front_gap = best_gap;
    // The platoon's headway target to its predecessor (1.5 s CLOSE, 3.0 s
    // GAP, 3.1.3.3) instead of the usual one; any other vehicle in front
    // (one that merged into the gap) keeps the usual safe headway.
    const bool platoon_front = !coop.platoon_predecessor.empty() && front->id == coop.platoon_predecessor &&
                               std::isfinite(coop.platoon_headway) && coop.platoon_headway > 0.0;
    // The platoon's spacing is a pure time headway above walking speed
    // (gap = max(s0, h v), docs/platoon.md): 1.5 s is what SUMO measures.
    const double desired_gap = platoon_front ? std::max(p_.standstill_gap, coop.platoon_headway * ego_speed)
                                             : p_.standstill_gap + p_.time_headway * ego_speed;
    d.headway_speed = std::max(0.0, front->speed + p_.headway_gain * (best_gap - desired_gap));
  }
  // The stop line ahead (3.1.3.2, 3.2.2.1): the AGLOSA zone's speed...
  const bool has_stop = stop != nullptr && stop->s > ego_s;
  const double to_line = has_stop ? stop->s - ego_s : 0.0;  // CoG to the line
  if (has_stop && stop->advice) {
    for (const auto& z : stop->zones)
      if (to_line >= z.first.first && to_line < z.first.second) d.aglosa_speed = z.second;
    // The zone's speed is for its upstream edge; deeper in the zone the car
    // keeps to the same plan: arrive glosa_arrival_margin after green starts.
    // Only with a green start to aim at: the light seen red one step longer
    // than an advice that already says green (the two arrive on separate
    // topics) must not make this ~0.
    if (d.aglosa_speed > 0.0 && stop->red && stop->green_start > 0.0 && std::isfinite(stop->green_start))
      d.aglosa_speed = std::min(d.aglosa_speed, to_line / (stop->green_start + p_.glosa_arrival_margin));
  }
  d.desired_speed = d.speed_limit;
  d.source = SpeedSource::kSpeedLimit;
  if (d.aglosa_speed > 0.0 && d.aglosa_speed < d.desired_speed) {
    d.desired_speed = d.aglosa_speed;
    d.source = SpeedSource::kAglosa;
  }
  if (d.comfort_speed < d.desired_speed) {
    d.desired_speed = d.comfort_speed;
    d.source = SpeedSource::kLateralComfort;
  }
  if (front != nullptr && d.headway_speed < d.desired_speed) {
    d.desired_speed = d.headway_speed;
    d.source = SpeedSource::kHeadway;
  }
  d.advice_rejected = d.aglosa_speed > 0.0 && front != nullptr && d.headway_speed < d.aglosa_speed;
  d.merge_speed = std::isfinite(coop.merge) ? std::max(0.0, coop.merge) : 0.0;
  d.platoon_speed = std::isfinite(coop.platoon) ? std::max(0.0, coop.platoon) : 0.0;
  if (d.merge_speed > 0.0 && d.merge_speed < d.desired_speed) {
    d.desired_speed = d.merge_speed;
    d.source = SpeedSource::kMerging;
  }
  if (d.platoon_speed > 0.0 && d.platoon_speed < d.desired_speed) {
    d.desired_speed = d.platoon_speed;
    d.source = SpeedSource::kPlatoon;
  }
  // ... and on an observed red a hard stop point (the safety invariant, see
  // the header): only an observed green, an amber too late to stop at, or a
  // front that crossed at green / amber lifts it; the advice never does.
  if (has_stop && stop->signal_known && stop->red) {
    const double stop_s = stop->s - front_offset - p_.stop_margin;
    const double room = stop_s - ego_s;
    const double front_to_line = stop->s - (ego_s + front_offset);
    const bool clear_junction = front_to_line <= 0.0 && stop->front_crossed_on_green;
    // Amber: go when the front cannot stop before the line at max_stop_decel,
    // the braking built up at stop_jerk (a stop asked for there is one the
    // planner makes only by safety braking: Bologna, amber 11.8 m ahead at
    // 8.6 m/s, 3.1 m/s^2 at once, 16 m built up at 2.5 m/s^3).
    const double stop_need = common::jerkLimitedSlowDownDistance(ego_speed, 0.0, p_.max_stop_decel, p_.stop_jerk);
    const bool amber_run = stop->amber && (front_to_line <= 0.0 || stop_need > front_to_line);
    if (!clear_junction && !amber_run) {
      d.stop_s = std::max(stop_s, ego_s);
      d.stop_speed = std::sqrt(2.0 * p_.stop_decel * std::max(0.0, room));
      // A red whose latest end is known (not amber: red follows it): the plan may
      // reach the stop point then, so the profile asks no slower than arriving
      // there at that time (D3.3 3.1.3: the feasible region defined dynamically).
      const double until = stop->red_until + p_.red_end_margin;
      if (!stop->amber && std::isfinite(until) && until > 0.0) {
        d.stop_until = until;
        d.stop_speed = std::max(d.stop_speed, std::max(0.0, room) / until);
      }
    }
  }
  if (d.stop_s >= 0.0 && d.stop_speed < d.desired_speed) {
    d.desired_speed = d.stop_speed;
    d.source = SpeedSource::kStopPoint;
  }
  // The safe distance behind the vehicle ahead (found by the regression sweep:
  // fleet_three seeds 5, 11, 17, a car cutting in 2.7-8.7 m ahead while it
  // braked into a queue at red; with only the headway speed the planner ramped
  // down at 2 m/s^2 and stood 1 m behind it). A stop point, not a speed: the
  // planner brakes as hard as the point needs, and no harder.
  if (front != nullptr) {
    const double lead_rear = front->s - 0.5 * front->length;
    const double lead_stop = lead_rear + front->speed * front->speed / (2.0 * p_.leader_decel);
    const double follow_s = lead_stop - p_.standstill_gap - front_offset;
    const double room = follow_s - ego_s;
    const bool needed = room <= 0.0 || ego_speed * ego_speed / (2.0 * room) > p_.follow_stop_decel;
    if (needed && (d.stop_s < 0.0 || follow_s < d.stop_s)) {
      d.stop_s = std::max(follow_s, ego_s);
      d.stop_until = std::numeric_limits<double>::infinity();
      d.follow_stop = true;
    }
  }
  // The DMM's stop point (STOP_AND_GO behind a static obstacle, DESTINATION):
  // the same profile and a hard stop point, the nearer of the two binding.
  if (manoeuvre.kind != ManoeuvreStop::Kind::kNone && std::isfinite(manoeuvre.front_s)) {
    const double stop_s = manoeuvre.front_s - front_offset;
    const double room = stop_s - ego_s;
    d.manoeuvre_speed = std::sqrt(2.0 * p_.stop_decel * std::max(0.0, room));
    if (d.stop_s < 0.0 || stop_s < d.stop_s) {
      d.stop_s = std::max(stop_s, ego_s);
      d.stop_until = std::numeric_limits<double>::infinity();
    }
    if (d.manoeuvre_speed < d.desired_speed) {
      d.desired_speed = d.manoeuvre_speed;
      d.source = manoeuvre.kind == ManoeuvreStop::Kind::kObstacle ? SpeedSource::kObstacleStop : SpeedSource::kDestination;
    }
  }
  return d;
}

}  // namespace tactical
}  // namespace coopdrive
