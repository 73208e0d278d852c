#pragma once
// The config files loaded as ROS parameters (rosparam load in launch/*.launch): one
// reader each, which is the file's schema (docs/architecture.md §5.4). The nodes read
// their values through it (nodes::RosParamSource: a launch arg may override a value);
// checkRosparamFiles reads each file through it and refuses any key it does not read,
// so a misspelt key is an error naming the file, the key and the closest known one.

// STL
#include <string>

// ours
#include "coopdrive/common/param_source.hpp"

namespace coopdrive {
namespace common {

/// config/v2x.yaml (v2x_interface, v2x_channel, rsu_emulator, sumo_bridge).
struct V2xConfig {
  int port_base = 0;                 ///< [-] first UDP port of the run's block (v2x_ports.hpp)
  double poll_period = 0.0;          ///< [s] wall time
  double step_frame_wait = 0.0;      ///< [s] wall time
  double cam_rate = 0.0;             ///< [Hz]
  double platoon_rate = 0.0;         ///< [Hz]
  struct Cam {                       ///< the CAM generation rule (v2x::CamTriggerParams)
    double heading_deg = 0.0, position_m = 0.0, speed_mps = 0.0, min_interval_s = 0.0, max_interval_s = 0.0;
  } cam;
  double green_horizon = 0.0;        ///< [s]
  double arrival_delay = 0.0;        ///< [s]
  double prediction_tolerance = 0.0; ///< [s]
  struct Channel {                   ///< the radio (v2x::ChannelParams) and its faults
    double range = 0.0, rsu_range = 0.0, latency = 0.0, jitter = 0.0, loss = 0.0, duplicate = 0.0,
           duplicate_delay = 0.0, reorder = 0.0, reorder_delay = 0.0, corrupt = 0.0;
    std::string spoof;
  } channel;
  double max_future_skew = 0.0;      ///< [s]
  struct Its {                       ///< the ETSI messages (docs/v2x_wire_format.md)
    int rsu_station_id = 0;          ///< [-] ItsPduHeader.stationID of the RSU
    int av_station_id_base = 0;      ///< [-] of the AVs: this + the AV's index in scenario.yaml's avs
    double mapem_interval = 0.0;     ///< [s] simulation time between a signal's MAPEMs
    double utc_second_of_hour_at_zero = 0.0;  ///< [s] v2x::its::SpatClock
    double origin_latitude = 0.0, origin_longitude = 0.0;  ///< [degree] WGS84 of the map's (0, 0)
    struct Match {                   ///< world::MapemMatchParams
      double max_mean_distance = 0.0, max_end_distance = 0.0, max_heading = 0.0, ambiguity_margin = 0.0,
             search_radius = 0.0, max_rotation = 0.0, max_shift = 0.0;
      int fit_iterations = 0;
    } match;
  } its;
  struct Security {                  ///< signed messages (ETSI TS 103 097, docs/security.md)
    bool enabled = false;            ///< sign what is sent, verify what is received (drop what fails)
    double certificate_interval = 0.0;  ///< [s] a station's ticket in full this often, else its digest
    double max_age = 0.0;            ///< [s] generation time within ± this of the receiver's clock
    double replay_window = 0.0;      ///< [s] genuine messages remembered (the same one again: replay)
    int validity_hours = 0;          ///< [h] the run's certificates, from an hour before simulation time 0
  } security;
};
V2xConfig readV2xConfig(const ParamSource& p);

/// config/route.yaml (every node that builds the AV's route, and the waiting ones).
struct RouteConfig {
  double route_resolution = 0.0;  ///< [m]
  int route_smoothing = 0;        ///< [-] passes
  double republish_period = 0.0;  ///< [s] wall time
};
RouteConfig readRouteConfig(const ParamSource& p);

/// config/sumo_bridge.yaml (sumo_bridge).
struct BridgeConfig {
  double sensor_range = 0.0, lockstep_timeout = 0.0, insertion_timeout = 0.0, lane_half_width = 0.0,
         arrival_margin = 0.0, headway_floor = 0.0, safety_braking_window = 0.0, headway_grace = 0.0,
         contact_range = 0.0, contact_tolerance = 0.0;
};
BridgeConfig readBridgeConfig(const ParamSource& p);

/// config/lockstep.yaml (trajectory_planner).
struct LockstepConfig {
  bool lockstep = true;
  double lockstep_solve_limit = 0.0;  ///< [s] wall time
};
LockstepConfig readLockstepConfig(const ParamSource& p);

/// v2x.yaml, route.yaml, sumo_bridge.yaml and lockstep.yaml of `config_dir`, each read by its
/// reader. @throws std::invalid_argument / std::runtime_error naming the file and the key.
void checkRosparamFiles(const std::string& config_dir);

}  // namespace common
}  // namespace coopdrive
