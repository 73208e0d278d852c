#pragma once
// The cryptography of the stack's signed messages (issue 22), over OpenSSL 3 (Debian libssl-dev):
// ECDSA on NIST P-256 with SHA-256, as IEEE 1609.2 / ETSI TS 103 097 sign.
//  - sha256(): the hash of 1609.2 (HashAlgorithm sha256).
//  - hashedId8(): HashedId8 of a certificate, the low-order (last) 8 octets of SHA-256 of its
//    COER (1609.2 6.3.34); hashedId3() the last 3.
//  - signatureInput(): what is signed, 1609.2 5.3.1.2.2: SHA-256( SHA-256(tbsData) ||
//    SHA-256(signer) ), the signer's part the COER of the signing certificate, or empty for
//    a self-signed root (SHA-256 of the empty string).
//  - EcKey: a P-256 key pair (generated, or read from / written to PEM), its public key as the
//    compressed point of 1609.2 (x and the parity of y), signing a 32-octet digest into r and s.
//  - verify(): a signature of a digest against a compressed public key.
// ROS-free. Keys never go into the repository: tests and `coopdrive pki` make their own.

// STL
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "coopdrive/v2x/sec/ieee1609dot2.hpp"

namespace coopdrive {
namespace v2x {
namespace sec {

using Digest = std::array<std::uint8_t, 32>;

Digest sha256(const std::uint8_t* data, std::size_t size);
inline Digest sha256(const std::vector<std::uint8_t>& d) { return sha256(d.data(), d.size()); }

/// HashedId8 / HashedId3 of a certificate: the last octets of SHA-256 of its COER.
HashedId8 hashedId8(const Certificate& cert);
HashedId3 hashedId3(const Certificate& cert);

/// The digest a 1609.2 signature signs: SHA-256(SHA-256(tbs) || SHA-256(signer)), `signer`
/// the COER of the signing certificate, or empty for a self-signed certificate.
Digest signatureInput(const std::vector<std::uint8_t>& tbs, const std::vector<std::uint8_t>& signer);
/// The same from the two hashes (SHA-256 of the tbsData, of the signer's COER), for a signer or a
/// receiver that hashed its certificate once and the tbsData already.
Digest signatureInput(const Digest& tbs_hash, const Digest& signer_hash);
/// HashedId8 of a certificate from SHA-256 of its COER (its last 8 octets).
HashedId8 hashedId8(const Digest& certificate_hash);
/// Octets as lower-case hex ("0a1b...").
std::string toHex(const std::vector<std::uint8_t>& octets);

/// A point on P-256 as 1609.2 carries a public key: compressed-y-0 / compressed-y-1 and x.
struct CompressedPoint {
  std::array<std::uint8_t, 32> x{};
  bool y_odd = false;
  bool operator==(const CompressedPoint& o) const { return x == o.x && y_odd == o.y_odd; }
};
EccP256CurvePoint toCurvePoint(const CompressedPoint& p);
/// @throws std::invalid_argument for x-only, fill or an uncompressed point (the stack sends compressed)
CompressedPoint fromCurvePoint(const EccP256CurvePoint& p);

/// What went wrong in OpenSSL, with its error queue's text.
struct CryptoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class EcKey {
 public:
  /// A fresh key pair. @throws CryptoError
  static EcKey generate();
  /// @throws CryptoError naming the file for a file that is not a P-256 private key in PEM
  static EcKey readPem(const std::string& path);
  /// The private key in PEM (PKCS#8), mode 0600. @throws CryptoError naming the file
  void writePem(const std::string& path) const;
  /// The public key in PEM (SubjectPublicKeyInfo), for `openssl dgst -verify`.
  std::string publicPem() const;
  CompressedPoint publicKey() const;
  /// The ECDSA signature (r, s) of a digest, as 1609.2's EcdsaP256Signature with r x-only.
  EcdsaP256Signature sign(const Digest& digest) const;

  EcKey(EcKey&&) noexcept;
  EcKey& operator=(EcKey&&) noexcept;
  ~EcKey();

 private:
  struct Impl;
  explicit EcKey(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// The signature as DER (ECDSA-Sig-Value), the form `openssl dgst -verify` reads; empty for an
/// r that is not x-only or compressed.
std::vector<std::uint8_t> toDer(const EcdsaP256Signature& signature);

/// A public key loaded once (the point decompressed, OpenSSL's key object built), for a receiver
/// that verifies many messages of one signer: the Verifier keeps one per known ticket.
class PublicKey {
 public:
  /// Null if `key` is not a point on P-256.
  static std::shared_ptr<const PublicKey> load(const CompressedPoint& key);
  /// Whether `signature` signs `digest`. Never throws.
  bool verify(const Digest& digest, const EcdsaP256Signature& signature) const;
  ~PublicKey();

 private:
  struct Impl;
  explicit PublicKey(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Whether `signature` signs `digest` under `key`. Never throws: a point not on the curve, a
/// signature of the wrong form or r / s out of range is simply not valid.
bool verify(const CompressedPoint& key, const Digest& digest, const EcdsaP256Signature& signature);

}  // namespace sec
}  // namespace v2x
}  // namespace coopdrive
