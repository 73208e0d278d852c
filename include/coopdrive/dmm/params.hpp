#pragma once
// Parameters of the HMETC Decision Making Module (D3.3 3.2.1), config/dmm.yaml.
// ROS-free.

// STL
#include <string>

namespace coopdrive {
namespace dmm {

/// Every threshold of the World Model Events, the gap check of fig. 20, the
/// lane-change progress, the LAM flow and the threat list (config/dmm.yaml,
/// section `dmm`). See docs/dmm.md for the reason behind each value.
struct DmmParams {
  // --- obstacle-related (own-lane leader, OLV)
  double cruise_speed = 0.0;     ///< ego set-speed cap; v_set = min(speed_limit, this) [m/s] (> 0)
  double static_speed = 0.0;     ///< the OLV is static below this speed [m/s] (> 0)
  double obstacle_range = 0.0;   ///< an OLV farther than this is no obstacle [m] (> 0)
  double slower_margin = 0.0;    ///< slower iff v_olv < v_set - this [m/s] (> faster_margin)
  double faster_margin = 0.0;    ///< faster iff v_olv >= v_set - this [m/s] (>= 0)
  double keep_standstill = 0.0;  ///< keep_distance = this + keep_time_gap * v_ego [m] (> 0)
  double keep_time_gap = 0.0;    ///< [s] (>= 0)
  // --- gap check (fig. 20) to start a change
  double gap_min = 0.0;          ///< bumper gap to LV / FV on top of the time gaps [m] (> 0)
  double gap_time_front = 0.0;   ///< LV gap >= gap_min + this * v_ego [s] (>= 0)
  double gap_time_rear = 0.0;    ///< FV gap >= gap_min + this * v_FV [s] (>= 0)
  double gap_ttc_min = 0.0;      ///< a closing LV / FV must be >= this far in time [s] (> 0)
  double olv_gap_min = 0.0;      ///< gap to the OLV needed to pull out [m] (> 0, <= stop_standoff)
  // --- lane-change progress
  double abort_decel = 0.0;      ///< LV braking harder than this aborts [m/s^2] (> 0)
  double abort_gap_min = 0.0;    ///< abort below abort_gap_min + abort_gap_time * v [m] (> 0, <= gap_min)
  double abort_gap_time = 0.0;   ///< [s] (>= 0, <= gap_time_front and gap_time_rear)
  double done_offset = 0.0;      ///< completed within this |offset| of the target centre [m] (> 0)
  double return_margin = 0.0;    ///< the overtaken obstacle must be this far behind to return [m] (> 0)
  double change_timeout = 0.0;   ///< a change running longer ends: completed if across the boundary, else aborted [s] (> 0)
  double retry_after_abort = 0.0;///< no new change for this long after an abort [s] (>= 0)
  // --- stop and go, signals, destination
  double stop_standoff = 0.0;    ///< S&G stops the front this far behind a static OLV [m] (>= 5)
  double stop_line_range = 0.0;  ///< a signalised line within this is being approached [m] (> 0)
  double queue_range = 0.0;      ///< a static OLV before a signalised line within this is queued there, not broken down [m] (>= stop_line_range)
  double destination_min = 0.0;  ///< near iff d_dest < max(this, v^2 / (2 destination_decel)) + margin [m] (> 0)
  double destination_decel = 0.0;///< [m/s^2] (> 0)
  double destination_margin = 0.0; ///< [m] (>= 0)
  // --- threat list
  double threat_ttc = 0.0;       ///< a path object closer in time than this is a threat [s] (> 0)
  double threat_distance = 0.0;  ///< ... or nearer than this + threat_time_gap * v_ego [m] (> 0)
  double threat_time_gap = 0.0;  ///< [s] (>= 0)

  /// @throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// Reads the `dmm` section of a YAML file (config/dmm.yaml).
/// @throws std::invalid_argument naming a missing key or a bad value,
///         std::runtime_error if the file cannot be read.
DmmParams loadDmmParams(const std::string& yaml_path);

}  // namespace dmm
}  // namespace coopdrive
