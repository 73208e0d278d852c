#pragma once
// The MAVEN Lane Advice Message (LAM, D3.3 3.2.2.1) as the stack sends it over GeoNetworking
// (issue 20, docs/v2x_wire_format.md "MAVEN additions"). No ETSI or ISO message carries a lane
// change advice, so it is a message of its own, in the style of the DSRC ones and described once
// for every codec of uper.hpp:
//
//   LAM ::= SEQUENCE {
//     header  ItsPduHeader,                      -- messageID 200 (kMessageId)
//     moy     MinuteOfTheYear, timeStamp DSecond, -- generation time
//     advice  SEQUENCE (SIZE (1..32)) OF LaneAdviceItem, ... }
//   LaneAdviceItem ::= SEQUENCE {
//     intersection IntersectionReferenceID,       -- the MAPEM's
//     ingressLane LaneID, targetLane LaneID,      -- the MAPEM's lane ids
//     triggerDistance INTEGER (0..50000),         -- 0.1 m upstream of the stop line
//     thresholdDistance INTEGER (0..50000), ... }
//
// on its own BTP-B port (gn::port::kMavenLam). Why not a SPATEM regional extension: a LAM is
// advice for lanes, sent by its own rule (scenario.yaml's lam), and a SPATEM receiver that does
// not know MAVEN's region would skip it silently; on its own port a receiver that does not know
// it drops it by the port, as a station does with any unknown port. Lanes are named by the
// MAPEM's lane ids, so the AV reads them through its MAPEM match like the SPaT.

#include "coopdrive/v2x/its/spatem.hpp"

namespace coopdrive {
namespace v2x {
namespace its {

using DecimetreDistance = Int<0, 50000>;  ///< 0.1 m

struct LaneAdviceItem {
  static constexpr bool kExtensible = true;
  IntersectionReferenceID intersection;
  LaneID ingressLane;
  LaneID targetLane;
  DecimetreDistance triggerDistance;
  DecimetreDistance thresholdDistance;
  template <class V> void fields(V& v) {
    v("intersection", intersection);
    v("ingressLane", ingressLane);
    v("targetLane", targetLane);
    v("triggerDistance", triggerDistance);
    v("thresholdDistance", thresholdDistance);
  }
};

struct Lam {
  static constexpr bool kExtensible = true;
  static constexpr int kMessageId = 200;  ///< ItsPduHeader.messageID: none of TS 102 894-2's
  ItsPduHeader header;
  MinuteOfTheYear moy;
  Int<0, 65535> timeStamp;  ///< DSecond: ms in the minute
  SeqOf<LaneAdviceItem, 1, 32> advice;
  template <class V> void fields(V& v) {
    v("header", header);
    v("moy", moy);
    v("timeStamp", timeStamp);
    v("advice", advice);
  }
};

}  // namespace its
}  // namespace v2x
}  // namespace coopdrive
