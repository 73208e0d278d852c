// GeoNetworking + BTP-B framing (include/coopdrive/v2x/geonet.hpp): the octets where
// EN 302 636-4-1 puts them, round trips of SHB and GBC frames with a UPER CAM inside, and
// frames this stack does not read refused with the field named.
#include <gtest/gtest.h>

// STL
#include <string>
#include <vector>

#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/its/cam.hpp"
#include "coopdrive/v2x/uper.hpp"

using namespace coopdrive::v2x;

namespace {
gn::Frame shb(std::vector<std::uint8_t> payload) {
  gn::Frame f;
  f.source.address.station_type = 5;
  f.source.address.mid = 0x0A0B0C0D0E0Full;
  f.source.timestamp = 123456789u;
  f.source.latitude = 444940000;
  f.source.longitude = -113420000;  // west: negative
  f.source.position_accurate = true;
  f.source.speed = 1389;
  f.source.heading = 900;
  f.payload = std::move(payload);
  return f;
}

std::string expectError(const std::vector<std::uint8_t>& d) {
  try {
    gn::decode(d);
  } catch (const gn::DecodeError& e) {
    return e.what();
  }
  return "<decoded>";
}
}  // namespace

TEST(GeoNetworking, ASingleHopBroadcastIsLaidOutAsTheStandardSays) {
  const gn::Frame f = shb({0xDE, 0xAD, 0xBE});
  const std::vector<std::uint8_t> d = gn::encode(f);
  ASSERT_EQ(d.size(), 4u + 8u + 28u + 4u + 3u);  // basic, common, SHB (LPV + media data), BTP-B, payload
  EXPECT_EQ(d[0], 0x11);                          // version 1, next header: common header
  EXPECT_EQ(d[2], 0x1A);                          // lifetime 6 x 10 s
  EXPECT_EQ(d[3], 1);                             // remaining hop limit
  EXPECT_EQ(d[4], 0x20);                          // next header BTP-B
  EXPECT_EQ(d[5], 0x50);                          // header type TSB, subtype 0: single-hop broadcast
  EXPECT_EQ(d[7], 0x80);                          // mobile
  EXPECT_EQ((d[8] << 8) | d[9], 4 + 3);           // payload length: BTP-B header + the message
  // GN_ADDR: M 0, station type 5 in bits 62..58, MID in the low 48 bits.
  EXPECT_EQ(d[12], 5 << 2);
  EXPECT_EQ(d[14], 0x0A);
  EXPECT_EQ(d[19], 0x0F);
  EXPECT_EQ(d[32] & 0x80, 0x80);                  // position accuracy indicator, then the speed
  EXPECT_EQ(((d[32] & 0x7F) << 8) | d[33], 1389);
  EXPECT_EQ((d[34] << 8) | d[35], 900);           // heading
  EXPECT_EQ((d[40] << 8) | d[41], gn::port::kCam);
  EXPECT_EQ(d[44], 0xDE);
  const gn::Frame back = gn::decode(d);
  EXPECT_EQ(back.kind, gn::Kind::kSingleHopBroadcast);
  EXPECT_EQ(back.source, f.source);
  EXPECT_EQ(back.payload, f.payload);
  EXPECT_EQ(back.destination_port, gn::port::kCam);
  EXPECT_TRUE(back.mobile);
}

TEST(GeoNetworking, AGeoBroadcastCarriesItsAreaAndANegativeSpeed) {
  gn::Frame f = shb({1, 2, 3, 4});
  f.kind = gn::Kind::kGeoBroadcast;
  f.mobile = false;  // an RSU
  f.source.speed = -250;
  f.sequence = 77;
  f.area = {gn::Shape::kEllipse, 444950000, 113430000, 300, 150, 45};
  f.destination_port = gn::port::kSpatem;
  const std::vector<std::uint8_t> d = gn::encode(f);
  ASSERT_EQ(d.size(), 4u + 8u + 44u + 4u + 4u);
  EXPECT_EQ(d[5], 0x42);  // GeoBroadcast, ellipse
  const gn::Frame back = gn::decode(d);
  EXPECT_EQ(back.kind, gn::Kind::kGeoBroadcast);
  EXPECT_EQ(back.area, f.area);
  EXPECT_EQ(back.sequence, 77);
  EXPECT_EQ(back.source.speed, -250);
  EXPECT_FALSE(back.mobile);
  EXPECT_EQ(back.destination_port, gn::port::kSpatem);
}

TEST(GeoNetworking, ACamTravelsInsideAndComesOutTheSame) {
  const its::Cam cam = uper::random<its::Cam>(9);
  const gn::Frame back = gn::decode(gn::encode(shb(uper::encode(cam))));
  EXPECT_EQ(uper::toJer(uper::decode<its::Cam>(back.payload)), uper::toJer(cam));
}

TEST(GeoNetworking, LifetimeCodes) {
  EXPECT_DOUBLE_EQ(gn::lifetimeSeconds(0x1A), 60.0);
  EXPECT_EQ(gn::lifetimeCode(1.0), 20 << 2);  // the finest base that holds it: 20 x 50 ms
  EXPECT_DOUBLE_EQ(gn::lifetimeSeconds(gn::lifetimeCode(60.0)), 60.0);
  EXPECT_DOUBLE_EQ(gn::lifetimeSeconds(gn::lifetimeCode(0.5)), 0.5);
  EXPECT_THROW(gn::lifetimeCode(0.0), std::invalid_argument);
}

TEST(GeoNetworking, WhatThisStackDoesNotReadIsRefusedNamingTheField) {
  const std::vector<std::uint8_t> good = gn::encode(shb({9, 9}));
  auto with = [&](std::size_t at, std::uint8_t v) {
    std::vector<std::uint8_t> d = good;
    d[at] = v;
    return d;
  };
  EXPECT_NE(expectError(with(0, 0x21)).find("GN version 2, not 1"), std::string::npos);
  EXPECT_NE(expectError(with(0, 0x12)).find("a secured packet"), std::string::npos);
  EXPECT_NE(expectError(with(4, 0x10)).find("BTP-A"), std::string::npos);
  EXPECT_NE(expectError(with(5, 0x10)).find("header type 1/0"), std::string::npos);  // a beacon
  std::vector<std::uint8_t> turned = with(34, 0x0E);
  turned[35] = 0x10;  // heading 0x0E10 = 3600
  EXPECT_NE(expectError(turned).find("heading 3600 > 3599"), std::string::npos);
  std::vector<std::uint8_t> longer = good;
  longer.push_back(0);
  EXPECT_NE(expectError(longer).find("payload length 6, the frame has 7"), std::string::npos) << expectError(longer);
  for (std::size_t n = 0; n < good.size(); ++n) {
    const std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<long>(n));
    EXPECT_NE(expectError(cut), "<decoded>") << n;
  }
  gn::Frame bad = shb({});
  bad.source.heading = 3600;
  EXPECT_THROW(gn::encode(bad), std::invalid_argument);
  bad = shb({});
  bad.source.address.station_type = 32;
  EXPECT_THROW(gn::encode(bad), std::invalid_argument);
}
