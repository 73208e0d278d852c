#include "coopdrive/dmm/dmm.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace coopdrive {
namespace dmm {

// ------------------------------------------------------------ threat list

std::vector<Threat> threatList(const Snapshot& s, const DmmParams& p, State current) {
  std::vector<Threat> out;
  if (!s.fresh) return out;
  const double v = std::max(0.0, s.ego_speed);
  const double near = p.threat_distance + p.threat_time_gap * v;
  std::set<std::string> seen;
  auto consider = [&](const std::string& id, double gap, double closing, bool joining) {
    if (!id.empty() && !seen.insert(id).second) return;  // listed already
    if (!std::isfinite(gap)) return;
    Threat t;
    t.id = id;
    t.distance = gap;
    t.joining = joining;
    t.ttc = closing > 0.0 ? std::max(0.0, gap) / closing : -1.0;
    if (t.ttc >= 0.0 && t.ttc < p.threat_ttc) t.reasons |= kReasonTtc;
    if (gap < near) t.reasons |= kReasonDistance;
    if (t.reasons != 0) out.push_back(t);
  };
  for (const PathObject& o : s.path_objects) consider(o.id, o.gap, o.closing_speed, o.joining);
  const int side = changeSide(current);
  if (side != 0 && !s.crossed_boundary) {
    const SideLane& target = side > 0 ? s.left : s.right;
    if (s.olv.present) consider(s.olv.id, s.olv.gap, v - s.olv.speed, false);
    if (target.lv.present) consider(target.lv.id, target.lv.gap, v - target.lv.speed, false);
    if (target.fv.present) consider(target.fv.id, target.fv.gap, target.fv.speed - v, false);
  }
  const auto key = [](const Threat& t) { return t.ttc < 0.0 ? std::numeric_limits<double>::infinity() : t.ttc; };
  std::stable_sort(out.begin(), out.end(), [&](const Threat& a, const Threat& b) {
    if (key(a) != key(b)) return key(a) < key(b);
    return a.distance < b.distance;
  });
  return out;
}

// ------------------------------------------------------------ guards

namespace {
using E = Event;

/// The side of an open LAM request: +1 / -1, 0 = none.
int lamSide(const EventSet& e) {
  if (!e.has(E::kLaneChangeRequest)) return 0;
  return e.value(E::kLaneChangeRequest) > 0.0 ? 1 : -1;
}
bool mayChange(const EventSet& e) { return !e.has(E::kLaneChangeInhibited); }

/// No change for an obstacle (condition 2) in the approach of a signalised
/// line, nor to pass a vehicle queued at one: there the ego waits in line.
bool obstacleChangeAllowed(const EventSet& e) {
  return !e.has(E::kApproachingStopLine) && !e.has(E::kObstacleStoppedBeforeStopLine);
}
/// A change to the left for an obstacle is possible (distance aside): the gap
/// is safe, no abort wait runs, no LAM asks for the other side, and no
/// signalised line is near (obstacleChangeAllowed).
bool leftFeasible(const EventSet& e) {
  return mayChange(e) && e.has(E::kLeftGapSafe) && lamSide(e) != -1 && obstacleChangeAllowed(e);
}
/// The same on the right; for an obstacle only a static one is passed on the right.
bool rightFeasible(const EventSet& e) {
  return mayChange(e) && e.has(E::kRightGapSafe) && lamSide(e) != 1 && obstacleChangeAllowed(e);
}

/// An obstacle the ego would have to follow or stop behind now.
bool slowerWithinKeep(const EventSet& e) { return e.has(E::kSlowerObstacle) && e.has(E::kObstacleWithinKeepDistance); }
bool staticWithinKeep(const EventSet& e) { return e.has(E::kStaticObstacle) && e.has(E::kObstacleWithinKeepDistance); }

/// Condition 2 to the left (overtake): a slower (or static) obstacle within keep_distance.
bool overtakeLeft(const EventSet& e) { return slowerWithinKeep(e) && leftFeasible(e); }
/// Condition 2 to the right: only a static obstacle, and only if the left is not feasible.
bool passStaticRight(const EventSet& e) { return staticWithinKeep(e) && rightFeasible(e) && !leftFeasible(e); }

bool lamLeft(const EventSet& e) { return mayChange(e) && lamSide(e) == 1 && e.has(E::kLeftGapSafe); }
bool lamRight(const EventSet& e) { return mayChange(e) && lamSide(e) == -1 && e.has(E::kRightGapSafe); }
bool returnRight(const EventSet& e) { return e.has(E::kOvertakenObstacleBehind) && rightFeasible(e); }

bool destinationNear(const EventSet& e) {
  return e.has(E::kDestinationNear) && !e.has(E::kDestinationBeyondSlowerObstacle) &&
         !e.has(E::kDestinationBeyondStaticObstacle);
}
}  // namespace

namespace guards {
// T1 LK -> DK: a slower obstacle within keep_distance, no lane change feasible.
bool t1_1(const EventSet& e) {
  return slowerWithinKeep(e) && !leftFeasible(e) && !(e.has(E::kStaticObstacle) && rightFeasible(e));
}
// T2 DK -> LK
bool t2_1(const EventSet& e) { return e.has(E::kFasterObstacle); }
bool t2_2(const EventSet& e) {
  return e.has(E::kObstacleAhead) && !e.has(E::kFasterObstacle) && !e.has(E::kObstacleWithinKeepDistance);
}
bool t2_3(const EventSet& e) { return !e.has(E::kObstacleAhead); }
// T3 DK -> S&G
bool t3_1(const EventSet& e) { return e.has(E::kObstacleStoppedBeforeStopLine); }
bool t3_2(const EventSet& e) { return e.has(E::kObstacleCrossedStopLineOnRed); }
bool t3_3(const EventSet& e) { return e.has(E::kApproachingStopLine) && e.has(E::kSignalRed); }
// (ext) the followed obstacle stopped, away from a signal, and no change is
// feasible: stop at a safe distance (the headway alone would creep into it).
bool t3_4(const EventSet& e) { return staticWithinKeep(e) && !leftFeasible(e) && !rightFeasible(e); }
// T4 S&G -> DK: a moving obstacle that is not faster, and GREEN (or no signalised line approached).
bool t4_1(const EventSet& e) {
  return e.has(E::kObstacleAhead) && !e.has(E::kStaticObstacle) && !e.has(E::kFasterObstacle) &&
         (!e.has(E::kApproachingStopLine) || e.has(E::kSignalGreen));
}
// T5 LK -> S&G
bool t5_1(const EventSet& e) { return e.has(E::kStaticObstacle) && !leftFeasible(e) && !rightFeasible(e); }
bool t5_2(const EventSet& e) { return e.has(E::kApproachingStopLine) && e.has(E::kSignalRed); }
// T6 S&G -> LK: an obstacle reason without a line approached; a line's reason by its GREEN.
bool t6_1(const EventSet& e) { return !e.has(E::kObstacleAhead) && !e.has(E::kApproachingStopLine); }
bool t6_2(const EventSet& e) { return e.has(E::kFasterObstacle) && !e.has(E::kApproachingStopLine); }
bool t6_3(const EventSet& e) { return e.has(E::kSignalGreen) && !e.has(E::kStaticObstacle); }
// T7 / T8 / T10 -> DEST: near, and no slower / static obstacle before the destination.
bool t7_1(const EventSet& e) { return destinationNear(e); }
bool t8_1(const EventSet& e) { return destinationNear(e); }
bool t10_1(const EventSet& e) { return destinationNear(e); }
// T9 DEST -> DK, T11 DEST -> S&G
bool t9_1(const EventSet& e) { return e.has(E::kDestinationBeyondSlowerObstacle); }
bool t11_1(const EventSet& e) { return e.has(E::kDestinationBeyondStaticObstacle); }
// T12 / T13 / T14 -> LLC
bool t12_1(const EventSet& e) { return lamLeft(e); }
bool t12_2(const EventSet& e) { return overtakeLeft(e); }
bool t13_1(const EventSet& e) { return lamLeft(e); }
bool t13_2(const EventSet& e) { return overtakeLeft(e); }
bool t14_1(const EventSet& e) { return lamLeft(e); }
bool t14_2(const EventSet& e) { return staticWithinKeep(e) && leftFeasible(e); }
// T15 LLC -> LK, T19 RLC -> LK
bool t15_1(const EventSet& e) { return e.has(E::kLaneChangeCompleted); }
bool t15_2(const EventSet& e) { return e.has(E::kLaneChangeAbortCondition); }
bool t19_1(const EventSet& e) { return e.has(E::kLaneChangeCompleted); }
bool t19_2(const EventSet& e) { return e.has(E::kLaneChangeAbortCondition); }
// T16 / T17 / T18 -> RLC
bool t16_1(const EventSet& e) { return lamRight(e); }
bool t16_2(const EventSet& e) { return passStaticRight(e); }
bool t16_3(const EventSet& e) { return returnRight(e); }
bool t17_1(const EventSet& e) { return lamRight(e); }
bool t17_2(const EventSet& e) { return passStaticRight(e); }
bool t17_3(const EventSet& e) { return returnRight(e); }
bool t18_1(const EventSet& e) { return lamRight(e); }
bool t18_2(const EventSet& e) { return passStaticRight(e); }
}  // namespace guards

const std::vector<Transition>& transitionTable() {
  using S = State;
  using namespace guards;
  static const std::vector<Transition> table = {
      // LANE_KEEP
      {7, 1, S::kLaneKeep, S::kDestination, t7_1, "destination closer than the threshold"},
      {12, 1, S::kLaneKeep, S::kLeftLaneChange, t12_1, "V2X LC request left + safe left gap"},
      {16, 1, S::kLaneKeep, S::kRightLaneChange, t16_1, "V2X LC request right + safe right gap"},
      {12, 2, S::kLaneKeep, S::kLeftLaneChange, t12_2, "slower / static obstacle + safe left gap"},
      {16, 2, S::kLaneKeep, S::kRightLaneChange, t16_2, "static obstacle + safe right gap, left not feasible"},
      {16, 3, S::kLaneKeep, S::kRightLaneChange, t16_3, "(ext) overtaken vehicle behind + safe right gap"},
      {5, 1, S::kLaneKeep, S::kStopAndGo, t5_1, "static obstacle, lane change not feasible"},
      {5, 2, S::kLaneKeep, S::kStopAndGo, t5_2, "approaching a signalised line at RED"},
      {1, 1, S::kLaneKeep, S::kDistanceKeep, t1_1, "slower obstacle within keep distance, LC not feasible"},
      // DISTANCE_KEEP
      {8, 1, S::kDistanceKeep, S::kDestination, t8_1, "destination closer than the threshold"},
      {13, 1, S::kDistanceKeep, S::kLeftLaneChange, t13_1, "V2X LC request left + safe left gap"},
      {17, 1, S::kDistanceKeep, S::kRightLaneChange, t17_1, "V2X LC request right + safe right gap"},
      {13, 2, S::kDistanceKeep, S::kLeftLaneChange, t13_2, "slower / static obstacle + safe left gap"},
      {17, 2, S::kDistanceKeep, S::kRightLaneChange, t17_2, "static obstacle + safe right gap, left not feasible"},
      {17, 3, S::kDistanceKeep, S::kRightLaneChange, t17_3, "(ext) overtaken vehicle behind + safe right gap"},
      {3, 1, S::kDistanceKeep, S::kStopAndGo, t3_1, "obstacle stopped before a signalised line"},
      {3, 2, S::kDistanceKeep, S::kStopAndGo, t3_2, "obstacle crossed a signalised line, RED"},
      {3, 3, S::kDistanceKeep, S::kStopAndGo, t3_3, "approaching a signalised line at RED"},
      {3, 4, S::kDistanceKeep, S::kStopAndGo, t3_4, "(ext) the followed obstacle stopped, LC not feasible"},
      {2, 1, S::kDistanceKeep, S::kLaneKeep, t2_1, "obstacle faster"},
      {2, 2, S::kDistanceKeep, S::kLaneKeep, t2_2, "obstacle beyond the keep distance"},
      {2, 3, S::kDistanceKeep, S::kLaneKeep, t2_3, "no obstacle"},
      // STOP_AND_GO
      {10, 1, S::kStopAndGo, S::kDestination, t10_1, "destination closer than the threshold"},
      {14, 1, S::kStopAndGo, S::kLeftLaneChange, t14_1, "V2X LC request left + safe left gap"},
      {18, 1, S::kStopAndGo, S::kRightLaneChange, t18_1, "V2X LC request right + safe right gap"},
      {14, 2, S::kStopAndGo, S::kLeftLaneChange, t14_2, "static obstacle + safe left gap"},
      {18, 2, S::kStopAndGo, S::kRightLaneChange, t18_2, "static obstacle + safe right gap, left not feasible"},
      {4, 1, S::kStopAndGo, S::kDistanceKeep, t4_1, "moving slower obstacle, GREEN (or no line)"},
      {6, 1, S::kStopAndGo, S::kLaneKeep, t6_1, "no obstacle (no line approached)"},
      {6, 2, S::kStopAndGo, S::kLaneKeep, t6_2, "obstacle faster (no line approached)"},
      {6, 3, S::kStopAndGo, S::kLaneKeep, t6_3, "signal GREEN, no static obstacle"},
      // DESTINATION
      {11, 1, S::kDestination, S::kStopAndGo, t11_1, "destination beyond a static obstacle"},
      {9, 1, S::kDestination, S::kDistanceKeep, t9_1, "destination beyond a slower obstacle"},
      // LEFT / RIGHT_LANE_CHANGE
      {15, 1, S::kLeftLaneChange, S::kLaneKeep, t15_1, "lane change completed"},
      {15, 2, S::kLeftLaneChange, S::kLaneKeep, t15_2, "lane change aborted"},
      {19, 1, S::kRightLaneChange, S::kLaneKeep, t19_1, "lane change completed"},
      {19, 2, S::kRightLaneChange, S::kLaneKeep, t19_2, "lane change aborted"},
  };
  return table;
}

// ------------------------------------------------------------ DecisionMaker

DecisionMaker::DecisionMaker(const DmmParams& params, const std::string& route_lane) : p_(params) {
  p_.validate();
  reset(route_lane);
}

void DecisionMaker::reset(const std::string& route_lane, State state, const std::string& target_lane) {
  state_ = state;
  route_lane_ = route_lane;
  target_lane_ = changeSide(state) != 0 ? target_lane : std::string();
  change_lam_key_.clear();
  change_overtake_ = false;
  change_obstacle_id_.clear();
  overtaken_id_.clear();
  abort_t_ = 0.0;
  aborted_ = false;
  lam_.clear();
  prev_events_ = EventSet{};
  last_ = Decision{};
  last_.state = last_.previous_state = state_;
  last_.route_lane = route_lane_;
  last_.target_lane = target_lane_;
}

Decision DecisionMaker::step(const Snapshot& s) {
  if (!s.fresh) {  // stale: generate nothing, fire nothing, the state (and the memory) holds
    Decision d = last_;
    d.previous_state = d.state = state_;
    d.transition = d.condition = 0;
    d.abort = false;
    d.stale = true;
    d.events = EventSet{};
    d.changes.clear();
    d.threats.clear();
    return d;
  }
  if (route_lane_.empty()) route_lane_ = s.ego_lane;

  const double inhibited_for = aborted_ ? abort_t_ + p_.retry_after_abort - s.t : 0.0;

  // The LAM flow (3.2.2.1), before the guards: is the request's key open?
  LamStatus lam = LamStatus::kNone;
  if (s.lam.present) {
    const auto it = lam_.find(s.lam.key);
    lam = it == lam_.end() ? LamStatus::kPending : it->second;
    if (lam == LamStatus::kAborted && inhibited_for <= 0.0) lam = LamStatus::kPending;  // retry after the wait
    if (lam == LamStatus::kPending && !(s.lam.to_threshold > 0.0)) {
      lam = LamStatus::kRefused;  // the threshold came without a safe gap: for good
      lam_[s.lam.key] = lam;
    }
  }

  EventContext ctx;
  ctx.lam_open = lam == LamStatus::kPending;
  ctx.overtaken_id = changeSide(state_) == 0 ? overtaken_id_ : std::string();
  ctx.inhibited_for = std::max(0.0, inhibited_for);
  EventSet ev = generateEvents(s, p_, state_, ctx);
  // A change that takes longer than change_timeout ends: completed if the
  // ego is over the boundary, else aborted (the tactical may never get it
  // centred, e.g. a tracking offset on a curve; the DMM must not stay in it).
  if (changeSide(state_) != 0 && s.t - change_t0_ > p_.change_timeout) {
    if (s.crossed_boundary) ev.set(Event::kLaneChangeCompleted, s.target_offset);
    else ev.set(Event::kLaneChangeAbortCondition);
  }

  const Transition* fired = nullptr;
  for (const Transition& t : transitionTable())
    if (t.from == state_ && t.guard(ev)) {
      fired = &t;
      break;
    }

  Decision d;
  d.previous_state = state_;
  std::string ended_lam_key, ended_lam_target;
  if (fired != nullptr) {
    d.transition = fired->number;
    d.condition = fired->condition;
    const int to_side = changeSide(fired->to);
    if (to_side != 0) {  // a change starts
      const SideLane& side = to_side > 0 ? s.left : s.right;
      const bool for_lam = fired->condition == 1;
      change_lam_key_ = for_lam ? s.lam.key : std::string();
      target_lane_ = for_lam && !s.lam.target_lane.empty() ? s.lam.target_lane : side.lane;
      change_overtake_ = to_side > 0 && fired->condition == 2;
      change_obstacle_id_ = change_overtake_ ? s.olv.id : std::string();
      overtaken_id_.clear();
      if (for_lam) lam = lam_[s.lam.key] = LamStatus::kAccepted;
      change_t0_ = s.t;
    } else if (changeSide(state_) != 0) {  // a change ends
      ended_lam_key = change_lam_key_;
      ended_lam_target = target_lane_;
      if (fired->condition == 1) {  // completed: the ego's lane is the target lane now
        route_lane_ = target_lane_;
        if (!ended_lam_key.empty()) lam_[ended_lam_key] = LamStatus::kDone;
        overtaken_id_ = change_overtake_ ? change_obstacle_id_ : std::string();
      } else {  // aborted: back to route_lane, no new change for retry_after_abort
        d.abort = true;
        aborted_ = true;
        abort_t_ = s.t;
        if (!ended_lam_key.empty()) lam_[ended_lam_key] = LamStatus::kAborted;
        overtaken_id_.clear();
      }
      target_lane_.clear();
      change_lam_key_.clear();
      change_overtake_ = false;
      change_obstacle_id_.clear();
    }
    state_ = fired->to;
  }
  d.state = state_;
  d.route_lane = route_lane_;
  d.target_lane = changeSide(state_) != 0 ? target_lane_ : std::string();

  // LAM status of this cycle
  if (!ended_lam_key.empty()) {
    d.lam_status = lam_[ended_lam_key];
    d.lam_target_lane = ended_lam_target;
  } else if (s.lam.present) {
    d.lam_status = lam;
    d.lam_target_lane = s.lam.target_lane;
  } else if (!change_lam_key_.empty()) {
    d.lam_status = LamStatus::kAccepted;
    d.lam_target_lane = target_lane_;
  }

  // the obstacle, the keep distance, the stop point
  const double v = std::max(0.0, s.ego_speed);
  d.keep_distance = keepDistance(v, p_);
  const bool longitudinal =
      state_ == State::kDistanceKeep || state_ == State::kStopAndGo || state_ == State::kDestination;
  if (longitudinal && ev.has(Event::kObstacleAhead)) {
    d.obstacle_id = s.olv.id;
    d.obstacle_gap = s.olv.gap;
    d.obstacle_speed = s.olv.speed;
  }
  if (state_ == State::kStopAndGo && ev.has(Event::kStaticObstacle))
    d.stop_distance = std::max(0.0, s.olv.gap - p_.stop_standoff);
  else if (std::isfinite(s.destination_distance) &&
           (state_ == State::kDestination ||
            (state_ == State::kDistanceKeep && ev.has(Event::kDestinationNear))))
    // Following a slower car that is still before the destination (T8 waits for it
    // to leave), the destination binds as well: otherwise its stop point appears
    // only when the car ahead leaves the lane, 18 m ahead at 9 m/s (maps/destination).
    d.stop_distance = std::max(0.0, s.destination_distance);

  d.events = ev;
  d.changes = diffEvents(prev_events_, ev);
  prev_events_ = ev;
  d.threats = threatList(s, p_, state_);
  last_ = d;
  return d;
}

}  // namespace dmm
}  // namespace coopdrive
