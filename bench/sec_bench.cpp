// sec_bench: signing and verifying one V2X message (ETSI TS 103 097 / IEEE 1609.2,
// include/coopdrive/v2x/sec/secured.hpp) per message, beside OpenSSL's bare ECDSA P-256 on the
// same digests (the floor: what `openssl speed ecdsap256` measures, the key loaded once),
// interleaved message by message in one process.
//
//   sec_bench [--messages N] [--json FILE]
//
// Per message: sign (the Signer: COER of the tbsData, SHA-256 three times, ECDSA, COER of the
// whole; by digest, and with the ticket), verify (the Verifier: COER decode, the checks, the
// replay window, SHA-256, ECDSA; the ticket's chain cached, as in a run) and the bare OpenSSL
// sign / verify of a digest. Prints median / p99 / mean [us], the octets around a 54 B CAM and
// a 288 B SPATEM, verifications per second of one core, and ours / bare.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <openssl/bio.h>
#include <openssl/evp.h>
#include <openssl/pem.h>

#include "coopdrive/v2x/sec/crypto.hpp"
#include "coopdrive/v2x/sec/secured.hpp"

namespace sec = coopdrive::v2x::sec;
using Clock = std::chrono::steady_clock;

namespace {

struct Stats {
  double median = 0, p99 = 0, mean = 0;
};
Stats stats(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  Stats s;
  s.median = us[us.size() / 2];
  s.p99 = us[std::min(us.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(us.size())))];
  for (double x : us) s.mean += x / static_cast<double>(us.size());
  return s;
}

template <class F>
double timed(F&& f) {
  const auto t0 = Clock::now();
  f();
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

std::vector<std::uint8_t> randomBytes(std::mt19937& rng, std::size_t n) {
  std::vector<std::uint8_t> b(n);
  for (auto& x : b) x = static_cast<std::uint8_t>(rng());
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  int messages = 4000;
  std::string json;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--messages" && i + 1 < argc) {
      messages = std::max(200, std::atoi(argv[++i]));
    } else if (a == "--json" && i + 1 < argc) {
      json = argv[++i];
    } else {
      std::cout << "usage: sec_bench [--messages N] [--json FILE]\n";
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  // A PKI of the bench's own, as coopdrive_pki makes one.
  const std::int64_t start = sec::time32(0.0, 0.0) - 3600;
  const std::vector<std::int64_t> its = {sec::psid::kCam, sec::psid::kSpatem};
  const sec::EcKey root_key = sec::EcKey::generate(), aa_key = sec::EcKey::generate();
  sec::EcKey at_key = sec::EcKey::generate(), at_key2 = sec::EcKey::generate();
  const sec::Certificate root = sec::issue({"root.bench", start, 48, {}, {}, true}, root_key.publicKey(), nullptr, root_key);
  const sec::Certificate aa = sec::issue({"aa.bench", start, 48, {}, its, false}, aa_key.publicKey(), &root, root_key);
  sec::Certificate at = sec::issue({"av.bench", start, 48, its, {}, false}, at_key.publicKey(), &aa, aa_key);
  sec::Certificate at2 = sec::issue({"rsu.bench", start, 48, its, {}, false}, at_key2.publicKey(), &aa, aa_key);
  sec::Signer by_digest(at, std::move(at_key), {1e9, 0.0});      // the ticket on the first message only
  sec::Signer with_cert(at2, std::move(at_key2), {1e-9, 0.0});   // the ticket in every message
  sec::Verifier verifier({root}, {aa}, {2.0, 10.0, 0.0});

  // The bare side: a key pair loaded once, its public key as an EVP_PKEY.
  const sec::EcKey bare = sec::EcKey::generate();
  const std::string pem = bare.publicPem();
  std::unique_ptr<BIO, decltype(&BIO_free)> bio(BIO_new_mem_buf(pem.data(), static_cast<int>(pem.size())), BIO_free);
  std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)> pub(PEM_read_bio_PUBKEY(bio.get(), nullptr, nullptr, nullptr),
                                                          EVP_PKEY_free);
  std::unique_ptr<EVP_PKEY_CTX, decltype(&EVP_PKEY_CTX_free)> vctx(EVP_PKEY_CTX_new(pub.get(), nullptr), EVP_PKEY_CTX_free);
  if (!pub || !vctx || EVP_PKEY_verify_init(vctx.get()) != 1) {
    std::cerr << "sec_bench: OpenSSL setup failed\n";
    return 1;
  }

  std::mt19937 rng(1);
  std::vector<double> sign_us, sign_cert_us, verify_us, verify_cert_us, bare_sign_us, bare_verify_us;
  std::size_t cam_digest = 0, cam_cert = 0, spatem_digest = 0;
  const int warmup = 100;
  int bad = 0;
  for (int i = 0; i < warmup + messages; ++i) {
    const double t = 1.0 + 1e-3 * i;  // [s] each message of its own generation time
    const std::vector<std::uint8_t> cam = randomBytes(rng, 54);
    std::vector<std::uint8_t> a, b;
    const bool first = i % 2 == 0;  // alternate which side goes first
    double ts = 0, tc = 0, tv = 0, tvc = 0, tbs = 0, tbv = 0;
    const sec::Digest digest = sec::sha256(cam);
    sec::EcdsaP256Signature sig;
    auto ours = [&] {
      ts = timed([&] { a = by_digest.sign(cam, sec::psid::kCam, t); });
      tc = timed([&] { b = with_cert.sign(cam, sec::psid::kCam, t); });
      sec::Verified va, vb;
      tv = timed([&] { va = verifier.verify(a.data(), a.size(), t + 0.01); });
      tvc = timed([&] { vb = verifier.verify(b.data(), b.size(), t + 0.01); });
      bad += va.verdict != sec::Verdict::kOk || vb.verdict != sec::Verdict::kOk;
    };
    auto peer = [&] {
      tbs = timed([&] { sig = bare.sign(digest); });
      const std::vector<std::uint8_t> der = sec::toDer(sig);  // not timed: the DER form OpenSSL reads
      tbv = timed([&] { bad += EVP_PKEY_verify(vctx.get(), der.data(), der.size(), digest.data(), digest.size()) != 1; });
    };
    if (first) {
      ours();
      peer();
    } else {
      peer();
      ours();
    }
    if (i < warmup) continue;
    sign_us.push_back(ts);
    sign_cert_us.push_back(tc);
    verify_us.push_back(tv);
    verify_cert_us.push_back(tvc);
    bare_sign_us.push_back(tbs);
    bare_verify_us.push_back(tbv);
    cam_digest = a.size();
    cam_cert = b.size();
    if (i == warmup) spatem_digest = by_digest.sign(randomBytes(rng, 288), sec::psid::kSpatem, t + 5e-4).size();
  }
  if (bad) {
    std::cerr << "sec_bench: " << bad << " messages did not verify\n";
    return 1;
  }
  const Stats s = stats(sign_us), sc = stats(sign_cert_us), v = stats(verify_us), vc = stats(verify_cert_us),
              bs = stats(bare_sign_us), bv = stats(bare_verify_us);
  char line[512];
  std::printf("per message [us], %d messages, interleaved (median / p99 / mean):\n", messages);
  auto row = [&](const char* what, const Stats& x, const Stats* floor) {
    std::snprintf(line, sizeof line, "  %-34s %8.1f %8.1f %8.1f", what, x.median, x.p99, x.mean);
    std::printf("%s", line);
    if (floor) std::printf("   ours / bare %.2f (median)", x.median / floor->median);
    std::printf("\n");
  };
  row("sign, signer by digest", s, &bs);
  row("sign, with the ticket", sc, &bs);
  row("verify, signer by digest", v, &bv);
  row("verify, with the ticket (cached)", vc, &bv);
  row("bare OpenSSL ECDSA P-256 sign", bs, nullptr);
  row("bare OpenSSL ECDSA P-256 verify", bv, nullptr);
  std::printf("octets: CAM 54 -> %zu by digest, %zu with the ticket; SPATEM 288 -> %zu by digest\n", cam_digest, cam_cert,
              spatem_digest);
  std::printf("verifications per second, one core: %.0f (by digest, mean)\n", 1e6 / v.mean);
  if (!json.empty()) {
    std::ofstream f(json);
    auto obj = [&](const Stats& x) {
      return "{\"median_us\": " + std::to_string(x.median) + ", \"p99_us\": " + std::to_string(x.p99) +
             ", \"mean_us\": " + std::to_string(x.mean) + "}";
    };
    f << "{\"messages\": " << messages << ", \"sign\": " << obj(s) << ", \"sign_with_ticket\": " << obj(sc)
      << ", \"verify\": " << obj(v) << ", \"verify_with_ticket\": " << obj(vc) << ", \"bare_sign\": " << obj(bs)
      << ", \"bare_verify\": " << obj(bv) << ", \"cam_octets\": {\"plain\": 54, \"by_digest\": " << cam_digest
      << ", \"with_ticket\": " << cam_cert << "}, \"spatem_octets\": {\"plain\": 288, \"by_digest\": " << spatem_digest
      << "}, \"verifications_per_second\": " << 1e6 / v.mean << "}\n";
  }
  return 0;
}
