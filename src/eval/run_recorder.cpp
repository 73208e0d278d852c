#include "coopdrive/eval/run_recorder.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace coopdrive {
namespace eval {

namespace {
// Arrival at a scenario arrival_pos (docs/scenarios.md "Destination").
constexpr double kStandSpeed = 0.1;        // [m/s] below it the AV stands
constexpr double kStandTime = 1.0;         // [s] standing this long with the front in the band: arrived
constexpr double kDestinationBand = 10.0;  // [m] |front - arrival point| within which standing is arriving
constexpr double kOvershoot = 10.0;        // [m] front beyond the arrival point by more: arrived (overshot)
constexpr double kDestinationReach = 2.0;  // [m] |error| for destination_reached

std::string cell(double v) {
  std::ostringstream os;
  os << v;  // the stream's default: what the bridge always wrote (nan as "nan")
  return os.str();
}
}  // namespace

// ---------------------------------------------------------------- CsvTable

CsvTable::CsvTable(std::vector<std::string> columns) : columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("[eval::CsvTable] no column");
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i].empty()) throw std::invalid_argument("[eval::CsvTable] an empty column name");
    if (!index_.emplace(columns_[i], i).second)
      throw std::invalid_argument("[eval::CsvTable] column '" + columns_[i] + "' given twice");
  }
}

std::size_t CsvTable::index(const std::string& column) const {
  const auto it = index_.find(column);
  if (it == index_.end()) throw std::logic_error("[eval::CsvTable] no column '" + column + "'");
  return it->second;
}

CsvTable::Row::Row(const CsvTable* t) : table_(t), cells_(t->columns_.size()) {}

CsvTable::Row& CsvTable::Row::set(const std::string& column, double v) {
  cells_[table_->index(column)] = cell(v);
  return *this;
}
CsvTable::Row& CsvTable::Row::set(const std::string& column, int v) {
  cells_[table_->index(column)] = std::to_string(v);
  return *this;
}
CsvTable::Row& CsvTable::Row::set(const std::string& column, const std::string& v) {
  std::string s = v;
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r') c = ';';
  cells_[table_->index(column)] = s;
  return *this;
}

std::string CsvTable::header() const {
  std::string h;
  for (std::size_t i = 0; i < columns_.size(); ++i) h += (i ? "," : "") + columns_[i];
  return h + "\n";
}

std::string CsvTable::line(const Row& r) const {
  if (r.table_ != this) throw std::logic_error("[eval::CsvTable] a row of another table");
  std::string l;
  for (std::size_t i = 0; i < r.cells_.size(); ++i) l += (i ? "," : "") + r.cells_[i];
  return l + "\n";
}

const std::vector<std::string>& avLogColumns() {
  static const std::vector<std::string> kColumns = {
      "t", "x", "y", "s", "speed", "speed_limit", "desired_speed", "speed_source", "lateral_deviation",
      "long_accel", "lat_accel", "solve_ms", "plan_source", "front_gap", "aglosa_speed", "signal", "lane_change",
      "route_lane", "gap_index", "gap_following", "merge_speed", "dmm_state", "dmm_transition", "dmm_condition",
      "lam_status", "dmm_events", "threats", "pl_state", "pl_distance", "pl_role", "pl_predecessor",
      "pl_headway_target", "pl_time_headway", "pl_fresh", "pl_speed", "pl_transition"};
  return kColumns;
}

// ---------------------------------------------------------------- RunRecorder

void RunParams::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(std::string("[eval::RunParams] ") + name + " must be > 0");
  };
  positive(lane_half_width, "lane_half_width");
  positive(vehicle_length, "vehicle_length");
  positive(contact_range, "contact_range");
  if (!(arrival_margin >= 0.0)) throw std::invalid_argument("[eval::RunParams] arrival_margin must be >= 0");
  if (!std::isfinite(front_offset)) throw std::invalid_argument("[eval::RunParams] front_offset must be finite");
  if (!(contact_tolerance >= 0.0) || !std::isfinite(contact_tolerance))
    throw std::invalid_argument("[eval::RunParams] contact_tolerance must be >= 0");
}

RunRecorder::RunRecorder(const map::Scenario& scenario, std::shared_ptr<const map::HdMap> m, const RunParams& params,
                         const Promises& promises, double route_resolution, int route_smoothing)
    : p_(params), kpi_(scenario.name), csv_(avLogColumns()) {
  p_.validate();
  kpi_.setPromises(promises);
  kpi_.setEventCount(static_cast<int>(scenario.events.size()));
  for (const map::AvSpec& spec : scenario.avs) {
    Av a;
    a.spec = spec;
    a.route = m->route(spec.route, map::departLaneIndex(spec, *m), route_resolution, route_smoothing);
    if (spec.arrival_pos >= 0.0) {
      // s of the arrival point: the start of the last edge on the route path + arrival_pos.
      const map::Edge& last = m->edge(spec.route.back());
      const auto it = std::find_if(a.route.lanes.begin(), a.route.lanes.end(),
                                   [&](const map::RouteLane& l) { return m->lane(l.lane).edge == last.id; });
      if (it == a.route.lanes.end())
        throw std::invalid_argument("[eval::RunRecorder] " + spec.id + "'s route path does not reach its last edge '" +
                                    last.id + "'");
      const double len = m->lane(it->lane).length;
      if (spec.arrival_pos > len)
        throw std::invalid_argument(scenario.folder + "/scenario.yaml: " + spec.id + " arrival_pos " +
                                    std::to_string(spec.arrival_pos) + " is beyond its last edge '" + last.id + "' (" +
                                    std::to_string(len) + " m)");
      a.s_arrival = it->s_begin + spec.arrival_pos * (it->s_end - it->s_begin) / std::max(len, 1e-9);
    }
    a.variants = std::make_shared<world::RouteVariants>(m, spec.route, route_resolution, route_smoothing);
    kpi_.addVehicle(spec.id);
    av_ids_.insert(spec.id);
    avs_.emplace(spec.id, std::move(a));
  }
}

RunRecorder::Av& RunRecorder::at(const std::string& av) {
  const auto it = avs_.find(av);
  if (it == avs_.end()) throw std::invalid_argument("[eval::RunRecorder] AV '" + av + "' is not in this run");
  return it->second;
}
const RunRecorder::Av& RunRecorder::at(const std::string& av) const { return const_cast<RunRecorder*>(this)->at(av); }

const map::Route& RunRecorder::route(const std::string& av) const { return at(av).route; }
double RunRecorder::lastS(const std::string& av) const { return at(av).last_s; }
bool RunRecorder::arrived(const std::string& av) const { return at(av).arrived; }

void RunRecorder::openLog(const std::string& av, std::unique_ptr<std::ostream> out) {
  Av& a = at(av);
  a.log = std::move(out);
  if (a.log) *a.log << csv_.header();
}

void RunRecorder::closeLogs() {
  for (auto& [id, a] : avs_) {
    if (a.log) a.log->flush();
    a.log.reset();
  }
}

AvStepResult RunRecorder::step(const std::string& id, const AvStep& in, const std::map<std::string, std::string>& signals) {
  Av& a = at(id);
  if (a.arrived) throw std::invalid_argument("[eval::RunRecorder::step] AV '" + id + "' has arrived");
  AvStepResult r;
  double d = 0.0;
  const double s_ego = a.route.path->centreLine().project({in.x, in.y}, &d);
  r.s = s_ego;
  KpiSample k;
  // The deviation from the lane the planner follows; between lanes it is a manoeuvre, not an error.
  const std::string lc_state = in.request ? in.request->lane_change_state : "";
  k.changing_lane = lc_state == "changing" || lc_state == "aborting";
  const map::Route* followed = &a.route;  // the depart lane's route unless the planner follows another
  if (in.request && !in.request->route_lane.empty() && in.request->route_lane != a.route.lanes.front().lane) {
    try {
      followed = &a.variants->lane(in.request->route_lane);
    } catch (const std::invalid_argument&) {
      r.unknown_route_lane = true;
    }
  }
  const double s_followed = followed == &a.route ? s_ego : followed->path->centreLine().project({in.x, in.y}, &d);
  laneChange(id, a, in, s_ego);
  k.t = in.t;
  k.speed = in.speed;
  k.speed_limit = a.route.path->speedLimit(s_ego);
  k.long_accel = in.long_accel;
  k.lat_accel = in.lat_accel;
  k.lateral_deviation = d;
  for (const ObjectSeen& obj : in.objects) {
    // The vehicle ahead in the lane the planner follows.
    double os = obj.s, od = obj.d;
    if (followed != &a.route) os = followed->path->centreLine().project({obj.x, obj.y}, &od);
    if (std::abs(od) > p_.lane_half_width) continue;
    const double gap = (os - 0.5 * obj.length) - (s_followed + 0.5 * p_.vehicle_length);
    if (os > s_followed && (k.front_gap < 0.0 || gap < k.front_gap)) {
      k.front_gap = std::max(0.0, gap);
      k.front_speed = obj.speed;
      k.front_id = obj.id;
    }
  }
  kpi_.sample(id, k);
  // A red light is passed when the front crosses a stop line on red.
  const double front = s_ego + p_.front_offset;
  if (a.has_front) {
    std::vector<StopLineState> lines;
    for (const map::StopLine& sl : a.route.stop_lines) {
      const auto st = signals.find(sl.tl);
      const bool known =
          st != signals.end() && sl.link_index >= 0 && sl.link_index < static_cast<int>(st->second.size());
      lines.push_back({sl.s, sl.tl, known ? st->second[sl.link_index] : '?'});
    }
    r.red_lights = kpi_.frontMoved(id, k.t, a.last_front, front, lines);
  }
  a.last_front = front;
  a.has_front = true;
  if (a.log) {
    CsvTable::Row row = csv_.row();
    row.set("t", k.t).set("x", in.x).set("y", in.y).set("s", s_ego).set("speed", in.speed);
    row.set("speed_limit", k.speed_limit).set("lateral_deviation", d).set("long_accel", in.long_accel);
    row.set("lat_accel", in.lat_accel).set("solve_ms", in.solve_ms).set("plan_source", in.plan_source);
    row.set("front_gap", k.front_gap).set("signal", std::string(1, nextSignal(a, s_ego, signals)));
    row.set("lane_change", lc_state);
    if (in.request) {
      const RequestSeen& q = *in.request;
      row.set("desired_speed", q.desired_speed).set("speed_source", q.speed_source).set("aglosa_speed", q.aglosa_speed);
      row.set("route_lane", q.route_lane).set("gap_index", q.gap_index).set("gap_following", q.gap_following);
      row.set("merge_speed", q.merge_speed);
    } else {
      row.set("desired_speed", NAN).set("aglosa_speed", 0.0).set("gap_index", -1).set("merge_speed", 0.0);
    }
    if (in.manoeuvre) {
      const ManoeuvreSeen& m = *in.manoeuvre;
      row.set("dmm_state", m.state).set("dmm_transition", m.transition).set("dmm_condition", m.condition);
      row.set("lam_status", m.lam_status).set("dmm_events", m.events).set("threats", m.threats);
    } else {  // no DMM
      row.set("dmm_state", -1).set("dmm_transition", 0).set("dmm_condition", 0).set("lam_status", 0).set("threats", 0);
    }
    if (in.platoon) {
      const PlatoonSeen& p = *in.platoon;
      row.set("pl_state", p.platooning).set("pl_distance", p.distance).set("pl_role", p.role);
      row.set("pl_predecessor", p.predecessor).set("pl_headway_target", p.headway_target);
      row.set("pl_time_headway", p.time_headway).set("pl_fresh", p.predecessor_fresh ? 1 : 0);
      row.set("pl_speed", p.speed).set("pl_transition", p.last_transition);
    } else {  // no platoon logic
      row.set("pl_state", 0).set("pl_distance", 0).set("pl_role", 0).set("pl_headway_target", 0.0);
      row.set("pl_time_headway", NAN).set("pl_fresh", 0).set("pl_speed", 0.0);
    }
    *a.log << csv_.line(row);
  }
  a.last_s = s_ego;
  a.stepped = true;
  if (a.s_arrival < 0.0) {
    if (s_ego >= a.route.path->length() - p_.arrival_margin) {
      a.arrived = r.arrived = true;
      kpi_.arrived(id, k.t);
    }
    return r;
  }
  // An arrival point: standing with the front near it, or past it (overshot).
  const double err = front - a.s_arrival;
  a.destination_error = r.destination_error = err;
  if (in.speed < kStandSpeed) {
    if (a.stand_since < 0.0) a.stand_since = k.t;
  } else {
    a.stand_since = -1.0;
  }
  const bool stood = a.stand_since >= 0.0 && k.t - a.stand_since >= kStandTime - 1e-9 && std::abs(err) <= kDestinationBand;
  const bool overshot = err > kOvershoot || s_ego >= a.route.path->length() - 0.5;
  if (stood || overshot) {
    a.arrived = r.arrived = true;
    r.standing_arrival = stood;
    r.destination_reached = stood && std::abs(err) <= kDestinationReach;
    kpi_.arrived(id, k.t);
    kpi_.destination(id, err, r.destination_reached);
  }
  return r;
}

void RunRecorder::laneChange(const std::string& id, Av& a, const AvStep& in, double s_ego) {
  // The lane change as the tactical decision reports it, and the time headway
  // of the chosen gap's follower to the ego from the start of the change on.
  if (!in.request || in.request->lane_change_state.empty()) return;
  const RequestSeen& q = *in.request;
  LaneChangeKpi& l = a.lane_change;
  if (q.lane_change_state == "idle" && !a.has_lane_change) return;
  a.has_lane_change = true;
  if (q.lane_change_state != "idle") l.state = q.lane_change_state;
  if (!q.target_lane.empty()) l.target_lane = q.target_lane;
  if (q.lane_change_state == "changing" && l.state_before != "changing") {  // a (new) start
    l.start_t = in.t;
    l.start_s = s_ego;
    l.gap_index = q.gap_index;
    l.gap_preceding = q.gap_preceding;
    l.gap_following = q.gap_following;
    l.min_new_follower_headway = -1.0;
  }
  if (q.lane_change_state == "aborting" && l.state_before != "aborting") l.aborts++;
  if (q.lane_change_state == "done" && l.done_t < 0.0) {
    l.done_t = in.t;
    if (const map::StopLine* sl = world::nextStopLine(a.route, s_ego)) l.done_distance_to_stop_line = sl->s - s_ego;
  }
  if (l.start_t >= 0.0 && !l.gap_following.empty()) {
    for (const ObjectSeen& o : in.objects) {
      if (o.id != l.gap_following || o.s > s_ego) continue;
      const double h = (s_ego - 0.5 * p_.vehicle_length - (o.s + 0.5 * o.length)) / std::max(o.speed, 0.1);
      if (l.min_new_follower_headway < 0.0 || h < l.min_new_follower_headway) l.min_new_follower_headway = h;
    }
  }
  l.state_before = q.lane_change_state;
  kpi_.laneChange(id, l);
}

char RunRecorder::nextSignal(const Av& a, double s_ego, const std::map<std::string, std::string>& signals) const {
  const map::StopLine* sl = world::nextStopLine(a.route, s_ego - p_.front_offset);
  if (sl == nullptr) return '-';
  const auto st = signals.find(sl->tl);
  if (st == signals.end() || sl->link_index < 0 || sl->link_index >= static_cast<int>(st->second.size())) return '?';
  return st->second[sl->link_index];
}

std::vector<ContactEpisode> RunRecorder::contacts(double t, const std::vector<Footprint>& vehicles,
                                                  const std::vector<std::pair<std::string, std::string>>& sumo) {
  std::set<std::string> driving;
  for (const auto& [id, a] : avs_)
    if (!a.arrived) driving.insert(id);
  const std::vector<Contact> boxes = findContacts(vehicles, driving, p_.contact_range, p_.contact_tolerance);
  std::vector<std::pair<std::string, std::string>> sumo_avs;  // SUMO's pairs with an AV still driving
  for (const auto& c : sumo)
    if (driving.count(c.first) || driving.count(c.second)) sumo_avs.push_back(c);
  std::vector<ContactEpisode> began = contacts_.step(t, boxes, sumo_avs);
  for (const ContactEpisode& e : began) {
    const std::string how = e.box && e.sumo ? "SUMO and box overlap" : e.box ? "box overlap" : "SUMO";
    for (const auto& [me, other] : {std::make_pair(e.a, e.b), std::make_pair(e.b, e.a)})
      if (driving.count(me)) kpi_.collision(me, t, other + " (" + how + ")");
  }
  std::vector<KpiRecorder::Contact> all;
  for (const ContactEpisode& e : contacts_.episodes()) all.push_back({e.a, e.b, e.t_begin, e.depth, e.box, e.sumo});
  kpi_.setContacts(std::move(all));
  return began;
}

void RunRecorder::finish() {
  for (auto& [id, a] : avs_)  // an arrival point never reached: where it ended
    if (a.s_arrival >= 0.0 && !a.arrived && a.stepped) kpi_.destination(id, a.destination_error, false);
  closeLogs();
}

}  // namespace eval
}  // namespace coopdrive
