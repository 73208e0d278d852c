#include "coopdrive/common/run_config.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace coopdrive {
namespace common {

V2xConfig readV2xConfig(const ParamSource& p) {
  V2xConfig c;
  c.port_base = p.integer("port_base");
  c.poll_period = p.number("poll_period");
  c.step_frame_wait = p.number("step_frame_wait");
  c.cam_rate = p.number("cam_rate");
  c.cam.heading_deg = p.number("cam/heading_deg");
  c.cam.position_m = p.number("cam/position_m");
  c.cam.speed_mps = p.number("cam/speed_mps");
  c.cam.min_interval_s = p.number("cam/min_interval_s");
  c.cam.max_interval_s = p.number("cam/max_interval_s");
  c.platoon_rate = p.number("platoon_rate");
  c.green_horizon = p.number("green_horizon");
  c.arrival_delay = p.number("arrival_delay");
  c.prediction_tolerance = p.number("prediction_tolerance");
  c.channel.range = p.number("channel/range");
  c.channel.rsu_range = p.number("channel/rsu_range");
  c.channel.latency = p.number("channel/latency");
  c.channel.jitter = p.number("channel/jitter");
  c.channel.loss = p.number("channel/loss");
  c.channel.duplicate = p.number("channel/duplicate");
  c.channel.duplicate_delay = p.number("channel/duplicate_delay");
  c.channel.reorder = p.number("channel/reorder");
  c.channel.reorder_delay = p.number("channel/reorder_delay");
  c.channel.corrupt = p.number("channel/corrupt");
  c.channel.spoof = p.text("channel/spoof");
  c.max_future_skew = p.number("max_future_skew");
  c.its.rsu_station_id = p.integer("its/rsu_station_id");
  c.its.av_station_id_base = p.integer("its/av_station_id_base");
  c.its.mapem_interval = p.number("its/mapem_interval");
  c.its.utc_second_of_hour_at_zero = p.number("its/utc_second_of_hour_at_zero");
  c.its.origin_latitude = p.number("its/origin_latitude");
  c.its.origin_longitude = p.number("its/origin_longitude");
  c.its.match.max_mean_distance = p.number("its/match/max_mean_distance");
  c.its.match.max_end_distance = p.number("its/match/max_end_distance");
  c.its.match.max_heading = p.number("its/match/max_heading");
  c.its.match.ambiguity_margin = p.number("its/match/ambiguity_margin");
  c.its.match.search_radius = p.number("its/match/search_radius");
  c.its.match.max_rotation = p.number("its/match/max_rotation");
  c.its.match.max_shift = p.number("its/match/max_shift");
  c.its.match.fit_iterations = p.integer("its/match/fit_iterations");
  c.security.enabled = p.boolean("security/enabled");
  c.security.certificate_interval = p.number("security/certificate_interval");
  c.security.max_age = p.number("security/max_age");
  c.security.replay_window = p.number("security/replay_window");
  c.security.validity_hours = p.integer("security/validity_hours");
  const auto positive = [](double x, const char* name) {
    if (!(x > 0.0) || !std::isfinite(x))
      throw std::invalid_argument(std::string("v2x.yaml: security/") + name + " must be > 0, got " + std::to_string(x));
  };
  positive(c.security.certificate_interval, "certificate_interval [s]");
  positive(c.security.max_age, "max_age [s]");
  positive(c.security.replay_window, "replay_window [s]");
  // A replay within ±max_age of its generation must still find the original in the window.
  if (c.security.replay_window < 2.0 * c.security.max_age)
    throw std::invalid_argument("v2x.yaml: security/replay_window must be >= 2 * security/max_age [s], got " +
                                std::to_string(c.security.replay_window) + " < 2 * " + std::to_string(c.security.max_age));
  if (c.security.validity_hours < 1 || c.security.validity_hours > 65535)
    throw std::invalid_argument("v2x.yaml: security/validity_hours must be 1..65535 [h], got " +
                                std::to_string(c.security.validity_hours));
  return c;
}

RouteConfig readRouteConfig(const ParamSource& p) {
  RouteConfig c;
  c.route_resolution = p.number("route_resolution");
  c.route_smoothing = p.integer("route_smoothing");
  c.republish_period = p.number("republish_period");
  return c;
}

BridgeConfig readBridgeConfig(const ParamSource& p) {
  BridgeConfig c;
  c.sensor_range = p.number("sensor_range");
  c.lockstep_timeout = p.number("lockstep_timeout");
  c.insertion_timeout = p.number("insertion_timeout");
  c.lane_half_width = p.number("lane_half_width");
  c.arrival_margin = p.number("arrival_margin");
  c.headway_floor = p.number("headway_floor");
  c.safety_braking_window = p.number("safety_braking_window");
  c.headway_grace = p.number("headway_grace");
  c.contact_range = p.number("contact_range");
  c.contact_tolerance = p.number("contact_tolerance");
  return c;
}

LockstepConfig readLockstepConfig(const ParamSource& p) {
  LockstepConfig c;
  c.lockstep = p.boolean("lockstep");
  c.lockstep_solve_limit = p.number("lockstep_solve_limit");
  return c;
}

namespace {
template <class Read>
void checkFile(const std::string& path, Read read) {
  const YamlParamSource src(path);
  read(src);
  src.checkKnown();
}
}  // namespace

void checkRosparamFiles(const std::string& config_dir) {
  checkFile(config_dir + "/v2x.yaml", readV2xConfig);
  checkFile(config_dir + "/route.yaml", readRouteConfig);
  checkFile(config_dir + "/sumo_bridge.yaml", readBridgeConfig);
  checkFile(config_dir + "/lockstep.yaml", readLockstepConfig);
}

}  // namespace common
}  // namespace coopdrive
