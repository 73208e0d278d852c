#include "coopdrive/v2x/sec/crypto.hpp"

// STL
#include <cstdio>
#include <cstring>
#include <fstream>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/core_names.h>
#include <openssl/ec.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/param_build.h>
#include <openssl/pem.h>

#include "coopdrive/v2x/oer.hpp"

namespace coopdrive {
namespace v2x {
namespace sec {

namespace {
constexpr const char* kCurve = "prime256v1";  // NIST P-256

std::string opensslError(const std::string& what) {
  std::string s = what;
  unsigned long e = 0;
  while ((e = ERR_get_error()) != 0) {
    char buf[256];
    ERR_error_string_n(e, buf, sizeof buf);
    s += std::string(": ") + buf;
  }
  return s;
}
[[noreturn]] void fail(const std::string& what) { throw CryptoError(opensslError("[sec] " + what)); }

struct PkeyFree {
  void operator()(EVP_PKEY* p) const { EVP_PKEY_free(p); }
};
struct CtxFree {
  void operator()(EVP_PKEY_CTX* p) const { EVP_PKEY_CTX_free(p); }
};
struct BioFree {
  void operator()(BIO* b) const { BIO_free(b); }
};
struct SigFree {
  void operator()(ECDSA_SIG* s) const { ECDSA_SIG_free(s); }
};
using Pkey = std::unique_ptr<EVP_PKEY, PkeyFree>;
using Ctx = std::unique_ptr<EVP_PKEY_CTX, CtxFree>;
using Bio = std::unique_ptr<BIO, BioFree>;

bool isP256(EVP_PKEY* p) {
  if (EVP_PKEY_is_a(p, "EC") != 1) return false;
  char name[64] = {0};
  std::size_t len = 0;
  return EVP_PKEY_get_utf8_string_param(p, OSSL_PKEY_PARAM_GROUP_NAME, name, sizeof name, &len) == 1 &&
         std::string(name) == kCurve;
}

/// A public key from a compressed point; null if it is not a point on P-256.
Pkey publicFrom(const CompressedPoint& k) {
  std::uint8_t oct[33];
  oct[0] = k.y_odd ? 0x03 : 0x02;
  std::memcpy(oct + 1, k.x.data(), 32);
  OSSL_PARAM params[] = {
      OSSL_PARAM_construct_utf8_string(OSSL_PKEY_PARAM_GROUP_NAME, const_cast<char*>(kCurve), 0),
      OSSL_PARAM_construct_octet_string(OSSL_PKEY_PARAM_PUB_KEY, oct, sizeof oct), OSSL_PARAM_construct_end()};
  Ctx ctx(EVP_PKEY_CTX_new_from_name(nullptr, "EC", nullptr));
  EVP_PKEY* raw = nullptr;
  if (!ctx || EVP_PKEY_fromdata_init(ctx.get()) != 1 ||
      EVP_PKEY_fromdata(ctx.get(), &raw, EVP_PKEY_PUBLIC_KEY, params) != 1) {
    ERR_clear_error();
    return nullptr;
  }
  return Pkey(raw);
}
}  // namespace

Digest sha256(const std::uint8_t* data, std::size_t size) {
  Digest d{};
  unsigned int len = 0;
  if (EVP_Digest(data, size, d.data(), &len, EVP_sha256(), nullptr) != 1 || len != 32) fail("SHA-256 failed");
  return d;
}

HashedId8 hashedId8(const Digest& d) {
  HashedId8 h;
  h.bytes.assign(d.end() - 8, d.end());
  return h;
}
HashedId8 hashedId8(const Certificate& cert) { return hashedId8(sha256(oer::encode(cert))); }

std::string toHex(const std::vector<std::uint8_t>& octets) {
  static const char* h = "0123456789abcdef";
  std::string s;
  s.reserve(2 * octets.size());
  for (std::uint8_t x : octets) {
    s += h[x >> 4];
    s += h[x & 15];
  }
  return s;
}
HashedId3 hashedId3(const Certificate& cert) {
  const Digest d = sha256(oer::encode(cert));
  HashedId3 h;
  h.bytes.assign(d.end() - 3, d.end());
  return h;
}

Digest signatureInput(const std::vector<std::uint8_t>& tbs, const std::vector<std::uint8_t>& signer) {
  return signatureInput(sha256(tbs), sha256(signer));
}

Digest signatureInput(const Digest& a, const Digest& b) {
  std::uint8_t both[64];
  std::memcpy(both, a.data(), 32);
  std::memcpy(both + 32, b.data(), 32);
  return sha256(both, sizeof both);
}

EccP256CurvePoint toCurvePoint(const CompressedPoint& p) {
  EccP256CurvePoint c;
  Octets<32, 32> x;
  x.bytes.assign(p.x.begin(), p.x.end());
  if (p.y_odd)
    c.value.emplace<3>(std::move(x));
  else
    c.value.emplace<2>(std::move(x));
  return c;
}

CompressedPoint fromCurvePoint(const EccP256CurvePoint& c) {
  CompressedPoint p;
  const Octets<32, 32>* x = nullptr;
  if (c.value.index() == 2) {
    x = &std::get<2>(c.value);
  } else if (c.value.index() == 3) {
    x = &std::get<3>(c.value);
    p.y_odd = true;
  } else {
    throw std::invalid_argument("[sec] a public key that is not a compressed point (x-only, fill or uncompressed)");
  }
  std::copy(x->bytes.begin(), x->bytes.end(), p.x.begin());
  return p;
}

struct EcKey::Impl {
  Pkey key;
};

EcKey::EcKey(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
EcKey::EcKey(EcKey&&) noexcept = default;
EcKey& EcKey::operator=(EcKey&&) noexcept = default;
EcKey::~EcKey() = default;

EcKey EcKey::generate() {
  EVP_PKEY* raw = EVP_PKEY_Q_keygen(nullptr, nullptr, "EC", kCurve);
  if (raw == nullptr) fail("cannot generate a P-256 key");
  auto impl = std::make_unique<Impl>();
  impl->key.reset(raw);
  return EcKey(std::move(impl));
}

EcKey EcKey::readPem(const std::string& path) {
  Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) fail("cannot read the key file " + path);
  EVP_PKEY* raw = PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr);
  if (raw == nullptr) fail(path + " is not a private key in PEM");
  Pkey key(raw);
  if (!isP256(key.get())) fail(path + " is not a NIST P-256 key");
  auto impl = std::make_unique<Impl>();
  impl->key = std::move(key);
  return EcKey(std::move(impl));
}

void EcKey::writePem(const std::string& path) const {
  // The private key, the owner's alone from its first byte: created 0600 (not through the
  // process-wide umask, which other threads of an AV's process would see changed).
  Bio mem(BIO_new(BIO_s_mem()));
  if (!mem || PEM_write_bio_PrivateKey(mem.get(), impl_->key.get(), nullptr, nullptr, 0, nullptr, nullptr) != 1)
    fail("cannot write the key to " + path);
  char* data = nullptr;
  const long n = BIO_get_mem_data(mem.get(), &data);
  ::unlink(path.c_str());  // a file of the same name: replaced, never written through
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) fail("cannot write the key file " + path);
  const bool ok = n > 0 && ::write(fd, data, static_cast<std::size_t>(n)) == n;
  if (::close(fd) != 0 || !ok) fail("cannot write the key to " + path);
}

std::string EcKey::publicPem() const {
  Bio bio(BIO_new(BIO_s_mem()));
  if (!bio || PEM_write_bio_PUBKEY(bio.get(), impl_->key.get()) != 1) fail("cannot write the public key");
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

CompressedPoint EcKey::publicKey() const {
  std::uint8_t oct[65];
  std::size_t len = 0;
  if (EVP_PKEY_get_octet_string_param(impl_->key.get(), OSSL_PKEY_PARAM_ENCODED_PUBLIC_KEY, oct, sizeof oct, &len) != 1)
    fail("cannot read the public key");
  CompressedPoint p;
  if (len == 65 && oct[0] == 0x04) {
    std::memcpy(p.x.data(), oct + 1, 32);
    p.y_odd = (oct[64] & 1) != 0;
  } else if (len == 33 && (oct[0] == 0x02 || oct[0] == 0x03)) {
    std::memcpy(p.x.data(), oct + 1, 32);
    p.y_odd = oct[0] == 0x03;
  } else {
    fail("an unexpected public key encoding");
  }
  return p;
}

EcdsaP256Signature EcKey::sign(const Digest& digest) const {
  Ctx ctx(EVP_PKEY_CTX_new_from_pkey(nullptr, impl_->key.get(), nullptr));
  std::uint8_t der[80];
  std::size_t len = sizeof der;
  if (!ctx || EVP_PKEY_sign_init(ctx.get()) != 1 || EVP_PKEY_sign(ctx.get(), der, &len, digest.data(), digest.size()) != 1)
    fail("ECDSA signing failed");
  const std::uint8_t* p = der;
  std::unique_ptr<ECDSA_SIG, SigFree> sig(d2i_ECDSA_SIG(nullptr, &p, static_cast<long>(len)));
  if (!sig) fail("ECDSA signing gave no signature");
  const BIGNUM *r = nullptr, *s = nullptr;
  ECDSA_SIG_get0(sig.get(), &r, &s);
  EcdsaP256Signature out;
  Octets<32, 32> rx;
  rx.bytes.assign(32, 0);
  out.sSig.bytes.assign(32, 0);
  if (BN_bn2binpad(r, rx.bytes.data(), 32) != 32 || BN_bn2binpad(s, out.sSig.bytes.data(), 32) != 32)
    fail("an ECDSA signature beyond 32 octets");
  out.rSig.value.emplace<0>(std::move(rx));  // x-only
  return out;
}

std::vector<std::uint8_t> toDer(const EcdsaP256Signature& signature) {
  const Octets<32, 32>* r = nullptr;
  switch (signature.rSig.value.index()) {
    case 0: r = &std::get<0>(signature.rSig.value); break;
    case 2: r = &std::get<2>(signature.rSig.value); break;
    case 3: r = &std::get<3>(signature.rSig.value); break;
    default: return {};  // fill, uncompressed: not a form the stack reads
  }
  if (r->bytes.size() != 32 || signature.sSig.bytes.size() != 32) return {};
  std::unique_ptr<ECDSA_SIG, SigFree> sig(ECDSA_SIG_new());
  BIGNUM* rb = BN_bin2bn(r->bytes.data(), 32, nullptr);
  BIGNUM* sb = BN_bin2bn(signature.sSig.bytes.data(), 32, nullptr);
  if (!sig || rb == nullptr || sb == nullptr || ECDSA_SIG_set0(sig.get(), rb, sb) != 1) {
    BN_free(rb);
    BN_free(sb);
    ERR_clear_error();
    return {};
  }
  std::uint8_t* der = nullptr;
  const int len = i2d_ECDSA_SIG(sig.get(), &der);
  if (len <= 0) {
    ERR_clear_error();
    return {};
  }
  std::vector<std::uint8_t> out(der, der + len);
  OPENSSL_free(der);
  return out;
}

struct PublicKey::Impl {
  Pkey key;
};
PublicKey::PublicKey(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PublicKey::~PublicKey() = default;

std::shared_ptr<const PublicKey> PublicKey::load(const CompressedPoint& key) {
  Pkey k = publicFrom(key);
  if (!k) return nullptr;
  auto impl = std::make_unique<Impl>();
  impl->key = std::move(k);
  return std::shared_ptr<const PublicKey>(new PublicKey(std::move(impl)));
}

bool PublicKey::verify(const Digest& digest, const EcdsaP256Signature& signature) const {
  const std::vector<std::uint8_t> der = toDer(signature);
  if (der.empty()) return false;
  Ctx ctx(EVP_PKEY_CTX_new_from_pkey(nullptr, impl_->key.get(), nullptr));
  const bool ok = ctx && EVP_PKEY_verify_init(ctx.get()) == 1 &&
                  EVP_PKEY_verify(ctx.get(), der.data(), der.size(), digest.data(), digest.size()) == 1;
  ERR_clear_error();
  return ok;
}

bool verify(const CompressedPoint& key, const Digest& digest, const EcdsaP256Signature& signature) {
  const std::vector<std::uint8_t> der = toDer(signature);
  if (der.empty()) return false;
  const Pkey pub = publicFrom(key);
  if (!pub) return false;
  Ctx ctx(EVP_PKEY_CTX_new_from_pkey(nullptr, pub.get(), nullptr));
  const bool ok = ctx && EVP_PKEY_verify_init(ctx.get()) == 1 &&
                  EVP_PKEY_verify(ctx.get(), der.data(), der.size(), digest.data(), digest.size()) == 1;
  ERR_clear_error();
  return ok;
}

}  // namespace sec
}  // namespace v2x
}  // namespace coopdrive
