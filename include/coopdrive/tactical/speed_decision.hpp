#pragma once

// STL
#include <string>
#include <vector>

#include "coopdrive/common/reference_path.hpp"

namespace coopdrive {
namespace tactical {

/// Parameters of the speed candidates (config/tactical.yaml), D3.3 3.1.3.
struct SpeedParams {
  double max_lateral_accel = 0.0;  ///< lateral comfort a_lat,max [m/s^2] (> 0), D3.3: 2
  double curvature_lookahead = 0.0;///< how far ahead curvature limits the speed [m] (>= 0)
  double curvature_step = 0.0;     ///< sampling of that look-ahead [m] (> 0)
  double comfort_decel = 0.0;      ///< a curve ahead at distance d allows sqrt(v_c^2 + 2 a d) [m/s^2] (> 0)
  double time_headway = 0.0;       ///< desired time headway to the vehicle ahead [s] (> 0)
  double standstill_gap = 0.0;     ///< gap kept at standstill [m] (>= 0)
  double headway_gain = 0.0;       ///< speed per metre of gap error [1/s] (> 0)
  double lane_half_width = 0.0;    ///< a vehicle counts as in the ego lane within this |d| [m] (> 0)
  double front_range = 0.0;        ///< vehicles farther ahead are ignored [m] (> 0)
  void validate() const;
};
SpeedParams loadSpeedParams(const std::string& path);

/// A vehicle on the ego route: arc length and offset from its centre line.
struct RouteObject {
  std::string id;
  double s = 0.0, d = 0.0;  ///< [m]
  double speed = 0.0;       ///< [m/s]
  double length = 0.0;      ///< [m]
};

/// The candidates and the winner (the OcpRequest's content).
struct SpeedDecision {
  double desired_speed = 0.0;  ///< v_des [m/s], the minimum of the candidates
  std::string source;          ///< speed_limit | headway | lateral_comfort
  double speed_limit = 0.0;    ///< candidate [m/s]
  double headway_speed = 0.0;  ///< candidate [m/s], 0 = no vehicle ahead
  double comfort_speed = 0.0;  ///< candidate [m/s]
  std::string front_id;        ///< the vehicle ahead in the ego lane, empty if none
  double front_gap = 0.0;      ///< bumper-to-bumper gap to it [m]
};

/// Speed candidates of D3.3 3.1.3 available without infrastructure: the limit,
/// the front vehicle's time-headway speed and the lateral comfort speed from
/// the curvature ahead; v_des is their minimum (AGLOSA, merging and platoon
/// candidates join with their issues).
class SpeedDecider {
 public:
  explicit SpeedDecider(const SpeedParams& params);
  /// @param ego_s, ego_speed, ego_length: the ego on its route [m], [m/s], [m]
  SpeedDecision decide(const common::ReferencePath& path, double ego_s, double ego_speed, double ego_length,
                       const std::vector<RouteObject>& objects) const;

 private:
  SpeedParams p_;
};

}  // namespace tactical
}  // namespace coopdrive
