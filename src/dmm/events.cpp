#include "coopdrive/dmm/events.hpp"

// STL
#include <algorithm>
#include <cmath>

namespace coopdrive {
namespace dmm {

const char* toString(State s) {
  switch (s) {
    case State::kLaneKeep: return "LANE_KEEP";
    case State::kDistanceKeep: return "DISTANCE_KEEP";
    case State::kStopAndGo: return "STOP_AND_GO";
    case State::kLeftLaneChange: return "LEFT_LANE_CHANGE";
    case State::kRightLaneChange: return "RIGHT_LANE_CHANGE";
    case State::kDestination: return "DESTINATION";
  }
  return "UNKNOWN";
}

int changeSide(State s) {
  if (s == State::kLeftLaneChange) return 1;
  if (s == State::kRightLaneChange) return -1;
  return 0;
}

const char* toString(LamStatus s) {
  switch (s) {
    case LamStatus::kNone: return "NONE";
    case LamStatus::kPending: return "PENDING";
    case LamStatus::kAccepted: return "ACCEPTED";
    case LamStatus::kRefused: return "REFUSED";
    case LamStatus::kDone: return "DONE";
    case LamStatus::kAborted: return "ABORTED";
  }
  return "UNKNOWN";
}

const char* toString(Event e) {
  switch (e) {
    case Event::kLeftBoundaryCrossable: return "LEFT_BOUNDARY_CROSSABLE";
    case Event::kRightBoundaryCrossable: return "RIGHT_BOUNDARY_CROSSABLE";
    case Event::kObstacleAhead: return "OBSTACLE_AHEAD";
    case Event::kStaticObstacle: return "STATIC_OBSTACLE";
    case Event::kSlowerObstacle: return "SLOWER_OBSTACLE";
    case Event::kFasterObstacle: return "FASTER_OBSTACLE";
    case Event::kObstacleWithinKeepDistance: return "OBSTACLE_WITHIN_KEEP_DISTANCE";
    case Event::kObstacleStoppedBeforeStopLine: return "OBSTACLE_STOPPED_BEFORE_STOP_LINE";
    case Event::kObstacleCrossedStopLineOnRed: return "OBSTACLE_CROSSED_STOP_LINE_ON_RED";
    case Event::kOvertakenObstacleBehind: return "OVERTAKEN_OBSTACLE_BEHIND";
    case Event::kDestinationNear: return "DESTINATION_NEAR";
    case Event::kDestinationBeyondSlowerObstacle: return "DESTINATION_BEYOND_SLOWER_OBSTACLE";
    case Event::kDestinationBeyondStaticObstacle: return "DESTINATION_BEYOND_STATIC_OBSTACLE";
    case Event::kLaneChangeRequest: return "LANE_CHANGE_REQUEST";
    case Event::kApproachingStopLine: return "APPROACHING_STOP_LINE";
    case Event::kSignalRed: return "SIGNAL_RED";
    case Event::kSignalGreen: return "SIGNAL_GREEN";
    case Event::kLeftGapSafe: return "LEFT_GAP_SAFE";
    case Event::kRightGapSafe: return "RIGHT_GAP_SAFE";
    case Event::kLaneChangeCompleted: return "LANE_CHANGE_COMPLETED";
    case Event::kLaneChangeAbortCondition: return "LANE_CHANGE_ABORT_CONDITION";
    case Event::kLaneChangeInhibited: return "LANE_CHANGE_INHIBITED";
    case Event::kCount: break;
  }
  return "UNKNOWN_EVENT";
}

EventGroup groupOf(Event e) {
  switch (e) {
    case Event::kLeftBoundaryCrossable:
    case Event::kRightBoundaryCrossable: return EventGroup::kLane;
    case Event::kDestinationNear:
    case Event::kDestinationBeyondSlowerObstacle:
    case Event::kDestinationBeyondStaticObstacle: return EventGroup::kRoute;
    case Event::kLaneChangeRequest:
    case Event::kApproachingStopLine:
    case Event::kSignalRed:
    case Event::kSignalGreen: return EventGroup::kV2x;
    case Event::kLeftGapSafe:
    case Event::kRightGapSafe: return EventGroup::kGap;
    case Event::kLaneChangeCompleted:
    case Event::kLaneChangeAbortCondition:
    case Event::kLaneChangeInhibited: return EventGroup::kLaneChange;
    default: return EventGroup::kObstacle;
  }
}

const char* toString(EventGroup g) {
  switch (g) {
    case EventGroup::kLane: return "LANE";
    case EventGroup::kObstacle: return "OBSTACLE";
    case EventGroup::kRoute: return "ROUTE";
    case EventGroup::kV2x: return "V2X";
    case EventGroup::kGap: return "GAP";
    case EventGroup::kLaneChange: return "LANE_CHANGE";
  }
  return "UNKNOWN";
}

// ------------------------------------------------------------ EventSet

namespace {
std::size_t idx(Event e) { return static_cast<std::size_t>(e); }
}  // namespace

void EventSet::set(Event e, double value) {
  if (idx(e) >= kEventCount) return;
  set_[idx(e)] = true;
  value_[idx(e)] = value;
}

void EventSet::reset(Event e) {
  if (idx(e) >= kEventCount) return;
  set_[idx(e)] = false;
  value_[idx(e)] = 0.0;
}

bool EventSet::has(Event e) const { return idx(e) < kEventCount && set_[idx(e)]; }

double EventSet::value(Event e) const { return has(e) ? value_[idx(e)] : 0.0; }

std::vector<Event> EventSet::events() const {
  std::vector<Event> out;
  for (std::size_t i = 0; i < kEventCount; ++i)
    if (set_[i]) out.push_back(static_cast<Event>(i));
  return out;
}

std::size_t EventSet::size() const { return static_cast<std::size_t>(std::count(set_.begin(), set_.end(), true)); }

std::string EventSet::toString() const {
  std::string out;
  for (Event e : events()) {
    if (!out.empty()) out += '|';
    out += dmm::toString(e);
  }
  return out;
}

std::vector<EventChange> diffEvents(const EventSet& previous, const EventSet& current) {
  std::vector<EventChange> out;
  for (std::size_t i = 0; i < kEventCount; ++i) {
    const Event e = static_cast<Event>(i);
    if (current.has(e) && !previous.has(e)) out.push_back({e, true, current.value(e)});
    if (!current.has(e) && previous.has(e)) out.push_back({e, false, previous.value(e)});
  }
  return out;
}

// ------------------------------------------------------------ definitions

double setSpeed(const Snapshot& s, const DmmParams& p) {
  return s.speed_limit > 0.0 ? std::min(s.speed_limit, p.cruise_speed) : p.cruise_speed;
}

double keepDistance(double ego_speed, const DmmParams& p) {
  return p.keep_standstill + p.keep_time_gap * std::max(0.0, ego_speed);
}

double destinationThreshold(double ego_speed, const DmmParams& p) {
  const double v = std::max(0.0, ego_speed);
  return std::max(p.destination_min, v * v / (2.0 * p.destination_decel)) + p.destination_margin;
}

bool gapSafe(const SideLane& side, const Neighbour& olv, double ego_speed, const DmmParams& p) {
  if (!side.exists || !side.crossable) return false;
  const double v = std::max(0.0, ego_speed);
  if (olv.present && olv.gap < p.olv_gap_min) return false;  // no room to pull out
  if (side.lv.present) {
    if (side.lv.accel <= -p.abort_decel) return false;  // braking as hard as an abort's: not a gap to enter
    if (side.lv.gap < p.gap_min + p.gap_time_front * v) return false;
    const double closing = v - side.lv.speed;
    if (closing > 0.0 && side.lv.gap / closing < p.gap_ttc_min) return false;
  }
  if (side.fv.present) {
    const double v_fv = std::max(0.0, side.fv.speed);
    if (side.fv.gap < p.gap_min + p.gap_time_rear * v_fv) return false;
    const double closing = v_fv - v;
    if (closing > 0.0 && side.fv.gap / closing < p.gap_ttc_min) return false;
  }
  return true;
}

bool abortCondition(const SideLane& target, bool crossed_boundary, double ego_speed, const DmmParams& p) {
  if (crossed_boundary) return false;  // over the marking: finishing is safer than returning
  if (!target.exists || !target.crossable) return true;
  const double v = std::max(0.0, ego_speed);
  if (target.lv.present) {
    if (target.lv.accel <= -p.abort_decel) return true;  // drastic braking of the LV (T15 / T19 (2))
    if (target.lv.gap < p.abort_gap_min + p.abort_gap_time * v) return true;
  }
  if (target.fv.present && target.fv.gap < p.abort_gap_min + p.abort_gap_time * std::max(0.0, target.fv.speed))
    return true;
  return false;
}

// ------------------------------------------------------------ generation

EventSet generateEvents(const Snapshot& s, const DmmParams& p, State current, const EventContext& ctx) {
  EventSet ev;
  if (!s.fresh) return ev;  // stale inputs: generate nothing, fire nothing
  const double v = std::max(0.0, s.ego_speed);

  // lane-related
  if (s.left.exists && s.left.crossable) ev.set(Event::kLeftBoundaryCrossable);
  if (s.right.exists && s.right.crossable) ev.set(Event::kRightBoundaryCrossable);

  // V2X-related: the next signalised line, if it is being approached
  const bool approaching = s.stop.present && s.stop.distance >= 0.0 && s.stop.distance <= p.stop_line_range;
  if (approaching) {
    ev.set(Event::kApproachingStopLine, s.stop.distance);
    if (s.stop.signal == Signal::kRed) ev.set(Event::kSignalRed, s.stop.distance);
    if (s.stop.signal == Signal::kGreen) ev.set(Event::kSignalGreen, s.stop.distance);
  }

  // obstacle-related: the OLV within obstacle_range
  const Neighbour& o = s.olv;
  const bool ahead = o.present && o.gap <= p.obstacle_range;
  const double keep = keepDistance(v, p);
  bool is_static = false, slower = false;
  if (ahead) {
    const double v_set = setSpeed(s, p);
    ev.set(Event::kObstacleAhead, o.gap);
    is_static = o.speed < p.static_speed;
    // Following in a platoon, the platoon sets the pace: neither the predecessor
    // nor a car that changed in between (the GAP is open for it; it turns off or
    // the platoon closes behind it) is a slower obstacle to overtake. A standing
    // one still is a static obstacle.
    const bool platoon_pace = !s.platoon_predecessor.empty();
    slower = is_static || (!platoon_pace && o.speed < v_set - p.slower_margin);
    if (is_static) ev.set(Event::kStaticObstacle, o.speed);
    if (slower) ev.set(Event::kSlowerObstacle, o.speed);
    if (!slower && o.speed >= v_set - p.faster_margin) ev.set(Event::kFasterObstacle, o.speed);
    if (o.gap < keep) ev.set(Event::kObstacleWithinKeepDistance, keep);
    // Standing before a signalised line within queue_range: a queue at the
    // light (wait in it), not a broken-down car (pass it).
    if (s.stop.present && s.stop.distance >= 0.0 && s.stop.distance <= p.queue_range && is_static &&
        !s.stop.olv_crossed && o.gap <= s.stop.distance)
      ev.set(Event::kObstacleStoppedBeforeStopLine, o.gap);
    if (approaching && s.stop.olv_crossed && s.stop.signal == Signal::kRed)
      ev.set(Event::kObstacleCrossedStopLineOnRed, s.stop.distance);
  }

  // route-related
  const double dest = s.destination_distance;
  if (std::isfinite(dest)) {
    if (dest < destinationThreshold(v, p)) ev.set(Event::kDestinationNear, dest);
    if (ahead && o.gap < dest) {
      if (is_static) ev.set(Event::kDestinationBeyondStaticObstacle, o.gap);
      else if (slower && o.gap < keep) ev.set(Event::kDestinationBeyondSlowerObstacle, o.gap);
    }
  }

  // V2X-related: the LAM request, while its key is open
  if (s.lam.present && ctx.lam_open && (s.lam.side == 1 || s.lam.side == -1) && s.lam.to_threshold > 0.0)
    ev.set(Event::kLaneChangeRequest, s.lam.side);

  // gap-related (fig. 20)
  if (gapSafe(s.left, o, v, p)) ev.set(Event::kLeftGapSafe);
  if (gapSafe(s.right, o, v, p)) ev.set(Event::kRightGapSafe);

  // extension: the vehicle the DMM's own LLC overtook is now behind on the right
  if (!ctx.overtaken_id.empty() && s.right.fv.present && s.right.fv.id == ctx.overtaken_id &&
      s.right.fv.gap >= p.return_margin)
    ev.set(Event::kOvertakenObstacleBehind, s.right.fv.gap);

  // lane-change progress
  const int side = changeSide(current);
  if (side != 0) {
    if (std::isfinite(s.target_offset) && std::abs(s.target_offset) < p.done_offset)
      ev.set(Event::kLaneChangeCompleted, std::abs(s.target_offset));
    if (abortCondition(side > 0 ? s.left : s.right, s.crossed_boundary, v, p))
      ev.set(Event::kLaneChangeAbortCondition);
  }
  if (ctx.inhibited_for > 0.0) ev.set(Event::kLaneChangeInhibited, ctx.inhibited_for);
  return ev;
}

}  // namespace dmm
}  // namespace coopdrive
