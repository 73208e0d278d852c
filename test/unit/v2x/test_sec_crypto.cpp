// ECDSA P-256 / SHA-256 over OpenSSL (include/coopdrive/v2x/sec/crypto.hpp): signatures verify
// under their key only, of their digest only; hostile keys and signatures are not valid and
// never throw; keys go to and come from PEM (the private one 0600); hashes are SHA-256's.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <sys/stat.h>

#include "coopdrive/v2x/oer.hpp"
#include "coopdrive/v2x/sec/crypto.hpp"

using namespace coopdrive::v2x;
using namespace coopdrive::v2x::sec;

namespace {
std::string hex(const std::uint8_t* d, std::size_t n) {
  static const char* h = "0123456789abcdef";
  std::string s;
  for (std::size_t i = 0; i < n; ++i) {
    s += h[d[i] >> 4];
    s += h[d[i] & 15];
  }
  return s;
}
std::string tmpdir() {
  char t[] = "/tmp/coopdrive_sec_XXXXXX";
  return mkdtemp(t);
}
}  // namespace

TEST(SecCrypto, Sha256IsSha256) {
  const std::string abc = "abc";
  const Digest d = sha256(reinterpret_cast<const std::uint8_t*>(abc.data()), abc.size());
  EXPECT_EQ(hex(d.data(), 32), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  const Digest e = sha256(nullptr, 0);
  EXPECT_EQ(hex(e.data(), 32), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  // 1609.2: SHA-256(SHA-256(tbs) || SHA-256(signer)); a self-signed certificate's signer part is empty
  const std::vector<std::uint8_t> tbs = {1, 2, 3};
  std::vector<std::uint8_t> both(64);
  const Digest a = sha256(tbs);
  std::copy(a.begin(), a.end(), both.begin());
  std::copy(e.begin(), e.end(), both.begin() + 32);
  EXPECT_EQ(signatureInput(tbs, {}), sha256(both));
}

TEST(SecCrypto, ASignatureVerifiesUnderItsKeyOfItsDigestOnly) {
  const EcKey k = EcKey::generate(), other = EcKey::generate();
  EXPECT_FALSE(k.publicKey() == other.publicKey());
  for (int i = 0; i < 50; ++i) {
    Digest d = sha256(std::vector<std::uint8_t>{static_cast<std::uint8_t>(i)});
    const EcdsaP256Signature s = k.sign(d);
    EXPECT_EQ(s.rSig.value.index(), 0u) << "r as x-only";
    EXPECT_TRUE(verify(k.publicKey(), d, s));
    EXPECT_FALSE(verify(other.publicKey(), d, s));
    Digest wrong = d;
    wrong[i % 32] ^= 1;
    EXPECT_FALSE(verify(k.publicKey(), wrong, s));
    EcdsaP256Signature flipped = s;
    flipped.sSig.bytes[i % 32] ^= 0x10;
    EXPECT_FALSE(verify(k.publicKey(), d, flipped));
    // the key through 1609.2's compressed point and back
    EXPECT_TRUE(verify(fromCurvePoint(toCurvePoint(k.publicKey())), d, s));
    // through COER, as it travels
    const auto back = oer::decode<EcdsaP256Signature>(oer::encode(s));
    EXPECT_TRUE(verify(k.publicKey(), d, back));
  }
}

TEST(SecCrypto, HostileKeysAndSignaturesAreNotValidAndNeverThrow) {
  const EcKey k = EcKey::generate();
  const Digest d = sha256(std::vector<std::uint8_t>{42});
  const EcdsaP256Signature s = k.sign(d);
  CompressedPoint off = k.publicKey();
  for (int i = 0; i < 20; ++i) {  // most x are not on the curve
    off.x[i] ^= 0x5A;
    EXPECT_FALSE(verify(off, d, s));
  }
  CompressedPoint zero;
  EXPECT_FALSE(verify(zero, d, s));
  EcdsaP256Signature z = s;
  z.sSig.bytes.assign(32, 0);
  EXPECT_FALSE(verify(k.publicKey(), d, z)) << "s = 0";
  z = s;
  std::get<0>(z.rSig.value).bytes.assign(32, 0xFF);
  EXPECT_FALSE(verify(k.publicKey(), d, z)) << "r beyond the order";
  z = s;
  z.rSig.value.emplace<1>();
  EXPECT_FALSE(verify(k.publicKey(), d, z)) << "r as fill";
  EXPECT_THROW(fromCurvePoint(s.rSig), std::invalid_argument) << "x-only is no public key";
}

TEST(SecCrypto, KeysGoToAndComeFromPem) {
  const std::string dir = tmpdir();
  const EcKey k = EcKey::generate();
  k.writePem(dir + "/k.pem");
  struct stat st {};
  ASSERT_EQ(stat((dir + "/k.pem").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  const EcKey back = EcKey::readPem(dir + "/k.pem");
  EXPECT_TRUE(back.publicKey() == k.publicKey());
  const Digest d = sha256(std::vector<std::uint8_t>{7});
  EXPECT_TRUE(verify(k.publicKey(), d, back.sign(d)));
  EXPECT_NE(k.publicPem().find("BEGIN PUBLIC KEY"), std::string::npos);
  std::ofstream(dir + "/junk.pem") << "not a key\n";
  try {
    EcKey::readPem(dir + "/junk.pem");
    FAIL() << "a file that is not a key was read";
  } catch (const CryptoError& e) {
    EXPECT_NE(std::string(e.what()).find("junk.pem"), std::string::npos) << e.what();
  }
  EXPECT_THROW(EcKey::readPem(dir + "/missing.pem"), CryptoError);
  std::remove((dir + "/k.pem").c_str());
  std::remove((dir + "/junk.pem").c_str());
  rmdir(dir.c_str());
}

TEST(SecCrypto, HashedIdsAreTheLastOctetsOfTheCertificatesHash) {
  Certificate c;
  c.issuer.value.emplace<1>();  // self
  c.toBeSigned.id.value.emplace<3>();
  c.toBeSigned.cracaId.bytes = {0, 0, 0};
  c.toBeSigned.validityPeriod.duration.value.emplace<6>(sec::Uint16(10));
  c.toBeSigned.verifyKeyIndicator.value.emplace<0>().value.emplace<0>(toCurvePoint(EcKey::generate().publicKey()));
  const Digest d = sha256(oer::encode(c));
  EXPECT_EQ(hashedId8(c).bytes, std::vector<std::uint8_t>(d.end() - 8, d.end()));
  EXPECT_EQ(hashedId3(c).bytes, std::vector<std::uint8_t>(d.end() - 3, d.end()));
}
