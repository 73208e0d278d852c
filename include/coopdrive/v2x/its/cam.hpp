#pragma once
// The CAM of ETSI EN 302 637-2 V1.4.1 (CAM PDU Descriptions, protocolVersion 2) with the ITS PDU
// header and the common data of the ITS-Container it imports, version 2 (ETSI TS 102 894-2
// V1.3.1: CurvatureValue -1023..1023, ClosedLanes with inner / outer hard shoulder, extensible
// CauseCode and protected zones, as Wireshark and pycrate's ITS_CAM_2 read it), described once for every codec of
// uper.hpp: each type below is its ASN.1 definition written as C++ (the component order,
// the constraints, OPTIONAL as std::optional, extension markers as kExtensible), not a copy
// of the ASN.1 text. Units are the standard's: latitude / longitude 0.1 micro-degree,
// heading 0.1 degree from north clockwise, speed 0.01 m/s, length / width 0.1 m,
// acceleration 0.1 m/s^2, curvature 1 / 10000 m, yaw rate 0.01 degree/s.

#include "coopdrive/v2x/its/common.hpp"

namespace coopdrive {
namespace v2x {
namespace its {

// ---------------------------------------------------------------- common data (DE / DF)

using HeadingValue = Int<0, 3601>;               ///< 0.1 degree, 3601 = unavailable
using StationType = Int<0, 255>;                 ///< 5 = passengerCar, 15 = roadSideUnit

struct PosConfidenceEllipse {
  static constexpr bool kExtensible = false;
  Int<0, 4095> semiMajorConfidence{4095};  ///< cm, 4095 = unavailable
  Int<0, 4095> semiMinorConfidence{4095};
  HeadingValue semiMajorOrientation{3601};
  template <class V> void fields(V& v) {
    v("semiMajorConfidence", semiMajorConfidence);
    v("semiMinorConfidence", semiMinorConfidence);
    v("semiMajorOrientation", semiMajorOrientation);
  }
};

COOPDRIVE_ITS_NAMES(AltitudeConfidenceNames, false, "alt-000-01", "alt-000-02", "alt-000-05", "alt-000-10",
                    "alt-000-20", "alt-000-50", "alt-001-00", "alt-002-00", "alt-005-00", "alt-010-00", "alt-020-00",
                    "alt-050-00", "alt-100-00", "alt-200-00", "outOfRange", "unavailable");
struct Altitude {
  static constexpr bool kExtensible = false;
  Int<-100000, 800001> altitudeValue{800001};  ///< cm, 800001 = unavailable
  Enum<AltitudeConfidenceNames> altitudeConfidence{15};
  template <class V> void fields(V& v) {
    v("altitudeValue", altitudeValue);
    v("altitudeConfidence", altitudeConfidence);
  }
};

struct ReferencePosition {
  static constexpr bool kExtensible = false;
  Latitude latitude{900000001};
  Longitude longitude{1800000001};
  PosConfidenceEllipse positionConfidenceEllipse;
  Altitude altitude;
  template <class V> void fields(V& v) {
    v("latitude", latitude);
    v("longitude", longitude);
    v("positionConfidenceEllipse", positionConfidenceEllipse);
    v("altitude", altitude);
  }
};

struct Heading {
  static constexpr bool kExtensible = false;
  HeadingValue headingValue{3601};
  Int<1, 127> headingConfidence{127};  ///< 0.1 degree, 127 = unavailable
  template <class V> void fields(V& v) {
    v("headingValue", headingValue);
    v("headingConfidence", headingConfidence);
  }
};

struct Speed {
  static constexpr bool kExtensible = false;
  Int<0, 16383> speedValue{16383};   ///< 0.01 m/s, 16383 = unavailable
  Int<1, 127> speedConfidence{127};  ///< 0.01 m/s, 127 = unavailable
  template <class V> void fields(V& v) {
    v("speedValue", speedValue);
    v("speedConfidence", speedConfidence);
  }
};

COOPDRIVE_ITS_NAMES(DriveDirectionNames, false, "forward", "backward", "unavailable");
COOPDRIVE_ITS_NAMES(VehicleLengthConfidenceNames, false, "noTrailerPresent", "trailerPresentWithKnownLength",
                    "trailerPresentWithUnknownLength", "trailerPresenceIsUnknown", "unavailable");
struct VehicleLength {
  static constexpr bool kExtensible = false;
  Int<1, 1023> vehicleLengthValue{1023};  ///< 0.1 m, 1023 = unavailable
  Enum<VehicleLengthConfidenceNames> vehicleLengthConfidenceIndication{4};
  template <class V> void fields(V& v) {
    v("vehicleLengthValue", vehicleLengthValue);
    v("vehicleLengthConfidenceIndication", vehicleLengthConfidenceIndication);
  }
};
using VehicleWidth = Int<1, 62>;  ///< 0.1 m, 62 = unavailable

/// LongitudinalAcceleration, LateralAcceleration, VerticalAcceleration: one shape, the
/// components' names of each (Names::kValue, Names::kConfidence).
template <class Names>
struct AccelerationOf {
  static constexpr bool kExtensible = false;
  Int<-160, 161> value{161};    ///< 0.1 m/s^2, 161 = unavailable
  Int<0, 102> confidence{102};  ///< 0.1 m/s^2, 102 = unavailable
  template <class V> void fields(V& v) {
    v(Names::kValue, value);
    v(Names::kConfidence, confidence);
  }
};
struct LongitudinalAccelerationNames {
  static constexpr const char* kValue = "longitudinalAccelerationValue";
  static constexpr const char* kConfidence = "longitudinalAccelerationConfidence";
};
struct LateralAccelerationNames {
  static constexpr const char* kValue = "lateralAccelerationValue";
  static constexpr const char* kConfidence = "lateralAccelerationConfidence";
};
struct VerticalAccelerationNames {
  static constexpr const char* kValue = "verticalAccelerationValue";
  static constexpr const char* kConfidence = "verticalAccelerationConfidence";
};
using LongitudinalAcceleration = AccelerationOf<LongitudinalAccelerationNames>;
using LateralAcceleration = AccelerationOf<LateralAccelerationNames>;
using VerticalAcceleration = AccelerationOf<VerticalAccelerationNames>;

COOPDRIVE_ITS_NAMES(CurvatureConfidenceNames, false, "onePerMeter-0-00002", "onePerMeter-0-0001",
                    "onePerMeter-0-0005", "onePerMeter-0-002", "onePerMeter-0-01", "onePerMeter-0-1", "outOfRange",
                    "unavailable");
struct Curvature {
  static constexpr bool kExtensible = false;
  Int<-1023, 1023> curvatureValue{1023};  ///< 1 / 10000 m, left positive, 1023 = unavailable
  Enum<CurvatureConfidenceNames> curvatureConfidence{7};
  template <class V> void fields(V& v) {
    v("curvatureValue", curvatureValue);
    v("curvatureConfidence", curvatureConfidence);
  }
};
COOPDRIVE_ITS_NAMES(CurvatureCalculationModeNames, true, "yawRateUsed", "yawRateNotUsed", "unavailable");

COOPDRIVE_ITS_NAMES(YawRateConfidenceNames, false, "degSec-000-01", "degSec-000-05", "degSec-000-10",
                    "degSec-001-00", "degSec-005-00", "degSec-010-00", "degSec-100-00", "outOfRange", "unavailable");
struct YawRate {
  static constexpr bool kExtensible = false;
  Int<-32766, 32767> yawRateValue{32767};  ///< 0.01 degree/s, left positive, 32767 = unavailable
  Enum<YawRateConfidenceNames> yawRateConfidence{8};
  template <class V> void fields(V& v) {
    v("yawRateValue", yawRateValue);
    v("yawRateConfidence", yawRateConfidence);
  }
};

struct SteeringWheelAngle {
  static constexpr bool kExtensible = false;
  Int<-511, 512> steeringWheelAngleValue{512};  ///< 1.5 degree, 512 = unavailable
  Int<1, 127> steeringWheelAngleConfidence{127};
  template <class V> void fields(V& v) {
    v("steeringWheelAngleValue", steeringWheelAngleValue);
    v("steeringWheelAngleConfidence", steeringWheelAngleConfidence);
  }
};

struct CenDsrcTollingZone {
  static constexpr bool kExtensible = true;
  Latitude protectedZoneLatitude;
  Longitude protectedZoneLongitude;
  std::optional<Int<0, 134217727>> cenDsrcTollingZoneID;
  template <class V> void fields(V& v) {
    v("protectedZoneLatitude", protectedZoneLatitude);
    v("protectedZoneLongitude", protectedZoneLongitude);
    v("cenDsrcTollingZoneID", cenDsrcTollingZoneID);
  }
};

COOPDRIVE_ITS_NAMES(ProtectedZoneTypeNames, true, "permanentCenDsrcTolling");  // ..., temporaryCenDsrcTolling
struct ProtectedCommunicationZone {
  static constexpr bool kExtensible = true;
  Enum<ProtectedZoneTypeNames> protectedZoneType;
  std::optional<Int<0, 4398046511103>> expiryTime;  ///< TimestampIts [ms since 2004]
  Latitude protectedZoneLatitude;
  Longitude protectedZoneLongitude;
  std::optional<Int<1, 255, true>> protectedZoneRadius;  ///< m
  std::optional<Int<0, 134217727>> protectedZoneID;
  template <class V> void fields(V& v) {
    v("protectedZoneType", protectedZoneType);
    v("expiryTime", expiryTime);
    v("protectedZoneLatitude", protectedZoneLatitude);
    v("protectedZoneLongitude", protectedZoneLongitude);
    v("protectedZoneRadius", protectedZoneRadius);
    v("protectedZoneID", protectedZoneID);
  }
};

struct DeltaReferencePosition {
  static constexpr bool kExtensible = false;
  Int<-131071, 131072> deltaLatitude;
  Int<-131071, 131072> deltaLongitude;
  Int<-12700, 12800> deltaAltitude;
  template <class V> void fields(V& v) {
    v("deltaLatitude", deltaLatitude);
    v("deltaLongitude", deltaLongitude);
    v("deltaAltitude", deltaAltitude);
  }
};
struct PathPoint {
  static constexpr bool kExtensible = false;
  DeltaReferencePosition pathPosition;
  std::optional<Int<1, 65535, true>> pathDeltaTime;  ///< 10 ms
  template <class V> void fields(V& v) {
    v("pathPosition", pathPosition);
    v("pathDeltaTime", pathDeltaTime);
  }
};

// ---------------------------------------------------------------- CAM containers

struct BasicContainer {
  static constexpr bool kExtensible = true;
  StationType stationType{5};
  ReferencePosition referencePosition;
  template <class V> void fields(V& v) {
    v("stationType", stationType);
    v("referencePosition", referencePosition);
  }
};

struct BasicVehicleContainerHighFrequency {
  static constexpr bool kExtensible = false;
  Heading heading;
  Speed speed;
  Enum<DriveDirectionNames> driveDirection;
  VehicleLength vehicleLength;
  VehicleWidth vehicleWidth{62};
  LongitudinalAcceleration longitudinalAcceleration;
  Curvature curvature;
  Enum<CurvatureCalculationModeNames> curvatureCalculationMode{2};
  YawRate yawRate;
  std::optional<Bits<7, 7>> accelerationControl;
  std::optional<Int<-1, 14>> lanePosition;
  std::optional<SteeringWheelAngle> steeringWheelAngle;
  std::optional<LateralAcceleration> lateralAcceleration;
  std::optional<VerticalAcceleration> verticalAcceleration;
  std::optional<Int<0, 7>> performanceClass;
  std::optional<CenDsrcTollingZone> cenDsrcTollingZone;
  template <class V> void fields(V& v) {
    v("heading", heading);
    v("speed", speed);
    v("driveDirection", driveDirection);
    v("vehicleLength", vehicleLength);
    v("vehicleWidth", vehicleWidth);
    v("longitudinalAcceleration", longitudinalAcceleration);
    v("curvature", curvature);
    v("curvatureCalculationMode", curvatureCalculationMode);
    v("yawRate", yawRate);
    v("accelerationControl", accelerationControl);
    v("lanePosition", lanePosition);
    v("steeringWheelAngle", steeringWheelAngle);
    v("lateralAcceleration", lateralAcceleration);
    v("verticalAcceleration", verticalAcceleration);
    v("performanceClass", performanceClass);
    v("cenDsrcTollingZone", cenDsrcTollingZone);
  }
};

struct RsuContainerHighFrequency {
  static constexpr bool kExtensible = true;
  std::optional<SeqOf<ProtectedCommunicationZone, 1, 16>> protectedCommunicationZonesRSU;
  template <class V> void fields(V& v) { v("protectedCommunicationZonesRSU", protectedCommunicationZonesRSU); }
};

COOPDRIVE_ITS_NAMES(HighFrequencyContainerNames, true, "basicVehicleContainerHighFrequency",
                    "rsuContainerHighFrequency");
using HighFrequencyContainer =
    Choice<HighFrequencyContainerNames, BasicVehicleContainerHighFrequency, RsuContainerHighFrequency>;

COOPDRIVE_ITS_NAMES(VehicleRoleNames, false, "default", "publicTransport", "specialTransport", "dangerousGoods",
                    "roadWork", "rescue", "emergency", "safetyCar", "agriculture", "commercial", "military",
                    "roadOperator", "taxi", "reserved1", "reserved2", "reserved3");
struct BasicVehicleContainerLowFrequency {
  static constexpr bool kExtensible = false;
  Enum<VehicleRoleNames> vehicleRole;
  Bits<8, 8> exteriorLights;
  SeqOf<PathPoint, 0, 40> pathHistory;
  template <class V> void fields(V& v) {
    v("vehicleRole", vehicleRole);
    v("exteriorLights", exteriorLights);
    v("pathHistory", pathHistory);
  }
};
COOPDRIVE_ITS_NAMES(LowFrequencyContainerNames, true, "basicVehicleContainerLowFrequency");
using LowFrequencyContainer = Choice<LowFrequencyContainerNames, BasicVehicleContainerLowFrequency>;

struct PtActivation {
  static constexpr bool kExtensible = false;
  Int<0, 255> ptActivationType;
  Octets<1, 20> ptActivationData;
  template <class V> void fields(V& v) {
    v("ptActivationType", ptActivationType);
    v("ptActivationData", ptActivationData);
  }
};
struct PublicTransportContainer {
  static constexpr bool kExtensible = false;
  bool embarkationStatus = false;
  std::optional<PtActivation> ptActivation;
  template <class V> void fields(V& v) {
    v("embarkationStatus", embarkationStatus);
    v("ptActivation", ptActivation);
  }
};
struct SpecialTransportContainer {
  static constexpr bool kExtensible = false;
  Bits<4, 4> specialTransportType;
  Bits<2, 2> lightBarSirenInUse;
  template <class V> void fields(V& v) {
    v("specialTransportType", specialTransportType);
    v("lightBarSirenInUse", lightBarSirenInUse);
  }
};
COOPDRIVE_ITS_NAMES(DangerousGoodsBasicNames, false, "explosives1", "explosives2", "explosives3", "explosives4",
                    "explosives5", "explosives6", "flammableGases", "nonFlammableGases", "toxicGases",
                    "flammableLiquids", "flammableSolids", "substancesLiableToSpontaneousCombustion",
                    "substancesEmittingFlammableGasesUponContactWithWater", "oxidizingSubstances", "organicPeroxides",
                    "toxicSubstances", "infectiousSubstances", "radioactiveMaterial", "corrosiveSubstances",
                    "miscellaneousDangerousSubstances");
struct DangerousGoodsContainer {
  static constexpr bool kExtensible = false;
  Enum<DangerousGoodsBasicNames> dangerousGoodsBasic;
  template <class V> void fields(V& v) { v("dangerousGoodsBasic", dangerousGoodsBasic); }
};
COOPDRIVE_ITS_NAMES(HardShoulderStatusNames, false, "availableForStopping", "closed", "availableForDriving");
struct ClosedLanes {
  static constexpr bool kExtensible = true;
  std::optional<Enum<HardShoulderStatusNames>> innerhardShoulderStatus;
  std::optional<Enum<HardShoulderStatusNames>> outerhardShoulderStatus;
  std::optional<Bits<1, 13>> drivingLaneStatus;
  template <class V> void fields(V& v) {
    v("innerhardShoulderStatus", innerhardShoulderStatus);
    v("outerhardShoulderStatus", outerhardShoulderStatus);
    v("drivingLaneStatus", drivingLaneStatus);
  }
};
struct RoadWorksContainerBasic {
  static constexpr bool kExtensible = false;
  std::optional<Int<0, 255>> roadworksSubCauseCode;
  Bits<2, 2> lightBarSirenInUse;
  std::optional<ClosedLanes> closedLanes;
  template <class V> void fields(V& v) {
    v("roadworksSubCauseCode", roadworksSubCauseCode);
    v("lightBarSirenInUse", lightBarSirenInUse);
    v("closedLanes", closedLanes);
  }
};
struct RescueContainer {
  static constexpr bool kExtensible = false;
  Bits<2, 2> lightBarSirenInUse;
  template <class V> void fields(V& v) { v("lightBarSirenInUse", lightBarSirenInUse); }
};
struct CauseCode {
  static constexpr bool kExtensible = true;
  Int<0, 255> causeCode;
  Int<0, 255> subCauseCode;
  template <class V> void fields(V& v) {
    v("causeCode", causeCode);
    v("subCauseCode", subCauseCode);
  }
};
struct EmergencyContainer {
  static constexpr bool kExtensible = false;
  Bits<2, 2> lightBarSirenInUse;
  std::optional<CauseCode> incidentIndication;
  std::optional<Bits<2, 2>> emergencyPriority;
  template <class V> void fields(V& v) {
    v("lightBarSirenInUse", lightBarSirenInUse);
    v("incidentIndication", incidentIndication);
    v("emergencyPriority", emergencyPriority);
  }
};
COOPDRIVE_ITS_NAMES(TrafficRuleNames, true, "noPassing", "noPassingForTrucks", "passToRight", "passToLeft");
struct SafetyCarContainer {
  static constexpr bool kExtensible = false;
  Bits<2, 2> lightBarSirenInUse;
  std::optional<CauseCode> incidentIndication;
  std::optional<Enum<TrafficRuleNames>> trafficRule;
  std::optional<Int<1, 255>> speedLimit;  ///< km/h
  template <class V> void fields(V& v) {
    v("lightBarSirenInUse", lightBarSirenInUse);
    v("incidentIndication", incidentIndication);
    v("trafficRule", trafficRule);
    v("speedLimit", speedLimit);
  }
};
COOPDRIVE_ITS_NAMES(SpecialVehicleContainerNames, true, "publicTransportContainer", "specialTransportContainer",
                    "dangerousGoodsContainer", "roadWorksContainerBasic", "rescueContainer", "emergencyContainer",
                    "safetyCarContainer");
using SpecialVehicleContainer =
    Choice<SpecialVehicleContainerNames, PublicTransportContainer, SpecialTransportContainer, DangerousGoodsContainer,
           RoadWorksContainerBasic, RescueContainer, EmergencyContainer, SafetyCarContainer>;

struct CamParameters {
  static constexpr bool kExtensible = true;
  BasicContainer basicContainer;
  HighFrequencyContainer highFrequencyContainer;
  std::optional<LowFrequencyContainer> lowFrequencyContainer;
  std::optional<SpecialVehicleContainer> specialVehicleContainer;
  template <class V> void fields(V& v) {
    v("basicContainer", basicContainer);
    v("highFrequencyContainer", highFrequencyContainer);
    v("lowFrequencyContainer", lowFrequencyContainer);
    v("specialVehicleContainer", specialVehicleContainer);
  }
};

struct CoopAwareness {
  static constexpr bool kExtensible = false;
  Int<0, 65535> generationDeltaTime;  ///< TimestampIts mod 65536 [ms]
  CamParameters camParameters;
  template <class V> void fields(V& v) {
    v("generationDeltaTime", generationDeltaTime);
    v("camParameters", camParameters);
  }
};

/// CAM ::= SEQUENCE { header ItsPduHeader, cam CoopAwareness } (BTP-B port 2001).
struct Cam {
  static constexpr bool kExtensible = false;
  ItsPduHeader header;
  CoopAwareness cam;
  template <class V> void fields(V& v) {
    v("header", header);
    v("cam", cam);
  }
};

}  // namespace its
}  // namespace v2x
}  // namespace coopdrive
