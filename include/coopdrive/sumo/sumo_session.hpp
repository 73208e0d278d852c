#pragma once

// STL
#include <map>
#include <ios>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "coopdrive/sumo/fleet.hpp"

namespace coopdrive {
namespace sumo {

/// How SUMO is started (from scenario.yaml and config/sumo_bridge.yaml).
struct SessionParams {
  std::string binary;                  ///< "sumo" (headless) or "sumo-gui"
  std::string config_file;             ///< the scenario's .sumocfg
  double step_length = 0.0;            ///< [s] (> 0)
  int seed = 0;                        ///< SUMO --seed
  /// TraCI's TCP port on 127.0.0.1; -1 = one libtraci finds free. Runs started
  /// at the same moment can be handed the same free port (libtraci closes its
  /// probe socket before SUMO binds): the second run's client then connects to
  /// the first run's SUMO and waits for ever. A run passes a port it reserved.
  int port = -1;
  std::vector<std::string> extra_args; ///< further SUMO options (outputs, ...)
  /// SUMO's --error-log (warnings and errors); empty = none. Its errors are
  /// quoted when SUMO quits, and demandWarnings() reads it.
  std::string error_log;
  void validate() const;
};

/// The lines of a SUMO error log from byte `from` on that drop or move demand
/// (see SumoSession::demandWarnings); `*read_to` (if given) = the bytes read.
std::vector<std::string> demandWarnings(const std::string& error_log, std::streamoff from = 0,
                                        std::streamoff* read_to = nullptr);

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
  Rgba color;                      ///< its colour in sumo-gui (avColor(i) for the run's AV i)
  std::string depart_pos_word;     ///< SUMO's "free" or "base" instead of depart_pos ("" = depart_pos)
  double depart_time = -1.0;       ///< [s] SUMO time from which SUMO tries to insert it (< 0: now)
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
  int turn_signal = 0;      ///< its blinker: 0 none (or both: hazard lights), 1 left, 2 right
};

/// A traffic light's state.
struct SignalInfo {
  std::string id;
  std::string state;        ///< one character per link index
  int phase = 0;
  double next_switch = 0.0; ///< [s] simulation time
};

/// A vehicle on a lane, for freeDepartPos: its front bumper's lane position,
/// its length and its minimum gap to a leader [m].
struct LaneOccupant {
  double front = 0.0;
  double length = 0.0;
  double min_gap = 0.0;
};

/// depart_pos `free` (docs/scenarios.md): the front bumper position [m] for a
/// body of `length` on a lane of `lane_length` with `occupants`, in the middle
/// of the longest free stretch where it keeps `min_gap` to the vehicle ahead,
/// the vehicle behind keeps its own min_gap to it, and the whole body is on
/// the lane. nullopt when no stretch fits. (SUMO's own `free` may place the
/// front at the lane's start, the body hanging back over the junction: the
/// AV's route, and so its plant, begins at the lane's start.) SUMO's insertion
/// check still decides at the position. @throws std::invalid_argument for a
/// length <= 0, a min_gap < 0 or a non-finite occupant.
std::optional<double> freeDepartPos(std::vector<LaneOccupant> occupants, double lane_length, double length,
                                    double min_gap);

/// The SUMO program `name` ("sumo", "sumo-gui") of the selected SUMO install:
/// $SUMO_HOME/bin/<name> when it is there (Debian's SUMO_HOME=/usr/share/sumo
/// has no bin/: then `name` from PATH, /usr/bin). A path is returned as it is.
/// docs/running.md "Which SUMO".
std::string sumoBinary(const std::string& name);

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
  /// Takes an automated vehicle out of the network (it arrived: SUMO must not drive it
  /// on with its driver model off). @throws std::invalid_argument for an unknown ego.
  void removeEgo(const std::string& id);
  /// Advances one step.
  void step();
  /// Lets SUMO run on its own up to simulation time `time` [s] (the warm-up: the
  /// city alone, one TraCI call). No-op when SUMO is there already.
  /// @throws std::invalid_argument for a non-finite time.
  void runUntil(double time);
  /// The warnings SUMO wrote to error_log since the last call that drop or
  /// move demand (an unsorted route file, an invalid departPos / departLane /
  /// departSpeed, a vehicle that cannot depart, a route without connection):
  /// a broken scenario, not a warning (issue 11). Empty without error_log.
  /// SUMO writes the file buffered: most lines come only when it exits, so
  /// check demandWarnings(error_log) once more after the session closed.
  std::vector<std::string> demandWarnings();
  /// The "Error: ..." lines SUMO wrote to error_log (empty without one).
  std::string sumoErrors() const;
  /// Simulation time [s].
  double time() const;
  /// Whether a vehicle is in the network now.
  bool hasVehicle(const std::string& id) const;
  /// Vehicles other than `exclude` whose centre is within `range` [m] of (x, y).
  std::vector<VehicleInfo> vehiclesNear(double x, double y, double range, const std::vector<std::string>& exclude) const;
  /// Subscribes to the vehicles within `range` [m] of an automated vehicle:
  /// one TraCI round trip per step instead of seven per vehicle.
  void subscribeSurroundings(const std::string& ego, double range);
  /// The subscribed vehicles around `ego` after the last step (ego excluded
  /// unless `include_ego`: then it comes too, as SUMO placed it).
  std::vector<VehicleInfo> surroundings(const std::string& ego, bool include_ego = false) const;
  /// All traffic lights.
  std::vector<SignalInfo> signals() const;
  /// Vehicles that collided in the last step.
  std::vector<std::string> collisions() const;
  /// The pairs (collider, victim) SUMO's collision check found in the last
  /// step (junctions included: the session runs --collision.check-junctions).
  std::vector<std::pair<std::string, std::string>> collisionPairs() const;
  /// Vehicles still to come or in the network (0 = scenario over).
  int expectedVehicles() const;
  /// The vehicle's colour as SUMO has it. @throws std::runtime_error if it is not in the network.
  Rgba vehicleColor(const std::string& id) const;
  /// sumo-gui only: its main view ("View #0") follows vehicle `id` at `zoom` [%]
  /// (100 = the whole network). @throws std::runtime_error (no GUI, unknown vehicle).
  void trackInGui(const std::string& id, double zoom);

  // Scripted events (scenario.yaml events:, docs/scenarios.md) on SUMO-driven vehicles.

  /// The vehicle's speed [m/s]. @throws std::runtime_error if it is not in the network.
  double vehicleSpeed(const std::string& id) const;
  /// The vehicle's lane and its front bumper's position on it [m] (SUMO's lane position).
  /// @throws std::runtime_error if it is not in the network.
  std::pair<std::string, double> lanePosition(const std::string& id) const;
  /// The vehicles on lane `lane_id` now (for freeDepartPos). @throws std::runtime_error for an unknown lane.
  std::vector<LaneOccupant> laneOccupants(const std::string& lane_id) const;
  /// The minimum gap [m] of the AVs' SUMO type (SUMO's DEFAULT_VEHTYPE's, which addEgo copies).
  double egoMinGap() const;
  /// Changes a SUMO vehicle's speed to `speed` [m/s] at `rate` [m/s^2] and
  /// holds it there (speed 0: it brakes to a standstill and stays). SUMO's
  /// slowDown changes the speed linearly from the current one, reaching it one
  /// step after its duration, and then hands the car back to its car-following
  /// model: the duration is |dv| / rate - step, and from the step after its
  /// last one setSpeed holds the target (the speed mode back one step later). While it runs the vehicle's speed mode drops
  /// "regard max accel / decel" (a brake harder than its vType's decel);
  /// safe speed to its leader, right of way and red lights stay. Speeding up
  /// is still limited to the vType's accel by SUMO's car-following.
  /// @throws std::invalid_argument for speed < 0 or rate <= 0,
  ///         std::runtime_error if the vehicle is not in the network.
  void changeSpeed(const std::string& id, double speed, double rate);
  /// Asks SUMO vehicle `id` to change to lane `index` of its edge and stay
  /// there for `duration` [s] (TraCI changeLane; SUMO's lane-change model
  /// still waits for a safe gap). @throws std::runtime_error if the vehicle
  /// is not in the network or its edge has no lane `index`.
  void changeLane(const std::string& id, int index, double duration);
  /// Gives the vehicle back to SUMO's driver (setSpeed -1, its speed mode restored).
  void resumeVehicle(const std::string& id);
  /// Drives `id` at `speed` [m/s] from now on with every check off (SUMO speed
  /// mode 0: no safe speed, no right of way, no red light, no acceleration
  /// limit): a test's way to drive a car into another. resumeVehicle ends it.
  /// @throws std::invalid_argument for speed <= 0, std::runtime_error if it is not in the network.
  void driveReckless(const std::string& id, double speed);
  /// Switches SUMO vehicle `id`'s left (else right) blinker on for `duration` [s]
  /// (a lane-change intention others see; it does not change lanes). SUMO keeps a
  /// TraCI signal for one step only: step() sets it again each step until then.
  /// @throws std::invalid_argument for duration <= 0, std::runtime_error if the
  ///         vehicle is not in the network.
  void setTurnSignal(const std::string& id, bool left, double duration);

 private:
  struct SpeedHold {
    std::string id;
    double due = 0.0;   ///< [s] SUMO time from which setSpeed holds the target (restore: the mode back)
    double speed = 0.0; ///< [m/s]
    int speed_mode = 31;///< the vehicle's speed mode before the change
    bool restore = false;  ///< the held step is done: only the speed mode is left to restore
  };
  void requireVehicle(const char* what, const std::string& id) const;
  SessionParams p_;
  std::streamoff error_log_read_ = 0;  ///< bytes of error_log demandWarnings() has read
  std::vector<EgoSpec> egos_;
  std::vector<SpeedHold> holds_;
  struct Blinker {
    std::string id;
    int signals = 0;      ///< SUMO's signal bits (1 right, 2 left)
    double until = 0.0;   ///< [s] SUMO time up to which it is on
  };
  std::vector<Blinker> blinkers_;
  std::map<std::string, int> saved_speed_mode_;
  std::map<std::string, double> context_range_;  ///< [m] per ego with a context subscription  ///< per vehicle changed by changeSpeed
  bool open_ = false;
};

}  // namespace sumo
}  // namespace coopdrive
