#include "coopdrive/platoon/platoon.hpp"
#include "coopdrive/common/param_check.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>

#include "coopdrive/common/yaml.hpp"

// The semantics (who initiates, when states change, the speed candidate) are
// written down in docs/platoon.md; this file follows it section by section.

namespace coopdrive {
namespace platoon {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
/// [m/s] below this ego speed a time headway is not defined (the Output says NaN).
constexpr double kMinHeadwaySpeed = 0.5;
/// The members list never grows beyond what `position` (uint8) can number.
constexpr std::size_t kMaxMembers = 256;

using PeerIndex = std::map<std::string, const Peer*>;

const common::ParamCheck check("platoon::Params");

std::string fixed(double v, int decimals) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

/// A peer is used only with a fresh CAM and finite fields (gap NaN = not
/// seen, platoon_age +inf = no platoon message are legal values).
bool usable(const Peer& p, const std::string& ego_id, double cam_timeout) {
  if (p.id.empty() || p.id == ego_id) return false;
  if (!std::isfinite(p.cam_age) || p.cam_age > cam_timeout) return false;
  if (!std::isfinite(p.speed) || !std::isfinite(p.accel) || !std::isfinite(p.common_route)) return false;
  if (std::isinf(p.gap)) return false;
  if (std::isnan(p.platoon_age) || p.platoon_age == -std::numeric_limits<double>::infinity()) return false;
  for (const TrajectorySample& s : p.trajectory)
    if (!std::isfinite(s.t) || !std::isfinite(s.speed)) return false;
  return true;
}

/// The planned speed at `t` from `traj` (linear interpolation), only if the
/// samples are in time order and cover t.
bool trajectorySpeed(const std::vector<TrajectorySample>& traj, double t, double* v) {
  if (traj.empty() || t < traj.front().t || t > traj.back().t) return false;
  for (std::size_t i = 1; i < traj.size(); ++i)
    if (traj[i].t < traj[i - 1].t) return false;
  for (std::size_t i = 1; i < traj.size(); ++i) {
    const TrajectorySample &a = traj[i - 1], &b = traj[i];
    if (t > b.t) continue;
    const double dt = b.t - a.t;
    const double w = dt > 0.0 ? (t - a.t) / dt : 1.0;
    *v = std::max(0.0, a.speed + w * (b.speed - a.speed));
    return true;
  }
  *v = std::max(0.0, traj.back().speed);  // a single sample exactly at t
  return true;
}

std::uint8_t nextPosition(std::uint8_t pos) { return pos == 255 ? pos : static_cast<std::uint8_t>(pos + 1); }

void clearPlatoon(Output& o) {
  o.role = Role::kNone;
  o.platoon_id.clear();
  o.position = 0;
  o.predecessor.clear();
  o.follower.clear();
  o.members.clear();
}

}  // namespace

// ------------------------------------------------------------------ strings
const char* toString(PlatooningState s) {
  switch (s) {
    case PlatooningState::kNotInPlatoon: return "NOT_IN_PLATOON";
    case PlatooningState::kForming: return "FORMING";
    case PlatooningState::kInPlatoon: return "IN_PLATOON";
    case PlatooningState::kLeaving: return "LEAVING";
  }
  return "UNKNOWN";
}
const char* toString(MessageState s) {
  switch (s) {
    case MessageState::kCamOnly: return "CAM_ONLY";
    case MessageState::kPlatoonNoTrajectory: return "PLATOON_NO_TRAJECTORY";
    case MessageState::kPlatoonWithTrajectory: return "PLATOON_WITH_TRAJECTORY";
  }
  return "UNKNOWN";
}
const char* toString(DistanceState s) {
  switch (s) {
    case DistanceState::kNormal: return "NORMAL";
    case DistanceState::kClose: return "CLOSE";
    case DistanceState::kGap: return "GAP";
  }
  return "UNKNOWN";
}
const char* toString(Role r) {
  switch (r) {
    case Role::kNone: return "NONE";
    case Role::kLeader: return "LEADER";
    case Role::kFollower: return "FOLLOWER";
    case Role::kJoiner: return "JOINER";
    case Role::kLeaver: return "LEAVER";
  }
  return "UNKNOWN";
}

// ------------------------------------------------------------------ params
void Params::validate() const {
  check(min_common_route > 0.0, "min_common_route", "must be > 0", min_common_route);
  check(leave_common_route >= 0.0 && leave_common_route < min_common_route, "leave_common_route",
        "must be >= 0 and < min_common_route", leave_common_route);
  check(max_form_gap > 0.0, "max_form_gap", "must be > 0", max_form_gap);
  check(max_speed_difference > 0.0, "max_speed_difference", "must be > 0", max_speed_difference);
  check(normal_headway > 0.0, "normal_headway", "must be > 0", normal_headway);
  check(close_headway > 0.0 && close_headway < normal_headway, "close_headway", "must be > 0 and < normal_headway",
        close_headway);
  check(gap_headway > normal_headway, "gap_headway", "must be > normal_headway", gap_headway);
  check(standstill_gap >= 0.0, "standstill_gap", "must be >= 0", standstill_gap);
  check(headway_gain > 0.0, "headway_gain", "must be > 0", headway_gain);
  check(max_brake > 0.0, "max_brake", "must be > 0", max_brake);
  check(brake_horizon > 0.0, "brake_horizon", "must be > 0", brake_horizon);
  check(max_catch_up > 0.0, "max_catch_up", "must be > 0", max_catch_up);
  check(leader_wait_speed >= 0.0, "leader_wait_speed", "must be >= 0", leader_wait_speed);
  check(leader_wait_rate > 0.0, "leader_wait_rate", "must be > 0", leader_wait_rate);
  check(leader_wait_gain > 0.0, "leader_wait_gain", "must be > 0", leader_wait_gain);
  check(platoon_headroom >= 0.0, "platoon_headroom", "must be >= 0", platoon_headroom);
  check(leader_wait_stop >= 0.0, "leader_wait_stop", "must be >= 0", leader_wait_stop);
  check(leader_wait_start > leader_wait_stop, "leader_wait_start", "must be > leader_wait_stop", leader_wait_start);
  check(close_tolerance > 0.0, "close_tolerance", "must be > 0", close_tolerance);
  check(cam_timeout > 0.0, "cam_timeout", "must be > 0", cam_timeout);
  check(message_timeout > 0.0, "message_timeout", "must be > 0", message_timeout);
  check(lost_timeout >= message_timeout, "lost_timeout", "must be >= message_timeout", lost_timeout);
  check(forming_timeout > 0.0, "forming_timeout", "must be > 0", forming_timeout);
  check(leaving_time > 0.0, "leaving_time", "must be > 0", leaving_time);
  check(gap_hold_time >= 0.0, "gap_hold_time", "must be >= 0", gap_hold_time);
  check(rejoin_hold >= 0.0, "rejoin_hold", "must be >= 0", rejoin_hold);
  check(trajectory_lookahead >= 0.0, "trajectory_lookahead", "must be >= 0", trajectory_lookahead);
}

Params loadParams(const std::string& yaml_path) {
  using common::requireValue;
  const YAML::Node n = common::loadYamlFile(yaml_path);
  const std::string& c = yaml_path;
  common::KnownKeys known(n, c);  // a key not read below is refused (did you mean ...)
  Params p;
  p.min_common_route = requireValue<double>(n, "min_common_route", c);
  p.leave_common_route = requireValue<double>(n, "leave_common_route", c);
  p.max_form_gap = requireValue<double>(n, "max_form_gap", c);
  p.max_speed_difference = requireValue<double>(n, "max_speed_difference", c);
  p.normal_headway = requireValue<double>(n, "normal_headway", c);
  p.close_headway = requireValue<double>(n, "close_headway", c);
  p.gap_headway = requireValue<double>(n, "gap_headway", c);
  p.standstill_gap = requireValue<double>(n, "standstill_gap", c);
  p.headway_gain = requireValue<double>(n, "headway_gain", c);
  p.max_brake = requireValue<double>(n, "max_brake", c);
  p.brake_horizon = requireValue<double>(n, "brake_horizon", c);
  p.max_catch_up = requireValue<double>(n, "max_catch_up", c);
  p.leader_wait_speed = requireValue<double>(n, "leader_wait_speed", c);
  p.leader_wait_rate = requireValue<double>(n, "leader_wait_rate", c);
  p.leader_wait_gain = requireValue<double>(n, "leader_wait_gain", c);
  p.platoon_headroom = requireValue<double>(n, "platoon_headroom", c);
  p.leader_wait_start = requireValue<double>(n, "leader_wait_start", c);
  p.leader_wait_stop = requireValue<double>(n, "leader_wait_stop", c);
  p.close_tolerance = requireValue<double>(n, "close_tolerance", c);
  p.cam_timeout = requireValue<double>(n, "cam_timeout", c);
  p.message_timeout = requireValue<double>(n, "message_timeout", c);
  p.lost_timeout = requireValue<double>(n, "lost_timeout", c);
  p.forming_timeout = requireValue<double>(n, "forming_timeout", c);
  p.leaving_time = requireValue<double>(n, "leaving_time", c);
  p.gap_hold_time = requireValue<double>(n, "gap_hold_time", c);
  p.rejoin_hold = requireValue<double>(n, "rejoin_hold", c);
  p.trajectory_lookahead = requireValue<double>(n, "trajectory_lookahead", c);
  known.check();
  return common::validatedFrom(yaml_path, p);
}

// ------------------------------------------------------------------ logic
/// What the ego knows this cycle.
struct PlatoonLogic::Cycle {
  const Input& in;
  const Params& p;
  bool able = false;  ///< the ego has an id and is capable and wants to platoon
  PeerIndex peers;    ///< the usable peers by id (the freshest CAM if an id repeats)
  std::vector<std::string> notes;  ///< this cycle's transitions
  std::string gap_closed_for;      ///< the merger whose hold ended this cycle

  Cycle(const Input& input, const Params& params) : in(input), p(params) {}
  const Peer* find(const std::string& id) const {
    if (id.empty()) return nullptr;
    const auto it = peers.find(id);
    return it == peers.end() ? nullptr : it->second;
  }
  /// Its platoon message is within message_timeout.
  bool fresh(const Peer& x) const { return x.platoon_age <= p.message_timeout; }
  /// Its platoon message's fields still count (within lost_timeout).
  bool known(const Peer& x) const { return x.platoon_age <= p.lost_timeout; }
  std::string whyUnable() const {
    if (in.ego_id.empty()) return "no ego id";
    return !in.capable ? "not capable" : "no desire";
  }
};

PlatoonLogic::PlatoonLogic(const Params& p) : p_(p) { p_.validate(); }

Output PlatoonLogic::step(const Input& in) {
  try {
    runCycle(in);
  } catch (const std::exception& e) {
    // Nothing in the cycle throws by design (at most std::bad_alloc): keep the states, withdraw the speed.
    out_.speed = 0.0;
    out_.speed_for.clear();
    out_.used_trajectory = false;
    out_.last_transition = std::string("internal error, speed withdrawn: ") + e.what();
  }
  return out_;
}

void PlatoonLogic::runCycle(const Input& in) {
  Output& o = out_;
  o.speed = 0.0;
  o.speed_for.clear();
  o.used_trajectory = false;
  o.predecessor_fresh = false;
  o.time_headway = kNaN;
  o.spacing_reached = false;
  if (!std::isfinite(in.now)) return;  // no timer can run on it: keep the states, no candidate

  Cycle c(in, p_);
  c.able = !in.ego_id.empty() && in.capable && in.desire;
  for (const Peer& x : in.peers) {
    if (!usable(x, in.ego_id, p_.cam_timeout)) continue;
    const auto it = c.peers.find(x.id);
    if (it == c.peers.end() || x.cam_age < it->second->cam_age) c.peers[x.id] = &x;
  }

  switch (o.platooning) {
    case PlatooningState::kNotInPlatoon: stepNotInPlatoon(c); break;
    case PlatooningState::kForming: stepForming(c); break;
    case PlatooningState::kInPlatoon: stepInPlatoon(c); break;
    case PlatooningState::kLeaving: stepLeaving(c); break;
  }
  updateDistance(c);
  computeSpeeds(c);

  // The members as the ego knows them: the predecessor chain up to the leader, the ego, the follower chain.
  o.members.clear();
  if (o.platooning == PlatooningState::kInPlatoon) {
    std::set<std::string> seen{in.ego_id};
    std::vector<std::string> ahead;
    for (std::string id = o.predecessor; !id.empty() && !seen.count(id) && ahead.size() < kMaxMembers;) {
      ahead.push_back(id);
      seen.insert(id);
      const Peer* x = c.find(id);
      if (x == nullptr || !c.known(*x)) break;
      id = x->predecessor;
    }
    o.members.assign(ahead.rbegin(), ahead.rend());
    o.members.push_back(in.ego_id);
    for (std::string id = o.follower; !id.empty() && !seen.count(id) && o.members.size() < kMaxMembers;) {
      o.members.push_back(id);
      seen.insert(id);
      const Peer* x = c.find(id);
      if (x == nullptr || !c.known(*x)) break;
      id = x->follower;
    }
  }

  if (o.platooning == PlatooningState::kNotInPlatoon)
    o.message = MessageState::kCamOnly;
  else if (o.platooning == PlatooningState::kInPlatoon && in.has_trajectory)
    o.message = MessageState::kPlatoonWithTrajectory;
  else
    o.message = MessageState::kPlatoonNoTrajectory;

  if (!c.notes.empty()) {
    std::string t;
    for (const std::string& n : c.notes) t += (t.empty() ? "" : "; ") + n;
    o.last_transition = t;
    o.last_transition_time = in.now;
  }
}

void PlatoonLogic::enter(Cycle& c, PlatooningState to, const std::string& why) {
  c.notes.push_back(std::string(toString(out_.platooning)) + "->" + toString(to) + ": " + why);
  out_.platooning = to;
  state_since_ = c.in.now;
}

void PlatoonLogic::leave(Cycle& c, const std::string& why, bool routes_diverged) {
  enter(c, PlatooningState::kLeaving, why);
  left_ = out_.predecessor;
  left_for_route_ = routes_diverged;
  left_until_ = c.in.now + p_.leaving_time + p_.rejoin_hold;
  out_.role = Role::kLeaver;
  out_.follower.clear();
}

void PlatoonLogic::stepNotInPlatoon(Cycle& c) {
  if (!c.able) return;
  const Input& in = c.in;
  Output& o = out_;
  // Forming (the rear vehicle initiates): the nearest cooperative vehicle ahead on the ego's lane.
  const Peer* ahead = nullptr;
  for (const auto& kv : c.peers) {
    const Peer* x = kv.second;
    if (x->same_lane && std::isfinite(x->gap) && x->gap > 0.0 && (ahead == nullptr || x->gap < ahead->gap)) ahead = x;
  }
  if (ahead != nullptr) {
    const Peer& a = *ahead;
    const bool known = c.known(a);
    const bool blocked = a.id == left_ && in.now < left_until_ &&
                         !(left_for_route_ && a.common_route >= p_.min_common_route);
    const bool ok = a.gap <= p_.max_form_gap && a.common_route >= p_.min_common_route &&
                    std::abs(a.speed - in.ego_speed) <= p_.max_speed_difference && a.capable && a.desire &&
                    !(known && !a.follower.empty() && a.follower != in.ego_id) &&
                    !(known && a.role == Role::kLeaver) && !blocked && !a.others_between;
    if (ok) {
      enter(c, PlatooningState::kForming, "joins " + a.id + " (" + fixed(a.gap, 0) + " m ahead)");
      clearPlatoon(o);
      o.role = Role::kJoiner;
      o.predecessor = a.id;
      const bool in_platoon = known && !a.platoon_id.empty();
      o.platoon_id = in_platoon ? a.platoon_id : a.id;
      o.position = in_platoon ? nextPosition(a.position) : 1;
      pred_msg_time_ = std::isfinite(a.platoon_age) ? in.now - a.platoon_age : in.now - p_.lost_timeout;
      return;
    }
  }
  // Accepting: a joiner behind asks the ego to lead.
  manageFollower(c);
  if (!o.follower.empty()) {
    const std::string joiner = o.follower;
    c.notes.clear();  // "follower accepted" is said by the transition itself
    enter(c, PlatooningState::kInPlatoon, "leads, " + joiner + " joins");
    clearPlatoon(o);
    o.role = Role::kLeader;
    o.platoon_id = in.ego_id;
    o.follower = joiner;
  }
}

void PlatoonLogic::stepForming(Cycle& c) {
  const Input& in = c.in;
  Output& o = out_;
  const std::string pred = o.predecessor;
  const Peer* P = c.find(pred);
  auto abort = [&](const std::string& why, bool hold) {
    enter(c, PlatooningState::kNotInPlatoon, why);
    clearPlatoon(o);
    if (hold) {
      left_ = pred;
      left_for_route_ = false;
      left_until_ = in.now + p_.rejoin_hold;
    }
  };
  if (!c.able) return abort(c.whyUnable(), false);
  if (P != nullptr && c.fresh(*P) && P->follower == in.ego_id) {
    enter(c, PlatooningState::kInPlatoon, "accepted by " + pred);
    o.role = Role::kFollower;
    o.platoon_id = P->platoon_id.empty() ? P->id : P->platoon_id;
    o.position = nextPosition(P->position);
    pred_msg_time_ = in.now - P->platoon_age;
    return;
  }
  if (P == nullptr) return abort(pred + " gone (no fresh CAM)", false);
  if (c.known(*P) && !P->follower.empty() && P->follower != in.ego_id)
    return abort(pred + " accepted " + P->follower, true);
  if (in.now - state_since_ > p_.forming_timeout)
    return abort("no acceptance from " + pred + " in " + fixed(p_.forming_timeout, 1) + " s", true);
  if (std::isfinite(P->platoon_age)) pred_msg_time_ = std::max(pred_msg_time_, in.now - P->platoon_age);
  if (c.known(*P) && !P->platoon_id.empty()) {  // it joined a platoon meanwhile
    o.platoon_id = P->platoon_id;
    o.position = nextPosition(P->position);
  }
}

void PlatoonLogic::stepInPlatoon(Cycle& c) {
  const Input& in = c.in;
  Output& o = out_;
  if (!c.able) return leave(c, c.whyUnable(), false);
  if (o.predecessor.empty()) {  // the leader: it is in a platoon while someone follows
    manageFollower(c);
    if (o.follower.empty()) {
      enter(c, PlatooningState::kNotInPlatoon, "no follower");
      clearPlatoon(o);
    }
    return;
  }
  const std::string& pred = o.predecessor;
  const Peer* P = c.find(pred);
  // The age of its last platoon message: as received, or from the last one seen while it is missing.
  double age = in.now - pred_msg_time_;
  if (P != nullptr && std::isfinite(P->platoon_age)) {
    pred_msg_time_ = in.now - P->platoon_age;
    age = P->platoon_age;
  }
  if (age > p_.lost_timeout) return leave(c, pred + " messages lost (" + fixed(age, 1) + " s)", false);
  if (P != nullptr && P->common_route < p_.leave_common_route)
    return leave(c, "routes diverge (" + fixed(P->common_route, 0) + " m common)", true);
  if (P != nullptr && c.known(*P)) {
    if (P->role == Role::kLeaver) return leave(c, pred + " leaves", false);
    if (P->role != Role::kLeader && P->role != Role::kFollower) return leave(c, pred + " is not in a platoon", false);
    if (P->follower != in.ego_id)
      return leave(c, pred + (P->follower.empty() ? " dropped us" : " has follower " + P->follower), false);
    if (!P->platoon_id.empty()) o.platoon_id = P->platoon_id;
    o.position = nextPosition(P->position);
  }
  manageFollower(c);
}

void PlatoonLogic::stepLeaving(Cycle& c) {
  if (c.in.now - state_since_ <= p_.leaving_time) return;
  enter(c, PlatooningState::kNotInPlatoon, out_.predecessor.empty() ? "left" : "left " + out_.predecessor);
  clearPlatoon(out_);
}

void PlatoonLogic::manageFollower(Cycle& c) {
  const Input& in = c.in;
  Output& o = out_;
  if (!o.follower.empty()) {
    const Peer* F = c.find(o.follower);
    double age = in.now - follower_msg_time_;
    if (F != nullptr && std::isfinite(F->platoon_age)) {
      follower_msg_time_ = in.now - F->platoon_age;
      age = F->platoon_age;
    }
    std::string why;
    if (age > p_.lost_timeout) {
      why = "messages lost (" + fixed(age, 1) + " s)";
    } else if (F != nullptr && c.known(*F)) {
      if (F->predecessor != in.ego_id)
        why = "follows " + (F->predecessor.empty() ? std::string("nobody") : F->predecessor);
      else if (F->role == Role::kLeaver)
        why = "leaves";
      else if (F->role != Role::kJoiner && F->role != Role::kFollower)
        why = "is not in a platoon";
      else if (F->role == Role::kFollower && !F->platoon_id.empty() && F->platoon_id != o.platoon_id)
        why = "is in platoon " + F->platoon_id;
    }
    if (!why.empty()) {
      c.notes.push_back("follower " + o.follower + " dropped: " + why);
      o.follower.clear();
    }
  }
  if (!o.follower.empty()) return;
  // A joiner behind on the ego's lane whose fresh message names the ego as its predecessor; the nearest.
  const Peer* joiner = nullptr;
  for (const auto& kv : c.peers) {
    const Peer* x = kv.second;
    if (c.fresh(*x) && x->role == Role::kJoiner && x->predecessor == in.ego_id && x->same_lane &&
        std::isfinite(x->gap) && x->gap < 0.0 && (joiner == nullptr || x->gap > joiner->gap))
      joiner = x;
  }
  if (joiner == nullptr) return;
  o.follower = joiner->id;
  follower_msg_time_ = in.now - joiner->platoon_age;
  c.notes.push_back("follower " + joiner->id + " accepted");
}

void PlatoonLogic::updateDistance(Cycle& c) {
  const Input& in = c.in;
  Output& o = out_;
  const bool following = (o.platooning == PlatooningState::kForming || o.platooning == PlatooningState::kInPlatoon) &&
                         !o.predecessor.empty();
  DistanceState d = DistanceState::kNormal;
  std::string why;
  if (following) {
    const Peer* P = c.find(o.predecessor);
    o.predecessor_fresh = P != nullptr && c.fresh(*P);
    // GAP memory: the nearest merger between the ego and its predecessor (the node lists the ones changing in
    // up to a margin beyond the predecessor's rear); in the lane it counts while it is between the two.
    const double pred_gap = P != nullptr ? P->gap : kNaN;
    const Merger* m = nullptr;
    for (const Merger& x : in.mergers) {
      if (x.id.empty() || x.id == o.predecessor || !std::isfinite(x.gap) || x.gap <= 0.0) continue;
      if (x.in_lane && std::isfinite(pred_gap) && x.gap >= pred_gap) continue;  // beyond the predecessor
      if (m == nullptr || x.gap < m->gap) m = &x;
    }
    bool open = false;
    if (m != nullptr) {
      gap_for_ = m->id;
      gap_clearing_ = false;
      open = true;
    } else if (!gap_for_.empty()) {
      if (!gap_clearing_) {
        gap_clearing_ = true;
        gap_clear_since_ = in.now;
      }
      open = in.now - gap_clear_since_ < p_.gap_hold_time;
      if (!open) {
        c.gap_closed_for = gap_for_;
        gap_for_.clear();
        gap_clearing_ = false;
      }
    }
    if (!o.predecessor_fresh) {
      d = DistanceState::kNormal;  // never a closer gap on old data
      why = P == nullptr || !std::isfinite(P->platoon_age)
                ? o.predecessor + " messages not received"
                : o.predecessor + " messages " + fixed(P->platoon_age, 1) + " s old";
    } else if (open) {
      d = DistanceState::kGap;
      why = gap_for_ + " merging";
    } else {
      d = DistanceState::kClose;
      why = !c.gap_closed_for.empty() ? c.gap_closed_for + " gone for " + fixed(p_.gap_hold_time, 1) + " s"
            : o.distance == DistanceState::kNormal ? "following " + o.predecessor + " (messages fresh)"
                                                    : "following " + o.predecessor;
    }
  } else {
    gap_for_.clear();
    gap_clearing_ = false;
    why = o.platooning == PlatooningState::kLeaving ? "leaving" : "not following";
  }
  if (d != o.distance) {
    c.notes.push_back(std::string(toString(o.distance)) + "->" + toString(d) + ": " + why);
    o.distance = d;
  }
  o.headway_target = headwayOf(d);
}

/// [m/s] a follower this close to the limit (or above) is held by it: only then is it waited for.
constexpr double kHeldByLimit = 0.5;
/// [m/s^2] a follower decelerating harder than this is braking (a braking wave), not held by the limit.
constexpr double kBraking = 1.0;

double PlatoonLogic::headwayOf(DistanceState d) const {
  return d == DistanceState::kClose ? p_.close_headway : d == DistanceState::kGap ? p_.gap_headway : p_.normal_headway;
}

void PlatoonLogic::computeSpeeds(Cycle& c) {
  const Input& in = c.in;
  Output& o = out_;
  const bool following = (o.platooning == PlatooningState::kForming || o.platooning == PlatooningState::kInPlatoon) &&
                         !o.predecessor.empty();
  const Peer* P = following ? c.find(o.predecessor) : nullptr;
  const bool ego_speed_ok = std::isfinite(in.ego_speed);
  if (P != nullptr && std::isfinite(P->gap) && ego_speed_ok && in.ego_speed >= kMinHeadwaySpeed) {
    o.time_headway = P->gap / in.ego_speed;
    // The spacing policy is a pure time headway above walking speed (gap = max(s0, h v)): the
    // measured time headway gap / v is what reaches the target.
    o.spacing_reached = std::abs(o.time_headway - o.headway_target) <= p_.close_tolerance;
  }
  // The follower's platoon speed (3.1.3.2): feed-forward + spacing feedback, bounded by the braking limit.
  // Closer than the standstill gap is an emergency, not a spacing error: the candidate is withdrawn and the
  // tactical's own headway rule (no braking limit) decides.
  if (P != nullptr && o.distance != DistanceState::kNormal && o.predecessor_fresh && std::isfinite(P->gap) &&
      P->gap >= p_.standstill_gap && ego_speed_ok) {
    const double v_ego = std::max(0.0, in.ego_speed);
    double v_ff = 0.0;
    const bool traj = trajectorySpeed(P->trajectory, in.now + p_.trajectory_lookahead, &v_ff);
    if (!traj) v_ff = std::max(0.0, P->speed + P->accel * p_.trajectory_lookahead);
    const double desired_gap = std::max(p_.standstill_gap, o.headway_target * v_ego);
    const double v = v_ff + p_.headway_gain * (P->gap - desired_gap);
    const double floor = std::max(0.0, v_ego - p_.max_brake * p_.brake_horizon);
    const double speed = std::max(floor, std::min(v, v_ff + p_.max_catch_up));
    if (speed > 0.0) {
      o.speed = speed;
      o.speed_for = P->id;
      o.used_trajectory = traj;
    }
  }
  // Every member with a follower waits below its limit while that follower still closes from afar (with
  // the platoon at the limit a follower held to the limit too could never catch up; a member in the
  // middle that slows for its follower falls behind its own predecessor, which then waits for it: the
  // platoon slows as a whole until its tail has closed). It starts when the follower, held by the limit
  // (at it, not braking), is more than leader_wait_start behind its target spacing, and ends once it is
  // within leader_wait_stop of it: by leader_wait_gain per metre behind, at most leader_wait_speed,
  // changing at most at leader_wait_rate. A JOINER (not yet accepted) is waited for at the full amount.
  // Within leader_wait_start the follower's own transients (a braking wave) are its own: waiting for
  // them would pass them forward.
  const bool with_follower = o.platooning == PlatooningState::kInPlatoon && !o.follower.empty() &&
                             (o.role == Role::kLeader || o.role == Role::kFollower);
  const Peer* F = with_follower ? c.find(o.follower) : nullptr;
  // Members behind the ego (the tail's count is 0): the headroom below.
  std::size_t behind_members = 0;
  const auto me = std::find(o.members.begin(), o.members.end(), in.ego_id);
  if (me != o.members.end()) behind_members = static_cast<std::size_t>(o.members.end() - me) - 1;
  else if (!o.follower.empty()) behind_members = 1;
  // The follower's own cap: its limit less its headroom (one member fewer behind it).
  const double follower_cap =
      in.speed_limit - p_.platoon_headroom * static_cast<double>(behind_members > 0 ? behind_members - 1 : 0);
  double target_slow = 0.0;
  if (F == nullptr || !c.known(*F) || !(p_.leader_wait_speed > 0.0)) {
    waiting_ = false;
  } else if (F->role == Role::kJoiner) {
    waiting_ = true;
    target_slow = p_.leader_wait_speed;
  } else if (std::isfinite(F->gap) && F->gap < 0.0) {
    const double target = headwayOf(F->distance);
    const double behind = -F->gap - std::max(p_.standstill_gap, target * std::max(0.0, F->speed));  // [m]
    const bool held = F->speed >= follower_cap - kHeldByLimit && !(F->accel < -kBraking);
    if (behind <= p_.leader_wait_stop) waiting_ = false;
    else if (held && behind > p_.leader_wait_start) waiting_ = true;
    // While it is not held (braking, or below the limit) it closes by itself: no wait, but the
    // closing goes on (the hysteresis is not reset by its transients).
    if (waiting_ && held) target_slow = std::clamp(p_.leader_wait_gain * behind, 0.0, p_.leader_wait_speed);
  } else {
    waiting_ = false;
  }
  // Rate-limited towards its target (leader_wait_rate); without a follower to wait for it is gone at once.
  const double dt = wait_time_ < 0.0 ? 0.0 : std::max(0.0, in.now - wait_time_);
  wait_time_ = in.now;
  if (F == nullptr) {
    wait_ = 0.0;
    return;
  }
  wait_ += std::clamp(target_slow - wait_, -p_.leader_wait_rate * dt, p_.leader_wait_rate * dt);
  // Headroom: a member drives platoon_headroom below its limit per member behind it, so that every
  // follower, held by the same limit, can still close a small spacing error by itself (the tail
  // drives at the limit). Only the wait above closes a large one.
  const double slow = wait_ + p_.platoon_headroom * static_cast<double>(behind_members);
  const double v = in.speed_limit - slow;
  if (!(slow > 1e-3) || !std::isfinite(v) || !(v > 0.0)) return;
  if (o.speed > 0.0 && o.speed <= v) return;  // its own following speed is lower anyway
  // The lower of its following speed and the wait: a follower's candidate still stands for its
  // headway rule to its predecessor (speed_for kept).
  o.speed = v;
}

}  // namespace platoon
}  // namespace coopdrive
