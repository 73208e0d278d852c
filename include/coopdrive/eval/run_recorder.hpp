#pragma once

// The run's judge (issue 18): what sumo_bridge used to do inline, ROS-free.
// Per step and AV it takes a plain AvStep (the plant state, the last OCP
// request, DMM and platoon cycles, the objects around, the signal states) and
// records the KPIs (eval::KpiRecorder), judges red lights and arrival, follows
// the lane change, and writes the AV's <av>_log.csv row by column name. Per
// step it also takes every vehicle's footprint and counts contacts (SUMO's
// collisions and our oriented-box overlaps) as collisions, naming both ids.

// STL
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "coopdrive/eval/contact.hpp"
#include "coopdrive/eval/kpi.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/world/world_model.hpp"

namespace coopdrive {
namespace eval {

/// A CSV table whose rows are filled by column name: a name that is not a
/// column is a programming error (std::logic_error), a column left unset is
/// written empty.
class CsvTable {
 public:
  /// @throws std::invalid_argument for no column, an empty or repeated name.
  explicit CsvTable(std::vector<std::string> columns);
  class Row {
   public:
    Row& set(const std::string& column, double v);
    Row& set(const std::string& column, int v);
    Row& set(const std::string& column, const std::string& v);  ///< commas / line breaks become ';'
    Row& set(const std::string& column, const char* v) { return set(column, std::string(v)); }

   private:
    friend class CsvTable;
    explicit Row(const CsvTable* t);
    const CsvTable* table_;
    std::vector<std::string> cells_;
  };
  Row row() const { return Row(this); }
  std::string header() const;  ///< the names, comma-separated, with a line break
  std::string line(const Row& r) const;
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t index(const std::string& column) const;  ///< @throws std::logic_error if unknown

 private:
  std::vector<std::string> columns_;
  std::map<std::string, std::size_t> index_;
};

/// The columns of <av>_log.csv, in file order (docs/scenarios.md).
const std::vector<std::string>& avLogColumns();

/// What the run judge needs beyond the scenario (sumo_bridge.yaml).
struct RunParams {
  double lane_half_width = 0.0;  ///< [m] an object further off the followed lane is not ahead in it
  double arrival_margin = 0.0;   ///< [m] before the route's end an AV without arrival_pos has arrived
  double vehicle_length = 0.0;   ///< [m] the AV's box (URDF)
  double front_offset = 0.0;     ///< [m] base_link to the front bumper
  double contact_range = 0.0;    ///< [m] vehicles this close to an AV are checked for contact
  double contact_tolerance = 0.0;///< [m] an overlap deeper than this is a contact (>= 0)
  /// @throws std::invalid_argument naming the field.
  void validate() const;
};

/// A surrounding vehicle as the bridge published it to the AV.
struct ObjectSeen {
  std::string id;
  double x = 0.0, y = 0.0;   ///< [m] centre
  double s = 0.0, d = 0.0;   ///< [m] on the AV's depart-lane route
  double speed = 0.0;        ///< [m/s]
  double length = 0.0;       ///< [m]
};

/// The tactical decision's last OCP request (msg/OcpRequest), the fields the judge reads.
struct RequestSeen {
  std::string lane_change_state, route_lane, target_lane, speed_source, gap_preceding, gap_following;
  double desired_speed = 0.0, aglosa_speed = 0.0, merge_speed = 0.0;  ///< [m/s]
  int gap_index = -1;
};

/// The DMM's last cycle (msg/Manoeuvre).
struct ManoeuvreSeen {
  int state = 0, transition = 0, condition = 0, lam_status = 0;
  std::string events;
  int threats = 0;
};

/// The platoon logic's last cycle (msg/PlatoonStatus).
struct PlatoonSeen {
  int platooning = 0, distance = 0, role = 0;
  std::string predecessor, last_transition;
  double headway_target = 0.0, time_headway = 0.0, speed = 0.0;  ///< [s], [s], [m/s]
  bool predecessor_fresh = false;
};

/// One AV in one step: its plant state at `t` and what its stack said last.
struct AvStep {
  double t = 0.0;                          ///< [s] the plant state's stamp
  double x = 0.0, y = 0.0, yaw = 0.0;      ///< [m], [rad] base_link, map frame
  double speed = 0.0, long_accel = 0.0, lat_accel = 0.0;
  double solve_ms = 0.0;                   ///< the planner's last solve
  std::string plan_source;                 ///< its Trajectory.source
  std::optional<RequestSeen> request;
  std::optional<ManoeuvreSeen> manoeuvre;  ///< none without a DMM
  std::optional<PlatoonSeen> platoon;      ///< none without the platoon logic
  std::vector<ObjectSeen> objects;
};

/// What one AV's step came to, for the caller to log and act on.
struct AvStepResult {
  double s = 0.0;                ///< [m] on its depart-lane route
  int red_lights = 0;            ///< red-light violations in this step
  bool arrived = false;          ///< arrived in this step (it leaves the world)
  bool destination_reached = false;
  double destination_error = 0.0;///< [m] front - arrival point (with an arrival_pos)
  bool standing_arrival = false; ///< arrived standing (not by overshooting)
  bool unknown_route_lane = false;  ///< the request names a lane not on the route (deviation from the depart lane)
};

class RunRecorder {
 public:
  /// @throws std::invalid_argument (bad params, an arrival_pos beyond its last edge).
  RunRecorder(const map::Scenario& scenario, std::shared_ptr<const map::HdMap> map, const RunParams& params,
              const Promises& promises, double route_resolution, int route_smoothing);
  /// Each AV's depart-lane route (s of the objects the bridge publishes).
  const map::Route& route(const std::string& av) const;
  /// The AV's CSV log goes to `out` (its header is written now).
  void openLog(const std::string& av, std::unique_ptr<std::ostream> out);
  void closeLogs();

  /// One step of `av` with the signal states (tl id -> one character per link).
  /// @throws std::invalid_argument for an unknown or arrived AV.
  AvStepResult step(const std::string& av, const AvStep& in, const std::map<std::string, std::string>& signals);
  /// Every vehicle's footprint near the AVs at `t` and SUMO's collisions of
  /// that step: each new contact episode involving an AV counts a collision of
  /// that AV (with the other's id); @return the episodes that began.
  std::vector<ContactEpisode> contacts(double t, const std::vector<Footprint>& vehicles,
                                       const std::vector<std::pair<std::string, std::string>>& sumo_collisions);
  /// The AV's last s [m] on its route (events triggered by distance); < 0 before its first step.
  double lastS(const std::string& av) const;
  bool arrived(const std::string& av) const;
  /// The end of the run: destinations never reached are recorded where the AV ended.
  void finish();
  KpiRecorder& kpi() { return kpi_; }
  const KpiRecorder& kpi() const { return kpi_; }

 private:
  struct Av {
    map::AvSpec spec;
    map::Route route;
    std::shared_ptr<world::RouteVariants> variants;
    LaneChangeKpi lane_change;
    bool has_lane_change = false, arrived = false, has_front = false, stepped = false;
    double last_s = -1.0, s_arrival = -1.0, stand_since = -1.0, destination_error = 0.0, last_front = 0.0;
    std::unique_ptr<std::ostream> log;
  };
  Av& at(const std::string& av);
  const Av& at(const std::string& av) const;
  void laneChange(const std::string& id, Av& a, const AvStep& in, double s_ego);
  char nextSignal(const Av& a, double s_ego, const std::map<std::string, std::string>& signals) const;

  RunParams p_;
  KpiRecorder kpi_;
  std::map<std::string, Av> avs_;
  std::set<std::string> av_ids_;
  ContactTracker contacts_;
  CsvTable csv_;
};

}  // namespace eval
}  // namespace coopdrive
