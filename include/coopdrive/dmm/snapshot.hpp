#pragma once
// The DMM's Data Extraction output (D3.3 3.2.1, fig. 16): what the world
// model answered this cycle, in the terms the World Model Events need. Filled
// by dmm::extract (src/dmm/extract.cpp) from the world model core; built by
// hand in the unit tests. ROS-free, plain data.

// STL
#include <limits>
#include <string>
#include <vector>

namespace coopdrive {
namespace dmm {

constexpr double kNone = std::numeric_limits<double>::infinity();

/// A vehicle around the ego (fig. 20: OLV, LV, FV). Gaps are bumper to bumper
/// along the lane's route, >= 0 (ahead for OLV / LV, behind for FV). A
/// vehicle alongside the ego (overlapping it) is the LV (its centre ahead of
/// the ego's) or the FV with gap 0: never "a free lane".
struct Neighbour {
  bool present = false;
  std::string id;
  double gap = kNone;    ///< [m]
  double speed = 0.0;    ///< [m/s]
  double accel = 0.0;    ///< [m/s^2] (SUMO's, < 0 braking)
};

/// The lane left or right of the ego lane on the same edge.
struct SideLane {
  bool exists = false;        ///< a lane on that side exists and carries the route on
  bool crossable = false;     ///< the boundary to it may be crossed (SUMO changeLeft/changeRight permissions)
  std::string lane;           ///< its SUMO lane id
  Neighbour lv;               ///< the leading vehicle on it (ahead of the ego's front)
  Neighbour fv;               ///< the following vehicle on it (behind the ego's rear)
};

/// The next signalised stop line on the ego's route.
enum class Signal { kUnknown, kRed, kAmber, kGreen };
struct StopLine {
  bool present = false;
  std::string tl;             ///< traffic light id
  std::string lane;           ///< the ingress lane
  double distance = kNone;    ///< [m] from the ego's front bumper to the line (< 0: the front is over it)
  Signal signal = Signal::kUnknown;  ///< as observed (SUMO stands for the camera / SPaT)
  /// The OLV's front is over this line (it crossed it).
  bool olv_crossed = false;
};

/// A LAM (3.2.2.1) for the ego's ingress lane, within its trigger distance.
struct LaneRequest {
  bool present = false;
  std::string key;            ///< identifies the request (ingress > target @ signal)
  std::string target_lane;
  int side = 0;               ///< +1 left, -1 right (from the SUMO lane indices)
  double to_threshold = kNone;///< [m] left before the threshold distance to the stop line (<= 0: reached)
  std::string ignored;        ///< non-empty (present false): a LAM for the lane was ignored, why (for the log)
};

/// An object on the ego's path (own lane, or joining it), for the threat list.
struct PathObject {
  std::string id;
  double gap = kNone;         ///< [m] bumper gap ahead along the path (< 0: overlapping)
  double closing_speed = 0.0; ///< [m/s] ego speed minus its speed along the path (> 0: closing)
  bool joining = false;       ///< on a lane that joins the path ahead (not in the ego lane)
};

/// The world as the DMM needs it, one cycle.
struct Snapshot {
  double t = 0.0;              ///< [s] stamp
  bool fresh = true;           ///< vehicle state and objects are of this stamp; false: fire nothing
  double ego_speed = 0.0;      ///< [m/s]
  double speed_limit = 0.0;    ///< [m/s] at the ego (the set speed the obstacle is compared with)
  std::string ego_lane;        ///< the SUMO lane the ego is on (its route variant's lane here)
  double ego_offset = 0.0;     ///< [m] lateral offset of the ego from ego_lane's centre (left > 0)
  Neighbour olv;               ///< own-lane leading vehicle
  /// The vehicle the ego follows in a platoon (forming or in it, msg/PlatoonStatus),
  /// empty if none: the platoon sets the pace, the OLV (the predecessor or a car
  /// that changed into the gap) is not a slower obstacle to overtake.
  std::string platoon_predecessor;
  SideLane left, right;
  StopLine stop;
  double destination_distance = kNone;  ///< [m] from the ego's front bumper to arrival_pos; kNone = not on the last edge / no arrival_pos
  LaneRequest lam;
  std::vector<PathObject> path_objects;
  /// During a lane change: the ego's lateral offset from the target lane's
  /// centre and whether it is nearer the target lane than the origin lane.
  double target_offset = kNone;  ///< [m]
  bool crossed_boundary = false;
};

}  // namespace dmm
}  // namespace coopdrive
