// Signed messages end to end (include/coopdrive/v2x/sec/secured.hpp): a PKI of the test's own
// (root CA, authorization authority, tickets for an RSU and an AV), a signer, a verifier with
// its trust store; every kind of forgery is dropped under its reason, genuine messages pass,
// a ticket's chain is verified once and then known by its digest.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <unistd.h>

#include "coopdrive/v2x/oer.hpp"
#include "coopdrive/v2x/sec/secured.hpp"

using namespace coopdrive::v2x;
using namespace coopdrive::v2x::sec;

namespace {
constexpr double kUtc0 = 0.0;
const std::int64_t kStart = time32(0.0, kUtc0) - 3600;  // valid from an hour before the run

struct Pki {
  EcKey root_key = EcKey::generate(), aa_key = EcKey::generate();
  EcKey rsu_key = EcKey::generate(), av_key = EcKey::generate();
  Certificate root, aa, rsu, av;
  explicit Pki(std::vector<std::int64_t> aa_may = {psid::kCam, psid::kSpatem, psid::kMapem}, int av_hours = 48) {
    root = issue({"root.test", kStart, 24 * 365, {}, {}, true}, root_key.publicKey(), nullptr, root_key);
    aa = issue({"aa.test", kStart, 24 * 90, {}, aa_may, false}, aa_key.publicKey(), &root, root_key);
    rsu = issue({"rsu", kStart, 48, {psid::kSpatem, psid::kMapem}, {}, false}, rsu_key.publicKey(), &aa, aa_key);
    av = issue({"av1", kStart, av_hours, {psid::kCam}, {}, false}, av_key.publicKey(), &aa, aa_key);
  }
  Verifier verifier() const { return Verifier({root}, {aa}, {2.0, 10.0, kUtc0}); }
};
std::vector<std::uint8_t> cam(std::uint8_t n = 1) { return {2, 2, 0, 0, 7, 0xd0, n, 2, 3}; }
Verdict check(Verifier& v, const std::vector<std::uint8_t>& m, double now) { return v.verify(m.data(), m.size(), now).verdict; }
}  // namespace

TEST(SecSecured, AGenuineMessagePassesAndItsTicketIsThenKnownByDigest) {
  Pki p;
  Signer s(p.av, std::move(p.av_key), {1.0, kUtc0});
  Verifier v = p.verifier();
  const auto first = s.sign(cam(1), psid::kCam, 10.0);
  const Verified r = v.verify(first.data(), first.size(), 10.0);
  ASSERT_EQ(r.verdict, Verdict::kOk) << toString(r.verdict);
  EXPECT_EQ(r.payload, cam(1));
  EXPECT_EQ(r.psid, psid::kCam);
  EXPECT_EQ(r.signer_name, "av1");
  EXPECT_EQ(r.signer.bytes, hashedId8(p.av).bytes);
  // the next ones by digest (once a second the ticket again): one ECDSA verification each
  const std::uint64_t before = v.ecdsaVerifications();
  int by_digest = 0;
  for (int k = 1; k <= 20; ++k) {
    const auto m = s.sign(cam(static_cast<std::uint8_t>(k)), psid::kCam, 10.0 + 0.1 * k);
    const auto d = oer::decode<Ieee1609Dot2Data>(m);
    by_digest += std::get<1>(d.content.value).signer.value.index() == 0;
    EXPECT_EQ(check(v, m, 10.0 + 0.1 * k), Verdict::kOk) << k;
  }
  EXPECT_EQ(by_digest, 18) << "the ticket itself at 11.0 and 12.0";
  EXPECT_EQ(v.ecdsaVerifications() - before, 20u) << "the chain is not verified again";
  EXPECT_EQ(v.ticketsKnown(), 1u);
  // a receiver that missed the message with the ticket: unknown signer until the next one
  Verifier late = p.verifier();
  const auto d1 = s.sign(cam(), psid::kCam, 12.5);
  EXPECT_EQ(check(late, d1, 12.5), Verdict::kUnknownSigner);
  EXPECT_EQ(check(late, s.sign(cam(), psid::kCam, 13.0), 13.0), Verdict::kOk);
  EXPECT_EQ(check(late, s.sign(cam(), psid::kCam, 13.1), 13.1), Verdict::kOk);
}

TEST(SecSecured, EveryForgeryIsDroppedUnderItsReason) {
  Pki p;
  Pki stranger;  // another root: an unknown certificate
  Signer av(p.av, std::move(p.av_key), {0.0, kUtc0});  // the ticket in every message
  Signer rsu(p.rsu, std::move(p.rsu_key), {0.0, kUtc0});
  Signer other(stranger.av, std::move(stranger.av_key), {0.0, kUtc0});
  Verifier v = p.verifier();
  EXPECT_EQ(check(v, rsu.sign(cam(), psid::kSpatem, 5.0), 5.0), Verdict::kOk);
  EXPECT_EQ(check(v, other.sign(cam(), psid::kCam, 5.0), 5.0), Verdict::kUntrusted) << "an unknown certificate";
  EXPECT_EQ(check(v, av.sign(cam(), psid::kSpatem, 5.0), 5.0), Verdict::kNotPermitted) << "an AV sending SPATEM";
  const auto genuine = rsu.sign(cam(), psid::kSpatem, 6.0);
  EXPECT_EQ(check(v, genuine, 6.0), Verdict::kOk);
  EXPECT_EQ(check(v, genuine, 6.2), Verdict::kReplay) << "a replayed genuine SPATEM";
  EXPECT_EQ(check(v, rsu.sign(cam(), psid::kSpatem, 7.0), 9.5), Verdict::kStale) << "2.5 s old";
  EXPECT_EQ(check(v, rsu.sign(cam(), psid::kSpatem, 12.0), 9.5), Verdict::kStale) << "2.5 s ahead";
  // the ticket it carries changed (its name): its chain no longer verifies
  auto forged = oer::decode<Ieee1609Dot2Data>(rsu.sign(cam(), psid::kSpatem, 12.5));
  Verifier fresh = p.verifier();
  std::get<1>(std::get<1>(std::get<1>(forged.content.value).signer.value).items[0].toBeSigned.id.value).text = "rsv";
  EXPECT_EQ(check(fresh, oer::encode(forged), 12.5), Verdict::kUntrusted);
  // the payload itself changed, structure intact
  auto d = oer::decode<Ieee1609Dot2Data>(rsu.sign(cam(), psid::kSpatem, 13.0));
  std::get<0>(std::get<1>(d.content.value).tbsData.payload.data->content.value).bytes[0] ^= 1;
  EXPECT_EQ(check(v, oer::encode(d), 13.0), Verdict::kBadSignature);
  const std::vector<std::uint8_t> garbage = {0x03, 0x81, 0x00, 0x01};
  EXPECT_EQ(check(v, garbage, 8.0), Verdict::kMalformed);
  Ieee1609Dot2Data plain;
  plain.content.value.emplace<0>(Opaque{cam()});
  EXPECT_EQ(check(v, oer::encode(plain), 8.0), Verdict::kUnsigned);
  EXPECT_EQ(v.count(Verdict::kOk), 2u);
  EXPECT_EQ(v.count(Verdict::kReplay), 1u);
  EXPECT_EQ(v.count(Verdict::kStale), 2u);
}

TEST(SecSecured, ChainsAreCheckedForValidityAndTheIssuersPermissions) {
  {
    Pki p({psid::kCam}, 1);  // an AV ticket of one hour, from an hour before the run: over at 0 s
    Signer av(p.av, std::move(p.av_key), {0.0, kUtc0});
    Verifier v = p.verifier();
    EXPECT_EQ(check(v, av.sign(cam(), psid::kCam, 5.0), 5.0), Verdict::kExpired);
  }
  {
    Pki p({psid::kSpatem, psid::kMapem});  // an AA that may not issue CAM tickets
    Signer av(p.av, std::move(p.av_key), {0.0, kUtc0});
    Verifier v = p.verifier();
    EXPECT_EQ(check(v, av.sign(cam(), psid::kCam, 5.0), 5.0), Verdict::kNotPermitted);
  }
  Pki p;
  EXPECT_THROW(Verifier({p.aa}, {}, {}), std::invalid_argument) << "a root that is not self-signed";
  EXPECT_THROW(Verifier({p.root}, {p.av}, {}), std::invalid_argument) << "an authority not issued by a root";
  Pki q;
  EXPECT_THROW(Signer(p.av, std::move(q.av_key), {}), std::invalid_argument) << "a key that is not the ticket's";
}

// A mutated frame never throws, and one that verifies says what the genuine one said: a bit flip
// that turns r from x-only into compressed-y-0 / -1 (the same x of R, both of 1609.2's forms)
// re-encodes the signature, not the message.
TEST(SecSecured, HostileFramesNeverThrow) {
  Pki p;
  Signer rsu(p.rsu, std::move(p.rsu_key), {0.0, kUtc0});
  Verifier v = p.verifier();
  const auto good = rsu.sign(cam(), psid::kSpatem, 3.0);
  std::mt19937 rng(5);
  int ok = 0;
  for (int i = 0; i < 3000; ++i) {
    auto m = good;
    const int n = 1 + static_cast<int>(rng() % 3);
    for (int k = 0; k < n; ++k) m[rng() % m.size()] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
    if (rng() % 4 == 0) m.resize(rng() % m.size());
    Verifier fresh = p.verifier();  // each on its own: no replay verdict between them
    Verified r;
    ASSERT_NO_THROW(r = fresh.verify(m.data(), m.size(), 3.0));
    if (r.verdict == Verdict::kOk) {
      ++ok;
      const auto a = oer::decode<Ieee1609Dot2Data>(m), b = oer::decode<Ieee1609Dot2Data>(good);
      EXPECT_EQ(oer::encode(std::get<1>(a.content.value).tbsData), oer::encode(std::get<1>(b.content.value).tbsData));
      EXPECT_EQ(r.payload, cam());
    }
  }
  EXPECT_LT(ok, 30) << "only the signature's form may change";
}

TEST(SecSecured, APkiFolderGivesTheTrustStoreAndTheSigners) {
  char tmpl[] = "/tmp/coopdrive_pki_XXXXXX";
  const std::string dir = mkdtemp(tmpl);
  Pki p;
  auto write = [&](const std::string& name, const Certificate& c) {
    const auto b = oer::encode(c);
    std::ofstream(dir + "/" + name, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
  };
  write("root.cert", p.root);
  write("aa.cert", p.aa);
  write("av1.cert", p.av);
  p.av_key.writePem(dir + "/av1.key.pem");
  std::ofstream(dir + "/trust.txt") << "# test\nroot root.cert\nauthority aa.cert\n";
  const TrustStore t = readTrustStore(dir);
  ASSERT_EQ(t.roots.size(), 1u);
  ASSERT_EQ(t.authorities.size(), 1u);
  Verifier v(t.roots, t.authorities, {2.0, 10.0, kUtc0});
  Signer s = signerOf(dir, "av1", {1.0, kUtc0});
  EXPECT_EQ(check(v, s.sign(cam(), psid::kCam, 1.0), 1.0), Verdict::kOk);
  std::ofstream(dir + "/trust.txt") << "root ../etc/passwd\n";
  EXPECT_THROW(readTrustStore(dir), std::invalid_argument);
  std::ofstream(dir + "/trust.txt") << "root root.cert extra\n";
  EXPECT_THROW(readTrustStore(dir), std::invalid_argument);
  std::ofstream(dir + "/bad.cert") << "xx";
  std::ofstream(dir + "/trust.txt") << "root bad.cert\n";
  try {
    readTrustStore(dir);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bad.cert"), std::string::npos) << e.what();
  }
  EXPECT_THROW(signerOf(dir, "av9", {}), std::invalid_argument);
  for (const char* f : {"root.cert", "aa.cert", "av1.cert", "av1.key.pem", "trust.txt", "bad.cert"})
    std::remove((dir + "/" + f).c_str());
  rmdir(dir.c_str());
}
