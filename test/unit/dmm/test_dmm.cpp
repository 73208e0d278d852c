// The HMETC DMM (D3.3 3.2.1): World Model Events, the T1..T19 state machine,
// the LAM flow of 3.2.2.1, the threat list and the parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "coopdrive/dmm/dmm.hpp"

using namespace coopdrive::dmm;

namespace {

std::string configPath() { return std::string(COOPDRIVE_CONFIG_DIR) + "/dmm.yaml"; }

/// The parameters the case table's numbers are worked out with (built in
/// code, so that tuning config/dmm.yaml does not move the table's edges).
/// With v_ego = 10 m/s and a limit of 13.9 m/s:
///   slower: v_olv < 11.9, faster: v_olv >= 13.4, keep_distance = 40 m,
///   LV gap >= 17 m, FV gap >= 5 + 1.2 v_FV, TTC >= 4 s, OLV gap >= 5 m,
///   destination near: d < max(20, 100 / 3) + 5 = 38.33 m,
///   abort: LV accel <= -4, LV gap < 8 m, FV gap < 2 + 0.6 v_FV.
DmmParams tableParams() {
  DmmParams p;
  p.cruise_speed = 36.1;
  p.static_speed = 0.5;
  p.obstacle_range = 150.0;
  p.slower_margin = 2.0;
  p.faster_margin = 0.5;
  p.keep_standstill = 10.0;
  p.keep_time_gap = 3.0;
  p.gap_min = 5.0;
  p.gap_time_front = 1.2;
  p.gap_time_rear = 1.2;
  p.gap_ttc_min = 4.0;
  p.olv_gap_min = 5.0;
  p.abort_decel = 4.0;
  p.abort_gap_min = 2.0;
  p.abort_gap_time = 0.6;
  p.done_offset = 0.3;
  p.return_margin = 10.0;
  p.retry_after_abort = 3.0;
  p.stop_standoff = 6.0;
  p.stop_line_range = 100.0;
  p.queue_range = 250.0;
  p.change_timeout = 20.0;
  p.destination_min = 20.0;
  p.destination_decel = 1.5;
  p.destination_margin = 5.0;
  p.threat_ttc = 4.0;
  p.threat_distance = 5.0;
  p.threat_time_gap = 0.5;
  return p;
}

const char* kEgoLane = "E_1";
const char* kLeftLane = "E_2";
const char* kRightLane = "E_0";

/// Snapshot builder: a free road at 10 m/s under a 13.9 m/s limit, no side
/// lanes, no leader, no stop line, no destination, no LAM.
struct B {
  Snapshot s;
  B() {
    s.t = 10.0;
    s.fresh = true;
    s.ego_speed = 10.0;
    s.speed_limit = 13.9;
    s.ego_lane = kEgoLane;
  }
  B& at(double t) { s.t = t; return *this; }
  B& speed(double v) { s.ego_speed = v; return *this; }
  B& limit(double v) { s.speed_limit = v; return *this; }
  B& lane(const std::string& l) { s.ego_lane = l; return *this; }
  B& olv(double gap, double speed, const std::string& id = "olv", double accel = 0.0) {
    s.olv = neighbour(id, gap, speed, accel);
    return *this;
  }
  B& left(bool crossable = true, const std::string& lane = kLeftLane) {
    s.left.exists = true;
    s.left.crossable = crossable;
    s.left.lane = lane;
    return *this;
  }
  B& right(bool crossable = true, const std::string& lane = kRightLane) {
    s.right.exists = true;
    s.right.crossable = crossable;
    s.right.lane = lane;
    return *this;
  }
  B& leftLv(double gap, double speed, double accel = 0.0, const std::string& id = "llv") {
    s.left.lv = neighbour(id, gap, speed, accel);
    return *this;
  }
  B& leftFv(double gap, double speed, const std::string& id = "lfv") {
    s.left.fv = neighbour(id, gap, speed, 0.0);
    return *this;
  }
  B& rightLv(double gap, double speed, double accel = 0.0, const std::string& id = "rlv") {
    s.right.lv = neighbour(id, gap, speed, accel);
    return *this;
  }
  B& rightFv(double gap, double speed, const std::string& id = "rfv") {
    s.right.fv = neighbour(id, gap, speed, 0.0);
    return *this;
  }
  B& stop(double distance, Signal sig, bool olv_crossed = false) {
    s.stop.present = true;
    s.stop.tl = "tl0";
    s.stop.lane = kEgoLane;
    s.stop.distance = distance;
    s.stop.signal = sig;
    s.stop.olv_crossed = olv_crossed;
    return *this;
  }
  B& dest(double d) { s.destination_distance = d; return *this; }
  B& lam(int side, const std::string& key = "lam1", double to_threshold = 50.0) {
    s.lam.present = true;
    s.lam.key = key;
    s.lam.side = side;
    s.lam.target_lane = side > 0 ? kLeftLane : kRightLane;
    s.lam.to_threshold = to_threshold;
    return *this;
  }
  B& offset(double target_offset, bool crossed = true) {
    s.target_offset = target_offset;
    s.crossed_boundary = crossed;
    return *this;
  }
  B& object(const std::string& id, double gap, double closing, bool joining = false) {
    s.path_objects.push_back({id, gap, closing, joining});
    return *this;
  }
  B& stale() { s.fresh = false; return *this; }
  operator Snapshot() const { return s; }  // NOLINT

  static Neighbour neighbour(const std::string& id, double gap, double speed, double accel) {
    Neighbour n;
    n.present = true;
    n.id = id;
    n.gap = gap;
    n.speed = speed;
    n.accel = accel;
    return n;
  }
};

using S = State;

/// A machine put into `from` (on E_1; a change goes to E_2 / E_0).
DecisionMaker machineIn(State from, const DmmParams& p = tableParams()) {
  DecisionMaker dm(p, kEgoLane);
  const std::string target = from == S::kLeftLaneChange ? kLeftLane : from == S::kRightLaneChange ? kRightLane : "";
  dm.reset(kEgoLane, from, target);
  return dm;
}

// ------------------------------------------------------------ the case table

struct Case {
  const char* name;
  State from;
  Snapshot snap;
  State to;
  int transition;
  int condition;
};

std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.name; }

const std::vector<Case>& cases() {
  static const std::vector<Case> k = {
      // ---------------------------------------------------------------- LANE_KEEP
      {"LK_T1_1_SlowerWithinKeep", S::kLaneKeep, B().olv(30, 5), S::kDistanceKeep, 1, 1},
      {"LK_Near_SlowerJustBeyondKeep", S::kLaneKeep, B().olv(40.5, 5), S::kLaneKeep, 0, 0},
      {"LK_Near_NotQuiteSlower", S::kLaneKeep, B().olv(30, 12.0), S::kLaneKeep, 0, 0},
      {"LK_T1_1_LeftNotCrossable", S::kLaneKeep, B().olv(30, 5).left(false), S::kDistanceKeep, 1, 1},
      {"LK_T1_1_LeftLvGap0p1Short", S::kLaneKeep, B().olv(30, 5).left().leftLv(16.9, 12), S::kDistanceKeep, 1, 1},
      {"LK_T12_2_LeftLvGapJustEnough", S::kLaneKeep, B().olv(30, 5).left().leftLv(17.1, 12), S::kLeftLaneChange, 12, 2},
      {"LK_T1_1_LeftFvClosingTtcShort", S::kLaneKeep, B().olv(30, 5).left().leftFv(39, 20), S::kDistanceKeep, 1, 1},
      {"LK_T12_2_LeftFvClosingTtcEnough", S::kLaneKeep, B().olv(30, 5).left().leftFv(40.5, 20), S::kLeftLaneChange, 12, 2},
      {"LK_T1_1_LeftFvGapShort", S::kLaneKeep, B().olv(30, 5).left().leftFv(10.9, 5), S::kDistanceKeep, 1, 1},
      {"LK_T1_1_LeftLvClosingTtcShort", S::kLaneKeep, B().olv(30, 5).left().leftLv(30, 2), S::kDistanceKeep, 1, 1},
      {"LK_T1_1_SlowMovingNotPassedOnRight", S::kLaneKeep, B().olv(30, 5).right(), S::kDistanceKeep, 1, 1},
      {"LK_T16_2_StaticPassedOnRight", S::kLaneKeep, B().olv(30, 0).right(), S::kRightLaneChange, 16, 2},
      {"LK_T12_2_StaticLeftFirst", S::kLaneKeep, B().olv(30, 0).left().right(), S::kLeftLaneChange, 12, 2},
      {"LK_T5_1_StaticNoSide", S::kLaneKeep, B().olv(30, 0), S::kStopAndGo, 5, 1},
      {"LK_T5_1_StaticFarNoSide", S::kLaneKeep, B().olv(120, 0), S::kStopAndGo, 5, 1},
      {"LK_Near_StaticFarLeftSafeWaits", S::kLaneKeep, B().olv(120, 0).left(), S::kLaneKeep, 0, 0},
      {"LK_Near_StaticBeyondRange", S::kLaneKeep, B().olv(151, 0), S::kLaneKeep, 0, 0},
      {"LK_T1_1_JustAboveStaticSpeed", S::kLaneKeep, B().olv(30, 0.6), S::kDistanceKeep, 1, 1},
      {"LK_T5_1_NoRoomToPullOut", S::kLaneKeep, B().speed(0).olv(4.9, 0).left(), S::kStopAndGo, 5, 1},
      {"LK_T5_2_Red", S::kLaneKeep, B().stop(50, Signal::kRed), S::kStopAndGo, 5, 2},
      {"LK_Near_Amber", S::kLaneKeep, B().stop(50, Signal::kAmber), S::kLaneKeep, 0, 0},
      {"LK_Near_Unknown", S::kLaneKeep, B().stop(50, Signal::kUnknown), S::kLaneKeep, 0, 0},
      {"LK_Near_RedEgoOverLine", S::kLaneKeep, B().stop(-0.5, Signal::kRed), S::kLaneKeep, 0, 0},
      {"LK_Near_RedBeyondRange", S::kLaneKeep, B().stop(100.5, Signal::kRed), S::kLaneKeep, 0, 0},
      {"LK_T7_1_DestinationNear", S::kLaneKeep, B().dest(35), S::kDestination, 7, 1},
      {"LK_Near_DestinationJustFar", S::kLaneKeep, B().dest(38.5), S::kLaneKeep, 0, 0},
      {"LK_T1_1_DestinationBeyondSlower", S::kLaneKeep, B().dest(35).olv(20, 5), S::kDistanceKeep, 1, 1},
      {"LK_Prio_DestinationOverLam", S::kLaneKeep, B().dest(35).lam(1).left(), S::kDestination, 7, 1},
      {"LK_T12_1_Lam", S::kLaneKeep, B().lam(1).left(), S::kLeftLaneChange, 12, 1},
      {"LK_Near_LamFvGapUnsafe", S::kLaneKeep, B().lam(1).left().leftFv(16.9, 10), S::kLaneKeep, 0, 0},
      {"LK_Near_LamNoLeftLane", S::kLaneKeep, B().lam(1).right(), S::kLaneKeep, 0, 0},
      {"LK_Near_LamAtThreshold", S::kLaneKeep, B().lam(1, "k", 0.0).left(), S::kLaneKeep, 0, 0},
      {"LK_T16_1_LamRight", S::kLaneKeep, B().lam(-1).right(), S::kRightLaneChange, 16, 1},
      {"LK_Prio_LamOverRed", S::kLaneKeep, B().lam(1).left().stop(50, Signal::kRed), S::kLeftLaneChange, 12, 1},
      {"LK_Prio_LamOverOvertake", S::kLaneKeep, B().olv(30, 5).left().lam(-1).right(), S::kRightLaneChange, 16, 1},
      {"LK_T1_1_NoOvertakeAgainstLam", S::kLaneKeep, B().olv(30, 5).left().lam(-1), S::kDistanceKeep, 1, 1},
      {"LK_Prio_StaticBeforeRed", S::kLaneKeep, B().olv(30, 0).stop(50, Signal::kRed), S::kStopAndGo, 5, 1},
      // No overtake in the approach of a signalised line: the red stops the ego (T5(2)).
      {"LK_NoOvertakeApproachingRed", S::kLaneKeep, B().olv(30, 5).left().stop(50, Signal::kRed), S::kStopAndGo, 5, 2},
      // A car standing 230 m before a signalised line is queued at it (queue_range 250 m):
      // wait behind it, do not pass it; 300 m before, it is a broken-down car: pass it.
      {"LK_QueuedStaticIsNotPassed", S::kLaneKeep, B().olv(30, 0).left().stop(230, Signal::kRed), S::kStopAndGo, 5, 1},
      {"LK_StaticBeyondQueueRangeIsPassed", S::kLaneKeep, B().olv(30, 0).left().stop(300, Signal::kRed), S::kLeftLaneChange, 12, 2},
      {"LK_Stale_SlowerWithinKeep", S::kLaneKeep, B().olv(30, 5).stale(), S::kLaneKeep, 0, 0},
      // ---------------------------------------------------------------- DISTANCE_KEEP
      {"DK_T2_1_Faster", S::kDistanceKeep, B().olv(30, 13.5), S::kLaneKeep, 2, 1},
      {"DK_Near_HysteresisBand", S::kDistanceKeep, B().olv(30, 12.5), S::kDistanceKeep, 0, 0},
      {"DK_Near_FasterBy0p1Short", S::kDistanceKeep, B().olv(30, 13.3), S::kDistanceKeep, 0, 0},
      {"DK_T2_2_SlowerBeyondKeep", S::kDistanceKeep, B().olv(45, 5), S::kLaneKeep, 2, 2},
      {"DK_T2_3_NoObstacle", S::kDistanceKeep, B(), S::kLaneKeep, 2, 3},
      {"DK_T2_3_ObstacleBeyondRange", S::kDistanceKeep, B().olv(151, 5), S::kLaneKeep, 2, 3},
      {"DK_T3_1_StoppedBeforeLine", S::kDistanceKeep, B().olv(20, 0).stop(40, Signal::kUnknown), S::kStopAndGo, 3, 1},
      {"DK_Near_CreepingBeforeLine", S::kDistanceKeep, B().olv(20, 0.6).stop(40, Signal::kUnknown), S::kDistanceKeep, 0, 0},
      // Stopped with no line near and the left lane free: not T3(4) but the overtake.
      {"DK_StoppedNoLineLeftFree", S::kDistanceKeep, B().olv(20, 0).left(), S::kLeftLaneChange, 13, 2},
      {"DK_T3_2_CrossedOnRed", S::kDistanceKeep, B().olv(20, 5).stop(15, Signal::kRed, true), S::kStopAndGo, 3, 2},
      {"DK_Near_CrossedOnAmber", S::kDistanceKeep, B().olv(20, 5).stop(15, Signal::kAmber, true), S::kDistanceKeep, 0, 0},
      {"DK_T3_3_ApproachingRed", S::kDistanceKeep, B().olv(30, 5).stop(50, Signal::kRed), S::kStopAndGo, 3, 3},
      // (ext) the followed car stops, no signal near, no change feasible: S&G at a safe distance.
      {"DK_T3_4_FollowedStops", S::kDistanceKeep, B().speed(1.0).olv(6, 0.2), S::kStopAndGo, 3, 4},
      {"DK_Near_FollowedSlowButMoving", S::kDistanceKeep, B().speed(1.0).olv(6, 0.6), S::kDistanceKeep, 0, 0},
      // A left lane whose leader brakes as hard as an abort's is no gap to enter.
      {"LK_Near_LeftLvBraking", S::kLaneKeep, B().olv(30, 5).left().leftLv(40, 10, -5.0), S::kDistanceKeep, 1, 1},
      {"DK_Near_RedEgoOverLine", S::kDistanceKeep, B().olv(30, 5).stop(-1.0, Signal::kRed, true), S::kDistanceKeep, 0, 0},
      {"DK_Prio_RedOverNoObstacle", S::kDistanceKeep, B().stop(50, Signal::kRed), S::kStopAndGo, 3, 3},
      {"DK_T8_1_DestinationNear", S::kDistanceKeep, B().dest(35), S::kDestination, 8, 1},
      {"DK_Near_DestinationBeyondSlower", S::kDistanceKeep, B().olv(20, 5).dest(35), S::kDistanceKeep, 0, 0},
      {"DK_T13_1_Lam", S::kDistanceKeep, B().olv(30, 5).lam(1).left(), S::kLeftLaneChange, 13, 1},
      {"DK_T13_2_Overtake", S::kDistanceKeep, B().olv(30, 5).left(), S::kLeftLaneChange, 13, 2},
      {"DK_T17_1_LamRight", S::kDistanceKeep, B().olv(30, 5).lam(-1).right(), S::kRightLaneChange, 17, 1},
      {"DK_T17_2_StaticPassedOnRight", S::kDistanceKeep, B().olv(20, 0).right(), S::kRightLaneChange, 17, 2},
      {"DK_Near_SlowMovingRightOnly", S::kDistanceKeep, B().olv(30, 5).right(), S::kDistanceKeep, 0, 0},
      // The leader stopped in the queue at a red: S&G behind it, no lane change.
      {"DK_QueuedAtRedStopAndGo", S::kDistanceKeep, B().olv(20, 0).stop(40, Signal::kRed).left(), S::kStopAndGo, 3, 1},
      {"DK_Stale_Faster", S::kDistanceKeep, B().olv(30, 13.5).stale(), S::kDistanceKeep, 0, 0},
      // ---------------------------------------------------------------- STOP_AND_GO
      {"SG_T4_1_SlowerAndGreen", S::kStopAndGo, B().speed(0).olv(8, 3).stop(30, Signal::kGreen), S::kDistanceKeep, 4, 1},
      {"SG_Near_SlowerAndAmber", S::kStopAndGo, B().speed(0).olv(8, 3).stop(30, Signal::kAmber), S::kStopAndGo, 0, 0},
      {"SG_Near_SlowerAndRed", S::kStopAndGo, B().speed(0).olv(8, 3).stop(30, Signal::kRed), S::kStopAndGo, 0, 0},
      {"SG_T4_1_SlowerNoLine", S::kStopAndGo, B().speed(0).olv(8, 3), S::kDistanceKeep, 4, 1},
      {"SG_Near_StaticAndGreen", S::kStopAndGo, B().speed(0).olv(8, 0).stop(30, Signal::kGreen), S::kStopAndGo, 0, 0},
      {"SG_T6_1_NoObstacle", S::kStopAndGo, B(), S::kLaneKeep, 6, 1},
      {"SG_T6_2_Faster", S::kStopAndGo, B().olv(30, 13.5), S::kLaneKeep, 6, 2},
      {"SG_T6_3_Green", S::kStopAndGo, B().stop(30, Signal::kGreen), S::kLaneKeep, 6, 3},
      {"SG_Near_NoObstacleRed", S::kStopAndGo, B().stop(30, Signal::kRed), S::kStopAndGo, 0, 0},
      {"SG_Near_NoObstacleUnknownSignal", S::kStopAndGo, B().stop(30, Signal::kUnknown), S::kStopAndGo, 0, 0},
      {"SG_T10_1_DestinationNear", S::kStopAndGo, B().speed(0).dest(15), S::kDestination, 10, 1},
      {"SG_Near_DestinationBeyondStatic", S::kStopAndGo, B().speed(0).olv(8, 0).dest(15), S::kStopAndGo, 0, 0},
      {"SG_T14_1_Lam", S::kStopAndGo, B().speed(0).lam(1).left(), S::kLeftLaneChange, 14, 1},
      {"SG_T14_2_Static", S::kStopAndGo, B().speed(0).olv(6, 0).left(), S::kLeftLaneChange, 14, 2},
      {"SG_Near_OlvGap0p1Short", S::kStopAndGo, B().speed(0).olv(4.9, 0).left(), S::kStopAndGo, 0, 0},
      {"SG_T18_1_LamRight", S::kStopAndGo, B().speed(0).lam(-1).right(), S::kRightLaneChange, 18, 1},
      {"SG_T18_2_StaticPassedOnRight", S::kStopAndGo, B().speed(0).olv(6, 0).right(), S::kRightLaneChange, 18, 2},
      {"SG_T4_1_CreepingNotOvertaken", S::kStopAndGo, B().speed(0).olv(8, 0.6).left(), S::kDistanceKeep, 4, 1},
      {"SG_Prio_StaticAndRedHold", S::kStopAndGo, B().speed(0).olv(8, 0).stop(30, Signal::kRed), S::kStopAndGo, 0, 0},
      // ---------------------------------------------------------------- DESTINATION
      {"DEST_T9_1_BeyondSlower", S::kDestination, B().olv(20, 5).dest(30), S::kDistanceKeep, 9, 1},
      {"DEST_T11_1_BeyondStatic", S::kDestination, B().olv(20, 0).dest(30), S::kStopAndGo, 11, 1},
      {"DEST_Near_SlowerBeyondDestination", S::kDestination, B().olv(40, 5).dest(30), S::kDestination, 0, 0},
      {"DEST_Near_SlowerBeyondKeep", S::kDestination, B().olv(45, 5).dest(60), S::kDestination, 0, 0},
      {"DEST_Near_NoLaneChangeFromDestination", S::kDestination, B().dest(30).lam(1).left(), S::kDestination, 0, 0},
      // ---------------------------------------------------------------- LEFT / RIGHT_LANE_CHANGE
      {"LLC_T15_1_Completed", S::kLeftLaneChange, B().offset(0.2), S::kLaneKeep, 15, 1},
      {"LLC_Near_OffsetJustTooLarge", S::kLeftLaneChange, B().offset(0.31), S::kLeftLaneChange, 0, 0},
      {"LLC_Near_NoOffsetYet", S::kLeftLaneChange, B().left(), S::kLeftLaneChange, 0, 0},
      {"LLC_T15_2_LvBrakes", S::kLeftLaneChange, B().offset(1.5, false).left().leftLv(30, 10, -5), S::kLaneKeep, 15, 2},
      {"LLC_Near_LvBrakesMildly", S::kLeftLaneChange, B().offset(1.5, false).left().leftLv(30, 10, -3.9), S::kLeftLaneChange, 0, 0},
      {"LLC_Near_LvBrakesAfterCrossing", S::kLeftLaneChange, B().offset(1.5, true).left().leftLv(30, 10, -5), S::kLeftLaneChange, 0, 0},
      {"LLC_T15_2_FvGapBelowAbort", S::kLeftLaneChange, B().offset(1.5, false).left().leftFv(7.9, 10), S::kLaneKeep, 15, 2},
      {"LLC_Near_FvGapBetweenAbortAndStart", S::kLeftLaneChange, B().offset(1.5, false).left().leftFv(8.1, 10), S::kLeftLaneChange, 0, 0},
      {"LLC_T15_2_TargetLaneGone", S::kLeftLaneChange, B().offset(1.5, false), S::kLaneKeep, 15, 2},
      {"LLC_Prio_CompletedOverAbort", S::kLeftLaneChange, B().offset(0.1, false).left().leftLv(30, 10, -6), S::kLaneKeep, 15, 1},
      {"LLC_Stale_Completed", S::kLeftLaneChange, B().offset(0.1).stale(), S::kLeftLaneChange, 0, 0},
      {"RLC_T19_1_Completed", S::kRightLaneChange, B().offset(-0.1), S::kLaneKeep, 19, 1},
      {"RLC_T19_2_LvGapBelowAbort", S::kRightLaneChange, B().offset(1.5, false).right().rightLv(7.9, 10), S::kLaneKeep, 19, 2},
      {"RLC_Near_IgnoresTheLeftLane", S::kRightLaneChange, B().offset(1.5, false).right().left().leftLv(3, 10, -6), S::kRightLaneChange, 0, 0},
  };
  return k;
}

class DmmTable : public ::testing::TestWithParam<Case> {};

TEST_P(DmmTable, FiresTheExpectedTransition) {
  const Case& c = GetParam();
  DecisionMaker dm = machineIn(c.from);
  const Decision d = dm.step(c.snap);
  EXPECT_EQ(toString(d.previous_state), std::string(toString(c.from)));
  EXPECT_EQ(toString(d.state), std::string(toString(c.to))) << "events: " << d.eventsString();
  EXPECT_EQ(int(d.transition), c.transition) << "events: " << d.eventsString();
  EXPECT_EQ(int(d.condition), c.condition) << "events: " << d.eventsString();
  EXPECT_EQ(dm.state(), c.to);
  EXPECT_EQ(d.stale, !c.snap.fresh);
  if (!c.snap.fresh) { EXPECT_TRUE(d.events.empty()); }
  // Every transition leaves LLC / RLC with a target lane, every end of one clears it.
  if (changeSide(c.to) != 0) {
    EXPECT_EQ(d.target_lane, c.to == S::kLeftLaneChange ? kLeftLane : kRightLane);
  } else {
    EXPECT_TRUE(d.target_lane.empty());
  }
  EXPECT_EQ(d.abort, (c.transition == 15 || c.transition == 19) && c.condition == 2);
}

INSTANTIATE_TEST_SUITE_P(Cases, DmmTable, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

TEST(DmmTableCoverage, EveryRowOfTheTransitionTableHasACase) {
  std::set<std::pair<int, int>> covered;
  for (const Case& c : cases())
    if (c.transition != 0) covered.insert({c.transition, c.condition});
  // 16(3) / 17(3) need the memory of an overtake: the sequence tests below.
  // 3(4), 16(3), 17(3) are our extensions (docs/dmm.md).
  covered.insert({16, 3});
  covered.insert({17, 3});
  std::set<std::pair<int, int>> rows;
  for (const Transition& t : transitionTable()) rows.insert({t.number, t.condition});
  EXPECT_EQ(rows, covered);
  // 3.2.1 lists T1..T19 with these condition counts (T16 / T17 condition 3 is ours).
  const std::vector<int> conditions = {0, 1, 3, 3, 1, 2, 3, 1, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 2, 2};
  for (int n = 1; n <= 19; ++n)
    for (int k = 1; k <= conditions[n]; ++k) EXPECT_TRUE(rows.count({n, k})) << "T" << n << "(" << k << ")";
  EXPECT_EQ(rows.size(), 37u);
  EXPECT_GE(cases().size(), 40u);
}

TEST(DmmTableCoverage, RowsGoFromAndToTheStatesOfFig19) {
  for (const Transition& t : transitionTable()) {
    const int n = t.number;
    if (n == 1 || n == 7 || n == 5 || n == 12 || n == 16) { EXPECT_EQ(t.from, S::kLaneKeep) << n; }
    if (n == 2 || n == 3 || n == 8 || n == 13 || n == 17) { EXPECT_EQ(t.from, S::kDistanceKeep) << n; }
    if (n == 4 || n == 6 || n == 10 || n == 14 || n == 18) { EXPECT_EQ(t.from, S::kStopAndGo) << n; }
    if (n == 9 || n == 11) { EXPECT_EQ(t.from, S::kDestination) << n; }
    if (n == 15) { EXPECT_EQ(t.from, S::kLeftLaneChange); }
    if (n == 19) { EXPECT_EQ(t.from, S::kRightLaneChange); }
    if (n == 1 || n == 4 || n == 9) { EXPECT_EQ(t.to, S::kDistanceKeep) << n; }
    if (n == 2 || n == 6 || n == 15 || n == 19) { EXPECT_EQ(t.to, S::kLaneKeep) << n; }
    if (n == 3 || n == 5 || n == 11) { EXPECT_EQ(t.to, S::kStopAndGo) << n; }
    if (n == 7 || n == 8 || n == 10) { EXPECT_EQ(t.to, S::kDestination) << n; }
    if (n >= 12 && n <= 14) { EXPECT_EQ(t.to, S::kLeftLaneChange) << n; }
    if (n >= 16 && n <= 18) { EXPECT_EQ(t.to, S::kRightLaneChange) << n; }
    EXPECT_NE(t.guard, nullptr);
  }
}

// ------------------------------------------------------------ sequences

TEST(DmmSequence, OvertakeOnTheLeftThenReturnRight) {
  DecisionMaker dm(tableParams(), kEgoLane);
  Decision d = dm.step(B().at(0).olv(30, 5, "truck").left());
  ASSERT_EQ(d.state, S::kLeftLaneChange);
  EXPECT_EQ(d.transition, 12);
  EXPECT_EQ(d.condition, 2);
  EXPECT_EQ(d.route_lane, kEgoLane);
  EXPECT_EQ(d.target_lane, kLeftLane);
  EXPECT_EQ(d.lam_status, LamStatus::kNone);
  d = dm.step(B().at(1).offset(1.6, false).left().olv(25, 5, "truck"));
  EXPECT_EQ(d.state, S::kLeftLaneChange);
  d = dm.step(B().at(2).offset(0.2, true));
  ASSERT_EQ(d.state, S::kLaneKeep);
  EXPECT_EQ(d.transition, 15);
  EXPECT_EQ(d.condition, 1);
  EXPECT_EQ(d.route_lane, kLeftLane);  // the ego's lane is the target lane now
  EXPECT_TRUE(d.target_lane.empty());
  EXPECT_FALSE(d.abort);
  // Now on E_2; the truck is alongside (neither LV nor FV): stay.
  d = dm.step(B().at(3).lane(kLeftLane).right(true, kEgoLane));
  EXPECT_EQ(d.state, S::kLaneKeep);
  // The truck is the right FV, 8 m behind: the gap is safe (>= 5 + 1.2 * 2 = 7.4 m) but the return margin is not.
  d = dm.step(B().at(4).lane(kLeftLane).right(true, kEgoLane).rightFv(8, 2, "truck"));
  EXPECT_EQ(d.state, S::kLaneKeep);
  EXPECT_FALSE(d.events.has(Event::kOvertakenObstacleBehind));
  // Another vehicle 12 m behind is not the overtaken one.
  d = dm.step(B().at(5).lane(kLeftLane).right(true, kEgoLane).rightFv(12, 2, "car"));
  EXPECT_EQ(d.state, S::kLaneKeep);
  // 12 m behind and a safe gap: return (T16 condition 3, our extension).
  d = dm.step(B().at(6).lane(kLeftLane).right(true, kEgoLane).rightFv(12, 2, "truck"));
  ASSERT_EQ(d.state, S::kRightLaneChange);
  EXPECT_EQ(d.transition, 16);
  EXPECT_EQ(d.condition, 3);
  EXPECT_EQ(d.route_lane, kLeftLane);
  EXPECT_EQ(d.target_lane, kEgoLane);
  d = dm.step(B().at(7).offset(-0.1));
  EXPECT_EQ(d.transition, 19);
  EXPECT_EQ(d.route_lane, kEgoLane);
  // Returned: the same truck behind on a further right lane is no reason to change again.
  d = dm.step(B().at(8).right(true, kRightLane).rightFv(30, 2, "truck"));
  EXPECT_EQ(d.state, S::kLaneKeep);
  EXPECT_EQ(d.transition, 0);
}

TEST(DmmSequence, ReturnRightFromDistanceKeep) {
  DecisionMaker dm(tableParams(), kEgoLane);
  ASSERT_EQ(dm.step(B().at(0).olv(30, 5, "truck").left()).state, S::kLeftLaneChange);
  ASSERT_EQ(dm.step(B().at(1).offset(0.1)).transition, 15);
  // On the left lane behind another slower car with no lane further left: DK.
  Decision d = dm.step(B().at(2).lane(kLeftLane).olv(30, 8, "van").right(true, kEgoLane).rightLv(5, 5, 0, "truck"));
  ASSERT_EQ(d.state, S::kDistanceKeep);
  EXPECT_EQ(d.transition, 1);
  d = dm.step(B().at(3).lane(kLeftLane).olv(30, 8, "van").right(true, kEgoLane).rightFv(15, 5, "truck"));
  ASSERT_EQ(d.state, S::kRightLaneChange);
  EXPECT_EQ(d.transition, 17);
  EXPECT_EQ(d.condition, 3);
}

TEST(DmmSequence, NoReturnAfterALamChange) {
  DecisionMaker dm(tableParams(), kEgoLane);
  Decision d = dm.step(B().at(0).olv(30, 5, "truck").lam(1, "tl0:E_1>E_2").left());
  ASSERT_EQ(d.state, S::kLeftLaneChange);
  EXPECT_EQ(d.condition, 1);  // the LAM, not the truck
  d = dm.step(B().at(1).offset(0.1).lam(1, "tl0:E_1>E_2"));
  EXPECT_EQ(d.lam_status, LamStatus::kDone);
  d = dm.step(B().at(2).lane(kLeftLane).right(true, kEgoLane).rightFv(30, 2, "truck"));
  EXPECT_EQ(d.state, S::kLaneKeep);
  EXPECT_FALSE(d.events.has(Event::kOvertakenObstacleBehind));
}

TEST(DmmSequence, AbortKeepsTheRouteLaneAndWaitsBeforeTheNextChange) {
  DecisionMaker dm(tableParams(), kEgoLane);
  ASSERT_EQ(dm.step(B().at(10).olv(30, 5, "truck").left()).state, S::kLeftLaneChange);
  Decision d = dm.step(B().at(11).olv(28, 5, "truck").offset(2.0, false).left().leftLv(20, 10, -6));
  ASSERT_EQ(d.state, S::kLaneKeep);
  EXPECT_EQ(d.transition, 15);
  EXPECT_EQ(d.condition, 2);
  EXPECT_TRUE(d.abort);
  EXPECT_EQ(d.route_lane, kEgoLane);
  // 2.9 s after the abort, with a safe gap again: no change, follow the truck.
  d = dm.step(B().at(13.9).olv(26, 5, "truck").left());
  EXPECT_FALSE(d.abort);
  EXPECT_TRUE(d.events.has(Event::kLaneChangeInhibited));
  ASSERT_EQ(d.state, S::kDistanceKeep);
  EXPECT_EQ(d.transition, 1);
  // 3 s after it: the overtake starts (T13 condition 2).
  d = dm.step(B().at(14.0).olv(26, 5, "truck").left());
  EXPECT_FALSE(d.events.has(Event::kLaneChangeInhibited));
  EXPECT_EQ(d.state, S::kLeftLaneChange);
  EXPECT_EQ(d.transition, 13);
  EXPECT_EQ(d.condition, 2);
  // An aborted overtake leaves nothing to return from.
  d = dm.step(B().at(15).offset(2.0, false).left().leftFv(1, 10));
  EXPECT_TRUE(d.abort);
  d = dm.step(B().at(30).right().rightFv(30, 2, "truck"));
  EXPECT_EQ(d.state, S::kLaneKeep);
}

TEST(DmmLam, PendingRetriedThenAcceptedThenDoneAndNeverAgain) {
  DecisionMaker dm(tableParams(), kEgoLane);
  const std::string key = "tl0:E_1>E_2";
  Decision d = dm.step(B().at(0).lam(1, key, 80).left().leftFv(10, 10));
  EXPECT_EQ(d.state, S::kLaneKeep);
  EXPECT_EQ(d.lam_status, LamStatus::kPending);
  EXPECT_EQ(d.lam_target_lane, kLeftLane);
  EXPECT_TRUE(d.events.has(Event::kLaneChangeRequest));
  d = dm.step(B().at(1).lam(1, key, 70).left().leftFv(16, 10));  // retried, still 1 m short
  EXPECT_EQ(d.state, S::kLaneKeep);
  EXPECT_EQ(d.lam_status, LamStatus::kPending);
  d = dm.step(B().at(2).lam(1, key, 60).left().leftFv(17.5, 10));
  ASSERT_EQ(d.state, S::kLeftLaneChange);
  EXPECT_EQ(d.transition, 12);
  EXPECT_EQ(d.condition, 1);
  EXPECT_EQ(d.lam_status, LamStatus::kAccepted);
  EXPECT_EQ(d.target_lane, kLeftLane);
  d = dm.step(B().at(3).lam(1, key, 50).offset(1.5, true));
  EXPECT_EQ(d.lam_status, LamStatus::kAccepted);
  EXPECT_FALSE(d.events.has(Event::kLaneChangeRequest));
  d = dm.step(B().at(4).offset(0.1));  // the request is no longer received: still reported
  EXPECT_EQ(d.transition, 15);
  EXPECT_EQ(d.lam_status, LamStatus::kDone);
  EXPECT_EQ(d.lam_target_lane, kLeftLane);
  EXPECT_EQ(d.route_lane, kLeftLane);
  // The same key again (e.g. re-sent): DONE, never a second change.
  d = dm.step(B().at(5).lane(kLeftLane).lam(1, key, 40).left(true, "E_3"));
  EXPECT_EQ(d.state, S::kLaneKeep);
  EXPECT_EQ(d.lam_status, LamStatus::kDone);
  EXPECT_FALSE(d.events.has(Event::kLaneChangeRequest));
}

TEST(DmmLam, ThresholdReachedWithoutGapRefusesForGood) {
  DecisionMaker dm(tableParams(), kEgoLane);
  Decision d = dm.step(B().at(0).lam(1, "k1", 5).left().leftLv(3, 10));
  EXPECT_EQ(d.lam_status, LamStatus::kPending);
  d = dm.step(B().at(1).lam(1, "k1", 0.0).left().leftLv(3, 10));
  EXPECT_EQ(d.lam_status, LamStatus::kRefused);
  EXPECT_EQ(d.state, S::kLaneKeep);
  // A safe gap now, and even a jittering distance above the threshold: refused.
  d = dm.step(B().at(2).lam(1, "k1", -3).left());
  EXPECT_EQ(d.lam_status, LamStatus::kRefused);
  EXPECT_EQ(d.state, S::kLaneKeep);
  d = dm.step(B().at(3).lam(1, "k1", 2).left());
  EXPECT_EQ(d.lam_status, LamStatus::kRefused);
  EXPECT_EQ(d.state, S::kLaneKeep);
  // No request: NONE. A new request (another key) is accepted.
  d = dm.step(B().at(4).left());
  EXPECT_EQ(d.lam_status, LamStatus::kNone);
  d = dm.step(B().at(5).lam(1, "k2", 40).left());
  EXPECT_EQ(d.lam_status, LamStatus::kAccepted);
  EXPECT_EQ(d.state, S::kLeftLaneChange);
}

TEST(DmmLam, AbortedThenRetriedAfterTheWait) {
  DecisionMaker dm(tableParams(), kEgoLane);
  Decision d = dm.step(B().at(0).lam(-1, "k", 80).right());
  ASSERT_EQ(d.state, S::kRightLaneChange);
  EXPECT_EQ(d.transition, 16);
  EXPECT_EQ(d.lam_status, LamStatus::kAccepted);
  d = dm.step(B().at(1).lam(-1, "k", 70).offset(-2.0, false).right().rightLv(10, 10, -4.5));
  EXPECT_EQ(d.transition, 19);
  EXPECT_EQ(d.condition, 2);
  EXPECT_TRUE(d.abort);
  EXPECT_EQ(d.lam_status, LamStatus::kAborted);
  EXPECT_EQ(d.route_lane, kEgoLane);
  d = dm.step(B().at(2).lam(-1, "k", 60).right());
  EXPECT_EQ(d.state, S::kLaneKeep);
  EXPECT_EQ(d.lam_status, LamStatus::kAborted);
  d = dm.step(B().at(4.0).lam(-1, "k", 40).right());
  EXPECT_EQ(d.state, S::kRightLaneChange);
  EXPECT_EQ(d.lam_status, LamStatus::kAccepted);
}

TEST(DmmLam, AbortedAndThresholdReachedIsRefused) {
  DecisionMaker dm(tableParams(), kEgoLane);
  ASSERT_EQ(dm.step(B().at(0).lam(1, "k", 10).left()).state, S::kLeftLaneChange);
  Decision d = dm.step(B().at(1).lam(1, "k", 5).offset(2.0, false).left().leftFv(1, 10));
  EXPECT_EQ(d.lam_status, LamStatus::kAborted);
  d = dm.step(B().at(5).lam(1, "k", -1).left());
  EXPECT_EQ(d.lam_status, LamStatus::kRefused);
  EXPECT_EQ(d.state, S::kLaneKeep);
}

TEST(DmmLam, AcceptedFromDistanceKeepAndStopAndGo) {
  {
    DecisionMaker dm = machineIn(S::kDistanceKeep);
    const Decision d = dm.step(B().olv(30, 5).lam(-1, "k", 30).right());
    EXPECT_EQ(d.transition, 17);
    EXPECT_EQ(d.condition, 1);
    EXPECT_EQ(d.lam_status, LamStatus::kAccepted);
    EXPECT_EQ(d.lam_target_lane, kRightLane);
  }
  {
    DecisionMaker dm = machineIn(S::kStopAndGo);
    Decision d = dm.step(B().speed(0).stop(20, Signal::kRed).lam(1, "k", 30).left().leftFv(4, 3));
    EXPECT_EQ(d.state, S::kStopAndGo);
    EXPECT_EQ(d.lam_status, LamStatus::kPending);
    d = dm.step(B().speed(0).stop(20, Signal::kRed).lam(1, "k", 30).left().leftFv(13, 3));  // 13 / 3 = 4.3 s
    EXPECT_EQ(d.transition, 14);
    EXPECT_EQ(d.condition, 1);
  }
}

// ------------------------------------------------------------ stale input, event changes, outputs

TEST(DmmStale, HoldsStateAndMemoryAndFiresNothing) {
  DecisionMaker dm(tableParams(), kEgoLane);
  Decision d = dm.step(B().at(0).olv(30, 5));
  ASSERT_EQ(d.state, S::kDistanceKeep);
  d = dm.step(B().at(1).olv(30, 13.5).stale());
  EXPECT_TRUE(d.stale);
  EXPECT_EQ(d.state, S::kDistanceKeep);
  EXPECT_EQ(d.transition, 0);
  EXPECT_TRUE(d.events.empty());
  EXPECT_TRUE(d.changes.empty());
  EXPECT_TRUE(d.threats.empty());
  EXPECT_TRUE(generateEvents(B().olv(30, 13.5).left().stale(), tableParams(), S::kLaneKeep).empty());
  EXPECT_TRUE(threatList(B().object("a", 1, 10).stale(), tableParams(), S::kLaneKeep).empty());
  // The next fresh cycle compares with the last fresh one.
  d = dm.step(B().at(2).olv(30, 13.5));
  EXPECT_FALSE(d.stale);
  EXPECT_EQ(d.transition, 2);
  EXPECT_EQ(d.condition, 1);
  bool slower_reset = false, faster_set = false;
  for (const EventChange& c : d.changes) {
    if (c.event == Event::kSlowerObstacle && !c.set) slower_reset = true;
    if (c.event == Event::kFasterObstacle && c.set) faster_set = true;
  }
  EXPECT_TRUE(slower_reset);
  EXPECT_TRUE(faster_set);
}

TEST(DmmEvents, SetAndResetVersusThePreviousCycle) {
  DecisionMaker dm(tableParams(), kEgoLane);
  Decision d = dm.step(B().at(0).olv(30, 5));
  EXPECT_EQ(d.eventsString(), "OBSTACLE_AHEAD|SLOWER_OBSTACLE|OBSTACLE_WITHIN_KEEP_DISTANCE");
  ASSERT_EQ(d.changes.size(), 3u);
  for (const EventChange& c : d.changes) EXPECT_TRUE(c.set);
  EXPECT_DOUBLE_EQ(d.events.value(Event::kObstacleAhead), 30.0);
  EXPECT_DOUBLE_EQ(d.events.value(Event::kSlowerObstacle), 5.0);
  EXPECT_DOUBLE_EQ(d.events.value(Event::kObstacleWithinKeepDistance), 40.0);
  d = dm.step(B().at(1).olv(45, 5));  // beyond the keep distance now
  ASSERT_EQ(d.changes.size(), 1u);
  EXPECT_EQ(d.changes[0].event, Event::kObstacleWithinKeepDistance);
  EXPECT_FALSE(d.changes[0].set);
  d = dm.step(B().at(2).olv(45, 5));
  EXPECT_TRUE(d.changes.empty());
}

TEST(DmmEvents, NamesAreUniqueUpperSnakeAndGrouped) {
  const std::regex upper_snake("[A-Z][A-Z0-9]*(_[A-Z0-9]+)*");
  std::set<std::string> names;
  for (std::size_t i = 0; i < kEventCount; ++i) {
    const std::string n = toString(static_cast<Event>(i));
    EXPECT_TRUE(std::regex_match(n, upper_snake)) << n;
    EXPECT_NE(n, "UNKNOWN_EVENT");
    names.insert(n);
  }
  EXPECT_EQ(names.size(), kEventCount);
  EXPECT_EQ(groupOf(Event::kLeftBoundaryCrossable), EventGroup::kLane);
  EXPECT_EQ(groupOf(Event::kSlowerObstacle), EventGroup::kObstacle);
  EXPECT_EQ(groupOf(Event::kDestinationBeyondStaticObstacle), EventGroup::kRoute);
  EXPECT_EQ(groupOf(Event::kSignalRed), EventGroup::kV2x);
  EXPECT_EQ(groupOf(Event::kLaneChangeRequest), EventGroup::kV2x);
  EXPECT_EQ(groupOf(Event::kRightGapSafe), EventGroup::kGap);
  EXPECT_EQ(groupOf(Event::kLaneChangeAbortCondition), EventGroup::kLaneChange);
}

TEST(DmmEvents, DefinitionsAtTheirEdges) {
  const DmmParams p = tableParams();
  EXPECT_DOUBLE_EQ(keepDistance(0.0, p), 10.0);
  EXPECT_DOUBLE_EQ(keepDistance(20.0, p), 70.0);
  EXPECT_DOUBLE_EQ(destinationThreshold(0.0, p), 25.0);
  EXPECT_NEAR(destinationThreshold(20.0, p), 400.0 / 3.0 + 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(setSpeed(B().limit(13.9), p), 13.9);
  EXPECT_DOUBLE_EQ(setSpeed(B().limit(50.0), p), 36.1);
  EXPECT_DOUBLE_EQ(setSpeed(B().limit(0.0), p), 36.1);
  // Slower / faster use the set speed, not the ego speed: in DK the ego drives at
  // the leader's speed and the leader stays SLOWER.
  const EventSet e = generateEvents(B().speed(5).olv(20, 5), p, S::kDistanceKeep);
  EXPECT_TRUE(e.has(Event::kSlowerObstacle));
  EXPECT_FALSE(e.has(Event::kFasterObstacle));
  // Static counts as slower even under a very low limit.
  const EventSet low = generateEvents(B().limit(1.0).olv(20, 0.2), p, S::kLaneKeep);
  EXPECT_TRUE(low.has(Event::kStaticObstacle));
  EXPECT_TRUE(low.has(Event::kSlowerObstacle));
  // Gap check: absent neighbours satisfy their parts; a missing lane does not.
  SideLane lane;
  EXPECT_FALSE(gapSafe(lane, Neighbour{}, 10.0, p));
  lane.exists = true;
  EXPECT_FALSE(gapSafe(lane, Neighbour{}, 10.0, p));
  lane.crossable = true;
  EXPECT_TRUE(gapSafe(lane, Neighbour{}, 10.0, p));
  // Abort only before the boundary.
  lane.lv = B::neighbour("lv", 5.0, 10.0, 0.0);
  EXPECT_TRUE(abortCondition(lane, false, 10.0, p));
  EXPECT_FALSE(abortCondition(lane, true, 10.0, p));
  // Lane-change progress events only in a change state.
  EXPECT_FALSE(generateEvents(B().offset(0.0), p, S::kLaneKeep).has(Event::kLaneChangeCompleted));
  EXPECT_TRUE(generateEvents(B().offset(0.0), p, S::kRightLaneChange).has(Event::kLaneChangeCompleted));
  // A LAM is an event only while its key is open and above its threshold.
  EventContext closed;
  closed.lam_open = false;
  EXPECT_FALSE(generateEvents(B().lam(1), p, S::kLaneKeep, closed).has(Event::kLaneChangeRequest));
  EXPECT_DOUBLE_EQ(generateEvents(B().lam(-1), p, S::kLaneKeep).value(Event::kLaneChangeRequest), -1.0);
  // A static OLV beyond the line (its front over it) is not "stopped before" it.
  EXPECT_FALSE(generateEvents(B().olv(20, 0).stop(15, Signal::kRed, true), p, S::kDistanceKeep)
                   .has(Event::kObstacleStoppedBeforeStopLine));
}

TEST(DmmOutput, StopDistanceObstacleAndKeepDistance) {
  const DmmParams p = tableParams();
  {
    DecisionMaker dm(p, kEgoLane);
    const Decision d = dm.step(B().speed(8).olv(50, 0, "wreck"));  // T5(1)
    ASSERT_EQ(d.state, S::kStopAndGo);
    EXPECT_DOUBLE_EQ(d.stop_distance, 50.0 - p.stop_standoff);
    EXPECT_GE(50.0 - d.stop_distance, 5.0);  // stops >= 5 m behind it
    EXPECT_EQ(d.obstacle_id, "wreck");
    EXPECT_DOUBLE_EQ(d.obstacle_gap, 50.0);
    EXPECT_DOUBLE_EQ(d.keep_distance, 10.0 + 3.0 * 8.0);
  }
  {
    DecisionMaker dm(p, kEgoLane);
    const Decision d = dm.step(B().stop(40, Signal::kRed));  // T5(2): the tactical handles the light
    ASSERT_EQ(d.state, S::kStopAndGo);
    EXPECT_DOUBLE_EQ(d.stop_distance, -1.0);
    EXPECT_TRUE(d.obstacle_id.empty());
  }
  {
    DecisionMaker dm(p, kEgoLane);
    const Decision d = dm.step(B().dest(30));
    ASSERT_EQ(d.state, S::kDestination);
    EXPECT_DOUBLE_EQ(d.stop_distance, 30.0);
  }
  {
    // Following a slower car that is before the destination (T8 waits): the
    // destination binds as soon as it is near, not when the car ahead leaves.
    DecisionMaker dm(p, kEgoLane);
    const Decision d = dm.step(B().olv(20, 5, "slow").dest(35));
    ASSERT_EQ(d.state, S::kDistanceKeep);
    EXPECT_DOUBLE_EQ(d.stop_distance, 35.0);
    DecisionMaker far(p, kEgoLane);
    const Decision f = far.step(B().olv(20, 5, "slow").dest(400));  // not near yet
    ASSERT_EQ(f.state, S::kDistanceKeep);
    EXPECT_DOUBLE_EQ(f.stop_distance, -1.0);
  }
  {
    DecisionMaker dm(p, kEgoLane);
    const Decision d = dm.step(B().olv(30, 5, "slow"));
    ASSERT_EQ(d.state, S::kDistanceKeep);
    EXPECT_DOUBLE_EQ(d.stop_distance, -1.0);
    EXPECT_EQ(d.obstacle_id, "slow");
    EXPECT_DOUBLE_EQ(d.obstacle_speed, 5.0);
  }
  {
    DecisionMaker dm(p, kEgoLane);  // LANE_KEEP reports no obstacle
    const Decision d = dm.step(B().olv(100, 5, "far"));
    ASSERT_EQ(d.state, S::kLaneKeep);
    EXPECT_TRUE(d.obstacle_id.empty());
    EXPECT_DOUBLE_EQ(d.obstacle_gap, -1.0);
  }
}

TEST(DmmOutput, RouteLaneFromTheFirstSnapshotAndStateNames) {
  DecisionMaker dm(tableParams());
  const Decision d = dm.step(B().lane("A_0"));
  EXPECT_EQ(d.route_lane, "A_0");
  EXPECT_EQ(int(S::kLaneKeep), 0);
  EXPECT_EQ(int(S::kDistanceKeep), 1);
  EXPECT_EQ(int(S::kStopAndGo), 2);
  EXPECT_EQ(int(S::kLeftLaneChange), 3);
  EXPECT_EQ(int(S::kRightLaneChange), 4);
  EXPECT_EQ(int(S::kDestination), 5);
  EXPECT_EQ(int(LamStatus::kNone), 0);
  EXPECT_EQ(int(LamStatus::kPending), 1);
  EXPECT_EQ(int(LamStatus::kAccepted), 2);
  EXPECT_EQ(int(LamStatus::kRefused), 3);
  EXPECT_EQ(int(LamStatus::kDone), 4);
  EXPECT_EQ(int(LamStatus::kAborted), 5);
  EXPECT_STREQ(toString(S::kStopAndGo), "STOP_AND_GO");
  EXPECT_STREQ(toString(S::kRightLaneChange), "RIGHT_LANE_CHANGE");
  EXPECT_STREQ(toString(LamStatus::kRefused), "REFUSED");
}

// ------------------------------------------------------------ threat list

TEST(DmmThreats, ReasonsTtcNotClosingAndOrder) {
  const DmmParams p = tableParams();  // v = 10: distance threshold 5 + 0.5 * 10 = 10 m, TTC 4 s
  const Snapshot s = B()
                         .object("far", 50, 5)          // ttc 10: no threat
                         .object("receding", 8, -1)     // not closing, near: DISTANCE, ttc -1
                         .object("fast", 20, 10)        // ttc 2: TTC
                         .object("joiner", 30, 10, true)// ttc 3: TTC
                         .object("slowclose", 9, 1)     // ttc 9: DISTANCE
                         .object("both", 3, 10)         // ttc 0.3, near: both
                         .object("edge", 40, 10);       // ttc 4.0: not < 4, not near
  const std::vector<Threat> t = threatList(s, p, S::kLaneKeep);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0].id, "both");
  EXPECT_EQ(t[0].reasons, kReasonTtc | kReasonDistance);
  EXPECT_NEAR(t[0].ttc, 0.3, 1e-12);
  EXPECT_EQ(t[1].id, "fast");
  EXPECT_EQ(t[1].reasons, kReasonTtc);
  EXPECT_EQ(t[2].id, "joiner");
  EXPECT_TRUE(t[2].joining);
  EXPECT_EQ(t[3].id, "slowclose");
  EXPECT_EQ(t[3].reasons, kReasonDistance);
  EXPECT_NEAR(t[3].ttc, 9.0, 1e-12);
  EXPECT_EQ(t[4].id, "receding");
  EXPECT_DOUBLE_EQ(t[4].ttc, -1.0);
  EXPECT_EQ(t[4].reasons, kReasonDistance);
  EXPECT_DOUBLE_EQ(t[4].distance, 8.0);
}

TEST(DmmThreats, NotClosingSortedByDistanceAndFasterEgoWidensTheDistance) {
  const DmmParams p = tableParams();
  const std::vector<Threat> t = threatList(B().object("b", 9, 0).object("a", 4, -2), p, S::kLaneKeep);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].id, "a");
  EXPECT_EQ(t[1].id, "b");
  // 12 m is no threat at 10 m/s (10 m) but one at 20 m/s (15 m).
  EXPECT_TRUE(threatList(B().object("x", 12, 0), p, S::kLaneKeep).empty());
  EXPECT_EQ(threatList(B().speed(20).object("x", 12, 0), p, S::kLaneKeep).size(), 1u);
}

TEST(DmmThreats, TargetLaneNeighboursDuringAChangeOnly) {
  const DmmParams p = tableParams();
  // FV 9.5 m behind at 12 m/s: no abort (>= 2 + 0.6 * 12 = 9.2 m), but a threat by distance (< 10 m).
  const Snapshot s = B().left().leftLv(12, 5, 0, "lv").leftFv(9.5, 12, "fv").olv(30, 10, "olv").object("lv", 12, 5);
  EXPECT_EQ(threatList(s, p, S::kLaneKeep).size(), 1u);  // only the path object
  const std::vector<Threat> t = threatList(s, p, S::kLeftLaneChange);
  ASSERT_EQ(t.size(), 2u);  // lv once (closing 5: ttc 2.4), fv (closing 2: ttc 4.75, 9.5 m); the OLV is no threat
  EXPECT_EQ(t[0].id, "lv");
  EXPECT_EQ(t[0].reasons, kReasonTtc);
  EXPECT_NEAR(t[0].ttc, 2.4, 1e-12);
  EXPECT_EQ(t[1].id, "fv");
  EXPECT_EQ(t[1].reasons, kReasonDistance);
  EXPECT_NEAR(t[1].ttc, 4.75, 1e-12);
  Snapshot crossed = s;
  crossed.crossed_boundary = true;
  EXPECT_EQ(threatList(crossed, p, S::kLeftLaneChange).size(), 1u);
  // The decision carries the list of its (new) state.
  DecisionMaker dm = machineIn(S::kLeftLaneChange);
  EXPECT_EQ(dm.step(s).threats.size(), 2u);
}

// ------------------------------------------------------------ parameters

std::string shippedYamlWithout(const std::string& key) {
  std::ifstream in(configPath());
  std::stringstream out;
  std::string line;
  while (std::getline(in, line))
    if (line.find("  " + key + ":") != 0) out << line << "\n";
  return out.str();
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(DmmParamsTest, TheShippedConfigLoadsAndDrivesTheThresholds) {
  const DmmParams p = loadDmmParams(configPath());
  EXPECT_GE(p.stop_standoff, 5.0);
  EXPECT_LT(p.faster_margin, p.slower_margin);
  // T1 at the edges of the loaded keep distance, whatever the file says.
  const double v = 10.0, keep = keepDistance(v, p);
  const double slow = setSpeed(B().speed(v), p) - p.slower_margin - 1.0;
  ASSERT_GT(slow, p.static_speed);
  ASSERT_LT(keep, p.obstacle_range);
  DecisionMaker in(p, kEgoLane), out(p, kEgoLane);
  EXPECT_EQ(in.step(B().speed(v).olv(keep - 0.5, slow)).transition, 1);
  EXPECT_EQ(out.step(B().speed(v).olv(keep + 0.5, slow)).transition, 0);
  // And T5(2) at the edge of the loaded stop-line range.
  DecisionMaker red_in(p, kEgoLane), red_out(p, kEgoLane);
  EXPECT_EQ(red_in.step(B().stop(p.stop_line_range - 0.5, Signal::kRed)).transition, 5);
  EXPECT_EQ(red_out.step(B().stop(p.stop_line_range + 0.5, Signal::kRed)).transition, 0);
}

TEST(DmmParamsTest, ParamsBuiltInCodeMoveTheEdges) {
  DmmParams p = tableParams();
  p.keep_time_gap = 1.0;  // keep distance at 10 m/s: 20 m
  DecisionMaker dm(p, kEgoLane);
  EXPECT_EQ(dm.step(B().olv(25, 5)).transition, 0);
  EXPECT_EQ(dm.step(B().olv(19, 5)).transition, 1);
  p = tableParams();
  p.static_speed = 1.0;
  DecisionMaker st(p, kEgoLane);
  EXPECT_EQ(st.step(B().olv(30, 0.8)).transition, 5);
}

TEST(DmmParamsTest, AMissingKeyFailsNamingIt) {
  for (const std::string key : {"threat_ttc", "keep_time_gap", "stop_standoff", "retry_after_abort"}) {
    const std::string path = writeTemp("dmm_missing_" + key + ".yaml", shippedYamlWithout(key));
    try {
      loadDmmParams(path);
      ADD_FAILURE() << "no error for a missing " << key;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("dmm." + key), std::string::npos) << e.what();
    }
  }
  const std::string path = writeTemp("dmm_no_section.yaml", "other:\n  a: 1\n");
  try {
    loadDmmParams(path);
    ADD_FAILURE() << "no error for a missing section";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dmm"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadDmmParams("/nonexistent/dmm.yaml"), std::runtime_error);
}

TEST(DmmParamsTest, ValidateRejectsBadValuesNamingTheField) {
  const std::vector<std::pair<std::string, void (*)(DmmParams&)>> bad = {
      {"slower_margin", [](DmmParams& p) { p.faster_margin = p.slower_margin; }},
      {"stop_standoff", [](DmmParams& p) { p.stop_standoff = 4.9; }},
      {"olv_gap_min", [](DmmParams& p) { p.olv_gap_min = p.stop_standoff + 0.1; }},
      {"abort_gap_min", [](DmmParams& p) { p.abort_gap_min = p.gap_min + 0.1; }},
      {"abort_gap_time", [](DmmParams& p) { p.abort_gap_time = p.gap_time_rear + 0.1; }},
      {"keep_time_gap", [](DmmParams& p) { p.keep_time_gap = -0.1; }},
      {"static_speed", [](DmmParams& p) { p.static_speed = 0.0; }},
      {"threat_ttc", [](DmmParams& p) { p.threat_ttc = std::nan(""); }},
      {"done_offset", [](DmmParams& p) { p.done_offset = 0.0; }},
  };
  for (const auto& b : bad) {
    DmmParams p = tableParams();
    b.second(p);
    try {
      p.validate();
      ADD_FAILURE() << "accepted a bad " << b.first;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(b.first), std::string::npos) << e.what();
    }
    EXPECT_THROW(DecisionMaker{p}, std::invalid_argument) << b.first;
  }
  EXPECT_NO_THROW(tableParams().validate());
}

TEST(DmmParamsTest, ABadValueInTheFileNamesTheFileAndTheField) {
  std::string text = shippedYamlWithout("stop_standoff");
  text += "  stop_standoff: 3.0\n";
  const std::string path = writeTemp("dmm_bad_standoff.yaml", text);
  try {
    loadDmmParams(path);
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("stop_standoff"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

}  // namespace

TEST(DmmSequence, AChangeLongerThanTheTimeoutEndsCompletedIfAcrossElseAborted) {
  const DmmParams p = tableParams();
  for (bool crossed : {false, true}) {
    DecisionMaker dm(p, kEgoLane);
    // An overtake of a slower car with a free left lane: T12(2) at t = 0.
    Decision d = dm.step(B().at(0.0).olv(30, 5).left());
    ASSERT_EQ(d.transition, 12);
    // Still in it (no completion, no abort condition) just before the timeout ...
    d = dm.step(B().at(p.change_timeout - 0.1).olv(30, 5).left().offset(1.0, crossed));
    EXPECT_EQ(d.state, S::kLeftLaneChange);
    EXPECT_EQ(d.transition, 0);
    // ... and after it: completed if across the boundary, else aborted.
    d = dm.step(B().at(p.change_timeout + 0.1).olv(30, 5).left().offset(1.0, crossed));
    EXPECT_EQ(d.state, S::kLaneKeep);
    EXPECT_EQ(d.transition, 15);
    EXPECT_EQ(d.condition, crossed ? 1 : 2);
    EXPECT_EQ(d.abort, !crossed);
    EXPECT_EQ(d.route_lane, crossed ? std::string(kLeftLane) : std::string(kEgoLane));
  }
}

// Following in a platoon (msg/PlatoonStatus: forming or in a platoon behind a
// predecessor) the platoon sets the pace: the OLV is not a slower obstacle, so
// the follower does not overtake its own platoon or a car in its gap; a
// standing OLV is still a static obstacle (stop and go behind it).
TEST(DmmPlatoon, ThePredecessorIsNotASlowerObstacle) {
  const DmmParams p = tableParams();
  Snapshot s = B().at(0).olv(30, 5, "av1").left();
  EXPECT_TRUE(generateEvents(s, p, S::kLaneKeep).has(Event::kSlowerObstacle));
  s.platoon_predecessor = "av1";
  const EventSet e = generateEvents(s, p, S::kLaneKeep);
  EXPECT_FALSE(e.has(Event::kSlowerObstacle));
  EXPECT_TRUE(e.has(Event::kObstacleAhead));
  DecisionMaker dm(p, kEgoLane);
  EXPECT_EQ(dm.step(s).state, S::kLaneKeep);  // without it: T12 to the left (DmmSequence above)
  // A car that changed into the platoon's gap is not overtaken either (it turns off, or the platoon closes
  // behind it); without a platoon it is.
  Snapshot other = B().at(0).olv(30, 5, "merger").left();
  EXPECT_TRUE(generateEvents(other, p, S::kLaneKeep).has(Event::kSlowerObstacle));
  other.platoon_predecessor = "av1";
  EXPECT_FALSE(generateEvents(other, p, S::kLaneKeep).has(Event::kSlowerObstacle));
  Snapshot standing = B().at(0).olv(20, 0.0, "av1");
  standing.platoon_predecessor = "av1";
  EXPECT_TRUE(generateEvents(standing, p, S::kDistanceKeep).has(Event::kStaticObstacle));
  EXPECT_TRUE(generateEvents(standing, p, S::kDistanceKeep).has(Event::kSlowerObstacle));
}
