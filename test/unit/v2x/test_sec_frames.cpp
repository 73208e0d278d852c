// Signed GeoNetworking frames (include/coopdrive/v2x/sec/secured_frames.hpp) and a run's PKI
// folder (sec/pki.hpp): a frame signed for its message's ITS-AID verifies back to the very
// frame; one signed for another ITS-AID than it carries, an unsigned one with security on,
// garbage: dropped under their reasons; with security off everything passes as it came. The
// PKI is made once however many processes of a run ask for it at once, and reused after.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>
#include <sys/wait.h>
#include <unistd.h>

#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/its/cam.hpp"
#include "coopdrive/v2x/its/lam.hpp"
#include "coopdrive/v2x/its/mapem.hpp"
#include "coopdrive/v2x/its/maven.hpp"
#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/uper.hpp"
#include "coopdrive/v2x/oer.hpp"
#include "coopdrive/v2x/sec/pki.hpp"
#include "coopdrive/v2x/sec/secured_frames.hpp"

using namespace coopdrive::v2x;
using namespace coopdrive::v2x::sec;
namespace fs = std::filesystem;

namespace {
constexpr double kUtc0 = 0.0;
const std::int64_t kStart = time32(0.0, kUtc0) - 3600;

struct Pki {
  EcKey root_key = EcKey::generate(), aa_key = EcKey::generate();
  Certificate root, aa;
  Pki() {
    root = issue({"root.test", kStart, 48, {}, {}, true}, root_key.publicKey(), nullptr, root_key);
    aa = issue({"aa.test", kStart, 48, {}, {psid::kCam, psid::kSpatem, psid::kMapem, psid::kMaven, psid::kMavenLam}, false},
               aa_key.publicKey(), &root, root_key);
  }
  Signer signer(const std::string& name, std::vector<std::int64_t> app) const {
    EcKey k = EcKey::generate();
    Certificate c = issue({name, kStart, 48, std::move(app), {}, false}, k.publicKey(), &aa, aa_key);
    return Signer(std::move(c), std::move(k), {1.0, kUtc0});
  }
  FrameVerifier verifier(bool require = true) const { return FrameVerifier(Verifier({root}, {aa}, {2.0, 10.0, kUtc0}), require); }
};

std::vector<std::uint8_t> frame(std::uint16_t port, std::uint8_t n = 1) {
  gn::Frame f;
  f.destination_port = port;
  f.source.address.mid = 1000;
  f.source.latitude = 444949000;
  f.source.longitude = 113426000;
  f.payload = {2, 4, 0, 0, 3, 0xe8, n, 7, 7, 7};
  return gn::encode(f);
}

fs::path tempDir(const std::string& what) {
  const fs::path d = fs::temp_directory_path() /
                     ("coopdrive_sec_frames_" + std::to_string(::getpid()) + "_" + what);
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(SecFrames, PsidByBtpPort) {
  EXPECT_EQ(psidOfPort(gn::port::kCam), psid::kCam);
  EXPECT_EQ(psidOfPort(gn::port::kSpatem), psid::kSpatem);
  EXPECT_EQ(psidOfPort(gn::port::kMapem), psid::kMapem);
  EXPECT_EQ(psidOfPort(gn::port::kMavenLam), psid::kMavenLam) << "the RSU's alone: an AV may not sign a LAM";
  EXPECT_EQ(psidOfPort(gn::port::kMavenAwareness), psid::kMaven);
  EXPECT_EQ(psidOfPort(gn::port::kMavenPlatoon), psid::kMaven);
  EXPECT_EQ(psidOfPort(2999), -1) << "a port the stack does not send on";
}

TEST(SecFrames, ASignedFrameOpensToTheVeryFrameWithItsSigner) {
  Pki p;
  Signer rsu = p.signer("rsu", {psid::kSpatem, psid::kMapem});
  Signer av = p.signer("av1", {psid::kCam});
  FrameVerifier v = p.verifier();
  for (const auto& [port, signer] : {std::pair<std::uint16_t, Signer*>{gn::port::kSpatem, &rsu},
                                     {gn::port::kMapem, &rsu}, {gn::port::kCam, &av}}) {
    const std::vector<std::uint8_t> plain = frame(port);
    const std::vector<std::uint8_t> s = signFrame(*signer, plain, 10.0);
    EXPECT_EQ(s[0] & 15, 2) << "basic header: next header secured";
    EXPECT_GT(s.size(), plain.size() + 64);
    const OpenedFrame o = v.open(s.data(), s.size(), 10.5);
    ASSERT_EQ(o.verdict, Verdict::kOk) << toString(o.verdict);
    EXPECT_TRUE(o.was_secured);
    EXPECT_EQ(o.frame, plain);
    EXPECT_EQ(o.psid, psidOfPort(port));
    EXPECT_EQ(o.signer, signerLabel(signer == &rsu ? "rsu" : "av1", signer->digest()));
  }
  EXPECT_EQ(v.count(Verdict::kOk), 3u);
}

TEST(SecFrames, ACamCarriesItsGenerationLocationOthersDoNot) {
  Pki p;
  Signer av = p.signer("av1", {psid::kCam, psid::kMaven});
  for (const std::uint16_t port : {gn::port::kCam, gn::port::kMavenLam}) {
    const std::vector<std::uint8_t> s = signFrame(av, frame(port), 3.0);
    const auto d = oer::decode<Ieee1609Dot2Data>(*gn::securedPart(s.data(), s.size()));
    const HeaderInfo& h = std::get<1>(d.content.value).tbsData.headerInfo;
    ASSERT_TRUE(h.generationTime);
    EXPECT_EQ(h.generationTime->value, time64(3.0, kUtc0));
    if (port == gn::port::kCam) {
      ASSERT_TRUE(h.generationLocation);
      EXPECT_EQ(h.generationLocation->latitude.value, 444949000);
      EXPECT_EQ(h.generationLocation->longitude.value, 113426000);
    } else {
      EXPECT_FALSE(h.generationLocation);
    }
  }
}

TEST(SecFrames, AFrameSignedForAnotherPsidThanItCarriesIsDropped) {
  // An AV's ticket may sign CAMs: a SPATEM inside a packet it signed as a CAM passes the
  // ticket's permission check, and must still not pass.
  Pki p;
  Signer av = p.signer("av1", {psid::kCam});
  FrameVerifier v = p.verifier();
  const std::vector<std::uint8_t> spatem = frame(gn::port::kSpatem);
  const std::vector<std::uint8_t> s =
      gn::secure(spatem, [&](const std::vector<std::uint8_t>& inner) { return av.sign(inner, psid::kCam, 5.0); });
  const OpenedFrame o = v.open(s.data(), s.size(), 5.0);
  EXPECT_EQ(o.verdict, Verdict::kPsidMismatch);
  EXPECT_TRUE(o.frame.empty());
  EXPECT_NE(o.signer.find("av1 "), std::string::npos) << "the signer is named: " << o.signer;
  // and signed for SPATEM it is the ticket's permission that fails
  const std::vector<std::uint8_t> s2 = signFrame(av, spatem, 5.1);
  EXPECT_EQ(v.open(s2.data(), s2.size(), 5.1).verdict, Verdict::kNotPermitted);
  EXPECT_EQ(v.count(Verdict::kPsidMismatch), 1u);
  EXPECT_EQ(v.count(Verdict::kNotPermitted), 1u);
  EXPECT_EQ(v.count(Verdict::kOk), 0u);
}

TEST(SecFrames, UnsignedGarbageAndTamperedFramesAreDroppedUnderTheirReasons) {
  Pki p;
  Signer rsu = p.signer("rsu", {psid::kSpatem});
  FrameVerifier v = p.verifier();
  const std::vector<std::uint8_t> plain = frame(gn::port::kSpatem);
  EXPECT_EQ(v.open(plain.data(), plain.size(), 1.0).verdict, Verdict::kUnsigned);
  const std::vector<std::uint8_t> junk = {1, 2};
  EXPECT_EQ(v.open(junk.data(), junk.size(), 1.0).verdict, Verdict::kMalformed);
  const std::vector<std::uint8_t> with_ticket = signFrame(rsu, plain, 1.0);
  EXPECT_EQ(v.open(with_ticket.data(), with_ticket.size(), 1.0).verdict, Verdict::kOk);
  std::vector<std::uint8_t> s = signFrame(rsu, frame(gn::port::kSpatem, 2), 1.05);  // by digest
  const std::vector<std::uint8_t> msg = {2, 4, 0, 0, 3, 0xe8, 2, 7, 7, 7};  // frame()'s payload, inside
  const auto at = std::search(s.begin(), s.end(), msg.begin(), msg.end());
  ASSERT_NE(at, s.end());
  at[6] ^= 0x01;
  EXPECT_EQ(v.open(s.data(), s.size(), 1.05).verdict, Verdict::kBadSignature);
  // 2000 random mutations of a signed frame: never a throw, never kOk for a changed frame
  std::mt19937 rng(7);
  const std::vector<std::uint8_t> good = signFrame(rsu, frame(gn::port::kSpatem, 9), 2.0);
  int ok = 0;
  for (int i = 0; i < 2000; ++i) {
    std::vector<std::uint8_t> m = good;
    const std::size_t at = 1 + rng() % (m.size() - 1);  // not the basic header's first octet
    m[at] ^= static_cast<std::uint8_t>(1 + rng() % 255);
    if (at < 4) continue;  // lifetime / hop limit of the basic header are not signed (as in ETSI)
    const OpenedFrame o = v.open(m.data(), m.size(), 2.0);
    ok += o.verdict == Verdict::kOk;
  }
  EXPECT_EQ(ok, 0);
}

TEST(SecFrames, WithSecurityOffEverythingPassesAsItCame) {
  Pki p;
  Signer rsu = p.signer("rsu", {psid::kSpatem});
  FrameVerifier v = p.verifier(false);
  const std::vector<std::uint8_t> plain = frame(gn::port::kSpatem);
  OpenedFrame o = v.open(plain.data(), plain.size(), 1.0);
  EXPECT_EQ(o.verdict, Verdict::kOk);
  EXPECT_EQ(o.frame, plain);
  EXPECT_FALSE(o.was_secured);
  const std::vector<std::uint8_t> s = signFrame(rsu, plain, 1.0);
  o = v.open(s.data(), s.size(), 500.0);  // not verified: not even its age
  EXPECT_EQ(o.verdict, Verdict::kOk);
  EXPECT_EQ(o.frame, plain);
  EXPECT_TRUE(o.was_secured);
  EXPECT_EQ(v.unverified(), 1u);
  EXPECT_EQ(v.verifier().ecdsaVerifications(), 0u);
}

TEST(SecFrames, ThePkiIsMadeOnceAndReusedAndNamesAMissingStation) {
  const fs::path d = tempDir("once");
  const PkiSpec spec{{{"rsu", true}, {"av1", false}, {"av2", false}}, 48, kUtc0};
  EXPECT_TRUE(ensurePki(d.string(), spec));
  for (const char* f : {"trust.txt", "root.cert", "aa.cert", "rsu.cert", "rsu.key.pem", "av1.cert", "av2.key.pem"})
    EXPECT_TRUE(fs::exists(d / f)) << f;
  EXPECT_EQ(fs::status(d / "av1.key.pem").permissions() & fs::perms::others_read, fs::perms::none);
  const Certificate root = readCertificate((d / "root.cert").string());
  EXPECT_FALSE(ensurePki(d.string(), spec)) << "reused";
  EXPECT_EQ(oer::encode(readCertificate((d / "root.cert").string())), oer::encode(root));
  // the tickets verify against the folder's trust store with the permissions of their kind
  const TrustStore t = readTrustStore(d.string());
  FrameVerifier v(Verifier(t.roots, t.authorities, {2.0, 10.0, kUtc0}), true);
  Signer rsu = signerOf(d.string(), "rsu", {1.0, kUtc0});
  Signer av = signerOf(d.string(), "av2", {1.0, kUtc0});
  const auto a = signFrame(rsu, frame(gn::port::kSpatem), 1.0), b = signFrame(av, frame(gn::port::kCam), 1.0),
             c = signFrame(av, frame(gn::port::kSpatem), 1.1);
  EXPECT_EQ(v.open(a.data(), a.size(), 1.0).verdict, Verdict::kOk);
  EXPECT_EQ(v.open(b.data(), b.size(), 1.0).verdict, Verdict::kOk);
  EXPECT_EQ(v.open(c.data(), c.size(), 1.1).verdict, Verdict::kNotPermitted) << "an AV may not sign SPATEM";
  // a station the PKI has no ticket for (a PKI made for another scenario): issued by its AA
  EXPECT_FALSE(ensurePki(d.string(), {{{"rsu", true}, {"av9", false}}, 48, kUtc0}));
  Signer av9 = signerOf(d.string(), "av9", {1.0, kUtc0});
  const auto e = signFrame(av9, frame(gn::port::kCam), 1.2);
  EXPECT_EQ(v.open(e.data(), e.size(), 1.2).verdict, Verdict::kOk);
  EXPECT_EQ(oer::encode(readCertificate((d / "root.cert").string())), oer::encode(root)) << "the same root";
  // without its AA's key it cannot: named
  fs::remove(d / "aa.key.pem");
  try {
    ensurePki(d.string(), {{{"rsu", true}, {"av10", false}}, 48, kUtc0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("av10"), std::string::npos) << e.what();
  }
  // a folder whose parent does not exist yet, named with a trailing slash
  const fs::path deep = d / "a" / "b" / "pki";
  EXPECT_TRUE(ensurePki(deep.string() + "/", spec));
  EXPECT_TRUE(fs::exists(deep / "trust.txt"));
  EXPECT_THROW(makePki(d.string(), spec), std::invalid_argument) << "a folder with a PKI is not overwritten";
  EXPECT_THROW(makePki((d / "x").string(), {{{"aa", false}}, 48, kUtc0}), std::invalid_argument);
  fs::remove_all(d);
}

TEST(SecFrames, ProcessesOfARunAskingAtOnceGetOnePki) {
  // Six processes (fork), as a run's nodes start: one makes it, the others use it; then six
  // more at once, each asking for a ticket the PKI does not have: each issued once.
  const fs::path d = tempDir("race");
  auto race = [&](auto&& ask) {
    std::vector<pid_t> kids;
    for (int i = 0; i < 6; ++i) {
      const pid_t pid = ::fork();
      if (pid == 0) {
        int rc = 1;
        try {
          rc = ask(i) ? 10 : 0;
        } catch (...) {
        }
        ::_exit(rc);
      }
      kids.push_back(pid);
    }
    int made = 0, failed = 0;
    for (pid_t k : kids) {
      int status = 0;
      ::waitpid(k, &status, 0);
      const int rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      made += rc == 10;
      failed += rc != 10 && rc != 0;
    }
    return std::make_pair(made, failed);
  };
  const PkiSpec spec{{{"rsu", true}, {"av1", false}}, 48, kUtc0};
  const auto [made, failed] = race([&](int) { return ensurePki(d.string(), spec); });
  EXPECT_EQ(made, 1);
  EXPECT_EQ(failed, 0);
  const std::string av1_key = [&] {
    std::ifstream f(d / "av1.key.pem");
    return std::string(std::istreambuf_iterator<char>(f), {});
  }();
  const auto [made2, failed2] = race([&](int i) {
    ensurePki(d.string(), {{{"rsu", true}, {"av1", false}, {"av7", false}, {"av" + std::to_string(20 + i), false}}, 48, kUtc0});
    return false;
  });
  EXPECT_EQ(failed2, 0);
  for (const char* n : {"av7", "av20", "av25"}) EXPECT_NO_THROW(signerOf(d.string(), n, {1.0, kUtc0})) << n;
  std::ifstream f(d / "av1.key.pem");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(f), {}), av1_key) << "an existing ticket is never issued again";
  // nothing left beside it, and the one in place is whole
  int beside = 0;
  for (const auto& e : fs::directory_iterator(d.parent_path()))
    beside += e.path().filename().string().rfind(d.filename().string() + ".tmp", 0) == 0;
  EXPECT_EQ(beside, 0);
  EXPECT_NO_THROW(readTrustStore(d.string()));
  EXPECT_NO_THROW(signerOf(d.string(), "av1", {1.0, kUtc0}));
  fs::remove_all(d);
}

TEST(SecFrames, GenerationTimeIsTaiSince2004) {
  // 2026-01-01T00:00:00Z is 694310400 s of UTC after 2004-01-01T00:00:00Z, and 5 leap seconds
  // more of TAI (IEEE 1609.2 Time64 / Time32)
  EXPECT_EQ(time64(0.0, 0.0), 694310405000000LL);
  EXPECT_EQ(time32(0.0, 0.0), 694310405LL);
  EXPECT_EQ(time64(2.5, 1800.0), (694310405LL + 1802) * 1000000LL + 500000LL);
}

TEST(SecFrames, ATicketSpeaksForItsOwnStationOnly) {
  Pki p;
  Signer av1 = p.signer("av1", {psid::kCam});
  Signer rsu = p.signer("rsu", {psid::kSpatem});
  FrameVerifier v = p.verifier();
  v.bindStations({{"rsu", 1000}, {"av1", 2000}, {"av2", 2001}});
  auto withStation = [](std::uint16_t port, std::uint32_t station) {
    gn::Frame f = gn::decode(frame(port));
    f.payload = {2, 2, static_cast<std::uint8_t>(station >> 24), static_cast<std::uint8_t>(station >> 16),
                 static_cast<std::uint8_t>(station >> 8), static_cast<std::uint8_t>(station), 9, 9};
    return gn::encode(f);
  };
  const auto own = signFrame(av1, withStation(gn::port::kCam, 2000), 1.0);
  EXPECT_EQ(v.open(own.data(), own.size(), 1.0).verdict, Verdict::kOk);
  const auto other = signFrame(av1, withStation(gn::port::kCam, 2001), 1.1);  // av1 speaking as av2
  EXPECT_EQ(v.open(other.data(), other.size(), 1.1).verdict, Verdict::kStationMismatch);
  const auto as_rsu = signFrame(rsu, withStation(gn::port::kSpatem, 2000), 1.2);  // the RSU as av1
  EXPECT_EQ(v.open(as_rsu.data(), as_rsu.size(), 1.2).verdict, Verdict::kStationMismatch);
  const auto rsu_own = signFrame(rsu, withStation(gn::port::kSpatem, 1000), 1.3);
  EXPECT_EQ(v.open(rsu_own.data(), rsu_own.size(), 1.3).verdict, Verdict::kOk);
  Signer stranger = p.signer("av9", {psid::kCam});  // a ticket of the trust store for no station of the run
  const auto s = signFrame(stranger, withStation(gn::port::kCam, 2000), 1.4);
  EXPECT_EQ(v.open(s.data(), s.size(), 1.4).verdict, Verdict::kStationMismatch);
  EXPECT_EQ(v.count(Verdict::kStationMismatch), 3u);
}

TEST(SecFrames, TheStationIsReadFromEachMessageTypesOwnHeader) {
  // Random messages of each type the stack sends (an extensible one has its extension bit before
  // the ItsPduHeader): each verifies when it carries its ticket's station, not with another.
  Pki p;
  Signer rsu = p.signer("rsu", {psid::kSpatem, psid::kMapem, psid::kMavenLam});
  Signer av = p.signer("av1", {psid::kCam, psid::kMaven});
  FrameVerifier v = p.verifier();
  v.bindStations({{"rsu", 1000}, {"av1", 2000}});
  double t = 1.0;
  auto check = [&](Signer& s, std::uint16_t port, auto message, std::uint32_t own) {
    for (const std::uint32_t station : {own, own + 7}) {
      message.header.stationID = station;
      gn::Frame f = gn::decode(frame(port));
      f.payload = uper::encode(message);
      t += 0.01;
      const auto x = signFrame(s, gn::encode(f), t);
      EXPECT_EQ(v.open(x.data(), x.size(), t).verdict, station == own ? Verdict::kOk : Verdict::kStationMismatch)
          << port << " station " << station;
    }
  };
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    check(av, gn::port::kCam, uper::random<its::Cam>(seed), 2000);
    check(av, gn::port::kMavenAwareness, uper::random<its::MavenAwareness>(seed), 2000);
    check(av, gn::port::kMavenPlatoon, uper::random<its::MavenPlatoon>(seed), 2000);
    check(rsu, gn::port::kSpatem, uper::random<its::Spatem>(seed), 1000);
    check(rsu, gn::port::kMapem, uper::random<its::Mapem>(seed), 1000);
    check(rsu, gn::port::kMavenLam, uper::random<its::Lam>(seed), 1000);
  }
}

TEST(SecFrames, AnAvTicketMayNotSignALam) {
  Pki p;
  Signer av = p.signer("av1", {psid::kCam, psid::kMaven});  // as a run's AV ticket
  FrameVerifier v = p.verifier();
  const auto lam = signFrame(av, frame(gn::port::kMavenLam), 1.0);
  EXPECT_EQ(v.open(lam.data(), lam.size(), 1.0).verdict, Verdict::kNotPermitted);
  // nor pass a LAM off as one of MAVEN's AV messages
  const auto as_maven = gn::secure(frame(gn::port::kMavenLam), [&](const std::vector<std::uint8_t>& inner) {
    return av.sign(inner, psid::kMaven, 1.1);
  });
  EXPECT_EQ(v.open(as_maven.data(), as_maven.size(), 1.1).verdict, Verdict::kPsidMismatch);
}
