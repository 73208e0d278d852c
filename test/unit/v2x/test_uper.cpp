// The UPER codec (include/coopdrive/v2x/uper.hpp) and the messages described with it
// (include/coopdrive/v2x/its/: CAM, SPATEM, MAPEM): bits as X.691 lays them out, a CAM encoded by an
// independent encoder (pycrate 0.8.1, its ETSI ITS modules) decoded here and encoded back to
// the same octets, round trips of random values, the path of a value outside its
// constraint, and frames that are not a CAM (truncated, hostile lengths, extensions).
#include <gtest/gtest.h>

// STL
#include <random>
#include <string>
#include <vector>

#include "coopdrive/v2x/its/cam.hpp"
#include "coopdrive/v2x/its/mapem.hpp"
#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/uper.hpp"

using namespace coopdrive::v2x;
using uper::Int;

namespace {
std::vector<std::uint8_t> fromHex(const std::string& h) {
  std::vector<std::uint8_t> b;
  for (std::size_t i = 0; i < h.size(); i += 2) b.push_back(static_cast<std::uint8_t>(std::stoi(h.substr(i, 2), nullptr, 16)));
  return b;
}

// A CAM as pycrate 0.8.1 encodes it (ITS_CAM_2: CAM v2 with ITS-Container v2,
// CAM_PDU_Descriptions.CAM.set_val(...).to_uper()): station 7,
// a passenger car at 44.4 N 11.3 E, heading 90.0 deg, 13.89 m/s, 4.6 x 1.8 m, 0.5 m/s^2,
// accelerationControl 1010101.
const char* kPycrateCam =
    "0202000000070064005a037a000e40c2081ffffffc23b7743e40384fc2b6fe02d08a9733ffe1fffa2a80";

its::Cam theCam() {
  its::Cam c;
  c.header.protocolVersion = 2;
  c.header.messageID = its::ItsPduHeader::kCam;
  c.header.stationID = 7;
  c.cam.generationDeltaTime = 100;
  auto& b = c.cam.camParameters.basicContainer;
  b.stationType = 5;
  b.referencePosition.latitude = 444000000;
  b.referencePosition.longitude = 113000000;
  its::BasicVehicleContainerHighFrequency hf;
  hf.heading.headingValue = 900;
  hf.speed.speedValue = 1389;
  hf.driveDirection = 0;
  hf.vehicleLength.vehicleLengthValue = 46;
  hf.vehicleLength.vehicleLengthConfidenceIndication = 0;
  hf.vehicleWidth = 18;
  hf.longitudinalAcceleration.value = 5;
  hf.curvature.curvatureValue = 0;
  hf.curvatureCalculationMode = 0;
  hf.yawRate.yawRateValue = 0;
  hf.accelerationControl.emplace();
  hf.accelerationControl->bits = {true, false, true, false, true, false, true};
  c.cam.camParameters.highFrequencyContainer.value = hf;
  return c;
}

struct One {
  static constexpr bool kExtensible = false;
  Int<-160, 161> x;
  template <class V> void fields(V& v) { v("x", x); }
};
struct Radius {
  static constexpr bool kExtensible = false;
  Int<1, 255, true> radius;  // INTEGER (1..255, ...)
  template <class V> void fields(V& v) { v("radius", radius); }
};

// A SEQUENCE with an extension marker and an optional component, for the extension tests.
struct Extensible {
  static constexpr bool kExtensible = true;
  Int<0, 7> a;
  std::optional<Int<0, 1>> b;
  template <class V> void fields(V& v) {
    v("a", a);
    v("b", b);
  }
};
}  // namespace

TEST(UperBits, WrittenMostSignificantFirstAndReadBack) {
  uper::BitWriter w;
  w.put(0b101, 3);
  w.put(0xABCD, 16);
  w.put(1, 1);
  ASSERT_EQ(w.bits(), 20u);
  ASSERT_EQ(w.bytes().size(), 3u);
  EXPECT_EQ(w.bytes()[0], 0b10110101);  // 101 then the top five bits of 0xABCD (10101)
  uper::BitReader r(w.bytes());
  EXPECT_EQ(r.get(3), 0b101u);
  EXPECT_EQ(r.get(16), 0xABCDu);
  EXPECT_EQ(r.get(1), 1u);
  EXPECT_EQ(r.remaining(), 4u);  // the padding
  EXPECT_THROW(r.get(5), uper::DecodeError);
}

TEST(UperBits, ConstrainedWholeNumbersTakeTheMinimumBits) {
  EXPECT_EQ(uper::bitsFor(1), 0);    // a single value: nothing on the wire
  EXPECT_EQ(uper::bitsFor(2), 1);
  EXPECT_EQ(uper::bitsFor(256), 8);
  EXPECT_EQ(uper::bitsFor(257), 9);
  EXPECT_EQ(uper::bitsFor(3602), 12);             // HeadingValue 0..3601
  EXPECT_EQ(uper::bitsFor(4294967296ull), 32);    // StationID
  // INTEGER (-160..161): the offset from -160 in 9 bits.
  One one;
  one.x = -159;
  const auto b = uper::encode(one);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0], 0x00);
  EXPECT_EQ(b[1], 0x80);  // offset 1 = 000000001 in 9 bits
}

TEST(UperCam, DecodesAnIndependentEncodersCamAndEncodesItBackToTheSameOctets) {
  const std::vector<std::uint8_t> frame = fromHex(kPycrateCam);
  const its::Cam c = uper::decode<its::Cam>(frame);
  EXPECT_EQ(c.header.stationID, 7);
  EXPECT_EQ(c.header.messageID, 2);
  EXPECT_EQ(c.cam.camParameters.basicContainer.referencePosition.latitude, 444000000);
  EXPECT_EQ(c.cam.camParameters.basicContainer.referencePosition.longitude, 113000000);
  const auto& hf = std::get<its::BasicVehicleContainerHighFrequency>(c.cam.camParameters.highFrequencyContainer.value);
  EXPECT_EQ(hf.heading.headingValue, 900);
  EXPECT_EQ(hf.speed.speedValue, 1389);
  EXPECT_EQ(hf.vehicleWidth, 18);
  EXPECT_EQ(hf.longitudinalAcceleration.value, 5);
  ASSERT_TRUE(hf.accelerationControl.has_value());
  EXPECT_EQ(hf.accelerationControl->bits, (std::vector<bool>{true, false, true, false, true, false, true}));
  EXPECT_FALSE(hf.lanePosition.has_value());
  EXPECT_FALSE(c.cam.camParameters.lowFrequencyContainer.has_value());
  EXPECT_EQ(uper::encode(c), frame);
  // The same CAM built here encodes to those octets too.
  EXPECT_EQ(uper::encode(theCam()), frame);
}

TEST(UperCam, RandomValuesRoundTrip) {
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    const its::Cam c = uper::random<its::Cam>(seed);
    ASSERT_EQ(uper::validate(c), "") << seed;
    const std::vector<std::uint8_t> frame = uper::encode(c);
    const its::Cam back = uper::decode<its::Cam>(frame);
    ASSERT_EQ(uper::toJer(back), uper::toJer(c)) << seed;
    ASSERT_EQ(uper::encode(back), frame) << seed;
  }
}

TEST(UperCam, AValueOutsideItsConstraintIsRefusedWithItsPath) {
  its::Cam c = theCam();
  std::get<its::BasicVehicleContainerHighFrequency>(c.cam.camParameters.highFrequencyContainer.value).speed.speedValue =
      16384;
  EXPECT_EQ(uper::validate(c),
            "cam.camParameters.highFrequencyContainer.basicVehicleContainerHighFrequency.speed.speedValue is 16384, "
            "outside 0..16383");
  EXPECT_THROW(uper::encode(c), uper::EncodeError);
  c = theCam();
  c.cam.camParameters.basicContainer.referencePosition.altitude.altitudeConfidence = 16;
  EXPECT_NE(uper::validate(c).find("altitude.altitudeConfidence is 16, not one of its 16 values"), std::string::npos)
      << uper::validate(c);
  c = theCam();
  its::BasicVehicleContainerLowFrequency lf;
  lf.pathHistory.items.resize(41);  // SIZE (0..40)
  c.cam.camParameters.lowFrequencyContainer.emplace();
  c.cam.camParameters.lowFrequencyContainer->value = lf;
  EXPECT_NE(uper::validate(c).find("pathHistory has size 41, outside 0..40"), std::string::npos) << uper::validate(c);
}

TEST(UperCam, EveryTruncationAndTrailingGarbageIsADecodeError) {
  const std::vector<std::uint8_t> frame = uper::encode(uper::random<its::Cam>(42));
  for (std::size_t n = 0; n + 1 < frame.size(); ++n) {
    const std::vector<std::uint8_t> cut(frame.begin(), frame.begin() + static_cast<long>(n));
    EXPECT_THROW(uper::decode<its::Cam>(cut), uper::DecodeError) << n << " of " << frame.size();
  }
  std::vector<std::uint8_t> longer = frame;
  longer.push_back(0);
  longer.push_back(0);
  EXPECT_THROW(uper::decode<its::Cam>(longer), uper::DecodeError);
}

TEST(UperCam, RandomOctetsNeverCrashTheDecoder) {
  std::mt19937 rng(3);
  int decoded = 0;
  for (int i = 0; i < 20000; ++i) {
    std::vector<std::uint8_t> b(1 + rng() % 80);
    for (auto& x : b) x = static_cast<std::uint8_t>(rng());
    try {
      const its::Cam c = uper::decode<its::Cam>(b);
      ++decoded;
      EXPECT_EQ(uper::validate(c), "");  // what decodes is inside every constraint
    } catch (const uper::DecodeError&) {
    }
  }
  EXPECT_LT(decoded, 20000);
}

TEST(UperSequence, UnknownExtensionAdditionsAreSkipped) {
  // Extensible ::= SEQUENCE { a INTEGER (0..7), b INTEGER (0..1) OPTIONAL, ..., <2 additions> }
  // sent by a newer encoder: ext bit 1, b absent, a = 5, two additions (bitmap 11), each an
  // open type of one octet.
  uper::BitWriter w;
  w.put(1, 1);      // extension bit
  w.put(0, 1);      // b absent
  w.put(5, 3);      // a
  w.put(0, 1);      // normally small length ...
  w.put(1, 6);      // ... of the bitmap: 2 - 1
  w.put(0b11, 2);   // both additions present
  w.put(1, 8);      // open type of 1 octet
  w.put(0xAA, 8);
  w.put(1, 8);
  w.put(0x55, 8);
  const Extensible e = uper::decode<Extensible>(w.bytes());
  EXPECT_EQ(e.a, 5);
  EXPECT_FALSE(e.b.has_value());
  // An addition whose length runs past the frame is refused.
  uper::BitWriter bad;
  bad.put(1, 1);
  bad.put(0, 1);
  bad.put(5, 3);
  bad.put(0, 1);
  bad.put(0, 6);     // one addition
  bad.put(1, 1);     // present
  bad.put(100, 8);   // 100 octets: the frame has 1
  bad.put(0, 8);
  EXPECT_THROW(uper::decode<Extensible>(bad.bytes()), uper::DecodeError);
  // Ours encode with the extension bit clear.
  Extensible mine;
  mine.a = 3;
  mine.b = 1;
  const auto b = uper::encode(mine);
  EXPECT_EQ(b[0] >> 7, 0);
  EXPECT_EQ(uper::decode<Extensible>(b).b.value(), 1);
}

TEST(UperInteger, AnExtensibleIntegerOutsideItsRootIsAnUnconstrainedNumber) {
  Radius r;
  r.radius = 300;  // beyond the root: ext bit 1, length 2, 0x012C
  const auto b = uper::encode(r);
  uper::BitReader rd(b);
  EXPECT_EQ(rd.get(1), 1u);
  EXPECT_EQ(rd.get(8), 2u);
  EXPECT_EQ(rd.get(16), 300u);
  EXPECT_EQ(uper::decode<Radius>(b).radius, 300);
  r.radius = -5;
  EXPECT_EQ(uper::decode<Radius>(uper::encode(r)).radius, -5);
  r.radius = 200;  // in the root: ext bit 0 and 8 bits
  EXPECT_EQ(uper::encode(r).size(), 2u);
  EXPECT_EQ(uper::decode<Radius>(uper::encode(r)).radius, 200);
}

TEST(UperSpatem, RandomValuesRoundTrip) {
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    const its::Spatem m = uper::random<its::Spatem>(seed);
    const std::vector<std::uint8_t> frame = uper::encode(m);
    const its::Spatem back = uper::decode<its::Spatem>(frame);
    ASSERT_EQ(uper::toJer(back), uper::toJer(m)) << seed;
    ASSERT_EQ(uper::encode(back), frame) << seed;
  }
}

// A signal group's red with its SPaT timing and two AGLOSA zones as AdvisorySpeed entries
// (MAVEN: one per zone, its distance the zone), as the RSU will send it.
TEST(UperSpatem, ASignalGroupWithTimingAndAglosaZones) {
  its::Spatem m;
  m.header.protocolVersion = 2;
  m.header.messageID = its::ItsPduHeader::kSpatem;
  m.header.stationID = 1001;
  its::IntersectionState is;
  is.id.id = 12;
  is.revision = 3;
  its::MovementState ms;
  ms.signalGroup = 4;
  its::MovementEvent ev;
  ev.eventState = its::PhaseState::kStopAndRemain;
  ev.timing.emplace();
  ev.timing->minEndTime = 35990;  // 59:59.0 in the hour ...
  ev.timing->likelyTime = 5;      // ... likely 00:00.5 in the next: the hour wraps
  ev.timing->maxEndTime = 36001;  // unknown
  its::AdvisorySpeed near, far;
  near.type = 1;  // greenwave
  near.speed = 83;  // 8.3 m/s
  near.distance = 50;
  far.type = 1;
  far.speed = 111;
  far.distance = 120;
  ev.speeds.emplace();
  ev.speeds->items = {near, far};
  ms.stateTimeSpeed.items = {ev};
  is.states.items = {ms};
  m.spat.intersections.items = {is};
  ASSERT_EQ(uper::validate(m), "");
  const its::Spatem back = uper::decode<its::Spatem>(uper::encode(m));
  const its::MovementEvent& e = back.spat.intersections.items[0].states.items[0].stateTimeSpeed.items[0];
  EXPECT_EQ(e.eventState, its::PhaseState::kStopAndRemain);
  EXPECT_EQ(e.eventState.name(), "stop-And-Remain");
  EXPECT_EQ(e.timing->likelyTime.value(), 5);
  EXPECT_EQ(e.timing->maxEndTime.value(), 36001);
  ASSERT_EQ(e.speeds->items.size(), 2u);
  EXPECT_EQ(e.speeds->items[1].distance.value(), 120);
  EXPECT_EQ(e.speeds->items[1].speed.value(), 111);
  EXPECT_NE(uper::toJer(back).find("\"state-time-speed\""), std::string::npos);
  EXPECT_EQ(uper::toJer(back).find("\"class\""), std::string::npos);  // an absent OPTIONAL is not written
  // A TimeMark past 36001 is refused, naming where.
  m.spat.intersections.items[0].states.items[0].stateTimeSpeed.items[0].timing->minEndTime = 36002;
  EXPECT_EQ(uper::validate(m),
            "spat.intersections[0].states[0].state-time-speed[0].timing.minEndTime is 36002, outside 0..36001");
}

TEST(UperMapem, RandomValuesRoundTrip) {
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const its::Mapem m = uper::random<its::Mapem>(seed);
    const std::vector<std::uint8_t> frame = uper::encode(m);
    const its::Mapem back = uper::decode<its::Mapem>(frame);
    ASSERT_EQ(uper::toJer(back), uper::toJer(m)) << seed;
    ASSERT_EQ(uper::encode(back), frame) << seed;
  }
}

// An ingress lane as the RSU will describe it: node offsets from the reference point in cm
// (the smallest node size that holds each), a connection to egress lane 7 on signal group 4.
TEST(UperMapem, AnIngressLaneWithNodesAndItsConnection) {
  its::GenericLane lane;
  lane.laneID = 3;
  lane.ingressApproach = 1;
  lane.laneAttributes.directionalUse.bits = {true, false};  // ingressPath
  lane.laneAttributes.laneType.value.emplace<0>();          // vehicle
  its::NodeXY a, b;
  a.delta.value = its::NodeXYOffset<-512, 511>{-150, 400};        // 1.5 m west, 4 m north
  b.delta.value = its::NodeXYOffset<-32768, 32767>{0, 12000};     // 120 m on: node-XY6
  its::NodeSetXY nodes;
  nodes.items = {a, b};
  lane.nodeList.value = nodes;
  its::Connection c;
  c.connectingLane.lane = 7;
  c.signalGroup = 4;
  lane.connectsTo.emplace();
  lane.connectsTo->items = {c};
  its::Mapem m;
  m.header.messageID = its::ItsPduHeader::kMapem;
  its::IntersectionGeometry g;
  g.id.id = 12;
  g.refPoint.lat = 444940000;
  g.refPoint.long_ = 113420000;
  g.laneSet.items = {lane};
  m.map.intersections.emplace();
  m.map.intersections->items = {g};
  ASSERT_EQ(uper::validate(m), "");
  const its::Mapem back = uper::decode<its::Mapem>(uper::encode(m));
  const its::GenericLane& l = back.map.intersections->items[0].laneSet.items[0];
  const auto& n = std::get<its::NodeSetXY>(l.nodeList.value).items;
  ASSERT_EQ(n.size(), 2u);
  EXPECT_EQ(n[0].delta.value.index(), 0u);
  EXPECT_EQ(std::get<0>(n[0].delta.value).x, -150);
  EXPECT_EQ(std::get<5>(n[1].delta.value).y, 12000);
  EXPECT_EQ(l.connectsTo->items[0].signalGroup.value(), 4);
  EXPECT_EQ(back.map.intersections->items[0].refPoint.long_, 113420000);
  EXPECT_NE(uper::toJer(back).find("\"node-XY6\":{\"x\":0,\"y\":12000}"), std::string::npos) << uper::toJer(back);
  // A node list of one node is refused (NodeSetXY is SIZE (2..63)).
  std::get<its::NodeSetXY>(m.map.intersections->items[0].laneSet.items[0].nodeList.value).items.resize(1);
  EXPECT_EQ(uper::validate(m), "map.intersections[0].laneSet[0].nodeList.nodes has size 1, outside 2..63");
}
