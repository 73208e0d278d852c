// Fault injection on the V2X path (issue 11, on the ETSI messages of issue 20): the spoofing
// sender's forgeries (include/coopdrive/v2x/spoof.hpp) are GN frames with a SPATEM / LAM that
// the AV's receiver reads as valid advice contradicting the signal, and a forgery stamped in
// the future is dropped by the receiver's clock check.
#include <gtest/gtest.h>

// STL
#include <algorithm>
#include <map>
#include <memory>
#include <stdexcept>
#include <vector>

#include "coopdrive/infra/rsu_broadcast.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/sec/secured_frames.hpp"
#include "coopdrive/v2x/spoof.hpp"
#include "coopdrive/world/v2x_receiver.hpp"

using namespace coopdrive;
using namespace coopdrive::v2x;

namespace {
std::shared_ptr<const map::HdMap> grid() {
  static const auto m =
      std::make_shared<const map::HdMap>(map::HdMap::fromNetFile(std::string(COOPDRIVE_TEST_DATA_DIR) + "/grid3x3.net.xml"));
  return m;
}
std::shared_ptr<const map::Projection> plane() {
  static const auto p = std::make_shared<map::LocalTangentPlane>(map::GeoPoint{44.4949, 11.3426});
  return p;
}
constexpr double kNow = 40.0;

/// The RSU's frames for grid3x3's first signal at kNow (MAPEM, SPATEM), some of its groups red.
struct Rsu {
  std::string id;
  std::vector<std::vector<std::uint8_t>> frames;
};
Rsu rsuFrames() {
  infra::RsuLayout l;
  l.broadcast_rate = 10.0;
  for (const auto& [id, prog] : grid()->signalPrograms()) l.signals.push_back(infra::rsuSignal(*grid(), id));
  l.signals.resize(1);
  infra::RsuBroadcaster rsu(*grid(), l, std::nullopt, plane(), {});
  Rsu r{l.signals[0].id, {}};
  rsu.observe(r.id, kNow, 0, kNow + 20.0, r.frames);
  return r;
}

/// What the AV reads of the genuine frames and then of the forgeries.
struct Read {
  world::RxAdvice genuine, forged;
  std::vector<world::RxVerdict> verdicts;
};
Read readThrough(Spoofer& s) {
  const Rsu r = rsuFrames();
  world::V2xReceiver rx(grid(), plane(), {});
  Read out;
  std::vector<std::vector<std::uint8_t>> forgeries;
  for (const auto& f : r.frames) {
    rx.receive(f.data(), f.size(), kNow, 2.0, &out.genuine);
    for (auto& x : s.forge(f, kNow + 0.05)) forgeries.push_back(std::move(x));
  }
  for (const auto& f : forgeries) out.verdicts.push_back(rx.receive(f.data(), f.size(), kNow + 0.05, 2.0, &out.forged));
  return out;
}
}  // namespace

TEST(Spoof, KindsParseAndUnknownIsNamed) {
  EXPECT_EQ(parseSpoofKind("green_while_red"), SpoofKind::kGreenWhileRed);
  EXPECT_EQ(parseSpoofKind("future_stamp"), SpoofKind::kFutureStamp);
  try {
    parseSpoofKind("greenwhilered");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("greenwhilered"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("red_over"), std::string::npos);
  }
}

TEST(Spoof, GreenWhileRedForgesAValidGreen) {
  Spoofer s(SpoofKind::kGreenWhileRed);
  const Read r = readThrough(s);
  ASSERT_EQ(r.verdicts, std::vector<world::RxVerdict>{world::RxVerdict::kAccepted});
  EXPECT_EQ(s.forged(), 1u);
  int red = 0, turned = 0;
  for (std::size_t i = 0; i < r.genuine.glosa.size(); ++i) {
    const GlosaAdvice& g = r.genuine.glosa[i];
    const GlosaAdvice& f = r.forged.glosa.at(i);  // the same lanes and connections, in the same order
    EXPECT_EQ(f.ingress_lane, g.ingress_lane);
    if (g.phase != SignalPhase::kRed) {
      EXPECT_EQ(f.phase, g.phase);
      continue;
    }
    ++red;
    turned += f.phase == SignalPhase::kGreen;
    EXPECT_NEAR(f.max_end_time, kNow + 30.05, 0.11);
  }
  EXPECT_GT(red, 0);
  EXPECT_EQ(turned, red);
}

TEST(Spoof, RedOverEndsTheRedInThePast) {
  Spoofer s(SpoofKind::kRedOver);
  const Read r = readThrough(s);
  ASSERT_EQ(r.verdicts, std::vector<world::RxVerdict>{world::RxVerdict::kAccepted});
  int red = 0;
  for (const GlosaAdvice& f : r.forged.glosa) {
    if (f.phase != SignalPhase::kRed) continue;
    ++red;
    EXPECT_LT(f.max_end_time, kNow);
    EXPECT_DOUBLE_EQ(f.confidence, 1.0);
  }
  EXPECT_GT(red, 0);
}

TEST(Spoof, LamBlockedAdvisesTheNeighbourLane) {
  Spoofer s(SpoofKind::kLamBlocked);
  const Read r = readThrough(s);
  ASSERT_EQ(r.verdicts, std::vector<world::RxVerdict>{world::RxVerdict::kAccepted});
  ASSERT_FALSE(r.forged.lam.empty());
  for (const LaneAdvice& l : r.forged.lam) {
    EXPECT_NE(l.ingress_lane, l.target_lane);
    EXPECT_EQ(grid()->lane(l.ingress_lane).edge, grid()->lane(l.target_lane).edge);  // its neighbour
    EXPECT_DOUBLE_EQ(l.trigger_distance, 250.0);
  }
}

TEST(Spoof, FutureStampsAreDroppedAndCountedByTheReceiver) {
  Spoofer s(SpoofKind::kFutureStamp);
  const Read r = readThrough(s);
  EXPECT_EQ(r.verdicts, std::vector<world::RxVerdict>{world::RxVerdict::kFutureStamp});
  EXPECT_TRUE(r.forged.glosa.empty());
}

TEST(Spoof, GarbageAndOtherMessagesGiveNothing) {
  Spoofer s(SpoofKind::kGreenWhileRed);
  EXPECT_TRUE(s.forge({1, 2, 3}, kNow).empty());
  const Rsu r = rsuFrames();
  EXPECT_TRUE(s.forge(r.frames[0], kNow).empty());  // the MAPEM: learnt, nothing forged
  std::vector<std::uint8_t> cut = r.frames[1];
  cut.resize(cut.size() - 3);
  EXPECT_TRUE(s.forge(cut, kNow).empty());
  EXPECT_EQ(s.forged(), 0u);
}

// ---------------------------------------------------------------- signed (issue 22)
namespace {
const std::int64_t kStart = sec::time32(0.0, 0.0) - 3600;
/// The run's PKI: a root, an AA, the RSU's and an AV's ticket; the RSU's frames signed.
struct SignedRun {
  sec::EcKey root_key = sec::EcKey::generate(), aa_key = sec::EcKey::generate();
  sec::Certificate root, aa;
  SignedRun() {
    root = sec::issue({"root.test", kStart, 48, {}, {}, true}, root_key.publicKey(), nullptr, root_key);
    aa = sec::issue({"aa.test", kStart, 48, {}, {sec::psid::kCam, sec::psid::kSpatem, sec::psid::kMapem, sec::psid::kMaven, sec::psid::kMavenLam},
                     false}, aa_key.publicKey(), &root, root_key);
  }
  sec::Signer ticket(const std::string& name, std::vector<std::int64_t> app) const {
    sec::EcKey k = sec::EcKey::generate();
    sec::Certificate c = sec::issue({name, kStart, 48, std::move(app), {}, false}, k.publicKey(), &aa, aa_key);
    return sec::Signer(std::move(c), std::move(k), {1.0, 0.0});
  }
  sec::FrameVerifier verifier() const { return sec::FrameVerifier(sec::Verifier({root}, {aa}, {2.0, 10.0, 0.0}), true); }
};
/// The genuine frames at kNow signed by `rsu`, the forgeries of each, and what a verifying AV
/// makes of the forgeries.
struct SignedRead {
  std::vector<sec::Verdict> verdicts;
  world::RxAdvice forged;
};
SignedRead forgeSigned(Spoofer& s, sec::Signer& rsu, const SignedRun& run) {
  sec::FrameVerifier v = run.verifier();
  world::V2xReceiver rx(grid(), plane(), {});
  SignedRead out;
  world::RxAdvice genuine;
  for (const auto& f : rsuFrames().frames) {
    const auto g = sec::signFrame(rsu, f, kNow);
    const sec::OpenedFrame o = v.open(g.data(), g.size(), kNow);
    EXPECT_EQ(o.verdict, sec::Verdict::kOk);
    rx.receive(o.frame.data(), o.frame.size(), kNow, 2.0, &genuine);
    for (const auto& x : s.forge(g, kNow + 0.05)) {
      const sec::OpenedFrame q = v.open(x.data(), x.size(), kNow + 0.05);
      out.verdicts.push_back(q.verdict);
      if (q.verdict == sec::Verdict::kOk) rx.receive(q.frame.data(), q.frame.size(), kNow + 0.05, 2.0, &out.forged);
    }
  }
  return out;
}
}  // namespace

TEST(SpoofSigned, SignedKindsParse) {
  for (const char* k : {"unknown_certificate", "av_ticket_spatem", "av_ticket_lam", "replay", "rsu_key_green_while_red"})
    EXPECT_STREQ(toString(parseSpoofKind(k)), k);
  EXPECT_TRUE(needsRunKey(SpoofKind::kAvTicketSpatem));
  EXPECT_TRUE(needsRunKey(SpoofKind::kRsuKeyGreenWhileRed));
  EXPECT_TRUE(needsRunKey(SpoofKind::kAvTicketLam));
  EXPECT_FALSE(needsRunKey(SpoofKind::kUnknownCertificate));
  EXPECT_FALSE(needsRunKey(SpoofKind::kReplay));
}

TEST(SpoofSigned, AnUnsignedForgeryOfASignedRunIsDroppedAsUnsigned) {
  SignedRun run;
  sec::Signer rsu = run.ticket("rsu", {sec::psid::kSpatem, sec::psid::kMapem});
  Spoofer s(SpoofKind::kGreenWhileRed);
  const SignedRead r = forgeSigned(s, rsu, run);
  EXPECT_EQ(r.verdicts, std::vector<sec::Verdict>{sec::Verdict::kUnsigned}) << "it read the signed SPATEM and forged";
}

TEST(SpoofSigned, AForgeryWithACertificateOfItsOwnIsUntrusted) {
  SignedRun run;
  sec::Signer rsu = run.ticket("rsu", {sec::psid::kSpatem, sec::psid::kMapem});
  Spoofer s(SpoofKind::kUnknownCertificate);
  const SignedRead r = forgeSigned(s, rsu, run);
  EXPECT_EQ(r.verdicts, std::vector<sec::Verdict>{sec::Verdict::kUntrusted}) << "its first carries its ticket";
  // its next ones, by digest: a signer nobody knows
  Spoofer again(SpoofKind::kUnknownCertificate);
  sec::FrameVerifier v = run.verifier();
  const auto frames = rsuFrames().frames;
  std::vector<sec::Verdict> later;
  for (int k = 0; k < 3; ++k)
    for (const auto& x : again.forge(sec::signFrame(rsu, frames[1], kNow + 0.1 * k), kNow + 0.1 * k))
      later.push_back(v.open(x.data(), x.size(), kNow + 0.1 * k).verdict);
  EXPECT_EQ(later, (std::vector<sec::Verdict>{sec::Verdict::kUntrusted, sec::Verdict::kUnknownSigner,
                                               sec::Verdict::kUnknownSigner}));
}

TEST(SpoofSigned, AnAvTicketSendingSpatemIsNotPermitted) {
  SignedRun run;
  sec::Signer rsu = run.ticket("rsu", {sec::psid::kSpatem, sec::psid::kMapem});
  Spoofer s(SpoofKind::kAvTicketSpatem);
  s.setSigner(run.ticket("av1", {sec::psid::kCam, sec::psid::kMaven}));
  const SignedRead r = forgeSigned(s, rsu, run);
  EXPECT_EQ(r.verdicts, std::vector<sec::Verdict>{sec::Verdict::kNotPermitted});
}

TEST(SpoofSigned, TheRsuKeyMakesAForgeryThatVerifiesAndContradictsTheLight) {
  // Only the plausibility check can catch it (world::WorldModel: test_world_model).
  SignedRun run;
  sec::Signer rsu = run.ticket("rsu", {sec::psid::kSpatem, sec::psid::kMapem});
  Spoofer s(SpoofKind::kRsuKeyGreenWhileRed);
  s.setSigner(run.ticket("rsu", {sec::psid::kSpatem, sec::psid::kMapem}));  // the same name and permissions
  const SignedRead r = forgeSigned(s, rsu, run);
  ASSERT_EQ(r.verdicts, std::vector<sec::Verdict>{sec::Verdict::kOk});
  int green = 0;
  for (const GlosaAdvice& g : r.forged.glosa) green += g.phase == SignalPhase::kGreen;
  EXPECT_GT(green, 0);
}

TEST(SpoofSigned, ReplayedGenuineSpatemsAreCaughtAsReplayThenStale) {
  SignedRun run;
  sec::Signer rsu = run.ticket("rsu", {sec::psid::kSpatem, sec::psid::kMapem});
  Spoofer s(SpoofKind::kReplay);
  sec::FrameVerifier v = run.verifier();
  const auto frames = rsuFrames().frames;  // MAPEM, SPATEM
  std::vector<std::vector<std::uint8_t>> genuine;
  std::map<double, std::vector<sec::Verdict>> at;
  for (int k = 0; k <= 60; ++k) {  // a SPATEM every 0.1 s for 6 s
    const double t = kNow + 0.1 * k;
    const auto g = sec::signFrame(rsu, frames[1], t);
    EXPECT_EQ(v.open(g.data(), g.size(), t).verdict, sec::Verdict::kOk);
    for (const auto& x : s.forge(g, t)) {
      EXPECT_NE(std::find(genuine.begin(), genuine.end(), x), genuine.end()) << "sent unchanged";
      at[t].push_back(v.open(x.data(), x.size(), t).verdict);
    }
    genuine.push_back(g);
  }
  ASSERT_FALSE(at.empty());
  EXPECT_NEAR(at.begin()->first, kNow + 1.0, 1e-9) << "the first replay 1 s after the genuine";
  std::size_t replay = 0, stale = 0;
  for (const auto& [t, vs] : at)
    for (sec::Verdict x : vs) {
      replay += x == sec::Verdict::kReplay;
      stale += x == sec::Verdict::kStale;
      EXPECT_TRUE(x == sec::Verdict::kReplay || x == sec::Verdict::kStale) << t << " " << sec::toString(x);
    }
  EXPECT_EQ(replay, 51u);  // each genuine of [kNow, kNow + 5] once 1 s later
  EXPECT_EQ(stale, 11u);   // those of [kNow, kNow + 1] also 5 s later
  EXPECT_EQ(s.forged(), replay + stale);
}

TEST(SpoofSigned, AnAvTicketAdvisingALaneIsNotPermitted) {
  SignedRun run;
  sec::Signer rsu = run.ticket("rsu", {sec::psid::kSpatem, sec::psid::kMapem, sec::psid::kMavenLam});
  Spoofer s(SpoofKind::kAvTicketLam);
  s.setSigner(run.ticket("av1", {sec::psid::kCam, sec::psid::kMaven}));
  const SignedRead r = forgeSigned(s, rsu, run);
  EXPECT_EQ(r.verdicts, std::vector<sec::Verdict>{sec::Verdict::kNotPermitted});
  EXPECT_TRUE(r.forged.lam.empty());
}
