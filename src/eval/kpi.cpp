#include "coopdrive/eval/kpi.hpp"

#include "coopdrive/common/json.hpp"

#include "coopdrive/common/atomic_file.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace coopdrive {
namespace eval {

namespace {
constexpr double kStopSpeed = 0.1;    // [m/s] below it a moving car has stopped
constexpr double kMoveSpeed = 0.5;    // [m/s] above it it moves again
constexpr double kHeadwaySpeed = 1.0; // [m/s] time headway is measured above this ego speed

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(q * v.size())) - 1;
  return v[std::min(i, v.size() - 1)];
}
std::string num(double v) { return common::jsonNumber(v); }
std::string quoted(const std::string& v) { return common::jsonQuoted(v); }
bool changing(int state) { return state == 3 || state == 4; }  // LEFT/RIGHT_LANE_CHANGE
}  // namespace

std::string dmmStateName(int state) {
  static const char* kNames[] = {"LANE_KEEP", "DISTANCE_KEEP", "STOP_AND_GO", "LEFT_LANE_CHANGE", "RIGHT_LANE_CHANGE",
                                 "DESTINATION"};
  return state >= 0 && state < 6 ? kNames[state] : "?";
}

void KpiRecorder::destination(const std::string& id, double error, bool reached) {
  Av& a = av(id);
  a.has_destination = true;
  a.destination_error = error;
  a.destination_reached = reached;
}

void KpiRecorder::platoonCycle(const std::string& id, double t, int platooning, int distance,
                               const std::string& transition) {
  Av& a = av(id);
  a.has_platoon = true;
  if (a.platoon_last_t >= 0.0 && t > a.platoon_last_t) {
    const double dt = t - a.platoon_last_t;
    if (a.platoon_last_state == 2) a.in_platoon_s += dt;
    if (a.platoon_last_state == 1 || a.platoon_last_state == 2) {
      if (a.platoon_last_distance == 1) a.close_s += dt;
      if (a.platoon_last_distance == 2) a.gap_s += dt;
    }
  }
  if (t >= a.platoon_last_t) {
    a.platoon_last_t = t;
    a.platoon_last_state = platooning;
    a.platoon_last_distance = distance;
  }
  if (!transition.empty() && transition != a.platoon_last_transition) {
    a.platoon_transitions.emplace_back(t, transition);
    a.platoon_last_transition = transition;
  }
}

void KpiRecorder::dmmCycle(const std::string& id, const DmmCycle& c) {
  Av& a = av(id);
  a.has_dmm = true;
  if (c.transition != 0) a.transitions.push_back(c);
  if (changing(c.state) && !changing(a.dmm_last_state)) a.dmm_change_aborted = false;  // a change begins
  if (c.abort && !a.dmm_last_abort) {
    a.lc_aborts++;
    a.dmm_change_aborted = true;
  }
  if (changing(a.dmm_last_state) && c.state != a.dmm_last_state) {  // a change ends
    if (!a.dmm_change_aborted && !c.abort) a.lc_completed++;
    a.dmm_change_aborted = false;
  }
  if (c.lam_status == 3 && a.dmm_last_lam != 3) a.lam_refused++;   // LAM_REFUSED
  if (c.lam_status == 2 && a.dmm_last_lam != 2) a.lam_accepted++;  // LAM_ACCEPTED
  a.dmm_last_state = c.state;
  a.dmm_last_abort = c.abort;
  a.dmm_last_lam = c.lam_status;
}

void KpiRecorder::event(int index, double t, const std::string& vehicle, const std::string& action) {
  events_.push_back({index, t, vehicle, action});
}

KpiRecorder::Av& KpiRecorder::av(const std::string& id) {
  const auto it = avs_.find(id);
  if (it == avs_.end()) throw std::invalid_argument("[KpiRecorder] unknown vehicle '" + id + "'");
  return it->second;
}

void KpiRecorder::addVehicle(const std::string& id) {
  if (avs_.emplace(id, Av{}).second) order_.push_back(id);
}

void KpiRecorder::sample(const std::string& id, const KpiSample& s) {
  Av& a = av(id);
  if (a.first_t < 0.0) a.first_t = s.t;
  a.samples++;
  if (!s.changing_lane) {
    a.sum_dev2 += s.lateral_deviation * s.lateral_deviation;
    a.dev_samples++;
  }
  a.max_long = std::max(a.max_long, std::abs(s.long_accel));
  a.max_lat = std::max(a.max_lat, std::abs(s.lat_accel));
  a.max_over_limit = std::max(a.max_over_limit, s.speed - s.speed_limit);
  if (a.has_last && s.t > a.last_t) {
    const double jerk = std::abs(s.long_accel - a.last_accel) / (s.t - a.last_t);
    a.max_jerk = std::max(a.max_jerk, jerk);
    if (s.t - a.last_safety_braking > promises_.safety_braking_window + 1e-9) a.comfort_jerk.push_back(jerk);
  }
  if (s.speed > kMoveSpeed) a.moving = true;
  if (a.moving && s.speed < kStopSpeed) {
    a.stops++;
    a.moving = false;
  }
  if (s.front_gap >= 0.0) {
    const std::string leader = s.front_id.empty() ? "?" : s.front_id;  // "?": one without a name
    if (leader != a.leader) {
      a.leader = leader;
      a.leader_since = s.t;
    }
    if (s.speed > kHeadwaySpeed) a.min_headway = std::min(a.min_headway, s.front_gap / s.speed);
    if (s.speed > kHeadwaySpeed && s.t - a.leader_since >= promises_.headway_grace - 1e-9)
      a.min_following = std::min(a.min_following, s.front_gap / s.speed);
    if (s.speed > s.front_speed) a.min_ttc = std::min(a.min_ttc, s.front_gap / (s.speed - s.front_speed));
  } else {
    a.leader.clear();
  }
  a.last_t = s.t;
  a.last_accel = s.long_accel;
  a.has_last = true;
}

void KpiRecorder::solve(const std::string& id, double ms, bool missed, bool fallback) {
  Av& a = av(id);
  a.solve_ms.push_back(ms);
  a.deadline_misses += missed || fallback ? 1 : 0;
  a.fallbacks += fallback ? 1 : 0;
}

void KpiRecorder::hold(const std::string& id) { av(id).holds++; }
void KpiRecorder::safetyBraking(const std::string& id) {
  Av& a = av(id);
  a.safety_braking++;
  a.last_safety_braking = a.has_last ? a.last_t : 0.0;
}

void KpiRecorder::collision(const std::string& id, double t, const std::string& other) {
  Av& a = av(id);
  a.collisions++;
  a.collision_log.push_back(num(t) + " s with " + other);
}

int KpiRecorder::frontMoved(const std::string& id, double t, double front_before, double front_now,
                            const std::vector<StopLineState>& lines) {
  Av& a = av(id);
  int n = 0;
  for (const StopLineState& l : lines)
    if (front_before < l.s && front_now >= l.s && (l.state == 'r' || l.state == 'R' || l.state == 'u')) {
      a.red_light++;
      a.red_light_log.push_back(num(t) + " s at " + l.tl);
      ++n;
    }
  return n;
}

void KpiRecorder::laneChange(const std::string& id, const LaneChangeKpi& k) {
  Av& a = av(id);
  a.lane_change = k;
  a.has_lane_change = true;
}

void KpiRecorder::arrived(const std::string& id, double t) {
  Av& a = av(id);
  if (a.travel_time < 0.0) a.travel_time = t - std::max(0.0, a.first_t);
}

void KpiRecorder::departed(const std::string& id, double asked, double inserted) {
  Av& a = av(id);
  a.depart_asked = asked;
  a.inserted = inserted;
}

std::string KpiRecorder::avJson(const Av& a, bool per_av) const {
  std::ostringstream o;
  const double travel = a.travel_time >= 0.0 ? a.travel_time : a.last_t - std::max(0.0, a.first_t);
  o << "{\"collisions\": " << a.collisions << ", \"min_ttc_s\": " << num(a.min_ttc < 1e8 ? a.min_ttc : NAN)
    << ", \"min_time_headway_s\": " << num(a.min_headway < 1e8 ? a.min_headway : NAN)
    << ", \"min_following_headway_s\": " << num(a.min_following < 1e8 ? a.min_following : NAN)
    << ", \"red_light_violations\": " << a.red_light << ", \"stops\": " << a.stops
    << ", \"travel_time_s\": " << num(travel) << ", \"arrived\": " << (a.travel_time >= 0.0 ? "true" : "false")
    << ", \"max_abs_long_accel\": " << num(a.max_long) << ", \"max_abs_lat_accel\": " << num(a.max_lat)
    << ", \"max_abs_jerk\": " << num(a.max_jerk)
    << ", \"comfort_jerk\": {\"p99\": " << num(percentile(a.comfort_jerk, 0.99)) << ", \"max\": "
    << num(a.comfort_jerk.empty() ? 0.0 : *std::max_element(a.comfort_jerk.begin(), a.comfort_jerk.end()))
    << ", \"samples\": " << a.comfort_jerk.size() << "}"
    << ", \"rms_lateral_deviation_m\": " << num(a.dev_samples ? std::sqrt(a.sum_dev2 / a.dev_samples) : NAN)
    << ", \"max_speed_over_limit\": " << num(a.samples ? a.max_over_limit : NAN)
    << ", \"solve_time_ms\": {\"median\": " << num(percentile(a.solve_ms, 0.5)) << ", \"p99\": "
    << num(percentile(a.solve_ms, 0.99)) << ", \"max\": "
    << num(a.solve_ms.empty() ? 0.0 : *std::max_element(a.solve_ms.begin(), a.solve_ms.end()))
    << ", \"count\": " << a.solve_ms.size() << "}, \"deadline_misses\": " << a.deadline_misses
    << ", \"fallback_cycles\": " << a.fallbacks << ", \"hold_cycles\": " << a.holds << ", \"safety_braking_cycles\": " << a.safety_braking
    << ", \"samples\": " << a.samples;
  if (a.has_lane_change) {
    const LaneChangeKpi& l = a.lane_change;
    auto opt = [](double v) { return v < 0.0 ? std::string("null") : num(v); };
    o << ", \"lane_change\": {\"state\": \"" << l.state << "\", \"target_lane\": \"" << l.target_lane
      << "\", \"gap_index\": " << l.gap_index << ", \"gap_preceding\": \"" << l.gap_preceding
      << "\", \"gap_following\": \"" << l.gap_following << "\", \"start_t\": " << opt(l.start_t)
      << ", \"start_s\": " << num(l.start_s) << ", \"done_t\": " << opt(l.done_t)
      << ", \"done_distance_to_stop_line_m\": " << opt(l.done_distance_to_stop_line)
      << ", \"min_new_follower_headway_s\": " << opt(l.min_new_follower_headway) << ", \"aborts\": " << l.aborts
      << "}";
  }
  if (per_av) {
    auto opt = [](double v) { return v < 0.0 ? std::string("null") : num(v); };
    o << ", \"depart_s\": " << opt(a.depart_asked) << ", \"inserted_s\": " << opt(a.inserted)
      << ", \"insertion_delay_s\": " << (a.inserted >= 0.0 ? num(a.inserted - a.depart_asked) : "null");
    o << ", \"destination_error\": " << (a.has_destination ? num(a.destination_error) : "null")
      << ", \"destination_reached\": " << (a.has_destination ? (a.destination_reached ? "true" : "false") : "null");
    o << ", \"dmm\": {";
    if (a.has_dmm) {
      o << "\"transitions\": [";
      for (std::size_t i = 0; i < a.transitions.size(); ++i) {
        const DmmCycle& c = a.transitions[i];
        o << (i ? ", " : "") << "{\"t\": " << num(c.t) << ", \"s\": " << num(c.s) << ", \"from\": \""
          << dmmStateName(c.previous_state) << "\", \"to\": \"" << dmmStateName(c.state)
          << "\", \"transition\": " << c.transition << ", \"condition\": " << c.condition;
        if (c.abort) o << ", \"abort\": true";
        o << "}";
      }
      o << "], \"lane_changes_completed\": " << a.lc_completed << ", \"lane_change_aborts\": " << a.lc_aborts
        << ", \"lam_refused\": " << a.lam_refused << ", \"lam_accepted\": " << a.lam_accepted;
    }
    o << "}";
    o << ", \"platoon\": {";
    if (a.has_platoon) {
      o << "\"transitions\": [";
      for (std::size_t i = 0; i < a.platoon_transitions.size(); ++i) {
        std::string text;
        for (char ch : a.platoon_transitions[i].second) text += (ch == '"' || ch == '\\') ? '\'' : ch;
        o << (i ? ", " : "") << "{\"t\": " << num(a.platoon_transitions[i].first) << ", \"what\": \"" << text << "\"}";
      }
      o << "], \"in_platoon_s\": " << num(a.in_platoon_s) << ", \"close_s\": " << num(a.close_s)
        << ", \"gap_s\": " << num(a.gap_s);
    }
    o << "}";
  }
  o << ", \"collision_log\": [";
  for (std::size_t i = 0; i < a.collision_log.size(); ++i) o << (i ? ", " : "") << '"' << a.collision_log[i] << '"';
  o << "], \"red_light_log\": [";
  for (std::size_t i = 0; i < a.red_light_log.size(); ++i) o << (i ? ", " : "") << '"' << a.red_light_log[i] << '"';
  o << "]}";
  return o.str();
}

std::vector<std::string> KpiRecorder::violations() const {
  std::vector<std::string> v;
  auto fmt = [](double x) {
    std::ostringstream o;
    o.setf(std::ios::fixed);
    o.precision(2);
    o << x;
    return o.str();
  };
  bool all_arrived = !avs_.empty();
  for (const std::string& id : order_) {
    const Av& a = avs_.at(id);
    all_arrived = all_arrived && a.travel_time >= 0.0;
    if (a.collisions > 0)
      v.push_back(id + ": collision (" + std::to_string(a.collisions) + ")" +
                  (a.collision_log.empty() ? "" : ": " + a.collision_log.front()));
    if (a.red_light > 0)
      v.push_back(id + ": red-light violation (" + std::to_string(a.red_light) + ")" +
                  (a.red_light_log.empty() ? "" : ": " + a.red_light_log.front()));
    if (promises_.headway_floor > 0.0 && a.min_following < promises_.headway_floor)
      v.push_back(id + ": following headway " + fmt(a.min_following) + " s below its floor " +
                  fmt(promises_.headway_floor) + " s");
    const auto ex = promises_.expect.find(id);
    if (ex == promises_.expect.end()) continue;
    for (const std::string& k : ex->second) {
      std::string broken;
      if (k == "arrive" && a.travel_time < 0.0) broken = "it did not arrive";
      if (k == "lane_change" && a.lc_completed < 1)
        broken = "no lane change completed (" + std::to_string(a.lc_aborts) + " aborted)";
      if (k == "no_lane_change" && (a.lc_completed > 0 || a.lc_aborts > 0))
        broken = std::to_string(a.lc_completed) + " lane change(s) completed, " + std::to_string(a.lc_aborts) + " aborted";
      if (k == "lam_accepted" && a.lam_accepted < 1)
        broken = a.lam_refused > 0 ? "the LAM was refused" : "no LAM accepted";
      if (k == "lam_refused" && a.lam_refused < 1)
        broken = a.lam_accepted > 0 ? "the LAM was accepted" : "no LAM refused";
      if (k == "platoon" && !(a.in_platoon_s > 0.0)) broken = "never in a platoon";
      if (k == "destination" && !(a.has_destination && a.destination_reached))
        broken = a.has_destination ? "stopped " + fmt(a.destination_error) + " m from its destination" : "no destination stop";
      if (!broken.empty()) v.push_back(id + ": expected " + k + ": " + broken);
    }
  }
  if (simulated_ >= 0.0 && !all_arrived && simulated_ < promises_.asked_duration - 1e-6)
    v.push_back("run shorter than asked: " + fmt(simulated_) + " of " + fmt(promises_.asked_duration) + " s simulated");
  return v;
}

std::string KpiRecorder::json() const {
  // Worst case over the AVs (arrived: all of them).
  Av w;
  w.travel_time = 0.0;
  bool all_arrived = !avs_.empty();
  w.max_over_limit = -1e9;
  for (const auto& [id, a] : avs_) {
    all_arrived = all_arrived && a.travel_time >= 0.0;
    w.collisions += a.collisions;
    w.red_light += a.red_light;
    w.stops += a.stops;
    w.deadline_misses += a.deadline_misses;
    w.fallbacks += a.fallbacks;
    w.holds += a.holds;
    w.safety_braking += a.safety_braking;
    w.min_ttc = std::min(w.min_ttc, a.min_ttc);
    w.min_headway = std::min(w.min_headway, a.min_headway);
    w.min_following = std::min(w.min_following, a.min_following);
    w.max_long = std::max(w.max_long, a.max_long);
    w.max_lat = std::max(w.max_lat, a.max_lat);
    w.max_jerk = std::max(w.max_jerk, a.max_jerk);
    w.comfort_jerk.insert(w.comfort_jerk.end(), a.comfort_jerk.begin(), a.comfort_jerk.end());
    w.max_over_limit = std::max(w.max_over_limit, a.max_over_limit);
    w.travel_time = std::max(w.travel_time, a.travel_time >= 0.0 ? a.travel_time : a.last_t - std::max(0.0, a.first_t));
    w.solve_ms.insert(w.solve_ms.end(), a.solve_ms.begin(), a.solve_ms.end());
    w.collision_log.insert(w.collision_log.end(), a.collision_log.begin(), a.collision_log.end());
    for (const std::string& r : a.red_light_log) w.red_light_log.push_back(id + ": " + r);
    // rms: the worst AV's
    if (a.dev_samples && (w.dev_samples == 0 || a.sum_dev2 / a.dev_samples > w.sum_dev2 / w.dev_samples)) {
      w.sum_dev2 = a.sum_dev2;
      w.dev_samples = a.dev_samples;
      w.samples = a.samples;
    }
  }
  if (!all_arrived) w.travel_time = -1.0;
  w.last_t = 0.0;
  for (const auto& [id, a] : avs_) w.last_t = std::max(w.last_t, a.last_t - std::max(0.0, a.first_t));
  std::ostringstream o;
  std::string top = avJson(w, false);
  top = top.substr(1, top.size() - 2);  // without braces
  o << "{\n  \"scenario\": \"" << scenario_ << "\", \"ok\": " << (ok_ ? "true" : "false");
  if (!ok_) o << ", \"error\": " << quoted(error_);
  const std::vector<std::string> broken = violations();
  o << ", \"safe\": " << (broken.empty() ? "true" : "false") << ", \"violations\": [";
  for (std::size_t i = 0; i < broken.size(); ++i) o << (i ? ", " : "") << quoted(broken[i]);
  o << "]";
  o << ",\n  " << top << ",\n  \"real_time_factor\": " << num(real_time_factor_);
  o << ",\n  \"sumo_outputs\": [";
  for (std::size_t i = 0; i < sumo_outputs_.size(); ++i) {
    const RedirectedFile& f = sumo_outputs_[i];
    o << (i ? ", " : "") << "{\"source\": " << quoted(f.source) << ", \"what\": " << quoted(f.what)
      << ", \"from\": " << quoted(f.from) << ", \"to\": " << quoted(f.to) << "}";
  }
  o << "]";
  o << ",\n  \"events\": [";
  std::vector<bool> fired(static_cast<std::size_t>(std::max(0, event_count_)), false);
  for (std::size_t i = 0; i < events_.size(); ++i) {
    const Event& e = events_[i];
    o << (i ? ", " : "") << "{\"index\": " << e.index << ", \"t\": " << num(e.t) << ", \"vehicle\": " << quoted(e.vehicle)
      << ", \"action\": " << quoted(e.action) << "}";
    if (e.index >= 0 && e.index < static_cast<int>(fired.size())) fired[e.index] = true;
  }
  o << "], \"events_not_fired\": [";
  bool first_nf = true;
  for (std::size_t i = 0; i < fired.size(); ++i)
    if (!fired[i]) {
      o << (first_nf ? "" : ", ") << i;
      first_nf = false;
    }
  o << "]";
  // Every contact episode (SUMO's collisions and the oriented-box check, issue 18).
  o << ",\n  \"contacts\": [";
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const Contact& c = contacts_[i];
    o << (i ? ", " : "") << "{\"a\": " << quoted(c.a) << ", \"b\": " << quoted(c.b) << ", \"t_s\": " << num(c.t)
      << ", \"depth_m\": " << num(c.depth) << ", \"box\": " << (c.box ? "true" : "false")
      << ", \"sumo\": " << (c.sumo ? "true" : "false") << "}";
  }
  o << "]";
  // The fleet: how many AVs, how many arrived, sums of the safety counts and the
  // travel times as per_av reports them (time driven so far for an AV that did not arrive).
  int arrived = 0, collisions = 0, red_light = 0, stops = 0;
  double sum_travel = 0.0, max_travel = 0.0;
  for (const auto& [id, a] : avs_) {
    const double travel = a.travel_time >= 0.0 ? a.travel_time : a.last_t - std::max(0.0, a.first_t);
    arrived += a.travel_time >= 0.0 ? 1 : 0;
    collisions += a.collisions;
    red_light += a.red_light;
    stops += a.stops;
    sum_travel += travel;
    max_travel = std::max(max_travel, travel);
  }
  const bool any = !avs_.empty();
  o << ",\n  \"fleet\": {\"avs\": " << avs_.size() << ", \"ids\": [";
  for (std::size_t i = 0; i < order_.size(); ++i) o << (i ? ", " : "") << quoted(order_[i]);
  o << "], \"arrived\": " << arrived << ", \"collisions\": " << collisions
    << ", \"red_light_violations\": " << red_light << ", \"stops\": " << stops
    << ", \"mean_travel_time_s\": " << num(any ? sum_travel / static_cast<double>(avs_.size()) : NAN)
    << ", \"max_travel_time_s\": " << num(any ? max_travel : NAN) << "}";
  o << ",\n  \"per_av\": {";
  bool first = true;
  for (const auto& [id, a] : avs_) {
    o << (first ? "" : ",") << "\n    \"" << id << "\": " << avJson(a, true);
    first = false;
  }
  o << "\n  }\n}\n";
  return o.str();
}

void KpiRecorder::write(const std::string& path) const {
  // A reader never sees half a kpi.json.
  if (!common::writeFileAtomically(path, json()))
    throw std::runtime_error("[KpiRecorder::write] cannot write '" + path + "'");
}

}  // namespace eval
}  // namespace coopdrive
