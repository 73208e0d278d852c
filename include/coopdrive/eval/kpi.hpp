#pragma once

// STL
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace coopdrive {
namespace eval {

/// One step of one automated vehicle, as the run sees it.
struct KpiSample {
  double t = 0.0;                 ///< [s]
  double speed = 0.0;             ///< [m/s]
  double speed_limit = 0.0;       ///< [m/s] at its position
  double long_accel = 0.0;        ///< [m/s^2]
  double lat_accel = 0.0;         ///< [m/s^2]
  double lateral_deviation = 0.0; ///< from the route's centre line [m]
  double front_gap = -1.0;        ///< bumper-to-bumper gap to the vehicle ahead in lane [m], < 0 = none
  double front_speed = 0.0;       ///< [m/s]
  std::string front_id = "";      ///< that vehicle's id (a new one: a cut-in, see Promises::headway_grace)
  bool changing_lane = false;     ///< between two lanes: not part of the RMS lateral deviation
};

/// A run's lane change, as the bridge saw it (kpi.json per_av.lane_change).
struct LaneChangeKpi {
  std::string state;                       ///< the last lane_change_state seen
  std::string target_lane;
  int gap_index = -1;                      ///< 0 = the frontmost gap on the target lane
  std::string gap_preceding, gap_following;
  double start_t = -1.0, start_s = 0.0;    ///< [s], [m] when the (last) change began
  double done_t = -1.0;                    ///< [s], < 0 = not completed
  double done_distance_to_stop_line = -1.0;///< [m] left to the next stop line when completed
  double min_new_follower_headway = -1.0;  ///< [s] of the gap's follower to the ego from the start, < 0 = none
  int aborts = 0;
  std::string state_before;                ///< the previous cycle's state (bookkeeping)
};

/// A signalised stop line on an AV's route with its link's state this step.
struct StopLineState {
  double s = 0.0;     ///< [m] on the route
  std::string tl;     ///< traffic light id
  char state = '?';   ///< the link's SUMO state character ('?' = unknown)
};

/// One cycle of the DMM's coopdrive/Manoeuvre as the bridge saw it (kpi.json per_av.dmm).
struct DmmCycle {
  double t = 0.0;          ///< [s] its stamp
  double s = 0.0;          ///< [m] the AV's s on its route then
  int state = 0, previous_state = 0;  ///< Manoeuvre::LANE_KEEP ... DESTINATION
  int transition = 0;      ///< T1..T19 fired this cycle, 0 = none
  int condition = 0;
  bool abort = false;      ///< a lane change aborted this cycle
  int lam_status = 0;      ///< Manoeuvre::LAM_NONE ... LAM_ABORTED
};

/// The name of a Manoeuvre state (LANE_KEEP, ..., DESTINATION; "?" otherwise).
std::string dmmStateName(int state);

/// What a run promises, checked into kpi.json `safe` and `violations`.
struct Promises {
  double asked_duration = 0.0;  ///< [s] simulated time the scenario asks for
  double headway_floor = 0.0;   ///< [s] a following headway below this is a violation (> 0; <= 0: not checked)
  /// [s] the following headway counts once the same leader has been ahead this
  /// long: a car that cuts in close gives the AV this long to open the gap
  /// (kpi.json min_following_headway_s; min_time_headway_s counts every sample).
  double headway_grace = 0.0;
  /// [s] a jerk sample this soon after a safety-braking cycle is not a comfort
  /// sample (kpi.json comfort_jerk excludes it; max_abs_jerk counts everything).
  double safety_braking_window = 0.0;
  /// AV -> the manoeuvres it must make (map::ScenarioExpect kinds).
  std::map<std::string, std::vector<std::string>> expect;
};

/// Accumulates the KPIs of docs/architecture.md §3.6 and writes kpi.json.
class KpiRecorder {
 public:
  explicit KpiRecorder(std::string scenario) : scenario_(std::move(scenario)) {}
  void addVehicle(const std::string& av);
  void sample(const std::string& av, const KpiSample& s);
  /// One planner cycle that solved the OCP: its wall time; a solve over the
  /// budget or a fallback plan (shifted previous, braking) is a deadline miss.
  void solve(const std::string& av, double solve_time_ms, bool deadline_missed, bool fallback = false);
  /// One planner cycle that held the car at standstill (no OCP solved).
  void hold(const std::string& av);
  /// One planner cycle that braked for safety: its stop point was closer than the car
  /// could stop (Trajectory.safety_braking); the comfort limits do not hold for it.
  void safetyBraking(const std::string& av);
  void collision(const std::string& av, double t, const std::string& other);
  /// One contact episode for kpi.json `contacts` (the AVs' collisions are counted with collision()).
  struct Contact {
    std::string a, b;
    double t = 0.0;      ///< [s] its beginning
    double depth = 0.0;  ///< [m] the deepest box overlap (0: SUMO's check only)
    bool box = false, sumo = false;  ///< which checks saw it
  };
  /// The run's contact episodes so far (replaces the list: an episode's checks grow while it lasts).
  void setContacts(std::vector<Contact> c) { contacts_ = std::move(c); }
  /// The AV's front bumper moved from `front_before` to `front_now` [m on
  /// its route] in the step ending at `t`: each stop line it crossed whose
  /// link showed red ('r', 'R', or red-amber 'u') is a red-light violation.
  /// @return the violations found in this step.
  int frontMoved(const std::string& av, double t, double front_before, double front_now,
                 const std::vector<StopLineState>& lines);
  void arrived(const std::string& av, double t);
  /// The AV entered the world at `inserted` [s], asked for at `asked` [s] (scenario.yaml
  /// depart): kpi.json per_av depart_s, inserted_s and insertion_delay_s (null before).
  void departed(const std::string& av, double asked, double inserted);
  void laneChange(const std::string& av, const LaneChangeKpi& k);
  /// Where the AV ended against its arrival point (scenario arrival_pos):
  /// `error` [m] = front bumper minus arrival point (signed), `reached` = it
  /// stood within the reach tolerance. Not called: both null in kpi.json.
  void destination(const std::string& av, double error, bool reached);
  /// One DMM cycle: a transition joins per_av.dmm.transitions; leaving a lane
  /// change state without an abort in it counts a completed change; an abort
  /// (rising edge), a LAM refused / accepted (entering that status) count once.
  void dmmCycle(const std::string& av, const DmmCycle& c);
  /// One platoon logic cycle (msg/PlatoonStatus) of `av` at `t`: `platooning` 0..3 (NOT_IN_PLATOON,
  /// FORMING, IN_PLATOON, LEAVING), `distance` 0..2 (NORMAL, CLOSE, GAP); a new `transition` text
  /// joins per_av.platoon.transitions; the time IN_PLATOON and in each distance state is summed.
  void platoonCycle(const std::string& av, double t, int platooning, int distance, const std::string& transition);
  /// The number of scripted events of the scenario (kpi.json events_not_fired).
  void setEventCount(int n) { event_count_ = n; }
  /// A scripted event fired (kpi.json events).
  void event(int index, double t, const std::string& vehicle, const std::string& action);
  void fail(const std::string& why) { ok_ = false; error_ = why; }
  void setPromises(const Promises& p) { promises_ = p; }
  /// [s] how far the run got in simulated time.
  void setSimulated(double t) { simulated_ = t; }
  /// Each broken promise, named: "av1: collision (1): ...", "av1: red-light
  /// violation (1) ...", "av1: time headway 0.41 s below its floor 0.50 s",
  /// "av1: expected lam_accepted: ...", "run shorter than asked: ...". kpi.json
  /// `safe` is true only when this is empty.
  std::vector<std::string> violations() const;
  void setRealTimeFactor(double rtf) { real_time_factor_ = rtf; }
  /// An output the scenario's SUMO files name and where this run wrote it
  /// instead (sumo::redirectOutputs): kpi.json `sumo_outputs`.
  struct RedirectedFile {
    std::string source, what, from, to;
  };
  void setSumoOutputs(std::vector<RedirectedFile> f) { sumo_outputs_ = std::move(f); }
  /// JSON text: worst case over the AVs at the top level, each AV's own under
  /// per_av, and `fleet`: avs, ids (in the order added), arrived, the summed collisions /
  /// red_light_violations / stops, mean_travel_time_s and max_travel_time_s
  /// over per_av's travel_time_s (null without AVs).
  std::string json() const;
  /// Writes json() to `path`. @throws std::runtime_error if it cannot.
  void write(const std::string& path) const;

 private:
  struct Av {
    int collisions = 0, red_light = 0, stops = 0, deadline_misses = 0, samples = 0, dev_samples = 0;
    int fallbacks = 0, holds = 0, safety_braking = 0;
    bool has_lane_change = false;
    LaneChangeKpi lane_change;
    double min_ttc = 1e9, min_headway = 1e9, max_long = 0.0, max_lat = 0.0, max_jerk = 0.0;
    std::vector<double> comfort_jerk;   ///< |jerk| [m/s^3] of the samples outside safety braking
    double last_safety_braking = -1e9;  ///< [s] the last sample time when a safety-braking cycle came
    double min_following = 1e9;  ///< [s] time headway to a leader ahead for >= headway_grace
    std::string leader;          ///< the vehicle ahead in the last sample ("" = none)
    double leader_since = 0.0;   ///< [s] since when
    double sum_dev2 = 0.0, max_over_limit = -1e9, travel_time = -1.0, last_t = 0.0;
    double last_accel = 0.0, first_t = -1.0;
    double depart_asked = -1.0, inserted = -1.0;  ///< [s] departed(), < 0: not reported
    bool moving = false, has_last = false;
    std::vector<double> solve_ms;
    std::vector<std::string> collision_log, red_light_log;
    bool has_destination = false, destination_reached = false;
    double destination_error = 0.0;
    bool has_dmm = false, dmm_last_abort = false, dmm_change_aborted = false;
    int dmm_last_state = -1, dmm_last_lam = 0;
    int lc_completed = 0, lc_aborts = 0, lam_refused = 0, lam_accepted = 0;
    std::vector<DmmCycle> transitions;
    bool has_platoon = false;
    double platoon_last_t = -1.0, in_platoon_s = 0.0, close_s = 0.0, gap_s = 0.0;
    int platoon_last_state = 0, platoon_last_distance = 0;
    std::string platoon_last_transition;
    std::vector<std::pair<double, std::string>> platoon_transitions;
  };
  std::vector<Contact> contacts_;
  struct Event {
    int index = 0;
    double t = 0.0;
    std::string vehicle, action;
  };
  /// per_av: also the per-AV-only keys (destination, dmm).
  std::string avJson(const Av& a, bool per_av) const;
  Av& av(const std::string& id);

  std::string scenario_;
  std::map<std::string, Av> avs_;
  std::vector<std::string> order_;  ///< the AVs as added (the run's order: fleet.ids)
  bool ok_ = true;
  std::string error_;
  Promises promises_;
  double simulated_ = -1.0;  ///< < 0: not set (no run-length check)
  double real_time_factor_ = 0.0;
  std::vector<RedirectedFile> sumo_outputs_;
  int event_count_ = 0;
  std::vector<Event> events_;
};

}  // namespace eval
}  // namespace coopdrive
