#pragma once
// Messages -> the world model's plain structs (world::WorldModel), and its
// parameters from config/tactical.yaml. Shared by tactical_decision and dmm.
#include <string>
#include <vector>

#include "coopdrive/GlosaAdvice.h"
#include "coopdrive/LaneAdvice.h"
#include "coopdrive/ObjectList.h"
#include "coopdrive/common/yaml.hpp"
#include "coopdrive/model/vehicle_geometry.hpp"
#include "coopdrive/tactical/speed_decision.hpp"
#include "coopdrive/world/world_model.hpp"

namespace coopdrive {
namespace nodes {

inline std::vector<world::Object> toWorld(const coopdrive::ObjectList& l) {
  std::vector<world::Object> v;
  v.reserve(l.objects.size());
  for (const auto& o : l.objects)
    v.push_back({o.id, o.x, o.y, o.speed, o.accel, o.length, o.lane_id, o.width,
                 o.turn_signal <= 2 ? static_cast<world::Object::Signal>(o.turn_signal) : world::Object::Signal::kNone});
  return v;
}

inline world::GlosaAdvice toWorld(const coopdrive::GlosaAdvice& m) {
  world::GlosaAdvice a;
  a.intersection_id = m.intersection_id;
  a.ingress_lane = m.ingress_lane;
  if (m.egress_lanes.size() == 1) a.egress_lane = m.egress_lanes[0];
  a.egress_lanes = m.egress_lanes;
  a.phase = m.phase <= 3 ? static_cast<v2x::SignalPhase>(m.phase) : v2x::SignalPhase::kUnknown;
  a.min_end_time = m.min_end_time;
  a.likely_end_time = m.likely_end_time;
  a.max_end_time = m.max_end_time;
  a.confidence = m.confidence;
  for (const auto& z : m.zones) a.zones.push_back({{z.from, z.to}, z.speed});
  a.stamp = m.header.stamp.toSec();
  a.signer = m.signer;
  return a;
}

inline world::LaneAdvice toWorld(const coopdrive::LaneAdvice& m) {
  return {m.intersection_id, m.ingress_lane, m.target_lane, m.trigger_distance, m.threshold_distance,
          m.header.stamp.toSec()};
}

/// The world model's parameters: the speed and path sections of config/tactical.yaml.
inline world::WorldParams loadWorldParams(const std::string& tactical_yaml, const model::VehicleGeometry& g) {
  const tactical::SpeedParams sp = tactical::loadSpeedParams(tactical_yaml);
  const YAML::Node pn = common::requireNode(common::loadYamlFile(tactical_yaml), "path", tactical_yaml);
  const std::string c = tactical_yaml + ":path";
  common::KnownKeys known(pn, c);  // a key not read below is refused (did you mean ...)
  world::WorldParams p;
  p.advice_timeout = sp.advice_timeout;
  p.lane_half_width = sp.lane_half_width;
  p.max_join_length = common::requireValue<double>(pn, "max_join_length", c);
  p.foe.min_speed = common::requireValue<double>(pn, "foe_min_speed", c);
  p.foe.range = common::requireValue<double>(pn, "foe_range", c);
  p.foe.yield_time = common::requireValue<double>(pn, "foe_yield_time", c);
  p.foe.max_stop_decel = sp.max_stop_decel;
  p.ego_length = g.length;
  p.ego_width = g.width;
  p.pass_clearance = common::requireValue<double>(pn, "pass_clearance", c);
  p.front_offset = g.front_offset;
  known.check();
  return p;
}

}  // namespace nodes
}  // namespace coopdrive
