#pragma once

// STL
#include <string>
#include <vector>

// yaml-cpp
#include <yaml-cpp/yaml.h>

namespace coopdrive {
namespace map {

/// One automated vehicle of a scenario (docs/architecture.md §3.5).
struct AvSpec {
  /// depart_pos as scenario.yaml gives it: a position, or SUMO's `free` / `base`.
  enum class DepartPos { kGiven, kFree, kBase };
  static constexpr int kBestLane = -1;  ///< depart_lane `best` (departLaneIndex resolves it)
  std::string id;
  std::vector<std::string> route;  ///< SUMO edge ids
  int depart_lane = 0;             ///< lane index on the first edge, or kBestLane
  double depart_pos = 0.0;         ///< [m] along the first edge (kGiven; else SUMO chooses, 0 here)
  DepartPos depart_pos_mode = DepartPos::kGiven;
  double depart_speed = 0.0;       ///< [m/s]
  /// [s] after the run's start (the end of the warm-up): SUMO inserts it then,
  /// or later when its depart position is not free (docs/scenarios.md).
  double depart = 0.0;
  double arrival_pos = -1.0;       ///< [m] on the last edge, -1 = its end
  /// `platoon: {capable, desire}` (optional, both false when absent): the
  /// platoon logic's inputs the tactical sets (docs/platoon.md).
  bool platoon_capable = false;
  bool platoon_desire = false;
};

/// A scripted event of scenario.yaml `events:` (docs/scenarios.md): when its
/// trigger comes, the bridge makes SUMO vehicle `vehicle` do `action`, once.
struct ScenarioEvent {
  enum class Trigger { kTime, kDistance };
  enum class Action { kStop, kSpeed, kLane, kResume, kSignal, kReckless };
  Trigger trigger = Trigger::kTime;
  double at = 0.0;        ///< kTime: [s] scenario time (0 = the run's start)
  std::string av;         ///< kDistance: the AV whose position triggers it
  double distance = 0.0;  ///< kDistance: [m] the AV's s on its route (centre, from the start of its first edge)
  std::string vehicle;    ///< the SUMO vehicle it acts on
  Action action = Action::kStop;
  double speed = 0.0;     ///< kSpeed / kReckless: [m/s] target (kStop: 0)
  double decel = 0.0;     ///< kStop / kSpeed: [m/s^2] the rate of the speed change (> 0)
  int lane_index = 0;     ///< kLane: target lane index on its edge
  double duration = 0.0;  ///< kLane: [s] SUMO keeps trying to change (and stays) this long; kSignal: [s] the blinker is on
  bool left = false;      ///< kSignal: the left blinker (else the right): a lane-change intention others see
  /// "stop", "speed", "lane", "resume", "signal" or "reckless".
  std::string actionName() const;
};

/// scenario.yaml `expect:` (optional, docs/scenarios.md): the promises of the
/// scenario beyond safety, checked into kpi.json `violations`.
///   expect: {headway_floor: 0.8, avs: {av1: [lam_accepted, lane_change]}}
struct ScenarioExpect {
  double headway_floor = -1.0;  ///< [s] overrides sumo_bridge.yaml's headway_floor (< 0: that one)
  /// AV id -> what it must do: "arrive", "lane_change" (>= 1 completed),
  /// "lam_accepted", "lam_refused", "platoon" (time IN_PLATOON > 0),
  /// "destination" (stopped at its arrival_pos), "no_lane_change".
  std::vector<std::pair<std::string, std::vector<std::string>>> avs;
};

/// The names ScenarioExpect::avs may hold.
const std::vector<std::string>& expectKinds();

/// A scenario folder: SUMO files plus scenario.yaml.
struct Scenario {
  std::string name;
  std::string folder;        ///< absolute
  std::string sumo_config;   ///< absolute path of the .sumocfg
  std::string net_file;      ///< absolute path of the .net.xml the .sumocfg names
  std::vector<std::string> additional_files;  ///< absolute paths of its additional-files (e.g. tlLogic programs)
  double step_length = 0.0;  ///< [s]
  int seed = 0;
  double duration = 0.0;     ///< [s] simulated after the warm-up
  /// [s] `warmup:` SUMO runs the city alone this long before the run starts
  /// (no lockstep, no AV; ROS time 0 is its end). 0: none.
  double warmup = 0.0;
  double begin = 0.0;        ///< [s] the .sumocfg's <begin> (SUMO's time at its start), 0 when absent
  bool baseline = false;     ///< `baseline: true`: kpi.json gets SUMO's own driver on the AVs' routes
  /// [s] SUMO's time at the run's t = 0: begin + warmup + two steps (the AVs of
  /// depart 0 inserted, their surroundings read). An AV's depart d is SUMO time startTime() + d.
  double startTime() const { return begin + warmup + 2.0 * step_length; }
  std::vector<AvSpec> avs;
  YAML::Node infrastructure; ///< optional section, null when absent
  std::vector<ScenarioEvent> events;  ///< optional `events:` list, in file order
  ScenarioExpect expect;              ///< optional `expect:`
};

/// Loads `<folder>/scenario.yaml` and the .sumocfg it names.
/// @throws std::invalid_argument naming the file and the key (missing or bad
///         key, missing file, .sumocfg without a net-file, a malformed
///         event: "<file>: events[2].vehicle missing").
Scenario loadScenario(const std::string& folder);

/// The index of AV `id` in the scenario's avs list (the order of scenario.yaml:
/// its V2X port, its colour). @throws std::invalid_argument naming the id and the scenario file
std::size_t avIndex(const Scenario& scenario, const std::string& id);

class HdMap;
/// Checks the scenario's AVs against its network: every route edge exists
/// and the edges connect, the depart lane exists, depart_pos lies on the
/// first edge and arrival_pos on the last. SUMO would otherwise move or drop
/// the vehicle with only a warning (a run of 0 s that "arrived").
/// @throws std::invalid_argument "<folder>/scenario.yaml: avs[i].<key>: ..."
void validateAgainstNet(const Scenario& s, const HdMap& net);

/// The AV's depart lane index on its first edge: depart_lane, or for `best` the
/// lane from which its route needs the fewest lane changes (the lowest index
/// of those). SUMO's own `best` also weighs the free space ahead; the stack
/// resolves it from the map alone, since the AV's route (its reference path)
/// is built from its depart lane before it departs. @throws as HdMap::route.
int departLaneIndex(const AvSpec& av, const HdMap& net);

}  // namespace map
}  // namespace coopdrive
