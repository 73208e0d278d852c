#pragma once
// What the ETSI ITS messages of the stack share (uper.hpp descriptions): the ITS PDU header
// (TS 102 894-2), the DSRC regional extension (ISO TS 19091), the names macro of an
// ENUMERATED's or a CHOICE's items.

#include "coopdrive/v2x/uper.hpp"

namespace coopdrive {
namespace v2x {
namespace its {

using uper::Bits;
using uper::Choice;
using uper::Enum;
using uper::IA5;
using uper::Int;
using uper::Octets;
using uper::Open;
using uper::SeqOf;

// The names of an ENUMERATED's or a CHOICE's root items, in order (uper::Enum, uper::Choice).
#define COOPDRIVE_ITS_NAMES(Type, Ext, ...)          \
  struct Type {                                     \
    static constexpr bool kExtensible = Ext;        \
    static constexpr std::array kNames{__VA_ARGS__}; \
  }

// ---------------------------------------------------------------- ITS PDU header

/// ItsPduHeader (TS 102 894-2 A.114): messageID 2 = CAM, 4 = SPATEM, 5 = MAPEM.
struct ItsPduHeader {
  static constexpr bool kExtensible = false;
  static constexpr int kCam = 2, kSpatem = 4, kMapem = 5;
  Int<0, 255> protocolVersion;
  Int<0, 255> messageID;
  Int<0, 4294967295> stationID;
  template <class V> void fields(V& v) {
    v("protocolVersion", protocolVersion);
    v("messageID", messageID);
    v("stationID", stationID);
  }
};

/// The header of a message this stack sends: protocolVersion 2 (CAM of EN 302 637-2 V1.4.1,
/// SPATEM / MAPEM of TS 103 301 V1.3.1, and MAVEN's own).
inline ItsPduHeader pduHeader(int message_id, std::uint32_t station) {
  ItsPduHeader h;
  h.protocolVersion = 2;
  h.messageID = message_id;
  h.stationID = station;
  return h;
}

using Latitude = Int<-900000000, 900000001>;     ///< 0.1 micro-degree, 900000001 = unavailable
using Longitude = Int<-1800000000, 1800000001>;  ///< 0.1 micro-degree, 1800000001 = unavailable

/// RegionalExtension ::= SEQUENCE { regionId RegionId, regExtValue <open type> } (DSRC): a
/// region's addition, kept as its octets (the MAVEN additions use their own, docs).
struct RegionalExtension {
  static constexpr bool kExtensible = false;
  Int<0, 255> regionId;
  Open regExtValue;
  template <class V> void fields(V& v) {
    v("regionId", regionId);
    v("regExtValue", regExtValue);
  }
};
using Regional = SeqOf<RegionalExtension, 1, 4>;

}  // namespace its

namespace uper {
/// Random tests leave regional extensions out: an independent decoder interprets their
/// octets by its own object set.
template <> struct NotRandom<its::Regional> : std::true_type {};
template <> struct NotRandom<its::RegionalExtension> : std::true_type {};
}  // namespace uper

}  // namespace v2x
}  // namespace coopdrive
