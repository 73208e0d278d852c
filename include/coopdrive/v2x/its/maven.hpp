#pragma once
// MAVEN's messages between cooperating automated vehicles (D3.3 3.1.3.3, issue 20,
// docs/v2x_wire_format.md "MAVEN additions"), next to the ETSI CAM that each AV sends. No ETSI
// message carries platooning, so they are messages of their own, in the style of the ETSI ones
// and described once for every codec of uper.hpp:
//
//   MavenAwareness ::= SEQUENCE {          -- BTP-B port 2191, messageID 201
//     header ItsPduHeader,
//     generationDeltaTime GenerationDeltaTime,  -- that of the CAM it goes with
//     platoonCapable BOOLEAN, platoonDesire BOOLEAN,
//     routeAhead SEQUENCE (SIZE (0..16)) OF RoadName,  -- the road segments ahead, nearest first
//     ... }
//   RoadName ::= IA5String (SIZE (1..64))  -- the segment's name in the road network of the site
//
//   MavenPlatoon ::= SEQUENCE {            -- BTP-B port 2192, messageID 202
//     header ItsPduHeader,
//     generationDeltaTime GenerationDeltaTime,
//     platoonId StationID OPTIONAL,       -- the leader's; absent: not in a platoon (yet)
//     role ENUMERATED { none, leader, follower, joiner, leaver, ... },
//     position INTEGER (0..255),          -- index in the platoon, leader 0
//     predecessor StationID OPTIONAL, follower StationID OPTIONAL,
//     distanceState ENUMERATED { normal, close, gap, ... },
//     latitude Latitude, longitude Longitude,
//     speed SpeedValue, longitudinalAcceleration LongitudinalAccelerationValue,
//     timeGap INTEGER (0..1000),          -- 0.01 s, desired to the predecessor
//     trajectory SEQUENCE (SIZE (0..50)) OF PlannedSpeed,  -- the planned speed profile
//     ... }
//   PlannedSpeed ::= SEQUENCE { deltaTime INTEGER (0..65535),  -- 10 ms after generation
//                               speed SpeedValue }
//
// Why their own messages on their own ports and not a CAM extension: the CAM of EN 302 637-2 has
// no regional extension, and a container added to one of its CHOICEs would be read by every
// other station as an unknown alternative; on its own port a station that does not know MAVEN
// drops the message by its port, as it does any unknown port, and the CAM stays a CAM every
// decoder reads. The awareness message completes a CAM (the same generationDeltaTime, sent just
// before it); the platoon message goes at the platoon rate while the AV forms, is in or leaves a
// platoon. Stations are named by their ItsPduHeader.stationID.

#include "coopdrive/v2x/its/cam.hpp"

namespace coopdrive {
namespace v2x {
namespace its {

using RoadName = IA5<1, 64>;
using StationID = Int<0, 4294967295>;
using GenerationDeltaTime = Int<0, 65535>;  ///< TimestampIts mod 65536 [ms]

struct MavenAwareness {
  static constexpr bool kExtensible = true;
  static constexpr int kMessageId = 201;  ///< ItsPduHeader.messageID: none of TS 102 894-2's
  ItsPduHeader header;
  GenerationDeltaTime generationDeltaTime;
  bool platoonCapable = false;
  bool platoonDesire = false;
  SeqOf<RoadName, 0, 16> routeAhead;
  template <class V> void fields(V& v) {
    v("header", header);
    v("generationDeltaTime", generationDeltaTime);
    v("platoonCapable", platoonCapable);
    v("platoonDesire", platoonDesire);
    v("routeAhead", routeAhead);
  }
};

COOPDRIVE_ITS_NAMES(PlatoonRoleNames, true, "none", "leader", "follower", "joiner", "leaver");
COOPDRIVE_ITS_NAMES(PlatoonDistanceNames, true, "normal", "close", "gap");

struct PlannedSpeed {
  static constexpr bool kExtensible = false;
  Int<0, 65535> deltaTime;  ///< 10 ms after the message's generation
  Int<0, 16383> speed;      ///< SpeedValue: 0.01 m/s
  template <class V> void fields(V& v) {
    v("deltaTime", deltaTime);
    v("speed", speed);
  }
};

struct MavenPlatoon {
  static constexpr bool kExtensible = true;
  static constexpr int kMessageId = 202;
  ItsPduHeader header;
  GenerationDeltaTime generationDeltaTime;
  std::optional<StationID> platoonId;
  Enum<PlatoonRoleNames> role;
  Int<0, 255> position;
  std::optional<StationID> predecessor;
  std::optional<StationID> follower;
  Enum<PlatoonDistanceNames> distanceState;
  Latitude latitude{900000001};
  Longitude longitude{1800000001};
  Int<0, 16383> speed{16383};                    ///< SpeedValue: 0.01 m/s, 16383 = unavailable
  Int<-160, 161> longitudinalAcceleration{161};  ///< 0.1 m/s^2, 161 = unavailable
  Int<0, 1000> timeGap;                          ///< 0.01 s
  SeqOf<PlannedSpeed, 0, 50> trajectory;
  template <class V> void fields(V& v) {
    v("header", header);
    v("generationDeltaTime", generationDeltaTime);
    v("platoonId", platoonId);
    v("role", role);
    v("position", position);
    v("predecessor", predecessor);
    v("follower", follower);
    v("distanceState", distanceState);
    v("latitude", latitude);
    v("longitude", longitude);
    v("speed", speed);
    v("longitudinalAcceleration", longitudinalAcceleration);
    v("timeGap", timeGap);
    v("trajectory", trajectory);
  }
};

}  // namespace its
}  // namespace v2x
}  // namespace coopdrive
