#include "coopdrive/tactical/lane_change.hpp"
#include "coopdrive/common/param_check.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "coopdrive/common/yaml.hpp"

namespace coopdrive {
namespace tactical {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
const common::ParamCheck check("LaneChangeParams");
}  // namespace

void LaneChangeParams::validate() const {
  check(lane_half_width > 0.0, "lane_half_width", "must be > 0", lane_half_width);
  check(range_ahead > 0.0, "range_ahead", "must be > 0", range_ahead);
  check(range_behind > 0.0, "range_behind", "must be > 0", range_behind);
  check(standstill_gap >= 0.0, "standstill_gap", "must be >= 0", standstill_gap);
  check(start_headway_front > 0.0, "start_headway_front", "must be > 0", start_headway_front);
  check(start_headway_rear > 0.0, "start_headway_rear", "must be > 0", start_headway_rear);
  check(w_distance >= 0.0, "w_distance", "must be >= 0", w_distance);
  check(w_speed >= 0.0, "w_speed", "must be >= 0", w_speed);
  check(w_headway >= 0.0, "w_headway", "must be >= 0", w_headway);
  check(switch_margin >= 0.0, "switch_margin", "must be >= 0", switch_margin);
  check(switch_time >= 0.0, "switch_time", "must be >= 0", switch_time);
  check(merge_gain > 0.0, "merge_gain", "must be > 0", merge_gain);
  check(fit_margin >= 0.0, "fit_margin", "must be >= 0", fit_margin);
  check(duration > 0.0, "duration", "must be > 0", duration);
  check(min_transition_speed > 0.0, "min_transition_speed", "must be > 0", min_transition_speed);
  check(transition_lat_accel > 0.0, "transition_lat_accel", "must be > 0", transition_lat_accel);
  check(done_offset > 0.0, "done_offset", "must be > 0", done_offset);
}

LaneChangeParams loadLaneChangeParams(const std::string& path) {
  using common::requireValue;
  const YAML::Node root = common::loadYamlFile(path);
  const YAML::Node n = common::requireNode(root, "lane_change", path);
  const std::string c = path + ":lane_change";
  common::KnownKeys known(n, c);  // a key not read below is refused (did you mean ...)
  LaneChangeParams p;
  // One half width for every "a vehicle is on that lane" of the tactical layer (the speed
  // decision's, the world model's, the gap analysis's): speed.lane_half_width.
  p.lane_half_width = requireValue<double>(common::requireNode(root, "speed", path), "lane_half_width", path + ":speed");
  p.range_ahead = requireValue<double>(n, "range_ahead", c);
  p.range_behind = requireValue<double>(n, "range_behind", c);
  p.standstill_gap = requireValue<double>(n, "standstill_gap", c);
  p.start_headway_front = requireValue<double>(n, "start_headway_front", c);
  p.start_headway_rear = requireValue<double>(n, "start_headway_rear", c);
  p.w_distance = requireValue<double>(n, "w_distance", c);
  p.w_speed = requireValue<double>(n, "w_speed", c);
  p.w_headway = requireValue<double>(n, "w_headway", c);
  p.switch_margin = requireValue<double>(n, "switch_margin", c);
  p.switch_time = requireValue<double>(n, "switch_time", c);
  p.merge_gain = requireValue<double>(n, "merge_gain", c);
  p.fit_margin = requireValue<double>(n, "fit_margin", c);
  p.duration = requireValue<double>(n, "duration", c);
  p.min_transition_speed = requireValue<double>(n, "min_transition_speed", c);
  p.transition_lat_accel = requireValue<double>(n, "transition_lat_accel", c);
  p.done_offset = requireValue<double>(n, "done_offset", c);
  known.check();
  return common::validatedFrom(path, p);
}

std::vector<Gap> analyseGaps(const LaneChangeParams& p, double ego_s, double ego_speed, double ego_length,
                             std::vector<LaneObject> objects) {
  objects.erase(std::remove_if(objects.begin(), objects.end(),
                               [&](const LaneObject& o) {
                                 return !std::isfinite(o.s) || !std::isfinite(o.speed) ||
                                        o.s > ego_s + p.range_ahead || o.s < ego_s - p.range_behind;
                               }),
                objects.end());
  std::sort(objects.begin(), objects.end(), [](const LaneObject& a, const LaneObject& b) { return a.s > b.s; });
  std::vector<Gap> gaps;
  for (std::size_t i = 0; i <= objects.size(); ++i) {
    const LaneObject* pre = i > 0 ? &objects[i - 1] : nullptr;
    const LaneObject* fol = i < objects.size() ? &objects[i] : nullptr;
    Gap g;
    g.s_max = kInf;
    g.s_min = -kInf;
    if (pre != nullptr) {
      g.preceding = pre->id;
      g.v_preceding = pre->speed;
      g.s_max = pre->s - 0.5 * pre->length - p.standstill_gap - p.start_headway_front * ego_speed - 0.5 * ego_length;
    }
    if (fol != nullptr) {
      g.following = fol->id;
      g.v_following = fol->speed;
      g.s_min = fol->s + 0.5 * fol->length + p.standstill_gap + p.start_headway_rear * fol->speed + 0.5 * ego_length;
    }
    g.feasible = g.s_min <= g.s_max;
    const double m = g.feasible ? std::min(p.fit_margin, 0.5 * (g.s_max - g.s_min)) : 0.0;
    g.fit_s = std::clamp(ego_s, std::min(g.s_min, g.s_max) + m, g.s_max - m);
    const double v_gap = fol != nullptr ? fol->speed : pre != nullptr ? pre->speed : ego_speed;
    const double slack = (g.s_max - g.s_min) / std::max(ego_speed, 1.0);
    g.cost = g.feasible ? p.w_distance * std::abs(g.fit_s - ego_s) + p.w_speed * std::abs(v_gap - ego_speed) +
                              (std::isfinite(slack) ? p.w_headway / std::max(slack, 1e-3) : 0.0)
                        : kInf;
    gaps.push_back(g);
  }
  return gaps;
}

const char* toString(LaneChangeState s) {
  switch (s) {
    case LaneChangeState::kIdle: return "idle";
    case LaneChangeState::kMerging: return "merging";
    case LaneChangeState::kChanging: return "changing";
    case LaneChangeState::kAborting: return "aborting";
    case LaneChangeState::kDone: return "done";
  }
  return "?";
}

LaneChanger::LaneChanger(const LaneChangeParams& params) : p_(params) { p_.validate(); }

void LaneChanger::request(double /*t*/) {
  if (state_ != LaneChangeState::kIdle) return;
  state_ = LaneChangeState::kMerging;
  has_choice_ = false;
  challenger_since_ = -1.0;
}

void LaneChanger::reset() {
  state_ = LaneChangeState::kIdle;
  has_choice_ = false;
  challenger_since_ = -1.0;
  chosen_ = Gap{};
}

Gap LaneChanger::choose(const Input& in, const std::vector<Gap>& gaps, int* index) {
  // The gap choice is not convex and the traffic moves: the choice sticks
  // unless another gap is cheaper by switch_margin for switch_time (3.1.3.1,
  // "gap consistency").
  int best = -1, cur = -1;
  for (int i = 0; i < static_cast<int>(gaps.size()); ++i) {
    if (gaps[i].feasible && (best < 0 || gaps[i].cost < gaps[best].cost)) best = i;
    if (has_choice_ && gaps[i].sameAs(chosen_)) cur = i;
  }
  const bool committed = state_ == LaneChangeState::kChanging;
  if (!committed && best >= 0 && (!has_choice_ || cur < 0)) {
    cur = best;
    challenger_since_ = -1.0;
  } else if (!committed && best >= 0 && best != cur &&
             (!gaps[cur].feasible || gaps[best].cost < gaps[cur].cost * (1.0 - p_.switch_margin))) {
    if (challenger_since_ < 0.0 || !gaps[best].sameAs(challenger_)) {
      challenger_ = gaps[best];
      challenger_since_ = in.t;
    }
    if (in.t - challenger_since_ >= p_.switch_time) {
      cur = best;
      challenger_since_ = -1.0;
    }
  } else {
    challenger_since_ = -1.0;
  }
  *index = cur;
  if (cur < 0) return has_choice_ ? chosen_ : Gap{};
  chosen_ = gaps[cur];
  has_choice_ = true;
  return chosen_;
}

double LaneChanger::mergeSpeed(const Input& in, const Gap& g) const {
  // 3.1.3: "vehicle speed must be adapted based on the gap's following vehicle".
  if (!has_choice_ || (g.following.empty() && g.preceding.empty())) return 0.0;
  const double v_ref = !g.following.empty() ? g.v_following : g.v_preceding;
  return std::max(0.0, v_ref + p_.merge_gain * (g.fit_s - in.s_target));
}

LaneChangeOutput LaneChanger::update(const Input& in) {
  LaneChangeOutput out;
  if (state_ == LaneChangeState::kIdle || state_ == LaneChangeState::kDone) {
    out.state = state_;
    out.follow_target = state_ == LaneChangeState::kDone;
    return out;
  }
  out.gaps = analyseGaps(p_, in.s_target, in.speed, in.ego_length, in.target_objects);
  out.gap = choose(in, out.gaps, &out.gap_index);
  const double length = std::max(in.speed, p_.min_transition_speed) * p_.duration;
  switch (state_) {
    case LaneChangeState::kMerging:
      // The DMM decides whether the change is feasible and safe now (D3.3
      // 3.2.1, docs/dmm.md); it starts from where the ego is.
      if (in.go) {
        state_ = LaneChangeState::kChanging;
        tr_s_ = in.s_target;
        tr_d_ = in.d_target;
        tr_len_ = length;
      }
      break;
    case LaneChangeState::kChanging: {
      // The DMM aborts (T15/T19 condition 2); an abort is clean only while
      // the ego is still nearer its own lane.
      const bool crossed = std::abs(in.d_target) < std::abs(in.d_origin);
      if (in.abort && !crossed) {
        state_ = LaneChangeState::kAborting;
        tr_s_ = in.s_origin;
        tr_d_ = in.d_origin;
        tr_len_ = length;
      } else if (in.s_target >= tr_s_ + tr_len_ && std::abs(in.d_target) < p_.done_offset) {
        state_ = LaneChangeState::kDone;
      }
      break;
    }
    case LaneChangeState::kAborting:
      if (in.go) {  // the DMM decided the change again (its gap is safe again): from where the ego is
        state_ = LaneChangeState::kChanging;
        tr_s_ = in.s_target;
        tr_d_ = in.d_target;
        tr_len_ = length;
      } else if (in.s_origin >= tr_s_ + tr_len_ && std::abs(in.d_origin) < p_.done_offset) {
        state_ = LaneChangeState::kMerging;
        has_choice_ = false;  // the gap closed: choose again
      }
      break;
    default:
      break;
  }
  out.state = state_;
  out.follow_target = state_ == LaneChangeState::kChanging || state_ == LaneChangeState::kDone;
  out.transition = state_ == LaneChangeState::kChanging || state_ == LaneChangeState::kAborting;
  if (out.transition) {
    out.transition_s = tr_s_;
    out.transition_offset = tr_d_;
    out.transition_length = tr_len_;
  }
  if (state_ == LaneChangeState::kMerging || state_ == LaneChangeState::kChanging) out.merge_speed = mergeSpeed(in, out.gap);
  // Along the transition the peak curvature is 5.7735 |d0| / L^2 (the quintic's
  // peak second derivative): a speed above sqrt(a / kappa) would exceed the
  // lateral acceleration the transition was meant to have, whatever speed the
  // ego starts it at (an overtake accelerates through it).
  if (out.transition && std::abs(tr_d_) > 1e-3)
    out.transition_speed = std::sqrt(p_.transition_lat_accel * tr_len_ * tr_len_ / (5.7735 * std::abs(tr_d_)));
  return out;
}

}  // namespace tactical
}  // namespace coopdrive
