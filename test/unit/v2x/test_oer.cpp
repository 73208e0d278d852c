// The COER codec (include/coopdrive/v2x/oer.hpp) on the encodings X.696 prescribes, the
// DEFAULT rule, what a decoder refuses, and random IEEE 1609.2 structures round trip
// (python/tests/test_sec_interop.py checks them against pycrate).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "coopdrive/v2x/oer.hpp"
#include "coopdrive/v2x/sec/ieee1609dot2.hpp"

using namespace coopdrive::v2x;
using B = std::vector<std::uint8_t>;

namespace {
struct Seq {
  static constexpr bool kExtensible = true;
  uper::Int<0, 255> a;
  std::optional<uper::Int<0, 255>> b;
  std::optional<bool> c;
  template <class V> void fields(V& v) {
    v("a", a);
    v("b", b);
    v("c", c);
  }
};
COOPDRIVE_SEC_NAMES(ThreeNames, true, "x", "y", "z");
using Three = uper::Choice<ThreeNames, uper::Int<0, 255>, uper::Null, uper::Octets<2, 2>>;
B big(std::size_t n) { return B(n, 0xAB); }
}  // namespace

TEST(Oer, IntegersTakeTheirRangesOctetsOrALength) {
  EXPECT_EQ(oer::encode(uper::Int<0, 255>(5)), (B{0x05}));
  EXPECT_EQ(oer::encode(uper::Int<-128, 127>(-1)), (B{0xFF}));
  EXPECT_EQ(oer::encode(uper::Int<0, 65535>(258)), (B{0x01, 0x02}));
  EXPECT_EQ(oer::encode(uper::Int<-900000000, 900000001>(-1)), (B{0xFF, 0xFF, 0xFF, 0xFF}));
  EXPECT_EQ(oer::encode(sec::Uint32(1)), (B{0, 0, 0, 1}));
  EXPECT_EQ(oer::encode(sec::Time64(0x0102030405060708LL)), (B{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(oer::encode(sec::Psid(36)), (B{0x01, 0x24}));  // ITS-AID CA
  EXPECT_EQ(oer::encode(sec::Psid(137)), (B{0x01, 0x89}));
  EXPECT_EQ(oer::encode(sec::Psid(256)), (B{0x02, 0x01, 0x00}));
  EXPECT_EQ(oer::encode(sec::Integer(1)), (B{0x01, 0x01}));
  EXPECT_EQ(oer::encode(sec::Integer(-1)), (B{0x01, 0xFF}));
  EXPECT_EQ(oer::encode(sec::Integer(128)), (B{0x02, 0x00, 0x80}));
  EXPECT_EQ(oer::decode<sec::Integer>(B{0x02, 0xFF, 0x7F}).value, -129);
  EXPECT_EQ(oer::decode<sec::Psid>(B{0x02, 0x01, 0x00}).value, 256);
  EXPECT_THROW(oer::encode(uper::Int<0, 255>(256)), uper::EncodeError);
  EXPECT_THROW(oer::encode(sec::Psid(-1)), uper::EncodeError);
  EXPECT_THROW((oer::decode<uper::Int<3, 3>>(B{0x04})), uper::DecodeError) << "a single-value constraint";
}

TEST(Oer, StringsOfAFixedSizeHaveNoLengthTheOthersDo) {
  EXPECT_EQ(oer::encode(sec::HashedId3{{1, 2, 3}}), (B{1, 2, 3}));
  EXPECT_EQ(oer::encode(sec::Opaque{{1, 2, 3}}), (B{3, 1, 2, 3}));
  B long_form = oer::encode(sec::Opaque{big(200)});
  ASSERT_EQ(long_form.size(), 202u);
  EXPECT_EQ(long_form[0], 0x81);
  EXPECT_EQ(long_form[1], 200);
  EXPECT_EQ(oer::decode<sec::Opaque>(long_form).bytes, big(200));
  uper::Bits<0, 16> three;
  three.bits = {true, false, true};
  EXPECT_EQ(oer::encode(three), (B{0x02, 0x05, 0xA0})) << "length, unused bits, the bits";
  EXPECT_EQ((oer::decode<uper::Bits<0, 16>>(B{0x02, 0x05, 0xA0}).bits), three.bits);
  uper::Bits<8, 8> eight;
  eight.bits[0] = true;
  EXPECT_EQ(oer::encode(eight), (B{0x80}));
  EXPECT_EQ(oer::encode(uper::IA5<0, 255>{"ab"}), (B{2, 'a', 'b'}));
  EXPECT_THROW(oer::encode(uper::Octets<8, 8>{{1}}), uper::EncodeError);
}

TEST(Oer, SequencesHaveAPreambleChoicesATagSequenceOfsAQuantity) {
  Seq s;
  s.a = 7;
  s.b = 9;
  // preamble: extension 0, b present 1, c absent 0 -> 010 padded: 0x40
  EXPECT_EQ(oer::encode(s), (B{0x40, 7, 9}));
  s.c = true;
  EXPECT_EQ(oer::encode(s), (B{0x60, 7, 9, 0xFF}));
  const Seq back = oer::decode<Seq>(B{0x60, 7, 9, 0xFF});
  EXPECT_EQ(back.a, 7);
  EXPECT_EQ(*back.b, 9);
  EXPECT_TRUE(*back.c);
  Three t;
  t.value.emplace<2>(uper::Octets<2, 2>{{5, 6}});
  EXPECT_EQ(oer::encode(t), (B{0x82, 5, 6}));
  t.value.emplace<1>();
  EXPECT_EQ(oer::encode(t), (B{0x81}));
  uper::SeqOf<uper::Int<0, 255>, 0, 300> list;
  list.items = {1, 2};
  EXPECT_EQ(oer::encode(list), (B{0x01, 0x02, 1, 2}));
  list.items.assign(300, 0);
  const B q = oer::encode(list);
  EXPECT_EQ(B(q.begin(), q.begin() + 3), (B{0x02, 0x01, 0x2C}));
  // an extension addition of a newer sender is skipped: bitmap (1 bit), then its open type
  const Seq ext = oer::decode<Seq>(B{0xC0, 7, 9, 0x02, 0x07, 0x80, 0x02, 0xAA, 0xBB});
  EXPECT_EQ(ext.a, 7);
  EXPECT_EQ(*ext.b, 9);
}

TEST(Oer, ADefaultIsLeftOutAndReadBack) {
  sec::PsidGroupPermissions p;
  p.subjectPermissions.value.emplace<1>();  // all
  p.minChainLength = sec::Integer(1);       // its default: not sent
  p.eeType = sec::EeTypeDefault::value();
  EXPECT_EQ(oer::encode(p), (B{0x00, 0x81}));
  p.minChainLength = sec::Integer(2);
  EXPECT_EQ(oer::encode(p), (B{0x80, 0x81, 0x01, 0x02}));
  const sec::PsidGroupPermissions back = oer::decode<sec::PsidGroupPermissions>(B{0x00, 0x81});
  EXPECT_FALSE(back.minChainLength.has_value());
  EXPECT_EQ(back.minChainLength.get().value, 1);
  EXPECT_EQ(back.chainLengthRange.get().value, 0);
  EXPECT_EQ(back.eeType.get().bits, sec::EeTypeDefault::value().bits);
}

TEST(Oer, WhatIsNotCanonicalOrBeyondTheFrameIsRefused) {
  EXPECT_THROW(oer::decode<bool>(B{0x01}), uper::DecodeError) << "COER: 0xFF only";
  EXPECT_THROW(oer::decode<sec::Opaque>(B{0x81, 0x05, 1, 2, 3, 4, 5}), uper::DecodeError) << "long form below 128";
  EXPECT_THROW(oer::decode<Seq>(B{0x41, 7, 9}), uper::DecodeError) << "preamble padding not zero";
  EXPECT_THROW((oer::decode<uper::Int<0, 255>>(B{1, 2})), uper::DecodeError) << "trailing octets";
  EXPECT_THROW(oer::decode<sec::Opaque>(B{0x84, 0x7F, 0xFF, 0xFF, 0xFF}), uper::DecodeError) << "a hostile length";
  EXPECT_THROW((oer::decode<uper::SeqOf<sec::Opaque, 0, 1000000>>(B{0x04, 0x7F, 0xFF, 0xFF, 0xFF})), uper::DecodeError)
      << "a count beyond the frame allocates nothing";
  EXPECT_THROW(oer::decode<Three>(B{0x83}), uper::DecodeError) << "an alternative it does not know";
  EXPECT_THROW(oer::decode<Three>(B{0x02}), uper::DecodeError) << "not context-specific";
  sec::Certificate c;
  c.toBeSigned.region.emplace();
  EXPECT_THROW(oer::encode(c), uper::EncodeError) << "what the stack does not describe is never sent";
}

TEST(Oer, RandomSecuredDataAndCertificatesRoundTrip) {
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    const auto d = uper::random<sec::Ieee1609Dot2Data>(seed);
    const B b = oer::encode(d);
    const auto back = oer::decode<sec::Ieee1609Dot2Data>(b);
    ASSERT_EQ(uper::toJer(back), uper::toJer(d)) << seed;
    ASSERT_EQ(oer::encode(back), b) << seed;
    const auto c = uper::random<sec::Certificate>(seed);
    const B cb = oer::encode(c);
    ASSERT_EQ(oer::encode(oer::decode<sec::Certificate>(cb)), cb) << seed;
    std::size_t used = 0;
    B more = cb;
    more.push_back(0x00);
    oer::decode<sec::Certificate>(more.data(), more.size(), &used);
    ASSERT_EQ(used, cb.size()) << "a certificate read from the front of a longer frame";
  }
}
