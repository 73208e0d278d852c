#pragma once
// Signed messages (issue 22, ETSI TS 103 097 on IEEE 1609.2): the stack's small PKI, the signer
// of a station and the verifier of a receiver. ROS-free.
//
// PKI (issue()): a root CA (self-signed, certIssuePermissions all), an authorization
// authority (signed by the root, may issue the ITS-AIDs it is given) and authorization tickets
// per RSU and AV (signed by the AA, appPermissions: the ITS-AIDs they may send), each with its
// validity period. Certificates are explicit, named (Hostname) and carry their verification
// key as a compressed P-256 point.
//
// Signer: an Ieee1609Dot2Data signedData around a message: headerInfo with psid, generationTime
// (and generationLocation for a CAM), the payload as unsecuredData, the signer the AT's
// HashedId8, or the AT itself once per `certificate_interval` (TS 103 097: once a second) and
// on the first message; ECDSA P-256 over SHA-256 (1609.2 5.3.1.2.2).
//
// Verifier: the chain of the signer's certificate up to a root of the trust store (each
// certificate's signature by its issuer, its validity period at the receiver's clock, the
// issuer's permission to issue it), the psid against the ticket's appPermissions, the
// generation time within ±max_age of the receiver's clock, a replay window (the same signer
// and to-be-signed data again: an RSU signs several messages with one generation time), and the message's signature. A ticket whose chain verified is
// cached by its HashedId8, so a message signed by digest costs one ECDSA verification.
// Whatever fails is dropped with its reason.

// STL
#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "coopdrive/v2x/sec/crypto.hpp"
#include "coopdrive/v2x/sec/ieee1609dot2.hpp"

namespace coopdrive {
namespace v2x {
namespace sec {

/// Time64 (TAI µs since 2004-01-01T00:00:00Z) and Time32 (TAI s) of simulation time `t` on the
/// emulation's UTC (`utc_second_of_hour_at_zero` of 2026-01-01T00): the 5 leap seconds since
/// 2004 counted, as IEEE 1609.2 6.4.13 / 6.4.14 define them (tshark then shows the UTC that was meant).
std::int64_t time64(double t, double utc_second_of_hour_at_zero);
std::int64_t time32(double t, double utc_second_of_hour_at_zero);

/// What a certificate may do.
struct CertificateSpec {
  std::string name;                 ///< Hostname (<= 255 IA5 characters)
  std::int64_t start = 0;           ///< Time32 [s since 2004]
  int validity_hours = 0;           ///< > 0
  std::vector<std::int64_t> app;    ///< appPermissions: the psids it may sign (a ticket)
  std::vector<std::int64_t> issue;  ///< certIssuePermissions: the psids it may issue; empty with issue_all false: none
  bool issue_all = false;           ///< certIssuePermissions all (a root CA)
};

/// A certificate issued by `issuer` (null: self-signed, a root) for `subject`'s key.
/// @throws std::invalid_argument for a spec the certificate cannot carry
Certificate issue(const CertificateSpec& spec, const CompressedPoint& subject, const Certificate* issuer,
                  const EcKey& issuer_key);

/// The verification key a certificate carries. @throws std::invalid_argument if not a P-256 compressed point
CompressedPoint verificationKey(const Certificate& c);

class Signer {
 public:
  struct Params {
    double certificate_interval = 1.0;  ///< [s] the ticket itself this often, else its digest
    double utc_second_of_hour_at_zero = 0.0;
  };
  Signer(Certificate ticket, EcKey key, Params params);
  /// The COER of an Ieee1609Dot2Data signedData around `payload`, generated at `t` [s].
  std::vector<std::uint8_t> sign(const std::vector<std::uint8_t>& payload, std::int64_t psid, double t,
                                 const std::optional<ThreeDLocation>& location = std::nullopt);
  /// The next message carries the ticket itself (TS 103 097: on a new neighbour, so that it
  /// can verify this station's messages without waiting for the next second's ticket).
  void sendCertificateNext() { last_certificate_ = -1e300; }
  const HashedId8& digest() const { return digest_; }
  const Certificate& ticket() const { return ticket_; }

 private:
  Certificate ticket_;
  EcKey key_;
  Params params_;
  Digest ticket_hash_;  ///< SHA-256 of the ticket's COER (the signature input's signer part)
  HashedId8 digest_;
  double last_certificate_ = -1e300;
};

enum class Verdict : std::uint8_t {
  kOk = 0,
  kMalformed,       ///< not a COER Ieee1609Dot2Data signedData the stack reads
  kUnsigned,        ///< unsecuredData (or another content): nothing proves its sender
  kUnknownSigner,   ///< signed by the digest of a ticket not seen (yet)
  kUntrusted,       ///< the ticket's chain does not end at a root of the trust store, or a signature in it fails
  kExpired,         ///< a certificate of the chain is not valid at the receiver's clock
  kNotPermitted,    ///< the psid is not in the ticket's appPermissions (or its issuer's)
  kStale,           ///< generation time beyond ±max_age of the receiver's clock, or none
  kReplay,          ///< the same signed message (signer and to-be-signed data) again
  kBadSignature,    ///< the message's signature does not verify
  kPsidMismatch,    ///< verified, but its psid is not the one of the message inside (sec/secured_frames.hpp)
  kStationMismatch, ///< verified, but the message names another ITS station than the ticket's (sec/secured_frames.hpp)
  kCount
};
const char* toString(Verdict v);

struct Verified {
  Verdict verdict = Verdict::kMalformed;
  std::vector<std::uint8_t> payload;  ///< the unsecured message (kOk)
  std::int64_t psid = -1;
  HashedId8 signer;                   ///< the ticket's digest (when known)
  std::string signer_name;            ///< its Hostname (when known)
};

class Verifier {
 public:
  struct Params {
    double max_age = 2.0;         ///< [s] generation time within ± this of the receiver's clock
    double replay_window = 10.0;  ///< [s] (signer, generation time) pairs remembered
    double utc_second_of_hour_at_zero = 0.0;
  };
  /// @param roots self-signed root CAs; @param authorities certificates issued by them (AAs)
  /// @throws std::invalid_argument for a root that is not self-signed and valid, an authority not issued by a root
  Verifier(const std::vector<Certificate>& roots, const std::vector<Certificate>& authorities, Params params);
  // Movable (std::map's nodes stay where they are), not copyable: the chain points into the maps.
  Verifier(Verifier&&) = default;
  Verifier& operator=(Verifier&&) = default;
  Verifier(const Verifier&) = delete;
  Verifier& operator=(const Verifier&) = delete;
  /// A frame received at `now` [s]. Never throws on input.
  Verified verify(const std::uint8_t* data, std::size_t size, double now);
  std::uint64_t count(Verdict v) const { return counts_[static_cast<std::size_t>(v)]; }
  std::uint64_t ecdsaVerifications() const { return ecdsa_; }
  std::size_t ticketsKnown() const { return tickets_.size(); }

 private:
  struct Known {
    Certificate cert;
    CompressedPoint key;
    std::shared_ptr<const PublicKey> loaded;  ///< `key`, loaded once (null: not on the curve)
    Digest hash;                    ///< SHA-256 of its COER: its HashedId8, and the signer part of what it signs
    const Known* issuer = nullptr;  ///< null for a root
  };
  static Known known(const Certificate& c, const CompressedPoint& key, std::shared_ptr<const PublicKey> loaded,
                     const Known* issuer);
  Verdict checkTicket(const Certificate& c, double now, const Known** out);
  bool validAt(const Certificate& c, double now) const;
  Verified counted(Verified v) {
    counts_[static_cast<std::size_t>(v.verdict)]++;
    return v;
  }
  Params params_;
  std::map<std::vector<std::uint8_t>, Known> authorities_;  ///< by HashedId8: roots and AAs
  std::map<std::vector<std::uint8_t>, Known> tickets_;      ///< by HashedId8: verified tickets (cache)
  using SeenKey = std::array<std::uint8_t, 40>;  ///< the signer's HashedId8 and SHA-256 of the tbsData
  std::set<SeenKey> seen_;                        ///< the replay window's genuine messages ...
  std::deque<std::pair<double, SeenKey>> seen_order_;  ///< ... in the order received (the oldest go first)
  std::array<std::uint64_t, static_cast<std::size_t>(Verdict::kCount)> counts_{};
  std::uint64_t ecdsa_ = 0;
};

/// A PKI folder of coopdrive_pki (docs/security.md): trust.txt lists the roots ("root <file>")
/// and the authorities ("authority <file>"), each a COER certificate.
struct TrustStore {
  std::vector<Certificate> roots, authorities;
};
/// @throws std::invalid_argument naming the file for a missing or malformed trust.txt or certificate
TrustStore readTrustStore(const std::string& dir);
/// A COER certificate file. @throws std::invalid_argument naming the file
Certificate readCertificate(const std::string& path);
/// The signer of station `name` of a PKI folder: <name>.cert and <name>.key.pem.
/// @throws std::invalid_argument / CryptoError naming the file
Signer signerOf(const std::string& dir, const std::string& name, Signer::Params params);

}  // namespace sec
}  // namespace v2x
}  // namespace coopdrive
