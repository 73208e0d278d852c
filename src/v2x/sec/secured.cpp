#include "coopdrive/v2x/sec/secured.hpp"

// STL
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "coopdrive/v2x/oer.hpp"

namespace coopdrive {
namespace v2x {
namespace sec {

namespace {
constexpr std::int64_t kYearStartMs = 694310400000LL;  // 2026-01-01T00:00:00Z since 2004-01-01 (as the CAM's)
// 1609.2's Time32 / Time64 count TAI since 2004-01-01T00:00:00Z: the 5 leap seconds since then
// (2005-12-31, 2008-12-31, 2012-06-30, 2015-06-30, 2016-12-31; none announced after) are counted.
constexpr std::int64_t kLeapSeconds = 5;
constexpr std::size_t kMaxTickets = 4096;             // verified tickets cached (a city's stations: hundreds)

std::vector<std::uint8_t> key(const HashedId8& h) { return h.bytes; }

/// [s] a Duration's length (1609.2 6.4.15: years of 31556952 s).
double seconds(const Duration& d) {
  const double v = static_cast<double>(std::visit([](const auto& x) { return static_cast<std::int64_t>(x); }, d.value));
  switch (d.value.index()) {
    case 0: return v * 1e-6;
    case 1: return v * 1e-3;
    case 2: return v;
    case 3: return v * 60.0;
    case 4: return v * 3600.0;
    case 5: return v * 216000.0;
    default: return v * 31556952.0;
  }
}

bool permits(const SequenceOfPsidGroupPermissions& perms, std::int64_t psid) {
  for (const PsidGroupPermissions& g : perms.items) {
    if (g.subjectPermissions.value.index() == 1) return true;  // all
    for (const PsidSspRange& r : std::get<0>(g.subjectPermissions.value).items)
      if (r.psid.value == psid) return true;
  }
  return false;
}
bool inApp(const Certificate& c, std::int64_t psid) {
  if (!c.toBeSigned.appPermissions) return false;
  for (const PsidSsp& p : c.toBeSigned.appPermissions->items)
    if (p.psid.value == psid) return true;
  return false;
}
}  // namespace

std::int64_t time64(double t, double utc0) {
  return (kYearStartMs + kLeapSeconds * 1000) * 1000 + std::llround((utc0 + t) * 1e6);
}
std::int64_t time32(double t, double utc0) {
  return kYearStartMs / 1000 + kLeapSeconds + static_cast<std::int64_t>(std::floor(utc0 + t));
}

const char* toString(Verdict v) {
  switch (v) {
    case Verdict::kOk: return "ok";
    case Verdict::kMalformed: return "malformed";
    case Verdict::kUnsigned: return "unsigned";
    case Verdict::kUnknownSigner: return "unknown_signer";
    case Verdict::kUntrusted: return "untrusted";
    case Verdict::kExpired: return "expired";
    case Verdict::kNotPermitted: return "not_permitted";
    case Verdict::kStale: return "stale";
    case Verdict::kReplay: return "replay";
    case Verdict::kBadSignature: return "bad_signature";
    case Verdict::kPsidMismatch: return "psid_mismatch";
    case Verdict::kStationMismatch: return "station_mismatch";
    case Verdict::kCount: break;
  }
  return "?";
}

Certificate issue(const CertificateSpec& spec, const CompressedPoint& subject, const Certificate* issuer,
                  const EcKey& issuer_key) {
  if (spec.name.empty() || spec.name.size() > 255)
    throw std::invalid_argument("[sec::issue] a certificate's name must be 1..255 characters");
  if (spec.validity_hours <= 0 || spec.validity_hours > 65535)
    throw std::invalid_argument("[sec::issue] validity_hours must be 1..65535, got " + std::to_string(spec.validity_hours));
  if (spec.start < 0 || spec.start > 4294967295LL) throw std::invalid_argument("[sec::issue] start is not a Time32");
  Certificate c;
  c.type = 0;  // explicit
  if (issuer != nullptr)
    c.issuer.value.emplace<0>(hashedId8(*issuer));
  else
    c.issuer.value.emplace<1>(0);  // self, sha256
  ToBeSignedCertificate& t = c.toBeSigned;
  IA5<0, 255> name;
  name.text = spec.name;
  t.id.value.emplace<1>(std::move(name));
  t.cracaId = issuer != nullptr ? hashedId3(*issuer) : HashedId3{{0, 0, 0}};
  t.crlSeries = 0;
  t.validityPeriod.start = spec.start;
  t.validityPeriod.duration.value.emplace<4>(Uint16(spec.validity_hours));
  if (!spec.app.empty()) {
    t.appPermissions.emplace();
    for (std::int64_t p : spec.app) t.appPermissions->items.push_back({Psid(p), std::nullopt});
  }
  if (spec.issue_all || !spec.issue.empty()) {
    PsidGroupPermissions g;
    if (spec.issue_all) {
      g.subjectPermissions.value.emplace<1>();
    } else {
      auto& list = g.subjectPermissions.value.emplace<0>();
      for (std::int64_t p : spec.issue) list.items.push_back({Psid(p), std::nullopt});
    }
    t.certIssuePermissions.emplace();
    t.certIssuePermissions->items.push_back(std::move(g));
  }
  t.verifyKeyIndicator.value.emplace<0>().value.emplace<0>(toCurvePoint(subject));
  const Digest d = signatureInput(oer::encode(t), issuer != nullptr ? oer::encode(*issuer) : std::vector<std::uint8_t>{});
  Signature s;
  s.value.emplace<0>(issuer_key.sign(d));
  c.signature = std::move(s);
  return c;
}

CompressedPoint verificationKey(const Certificate& c) {
  const VerificationKeyIndicator& v = c.toBeSigned.verifyKeyIndicator;
  if (v.value.index() != 0 || std::get<0>(v.value).value.index() != 0)
    throw std::invalid_argument("[sec] a certificate without a NIST P-256 verification key");
  return fromCurvePoint(std::get<0>(std::get<0>(v.value).value));
}

// ---------------------------------------------------------------- Signer

Signer::Signer(Certificate ticket, EcKey key, Params params)
    : ticket_(std::move(ticket)),
      key_(std::move(key)),
      params_(params),
      ticket_hash_(sha256(oer::encode(ticket_))),
      digest_(hashedId8(ticket_hash_)) {
  if (!(verificationKey(ticket_) == key_.publicKey()))
    throw std::invalid_argument("[sec::Signer] the key is not the ticket's");
  if (!(params_.certificate_interval >= 0.0)) throw std::invalid_argument("[sec::Signer] certificate_interval must be >= 0 [s]");
}

std::vector<std::uint8_t> Signer::sign(const std::vector<std::uint8_t>& payload, std::int64_t psid, double t,
                                       const std::optional<ThreeDLocation>& location) {
  if (payload.size() > kMaxOpaque) throw std::invalid_argument("[sec::Signer] a payload beyond 65535 octets");
  SignedData sd;
  sd.hashId = 0;  // sha256
  InnerData inner;
  inner.content.value.emplace<0>(Opaque{payload});
  sd.tbsData.payload.data = std::move(inner);
  HeaderInfo& h = sd.tbsData.headerInfo;
  h.psid = psid;
  h.generationTime = Time64(time64(t, params_.utc_second_of_hour_at_zero));
  h.generationLocation = location;
  if (t - last_certificate_ >= params_.certificate_interval - 1e-9) {
    sd.signer.value.emplace<1>().items.push_back(ticket_);
    last_certificate_ = t;
  } else {
    sd.signer.value.emplace<0>(digest_);
  }
  sd.signature.value.emplace<0>(key_.sign(signatureInput(sha256(oer::encode(sd.tbsData)), ticket_hash_)));
  Ieee1609Dot2Data d;
  d.content.value.emplace<1>(std::move(sd));
  return oer::encode(d);
}

// ---------------------------------------------------------------- Verifier

Verifier::Known Verifier::known(const Certificate& c, const CompressedPoint& key, std::shared_ptr<const PublicKey> loaded,
                                const Known* issuer) {
  return Known{c, key, std::move(loaded), sha256(oer::encode(c)), issuer};
}

Verifier::Verifier(const std::vector<Certificate>& roots, const std::vector<Certificate>& authorities, Params params)
    : params_(params) {
  for (const Certificate& r : roots) {
    if (r.issuer.value.index() != 1 || !r.signature || r.signature->value.index() != 0)
      throw std::invalid_argument("[sec::Verifier] a root that is not self-signed with P-256");
    Known k = known(r, verificationKey(r), nullptr, nullptr);
    if (!sec::verify(k.key, signatureInput(oer::encode(r.toBeSigned), {}), std::get<0>(r.signature->value)))
      throw std::invalid_argument("[sec::Verifier] a root whose self-signature does not verify");
    const std::vector<std::uint8_t> id = key(hashedId8(k.hash));
    authorities_[id] = std::move(k);
  }
  for (const Certificate& a : authorities) {
    const Known* issuer = nullptr;
    if (a.issuer.value.index() == 0) {
      const auto it = authorities_.find(std::get<0>(a.issuer.value).bytes);
      if (it != authorities_.end() && it->second.issuer == nullptr) issuer = &it->second;
    }
    if (issuer == nullptr) throw std::invalid_argument("[sec::Verifier] an authority not issued by a root of the store");
    if (!a.signature || a.signature->value.index() != 0 ||
        !sec::verify(issuer->key, signatureInput(sha256(oer::encode(a.toBeSigned)), issuer->hash), std::get<0>(a.signature->value)))
      throw std::invalid_argument("[sec::Verifier] an authority whose signature by its root does not verify");
    Known k = known(a, verificationKey(a), nullptr, issuer);
    const std::vector<std::uint8_t> id = key(hashedId8(k.hash));
    authorities_[id] = std::move(k);
  }
}

bool Verifier::validAt(const Certificate& c, double now) const {
  const double start = static_cast<double>(c.toBeSigned.validityPeriod.start.value);
  const double end = start + seconds(c.toBeSigned.validityPeriod.duration);
  const double t = static_cast<double>(time32(now, params_.utc_second_of_hour_at_zero));
  return t >= start && t < end;
}

Verdict Verifier::checkTicket(const Certificate& c, double now, const Known** out) {
  if (c.type.value != 0 || c.issuer.value.index() != 0 || !c.signature || c.signature->value.index() != 0)
    return Verdict::kUntrusted;
  const auto aa = authorities_.find(std::get<0>(c.issuer.value).bytes);
  if (aa == authorities_.end()) return Verdict::kUntrusted;
  CompressedPoint k;
  try {
    k = verificationKey(c);
  } catch (const std::invalid_argument&) {
    return Verdict::kUntrusted;
  }
  ecdsa_++;
  if (!sec::verify(aa->second.key, signatureInput(sha256(oer::encode(c.toBeSigned)), aa->second.hash),
              std::get<0>(c.signature->value)))
    return Verdict::kUntrusted;
  if (c.toBeSigned.appPermissions) {
    const auto& perms = aa->second.cert.toBeSigned.certIssuePermissions;
    for (const PsidSsp& p : c.toBeSigned.appPermissions->items)
      if (!perms || !permits(*perms, p.psid.value)) return Verdict::kNotPermitted;
  }
  std::shared_ptr<const PublicKey> loaded = PublicKey::load(k);  // once per ticket: each message is then one ECDSA
  if (!loaded) return Verdict::kUntrusted;
  if (tickets_.size() >= kMaxTickets) tickets_.erase(tickets_.begin());
  Known t = known(c, k, std::move(loaded), &aa->second);
  Known& stored = tickets_[key(hashedId8(t.hash))];
  stored = std::move(t);
  *out = &stored;
  (void)now;
  return Verdict::kOk;
}

Verified Verifier::verify(const std::uint8_t* data, std::size_t size, double now) {
  Verified v;
  Ieee1609Dot2Data d;
  try {
    d = oer::decode<Ieee1609Dot2Data>(data, size);
  } catch (const uper::DecodeError&) {
    return counted(v);  // kMalformed
  }
  if (d.content.value.index() != 1) {
    v.verdict = Verdict::kUnsigned;
    return counted(v);
  }
  const SignedData& sd = std::get<1>(d.content.value);
  const HeaderInfo& h = sd.tbsData.headerInfo;
  v.psid = h.psid.value;
  if (!sd.tbsData.payload.data || sd.tbsData.payload.data->content.value.index() != 0 || sd.signature.value.index() != 0)
    return counted(v);  // kMalformed: no unsecured data inside, or not an ECDSA P-256 signature
  // Its generation time, against the receiver's clock.
  const std::int64_t now64 = time64(now, params_.utc_second_of_hour_at_zero);
  if (!h.generationTime || std::abs(static_cast<double>(h.generationTime->value - now64)) > params_.max_age * 1e6) {
    v.verdict = Verdict::kStale;
    return counted(v);
  }
  // Its signer: a ticket known by digest, or one it carries (its chain checked once, then cached).
  const Known* ticket = nullptr;
  switch (sd.signer.value.index()) {
    case 0: {
      const auto it = tickets_.find(std::get<0>(sd.signer.value).bytes);
      if (it == tickets_.end()) {
        v.verdict = Verdict::kUnknownSigner;
        v.signer = std::get<0>(sd.signer.value);
        return counted(v);
      }
      ticket = &it->second;
      break;
    }
    case 1: {
      const auto& certs = std::get<1>(sd.signer.value).items;
      if (certs.size() != 1) {
        v.verdict = Verdict::kUntrusted;  // TS 103 097: exactly the ticket
        return counted(v);
      }
      const auto it = tickets_.find(key(hashedId8(certs[0])));
      if (it != tickets_.end()) {
        ticket = &it->second;
      } else {
        const Verdict c = checkTicket(certs[0], now, &ticket);
        if (c != Verdict::kOk) {
          v.verdict = c;
          return counted(v);
        }
      }
      break;
    }
    default:
      v.verdict = Verdict::kUntrusted;  // self-signed messages: nothing vouches for them
      return counted(v);
  }
  v.signer = hashedId8(ticket->hash);
  if (ticket->cert.toBeSigned.id.value.index() == 1) v.signer_name = std::get<1>(ticket->cert.toBeSigned.id.value).text;
  for (const Known* c = ticket; c != nullptr; c = c->issuer)
    if (!validAt(c->cert, now)) {
      v.verdict = Verdict::kExpired;
      return counted(v);
    }
  if (!inApp(ticket->cert, v.psid)) {
    v.verdict = Verdict::kNotPermitted;
    return counted(v);
  }
  const std::vector<std::uint8_t> tbs = oer::encode(sd.tbsData);
  const Digest tbs_hash = sha256(tbs);
  SeenKey seen_key;
  std::copy(v.signer.bytes.begin(), v.signer.bytes.end(), seen_key.begin());
  std::copy(tbs_hash.begin(), tbs_hash.end(), seen_key.begin() + 8);
  if (seen_.count(seen_key)) {
    v.verdict = Verdict::kReplay;
    return counted(v);
  }
  ecdsa_++;
  if (!ticket->loaded->verify(signatureInput(tbs_hash, ticket->hash), std::get<0>(sd.signature.value))) {
    v.verdict = Verdict::kBadSignature;
    return counted(v);
  }
  // Remembered only once genuine (a forgery cannot fill the window); the old ones go.
  seen_.insert(seen_key);
  seen_order_.emplace_back(now, seen_key);
  while (!seen_order_.empty() && (now - seen_order_.front().first > params_.replay_window || now < seen_order_.front().first - params_.replay_window)) {
    seen_.erase(seen_order_.front().second);
    seen_order_.pop_front();
  }
  v.verdict = Verdict::kOk;
  v.payload = std::get<0>(sd.tbsData.payload.data->content.value).bytes;
  return counted(v);
}

// ---------------------------------------------------------------- files

Certificate readCertificate(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::invalid_argument("[sec] cannot read the certificate " + path);
  const std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  try {
    return oer::decode<Certificate>(b);
  } catch (const uper::DecodeError& e) {
    throw std::invalid_argument("[sec] " + path + " is not a COER certificate: " + e.what());
  }
}

TrustStore readTrustStore(const std::string& dir) {
  const std::string list = dir + "/trust.txt";
  std::ifstream f(list);
  if (!f) throw std::invalid_argument("[sec] cannot read the trust store " + list);
  TrustStore t;
  std::string line;
  for (int n = 1; std::getline(f, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string kind, file, extra;
    ss >> kind >> file;
    if (file.empty() || (ss >> extra) || (kind != "root" && kind != "authority"))
      throw std::invalid_argument("[sec] " + list + ":" + std::to_string(n) + ": not 'root <file>' or 'authority <file>'");
    if (file.find('/') != std::string::npos)
      throw std::invalid_argument("[sec] " + list + ":" + std::to_string(n) + ": a file of the folder, not a path");
    (kind == "root" ? t.roots : t.authorities).push_back(readCertificate(dir + "/" + file));
  }
  if (t.roots.empty()) throw std::invalid_argument("[sec] " + list + " names no root");
  return t;
}

Signer signerOf(const std::string& dir, const std::string& name, Signer::Params params) {
  Certificate ticket = readCertificate(dir + "/" + name + ".cert");  // first: the certificate names the station
  return Signer(std::move(ticket), EcKey::readPem(dir + "/" + name + ".key.pem"), params);
}

}  // namespace sec
}  // namespace v2x
}  // namespace coopdrive
