#pragma once
// IEEE 1609.2 (2016) with its ETSI TS 103 097 V1.3.1 profile: the secured-message and
// certificate structures the stack signs and verifies (issue 22), described once for every
// codec (uper.hpp's visitors; on the wire COER, oer.hpp). Each type is its ASN.1 definition
// written as C++ (the component order, the constraints, OPTIONAL and DEFAULT as std::optional
// (COER leaves a DEFAULT out when it has its default value), extension markers as
// kExtensible), not a copy of the ASN.1 text. Alternatives and components the stack does not
// use are uper::Unsupported: a frame that holds one does not decode (a DecodeError, counted),
// so nothing is read past what the stack understands.
//
// Recursion: Ieee1609Dot2Data's SignedDataPayload.data is itself an Ieee1609Dot2Data. Here it
// is InnerData, whose content holds unsecuredData only (TS 103 097 5.2: a signed message's
// payload is the unsecured message): the same octets on the wire for what the stack sends,
// and a nested signedData or encryptedData inside a signature is refused.

#include <cstdint>

#include "coopdrive/v2x/uper.hpp"

namespace coopdrive {
namespace v2x {
namespace sec {

using uper::Bits;
using uper::Choice;
using uper::Enum;
using uper::IA5;
using uper::Int;
using uper::Null;
using uper::Octets;
using uper::SemiInt;
using uper::SeqOf;
using uper::Unsupported;

#define COOPDRIVE_SEC_NAMES(Type, Ext, ...)          \
  struct Type {                                     \
    static constexpr bool kExtensible = Ext;        \
    static constexpr std::array kNames{__VA_ARGS__}; \
  }

constexpr std::size_t kMaxOpaque = 65535;  ///< octets of an Opaque (unbounded in the standard)
constexpr std::size_t kMaxItems = 256;     ///< items of an unbounded SEQUENCE OF

// ---------------------------------------------------------------- base types

using Uint8 = Int<0, 255>;
using Uint16 = Int<0, 65535>;
using Uint32 = Int<0, 4294967295LL>;
/// Uint64 (0..2^64-1): 8 octets; values beyond 2^63 - 1 are refused (a Time64 is there in 294 000 years).
using Uint64 = Int<0, INT64_MAX>;
using Opaque = Octets<0, kMaxOpaque>;
using HashedId3 = Octets<3, 3>;
using HashedId8 = Octets<8, 8>;
using Time32 = Uint32;  ///< s since 2004-01-01 TAI
using Time64 = Uint64;  ///< µs since 2004-01-01 TAI
using Psid = SemiInt<0>;
using CrlSeries = Uint16;

COOPDRIVE_SEC_NAMES(HashAlgorithmNames, true, "sha256");  // ..., sha384

struct UncompressedP256 {
  static constexpr bool kExtensible = false;
  Octets<32, 32> x, y;
  template <class V> void fields(V& v) {
    v("x", x);
    v("y", y);
  }
};
COOPDRIVE_SEC_NAMES(EccP256CurvePointNames, false, "x-only", "fill", "compressed-y-0", "compressed-y-1",
                    "uncompressedP256");
using EccP256CurvePoint = Choice<EccP256CurvePointNames, Octets<32, 32>, Null, Octets<32, 32>, Octets<32, 32>, UncompressedP256>;

struct EcdsaP256Signature {
  static constexpr bool kExtensible = false;
  EccP256CurvePoint rSig;
  Octets<32, 32> sSig;
  template <class V> void fields(V& v) {
    v("rSig", rSig);
    v("sSig", sSig);
  }
};
COOPDRIVE_SEC_NAMES(SignatureNames, true, "ecdsaNistP256Signature", "ecdsaBrainpoolP256r1Signature");
using Signature = Choice<SignatureNames, EcdsaP256Signature, EcdsaP256Signature>;

struct ThreeDLocation {
  static constexpr bool kExtensible = false;
  Int<-900000000, 900000001> latitude{900000001};     ///< 0.1 micro-degree
  Int<-1799999999, 1800000001> longitude{1800000001};  ///< 0.1 micro-degree
  Uint16 elevation;                                    ///< ElevationInt, 0.1 m above -409.5 m
  template <class V> void fields(V& v) {
    v("latitude", latitude);
    v("longitude", longitude);
    v("elevation", elevation);
  }
};

struct MissingCrlIdentifier {
  static constexpr bool kExtensible = true;
  HashedId3 cracaId;
  CrlSeries crlSeries;
  template <class V> void fields(V& v) {
    v("cracaId", cracaId);
    v("crlSeries", crlSeries);
  }
};

COOPDRIVE_SEC_NAMES(SymmAlgorithmNames, true, "aes128Ccm");
COOPDRIVE_SEC_NAMES(BasePublicEncryptionKeyNames, true, "eciesNistP256", "eciesBrainpoolP256r1");
using BasePublicEncryptionKey = Choice<BasePublicEncryptionKeyNames, EccP256CurvePoint, EccP256CurvePoint>;
struct PublicEncryptionKey {
  static constexpr bool kExtensible = false;
  Enum<SymmAlgorithmNames> supportedSymmAlg;
  BasePublicEncryptionKey publicKey;
  template <class V> void fields(V& v) {
    v("supportedSymmAlg", supportedSymmAlg);
    v("publicKey", publicKey);
  }
};
COOPDRIVE_SEC_NAMES(SymmetricEncryptionKeyNames, true, "aes128Ccm");
using SymmetricEncryptionKey = Choice<SymmetricEncryptionKeyNames, Octets<16, 16>>;
COOPDRIVE_SEC_NAMES(EncryptionKeyNames, false, "public", "symmetric");
using EncryptionKey = Choice<EncryptionKeyNames, PublicEncryptionKey, SymmetricEncryptionKey>;

// ---------------------------------------------------------------- certificates

COOPDRIVE_SEC_NAMES(ServiceSpecificPermissionsNames, true, "opaque");  // ..., bitmapSsp
using ServiceSpecificPermissions = Choice<ServiceSpecificPermissionsNames, Opaque>;
struct PsidSsp {
  static constexpr bool kExtensible = false;
  Psid psid;
  std::optional<ServiceSpecificPermissions> ssp;
  template <class V> void fields(V& v) {
    v("psid", psid);
    v("ssp", ssp);
  }
};
using SequenceOfPsidSsp = SeqOf<PsidSsp, 0, kMaxItems>;

COOPDRIVE_SEC_NAMES(SspRangeNames, true, "opaque", "all");  // ..., bitmapSspRange
using SspRange = Choice<SspRangeNames, SeqOf<Opaque, 0, kMaxItems>, Null>;
struct PsidSspRange {
  static constexpr bool kExtensible = false;
  Psid psid;
  std::optional<SspRange> sspRange;
  template <class V> void fields(V& v) {
    v("psid", psid);
    v("sspRange", sspRange);
  }
};
COOPDRIVE_SEC_NAMES(SubjectPermissionsNames, true, "explicit", "all");
using SubjectPermissions = Choice<SubjectPermissionsNames, SeqOf<PsidSspRange, 0, kMaxItems>, Null>;
// INTEGER (unconstrained): an extensible 32-bit range has its wire form (a length and the
// minimal two's complement) and reads any value that fits 63 bits.
using Integer = Int<-2147483648LL, 2147483647LL, true>;
template <std::int64_t V>
struct IntegerDefault {
  static Integer value() { return V; }
  static bool is(const Integer& x) { return x.value == V; }
};
struct EeTypeDefault {  // EndEntityType DEFAULT {app}: bit 0
  static Bits<8, 8> value() {
    Bits<8, 8> b;
    b.bits[0] = true;
    return b;
  }
  static bool is(const Bits<8, 8>& x) { return x.bits == value().bits; }
};
struct PsidGroupPermissions {
  static constexpr bool kExtensible = false;
  SubjectPermissions subjectPermissions;
  uper::Defaulted<Integer, IntegerDefault<1>> minChainLength;
  uper::Defaulted<Integer, IntegerDefault<0>> chainLengthRange;
  uper::Defaulted<Bits<8, 8>, EeTypeDefault> eeType;
  template <class V> void fields(V& v) {
    v("subjectPermissions", subjectPermissions);
    v("minChainLength", minChainLength);
    v("chainLengthRange", chainLengthRange);
    v("eeType", eeType);
  }
};
using SequenceOfPsidGroupPermissions = SeqOf<PsidGroupPermissions, 0, kMaxItems>;

COOPDRIVE_SEC_NAMES(DurationNames, false, "microseconds", "milliseconds", "seconds", "minutes", "hours",
                    "sixtyHours", "years");
using Duration = Choice<DurationNames, Uint16, Uint16, Uint16, Uint16, Uint16, Uint16, Uint16>;
struct ValidityPeriod {
  static constexpr bool kExtensible = false;
  Time32 start;
  Duration duration;
  template <class V> void fields(V& v) {
    v("start", start);
    v("duration", duration);
  }
};

COOPDRIVE_SEC_NAMES(CertificateIdNames, true, "linkageData", "name", "binaryId", "none");
using CertificateId = Choice<CertificateIdNames, Unsupported, IA5<0, 255>, Octets<1, 64>, Null>;

COOPDRIVE_SEC_NAMES(PublicVerificationKeyNames, true, "ecdsaNistP256", "ecdsaBrainpoolP256r1");
using PublicVerificationKey = Choice<PublicVerificationKeyNames, EccP256CurvePoint, EccP256CurvePoint>;
COOPDRIVE_SEC_NAMES(VerificationKeyIndicatorNames, true, "verificationKey", "reconstructionValue");
using VerificationKeyIndicator = Choice<VerificationKeyIndicatorNames, PublicVerificationKey, EccP256CurvePoint>;

struct ToBeSignedCertificate {
  static constexpr bool kExtensible = true;
  CertificateId id;
  HashedId3 cracaId;
  CrlSeries crlSeries;
  ValidityPeriod validityPeriod;
  std::optional<Unsupported> region;  ///< GeographicRegion: not used by the stack
  std::optional<Octets<1, 1>> assuranceLevel;
  std::optional<SequenceOfPsidSsp> appPermissions;
  std::optional<SequenceOfPsidGroupPermissions> certIssuePermissions;
  std::optional<SequenceOfPsidGroupPermissions> certRequestPermissions;
  std::optional<Null> canRequestRollover;
  std::optional<PublicEncryptionKey> encryptionKey;
  VerificationKeyIndicator verifyKeyIndicator;
  template <class V> void fields(V& v) {
    v("id", id);
    v("cracaId", cracaId);
    v("crlSeries", crlSeries);
    v("validityPeriod", validityPeriod);
    v("region", region);
    v("assuranceLevel", assuranceLevel);
    v("appPermissions", appPermissions);
    v("certIssuePermissions", certIssuePermissions);
    v("certRequestPermissions", certRequestPermissions);
    v("canRequestRollover", canRequestRollover);
    v("encryptionKey", encryptionKey);
    v("verifyKeyIndicator", verifyKeyIndicator);
  }
};

COOPDRIVE_SEC_NAMES(IssuerIdentifierNames, true, "sha256AndDigest", "self");  // ..., sha384AndDigest
using IssuerIdentifier = Choice<IssuerIdentifierNames, HashedId8, Enum<HashAlgorithmNames>>;
COOPDRIVE_SEC_NAMES(CertificateTypeNames, true, "explicit", "implicit");

/// CertificateBase (TS 103 097: an explicit certificate with its signature).
struct Certificate {
  static constexpr bool kExtensible = false;
  Int<3, 3> version{3};  ///< Uint8 (3)
  Enum<CertificateTypeNames> type;
  IssuerIdentifier issuer;
  ToBeSignedCertificate toBeSigned;
  std::optional<Signature> signature;
  template <class V> void fields(V& v) {
    v("version", version);
    v("type", type);
    v("issuer", issuer);
    v("toBeSigned", toBeSigned);
    v("signature", signature);
  }
};

// ---------------------------------------------------------------- secured data

struct HeaderInfo {
  static constexpr bool kExtensible = true;
  Psid psid;
  std::optional<Time64> generationTime;
  std::optional<Time64> expiryTime;
  std::optional<ThreeDLocation> generationLocation;
  std::optional<HashedId3> p2pcdLearningRequest;
  std::optional<MissingCrlIdentifier> missingCrlIdentifier;
  std::optional<EncryptionKey> encryptionKey;
  template <class V> void fields(V& v) {
    v("psid", psid);
    v("generationTime", generationTime);
    v("expiryTime", expiryTime);
    v("generationLocation", generationLocation);
    v("p2pcdLearningRequest", p2pcdLearningRequest);
    v("missingCrlIdentifier", missingCrlIdentifier);
    v("encryptionKey", encryptionKey);
  }
};

COOPDRIVE_SEC_NAMES(InnerContentNames, true, "unsecuredData");  // a signed payload's: unsecured only
using InnerContent = Choice<InnerContentNames, Opaque>;
/// Ieee1609Dot2Data inside SignedDataPayload: its content unsecuredData only (see the top).
struct InnerData {
  static constexpr bool kExtensible = false;
  Int<3, 3> protocolVersion{3};  ///< Uint8 (3)
  InnerContent content;
  template <class V> void fields(V& v) {
    v("protocolVersion", protocolVersion);
    v("content", content);
  }
};

COOPDRIVE_SEC_NAMES(HashedDataNames, true, "sha256HashedData");
using HashedData = Choice<HashedDataNames, Octets<32, 32>>;
struct SignedDataPayload {
  static constexpr bool kExtensible = true;
  std::optional<InnerData> data;
  std::optional<HashedData> extDataHash;
  template <class V> void fields(V& v) {
    v("data", data);
    v("extDataHash", extDataHash);
  }
};

struct ToBeSignedData {
  static constexpr bool kExtensible = false;
  SignedDataPayload payload;
  HeaderInfo headerInfo;
  template <class V> void fields(V& v) {
    v("payload", payload);
    v("headerInfo", headerInfo);
  }
};

using SequenceOfCertificate = SeqOf<Certificate, 0, kMaxItems>;
COOPDRIVE_SEC_NAMES(SignerIdentifierNames, true, "digest", "certificate", "self");
using SignerIdentifier = Choice<SignerIdentifierNames, HashedId8, SequenceOfCertificate, Null>;

struct SignedData {
  static constexpr bool kExtensible = false;
  Enum<HashAlgorithmNames> hashId;
  ToBeSignedData tbsData;
  SignerIdentifier signer;
  Signature signature;
  template <class V> void fields(V& v) {
    v("hashId", hashId);
    v("tbsData", tbsData);
    v("signer", signer);
    v("signature", signature);
  }
};

COOPDRIVE_SEC_NAMES(Ieee1609Dot2ContentNames, true, "unsecuredData", "signedData", "encryptedData",
                    "signedCertificateRequest");
using Ieee1609Dot2Content = Choice<Ieee1609Dot2ContentNames, Opaque, SignedData, Unsupported, Opaque>;

/// Ieee1609Dot2Data (TS 103 097: EtsiTs103097Data), protocolVersion 3.
struct Ieee1609Dot2Data {
  static constexpr bool kExtensible = false;
  Int<3, 3> protocolVersion{3};  ///< Uint8 (3)
  Ieee1609Dot2Content content;
  template <class V> void fields(V& v) {
    v("protocolVersion", protocolVersion);
    v("content", content);
  }
};

/// ITS-AIDs (ETSI TS 102 965): what a ticket permits and a header names.
namespace psid {
constexpr std::int64_t kCam = 36, kDenm = 37, kSpatem = 137, kMapem = 138;
/// MAVEN's own messages: no ITS-AID is assigned to them. 10173 (0x27BD, the AVs' awareness and
/// platoon messages) and 10174 (0x27BE, the RSU's LAM: an AV may not sign a lane advice) are
/// numbers of the stack's own, not registered; to be replaced by assigned ones.
constexpr std::int64_t kMaven = 0x27BD, kMavenLam = 0x27BE;
}  // namespace psid

}  // namespace sec

namespace uper {
/// Random tests leave out what the stack does not describe.
template <> struct NotRandom<Unsupported> : std::true_type {};
}  // namespace uper

}  // namespace v2x
}  // namespace coopdrive
