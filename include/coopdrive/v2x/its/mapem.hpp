#pragma once
// MAPEM (ETSI TS 103 301, MAPEM PDU Descriptions) with the MapData of ISO TS 19091 (DSRC
// module), described once for every codec of uper.hpp: intersections as lanes (GenericLane:
// laneID, ingress / egress approach, attributes, node lists of offsets from the
// intersection's reference point in cm, connections with their signal group and maneuver).

#include "coopdrive/v2x/its/spatem.hpp"

namespace coopdrive {
namespace v2x {
namespace its {

using Elevation = Int<-4096, 61439>;  ///< 10 cm, -4096 = unknown

struct Position3D {
  static constexpr bool kExtensible = true;
  Latitude lat{900000001};
  Longitude long_{1800000001};  ///< "long"
  std::optional<Elevation> elevation;
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("lat", lat);
    v("long", long_);
    v("elevation", elevation);
    v("regional", regional);
  }
};

COOPDRIVE_ITS_NAMES(SpeedLimitTypeNames, true, "unknown", "maxSpeedInSchoolZone",
                    "maxSpeedInSchoolZoneWhenChildrenArePresent", "maxSpeedInConstructionZone", "vehicleMinSpeed",
                    "vehicleMaxSpeed", "vehicleNightMaxSpeed", "truckMinSpeed", "truckMaxSpeed",
                    "truckNightMaxSpeed", "vehiclesWithTrailersMinSpeed", "vehiclesWithTrailersMaxSpeed",
                    "vehiclesWithTrailersNightMaxSpeed");
struct RegulatorySpeedLimit {
  static constexpr bool kExtensible = false;
  Enum<SpeedLimitTypeNames> type;
  Int<0, 8191> speed;  ///< Velocity, 0.02 m/s (8191 = unavailable)
  template <class V> void fields(V& v) {
    v("type", type);
    v("speed", speed);
  }
};
using SpeedLimitList = SeqOf<RegulatorySpeedLimit, 1, 9>;

/// LaneTypeAttributes: the bits of the lane's kind.
COOPDRIVE_ITS_NAMES(LaneTypeAttributesNames, true, "vehicle", "crosswalk", "bikeLane", "sidewalk", "median",
                    "striping", "trackedVehicle", "parking");
using LaneTypeAttributes = Choice<LaneTypeAttributesNames, Bits<8, 8, true>, Bits<16, 16>, Bits<16, 16>, Bits<16, 16>,
                                  Bits<16, 16>, Bits<16, 16>, Bits<16, 16>, Bits<16, 16>>;

struct LaneAttributes {
  static constexpr bool kExtensible = false;
  Bits<2, 2> directionalUse;  ///< LaneDirection: bit 0 ingressPath, bit 1 egressPath
  Bits<10, 10> sharedWith;    ///< LaneSharing
  LaneTypeAttributes laneType;
  std::optional<RegionalExtension> regional;
  template <class V> void fields(V& v) {
    v("directionalUse", directionalUse);
    v("sharedWith", sharedWith);
    v("laneType", laneType);
    v("regional", regional);
  }
};

/// Node-XY-20b ... Node-XY-32b: an offset from the previous node (the first: from the
/// reference point), x east and y north, in cm.
template <std::int64_t Lo, std::int64_t Hi>
struct NodeXYOffset {
  static constexpr bool kExtensible = false;
  Int<Lo, Hi> x, y;
  template <class V> void fields(V& v) {
    v("x", x);
    v("y", y);
  }
};
struct NodeLLmD64b {
  static constexpr bool kExtensible = false;
  Longitude lon;
  Latitude lat;
  template <class V> void fields(V& v) {
    v("lon", lon);
    v("lat", lat);
  }
};
COOPDRIVE_ITS_NAMES(NodeOffsetPointXYNames, false, "node-XY1", "node-XY2", "node-XY3", "node-XY4", "node-XY5",
                    "node-XY6", "node-LatLon", "regional");
using NodeOffsetPointXY =
    Choice<NodeOffsetPointXYNames, NodeXYOffset<-512, 511>, NodeXYOffset<-1024, 1023>, NodeXYOffset<-2048, 2047>,
           NodeXYOffset<-4096, 4095>, NodeXYOffset<-8192, 8191>, NodeXYOffset<-32768, 32767>, NodeLLmD64b,
           RegionalExtension>;

COOPDRIVE_ITS_NAMES(NodeAttributeXYNames, true, "reserved", "stopLine", "roundedCapStyleA", "roundedCapStyleB",
                    "mergePoint", "divergePoint", "downstreamStopLine", "downstreamStartNode", "closedToTraffic",
                    "safeIsland", "curbPresentAtStepOff", "hydrantPresent");
COOPDRIVE_ITS_NAMES(SegmentAttributeXYNames, true, "reserved", "doNotBlock", "whiteLine", "mergingLaneLeft",
                    "mergingLaneRight", "curbOnLeft", "curbOnRight", "loadingzoneOnLeft", "loadingzoneOnRight",
                    "turnOutPointOnLeft", "turnOutPointOnRight", "adjacentParkingOnLeft", "adjacentParkingOnRight",
                    "adjacentBikeLaneOnLeft", "adjacentBikeLaneOnRight", "sharedBikeLane", "bikeBoxInFront",
                    "transitStopOnLeft", "transitStopOnRight", "transitStopInLane", "sharedWithTrackedVehicle",
                    "safeIsland", "lowCurbsPresent", "rumbleStripPresent", "audibleSignalingPresent",
                    "adaptiveTimingPresent", "rfSignalRequestPresent", "partialCurbIntrusion", "taperToLeft",
                    "taperToRight", "taperToCenterLine", "parallelParking", "headInParking", "freeParking",
                    "timeRestrictionsOnParking", "costToPark", "midBlockCurbPresent", "unEvenPavementPresent");
using SegmentAttributeXYList = SeqOf<Enum<SegmentAttributeXYNames>, 1, 8>;

COOPDRIVE_ITS_NAMES(LaneDataAttributeNames, true, "pathEndPointAngle", "laneCrownPointCenter", "laneCrownPointLeft",
                    "laneCrownPointRight", "laneAngle", "speedLimits", "regional");
using LaneDataAttribute = Choice<LaneDataAttributeNames, Int<-150, 150>, Int<-128, 127>, Int<-128, 127>,
                                 Int<-128, 127>, Int<-180, 180>, SpeedLimitList, Regional>;

struct NodeAttributeSetXY {
  static constexpr bool kExtensible = true;
  std::optional<SeqOf<Enum<NodeAttributeXYNames>, 1, 8>> localNode;
  std::optional<SegmentAttributeXYList> disabled;
  std::optional<SegmentAttributeXYList> enabled;
  std::optional<SeqOf<LaneDataAttribute, 1, 8>> data;
  std::optional<Int<-512, 511>> dWidth;      ///< cm
  std::optional<Int<-512, 511>> dElevation;  ///< cm
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("localNode", localNode);
    v("disabled", disabled);
    v("enabled", enabled);
    v("data", data);
    v("dWidth", dWidth);
    v("dElevation", dElevation);
    v("regional", regional);
  }
};

struct NodeXY {
  static constexpr bool kExtensible = true;
  NodeOffsetPointXY delta;
  std::optional<NodeAttributeSetXY> attributes;
  template <class V> void fields(V& v) {
    v("delta", delta);
    v("attributes", attributes);
  }
};
using NodeSetXY = SeqOf<NodeXY, 2, 63>;

COOPDRIVE_ITS_NAMES(DrivenLineOffsetNames, false, "small", "large");
using DrivenLineOffset = Choice<DrivenLineOffsetNames, Int<-2047, 2047>, Int<-32767, 32767>>;
struct ComputedLane {
  static constexpr bool kExtensible = true;
  LaneID referenceLaneId;
  DrivenLineOffset offsetXaxis;
  DrivenLineOffset offsetYaxis;
  std::optional<Int<0, 28800>> rotateXY;  ///< Angle, 0.0125 degree
  std::optional<Int<-2048, 2047>> scaleXaxis;
  std::optional<Int<-2048, 2047>> scaleYaxis;
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("referenceLaneId", referenceLaneId);
    v("offsetXaxis", offsetXaxis);
    v("offsetYaxis", offsetYaxis);
    v("rotateXY", rotateXY);
    v("scaleXaxis", scaleXaxis);
    v("scaleYaxis", scaleYaxis);
    v("regional", regional);
  }
};
COOPDRIVE_ITS_NAMES(NodeListXYNames, true, "nodes", "computed");
using NodeListXY = Choice<NodeListXYNames, NodeSetXY, ComputedLane>;

using AllowedManeuvers = Bits<12, 12>;  ///< bit 0 straight, 1 left, 2 right, 3 U-turn, ...

struct ConnectingLane {
  static constexpr bool kExtensible = false;
  LaneID lane;
  std::optional<AllowedManeuvers> maneuver;
  template <class V> void fields(V& v) {
    v("lane", lane);
    v("maneuver", maneuver);
  }
};
struct Connection {
  static constexpr bool kExtensible = false;
  ConnectingLane connectingLane;
  std::optional<IntersectionReferenceID> remoteIntersection;
  std::optional<SignalGroupID> signalGroup;
  std::optional<Int<0, 255>> userClass;
  std::optional<Int<0, 255>> connectionID;
  template <class V> void fields(V& v) {
    v("connectingLane", connectingLane);
    v("remoteIntersection", remoteIntersection);
    v("signalGroup", signalGroup);
    v("userClass", userClass);
    v("connectionID", connectionID);
  }
};

struct GenericLane {
  static constexpr bool kExtensible = true;
  LaneID laneID;
  std::optional<DescriptiveName> name;
  std::optional<Int<0, 15>> ingressApproach;  ///< ApproachID
  std::optional<Int<0, 15>> egressApproach;
  LaneAttributes laneAttributes;
  std::optional<AllowedManeuvers> maneuvers;
  NodeListXY nodeList;
  std::optional<SeqOf<Connection, 1, 16>> connectsTo;
  std::optional<SeqOf<LaneID, 1, 5>> overlays;
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("laneID", laneID);
    v("name", name);
    v("ingressApproach", ingressApproach);
    v("egressApproach", egressApproach);
    v("laneAttributes", laneAttributes);
    v("maneuvers", maneuvers);
    v("nodeList", nodeList);
    v("connectsTo", connectsTo);
    v("overlays", overlays);
    v("regional", regional);
  }
};

struct SignalControlZone {
  static constexpr bool kExtensible = true;
  RegionalExtension zone;
  template <class V> void fields(V& v) { v("zone", zone); }
};
using PreemptPriorityList = SeqOf<SignalControlZone, 1, 32>;

struct IntersectionGeometry {
  static constexpr bool kExtensible = true;
  std::optional<DescriptiveName> name;
  IntersectionReferenceID id;
  Int<0, 127> revision;
  Position3D refPoint;
  std::optional<Int<0, 32767>> laneWidth;  ///< cm
  std::optional<SpeedLimitList> speedLimits;
  SeqOf<GenericLane, 1, 255> laneSet;
  std::optional<PreemptPriorityList> preemptPriorityData;
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("name", name);
    v("id", id);
    v("revision", revision);
    v("refPoint", refPoint);
    v("laneWidth", laneWidth);
    v("speedLimits", speedLimits);
    v("laneSet", laneSet);
    v("preemptPriorityData", preemptPriorityData);
    v("regional", regional);
  }
};

struct RoadSegmentReferenceID {
  static constexpr bool kExtensible = false;
  std::optional<Int<0, 65535>> region;
  Int<0, 65535> id;
  template <class V> void fields(V& v) {
    v("region", region);
    v("id", id);
  }
};
struct RoadSegment {
  static constexpr bool kExtensible = true;
  std::optional<DescriptiveName> name;
  RoadSegmentReferenceID id;
  Int<0, 127> revision;
  Position3D refPoint;
  std::optional<Int<0, 32767>> laneWidth;
  std::optional<SpeedLimitList> speedLimits;
  SeqOf<GenericLane, 1, 255> roadLaneSet;
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("name", name);
    v("id", id);
    v("revision", revision);
    v("refPoint", refPoint);
    v("laneWidth", laneWidth);
    v("speedLimits", speedLimits);
    v("roadLaneSet", roadLaneSet);
    v("regional", regional);
  }
};

struct DataParameters {
  static constexpr bool kExtensible = true;
  std::optional<IA5<1, 255>> processMethod;
  std::optional<IA5<1, 255>> processAgency;
  std::optional<IA5<1, 255>> lastCheckedDate;
  std::optional<IA5<1, 255>> geoidUsed;
  template <class V> void fields(V& v) {
    v("processMethod", processMethod);
    v("processAgency", processAgency);
    v("lastCheckedDate", lastCheckedDate);
    v("geoidUsed", geoidUsed);
  }
};

COOPDRIVE_ITS_NAMES(RestrictionAppliesToNames, true, "none", "equippedTransit", "equippedTaxis", "equippedOther",
                    "emissionCompliant", "equippedBicycle", "weightCompliant", "heightCompliant", "pedestrians",
                    "slowMovingPersons", "wheelchairUsers", "visualDisabilities", "audioDisabilities",
                    "otherUnknownDisabilities");
COOPDRIVE_ITS_NAMES(RestrictionUserTypeNames, true, "basicType", "regional");
using RestrictionUserType = Choice<RestrictionUserTypeNames, Enum<RestrictionAppliesToNames>, Regional>;
struct RestrictionClassAssignment {
  static constexpr bool kExtensible = false;
  Int<0, 255> id;
  SeqOf<RestrictionUserType, 1, 16> users;
  template <class V> void fields(V& v) {
    v("id", id);
    v("users", users);
  }
};

COOPDRIVE_ITS_NAMES(LayerTypeNames, true, "none", "mixedContent", "generalMapData", "intersectionData", "curveData",
                    "roadwaySectionData", "parkingAreaData", "sharedLaneData");
struct MapData {
  static constexpr bool kExtensible = true;
  std::optional<MinuteOfTheYear> timeStamp;
  Int<0, 127> msgIssueRevision;
  std::optional<Enum<LayerTypeNames>> layerType;
  std::optional<Int<0, 100>> layerID;
  std::optional<SeqOf<IntersectionGeometry, 1, 32>> intersections;
  std::optional<SeqOf<RoadSegment, 1, 32>> roadSegments;
  std::optional<DataParameters> dataParameters;
  std::optional<SeqOf<RestrictionClassAssignment, 1, 254>> restrictionList;
  std::optional<Regional> regional;
  template <class V> void fields(V& v) {
    v("timeStamp", timeStamp);
    v("msgIssueRevision", msgIssueRevision);
    v("layerType", layerType);
    v("layerID", layerID);
    v("intersections", intersections);
    v("roadSegments", roadSegments);
    v("dataParameters", dataParameters);
    v("restrictionList", restrictionList);
    v("regional", regional);
  }
};

/// MAPEM ::= SEQUENCE { header ItsPduHeader, map MapData } (BTP-B port 2003).
struct Mapem {
  static constexpr bool kExtensible = false;
  ItsPduHeader header;
  MapData map;
  template <class V> void fields(V& v) {
    v("header", header);
    v("map", map);
  }
};

}  // namespace its

namespace uper {
/// Random tests leave out what carries a regional extension that is not OPTIONAL.
template <> struct NotRandom<its::PreemptPriorityList> : std::true_type {};
}  // namespace uper

}  // namespace v2x
}  // namespace coopdrive
