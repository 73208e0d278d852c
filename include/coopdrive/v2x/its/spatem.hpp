#pragma once
// SPATEM (ETSI TS 103 301, SPATEM PDU Descriptions) with the SPAT of ISO TS 19091 (DSRC
// module), described once for every codec of uper.hpp. A TimeMark is tenths of a second in
// the current hour (0..35999; 36000 a leap second; 36001 unknown), so it wraps at the hour.
// AGLOSA zone speeds (MAVEN) are AdvisorySpeed entries of a MovementEvent: one per zone, its
// `distance` the zone's length (docs/v2x_wire_format.md).

#include <utility>

#include "coopdrive/v2x/its/common.hpp"

namespace coopdrive {
namespace v2x {
namespace its {

using MinuteOfTheYear = Int<0, 527040>;
using DescriptiveName = IA5<1, 63>;
using TimeMark = Int<0, 36001>;       ///< 0.1 s in the hour, 36001 = unknown
using LaneID = Int<0, 255>;
using SignalGroupID = Int<0, 255>;
using ZoneLength = Int<0, 10000>;     ///< m

struct IntersectionReferenceID {
  static constexpr bool kExtensible = false;
  std::optional<Int<0, 65535>> region;
  Int<0, 65535> id;
  template <class V> void fields(V& v) {
    v("region", region);
    v("id", id);
  }
};

/// An intersection's (region, id) as a key: region 0 when absent.
inline std::pair<int, int> intersectionKey(const IntersectionReferenceID& r) {
  return {r.region ? static_cast<int>(r.region->value) : 0, static_cast<int>(r.id)};
}

COOPDRIVE_ITS_NAMES(MovementPhaseStateNames, false, "unavailable", "dark", "stop-Then-Proceed", "stop-And-Remain",
                    "pre-Movement", "permissive-Movement-Allowed", "protected-Movement-Allowed",
                    "permissive-clearance", "protected-clearance", "caution-Conflicting-Traffic");
/// MovementPhaseState values.
struct PhaseState {
  static constexpr int kUnavailable = 0, kDark = 1, kStopThenProceed = 2, kStopAndRemain = 3, kPreMovement = 4,
                       kPermissiveAllowed = 5, kProtectedAllowed = 6, kPermissiveClearance = 7,
                       kProtectedClearance = 8, kCautionConflicting = 9;
};

struct TimeChangeDetails {
  static constexpr bool kExtensible = false;
  std::optional<TimeMark> startTime;
  TimeMark minEndTime{36001};
  std::optional<TimeMark> maxEndTime;
  std::optional<TimeMark> likelyTime;
  std::optional<Int<0, 15>> confidence;  ///< TimeIntervalConfidence (a table index)
  std::optional<TimeMark> nextTime;
  template <class V> void fields(V& v) {
    v("startTime", startTime);
    v("minEndTime", minEndTime);
    v("maxEndTime", maxEndTime);
    v("likelyTime", likelyTime);
    v("confidence", confidence);
    v("nextTime", nextTime);
  }
};

COOPDRIVE_ITS_NAMES(AdvisorySpeedTypeNames, true, "none", "greenwave", "ecoDrive", "transit");
struct AdvisorySpeed {
  static constexpr bool kExtensible = true;
  Enum<AdvisorySpeedTypeNames> type;
  std::optional<Int<0, 500>> speed;       ///< SpeedAdvice, 0.1 m/s (500 = unavailable)
  std::optional<Int<1, 127>> confidence;  ///< SpeedConfidence, 0.01 m/s
  std::optional<ZoneLength> distance;     ///< m, the zone it applies to
  std::optional<Int<0, 255>> class_;      ///< RestrictionClassID ("class")
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("type", type);
    v("speed", speed);
    v("confidence", confidence);
    v("distance", distance);
    v("class", class_);
    v("regional", regional);
  }
};

struct MovementEvent {
  static constexpr bool kExtensible = true;
  Enum<MovementPhaseStateNames> eventState;
  std::optional<TimeChangeDetails> timing;
  std::optional<SeqOf<AdvisorySpeed, 1, 16>> speeds;
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("eventState", eventState);
    v("timing", timing);
    v("speeds", speeds);
    v("regional", regional);
  }
};

struct ConnectionManeuverAssist {
  static constexpr bool kExtensible = true;
  Int<0, 255> connectionID;
  std::optional<ZoneLength> queueLength;
  std::optional<ZoneLength> availableStorageLength;
  std::optional<bool> waitOnStop;
  std::optional<bool> pedBicycleDetect;
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("connectionID", connectionID);
    v("queueLength", queueLength);
    v("availableStorageLength", availableStorageLength);
    v("waitOnStop", waitOnStop);
    v("pedBicycleDetect", pedBicycleDetect);
    v("regional", regional);
  }
};
using ManeuverAssistList = SeqOf<ConnectionManeuverAssist, 1, 16>;

struct MovementState {
  static constexpr bool kExtensible = true;
  std::optional<DescriptiveName> movementName;
  SignalGroupID signalGroup;
  SeqOf<MovementEvent, 1, 16> stateTimeSpeed;  ///< "state-time-speed"
  std::optional<ManeuverAssistList> maneuverAssistList;
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("movementName", movementName);
    v("signalGroup", signalGroup);
    v("state-time-speed", stateTimeSpeed);
    v("maneuverAssistList", maneuverAssistList);
    v("regional", regional);
  }
};

struct IntersectionState {
  static constexpr bool kExtensible = true;
  std::optional<DescriptiveName> name;
  IntersectionReferenceID id;
  Int<0, 127> revision;  ///< MsgCount
  Bits<16, 16> status;   ///< IntersectionStatusObject
  std::optional<MinuteOfTheYear> moy;
  std::optional<Int<0, 65535>> timeStamp;  ///< DSecond: ms in the minute
  std::optional<SeqOf<LaneID, 1, 16>> enabledLanes;
  SeqOf<MovementState, 1, 255> states;
  std::optional<ManeuverAssistList> maneuverAssistList;
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("name", name);
    v("id", id);
    v("revision", revision);
    v("status", status);
    v("moy", moy);
    v("timeStamp", timeStamp);
    v("enabledLanes", enabledLanes);
    v("states", states);
    v("maneuverAssistList", maneuverAssistList);
    v("regional", regional);
  }
};

struct Spat {
  static constexpr bool kExtensible = true;
  std::optional<MinuteOfTheYear> timeStamp;
  std::optional<DescriptiveName> name;
  SeqOf<IntersectionState, 1, 32> intersections;
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("timeStamp", timeStamp);
    v("name", name);
    v("intersections", intersections);
    v("regional", regional);
  }
};

/// SPATEM ::= SEQUENCE { header ItsPduHeader, spat SPAT } (BTP-B port 2004).
struct Spatem {
  static constexpr bool kExtensible = false;
  ItsPduHeader header;
  Spat spat;
  template <class V> void fields(V& v) {
    v("header", header);
    v("spat", spat);
  }
};

}  // namespace its
}  // namespace v2x
}  // namespace coopdrive
