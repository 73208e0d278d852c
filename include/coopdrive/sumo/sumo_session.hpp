#pragma once

// STL
#include <string>
#include <vector>

namespace coopdrive {
namespace sumo {

/// How SUMO is started (from scenario.yaml and config/sumo_bridge.yaml).
struct SessionParams {
  std::string binary;                  ///< "sumo" (headless) or "sumo-gui"
  std::string config_file;             ///< the scenario's .sumocfg
  double step_length = 0.0;            ///< [s] (> 0)
  int seed = 0;                        ///< SUMO --seed
  std::vector<std::string> extra_args; ///< further SUMO options (outputs, ...)
  void validate() const;
};

/// An automated vehicle to insert.
struct EgoSpec {
  std::string id;
  std::vector<std::string> route;  ///< SUMO edge ids
  int depart_lane = 0;
  double depart_pos = 0.0;         ///< [m]
  double depart_speed = 0.0;       ///< [m/s]
  double length = 0.0;             ///< [m] body length
  double width = 0.0;              ///< [m] body width
  double front_offset = 0.0;       ///< [m] from its state's reference point (CoG) to the front bumper
};

/// A vehicle as SUMO sees it, at its geometric centre (SUMO reports the front bumper).
struct VehicleInfo {
  std::string id;
  double x = 0.0, y = 0.0;  ///< centre [m], map frame
  double yaw = 0.0;         ///< [rad], ENU (0 = east, counter-clockwise)
  double speed = 0.0;       ///< [m/s]
  double accel = 0.0;       ///< [m/s^2]
  double length = 0.0, width = 0.0;
  std::string lane_id;
};

/// A traffic light's state.
struct SignalInfo {
  std::string id;
  std::string state;        ///< one character per link index
  int phase = 0;
  double next_switch = 0.0; ///< [s] simulation time
};

/// One SUMO simulation through libtraci: headless or with GUI, stepped by the
/// caller (lockstep), automated vehicles moved to their plant states.
/// Every libtraci failure surfaces as std::runtime_error with SUMO's text.
class SumoSession {
 public:
  /// Starts SUMO. @throws std::invalid_argument (bad params), std::runtime_error (SUMO failed).
  explicit SumoSession(const SessionParams& params);
  ~SumoSession();
  SumoSession(const SumoSession&) = delete;
  SumoSession& operator=(const SumoSession&) = delete;

  /// Inserts an automated vehicle (no SUMO driver model: speed and lane-change modes off).
  void addEgo(const EgoSpec& ego);
  /// Moves an automated vehicle to its plant state (centre, ENU yaw [rad], speed [m/s]).
  void moveEgo(const std::string& id, double x, double y, double yaw, double speed);
  /// Advances one step.
  void step();
  /// Simulation time [s].
  double time() const;
  /// Whether a vehicle is in the network now.
  bool hasVehicle(const std::string& id) const;
  /// Vehicles other than `exclude` whose centre is within `range` [m] of (x, y).
  std::vector<VehicleInfo> vehiclesNear(double x, double y, double range, const std::vector<std::string>& exclude) const;
  /// Subscribes to the vehicles within `range` [m] of an automated vehicle:
  /// one TraCI round trip per step instead of seven per vehicle.
  void subscribeSurroundings(const std::string& ego, double range);
  /// The subscribed vehicles around `ego` after the last step (ego excluded).
  std::vector<VehicleInfo> surroundings(const std::string& ego) const;
  /// All traffic lights.
  std::vector<SignalInfo> signals() const;
  /// Vehicles that collided in the last step.
  std::vector<std::string> collisions() const;
  /// Vehicles still to come or in the network (0 = scenario over).
  int expectedVehicles() const;

 private:
  SessionParams p_;
  std::vector<EgoSpec> egos_;
  bool open_ = false;
};

}  // namespace sumo
}  // namespace coopdrive
