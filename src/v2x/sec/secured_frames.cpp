#include "coopdrive/v2x/sec/secured_frames.hpp"

#include "coopdrive/v2x/geonet.hpp"
#include "coopdrive/v2x/its/cam.hpp"
#include "coopdrive/v2x/its/lam.hpp"
#include "coopdrive/v2x/its/mapem.hpp"
#include "coopdrive/v2x/its/maven.hpp"
#include "coopdrive/v2x/its/spatem.hpp"
#include "coopdrive/v2x/oer.hpp"

namespace coopdrive {
namespace v2x {
namespace sec {

std::int64_t psidOfPort(std::uint16_t port) {
  switch (port) {
    case gn::port::kCam: return psid::kCam;
    case gn::port::kSpatem: return psid::kSpatem;
    case gn::port::kMapem: return psid::kMapem;
    case gn::port::kMavenLam: return psid::kMavenLam;  // the RSU's only
    case gn::port::kMavenAwareness:
    case gn::port::kMavenPlatoon: return psid::kMaven;  // the AVs' (docs/v2x_wire_format.md)
    default: return -1;  // a port the stack does not send on: signed for nothing it reads
  }
}

namespace {
/// Counts a SEQUENCE's OPTIONAL / DEFAULT components: its UPER preamble's bits.
struct PreambleBits {
  std::size_t n = 0;
  template <class X> void operator()(const char*, X&) { n += uper::IsOptional<X>::value || uper::IsDefaulted<X>::value; }
};
/// The first bit of the ItsPduHeader, the first component of every message the stack sends (its
/// description, its/*.hpp): after the extension bit (if extensible) and the preamble.
template <class T> std::size_t headerBit() {
  T t;
  PreambleBits c;
  t.fields(c);
  return (T::kExtensible ? 1 : 0) + c.n;
}

/// The ItsPduHeader stationID of the message on BTP port `port` (protocolVersion and messageID
/// of 8 bits each, then 32 bits), or none for a port the stack does not send on or a payload too short.
std::optional<std::uint32_t> stationIdOf(std::uint16_t port, const std::vector<std::uint8_t>& p) {
  static const std::size_t cam = headerBit<its::Cam>(), spatem = headerBit<its::Spatem>(),
                           mapem = headerBit<its::Mapem>(), lam = headerBit<its::Lam>(),
                           awareness = headerBit<its::MavenAwareness>(), platoon = headerBit<its::MavenPlatoon>();
  std::size_t header = 0;
  switch (port) {
    case gn::port::kCam: header = cam; break;
    case gn::port::kSpatem: header = spatem; break;
    case gn::port::kMapem: header = mapem; break;
    case gn::port::kMavenLam: header = lam; break;
    case gn::port::kMavenAwareness: header = awareness; break;
    case gn::port::kMavenPlatoon: header = platoon; break;
    default: return std::nullopt;
  }
  const std::size_t first = header + 16;  // the stationID's first bit
  if (p.size() * 8 < first + 32) return std::nullopt;
  std::uint32_t id = 0;
  for (std::size_t b = first; b < first + 32; ++b) id = id << 1 | ((p[b / 8] >> (7 - b % 8)) & 1u);
  return id;
}
}  // namespace

std::vector<std::uint8_t> signFrame(Signer& signer, const std::vector<std::uint8_t>& plain, double t) {
  const gn::Frame f = gn::decode(plain);
  const std::int64_t p = psidOfPort(f.destination_port);
  std::optional<ThreeDLocation> where;
  if (p == psid::kCam) {  // TS 103 097 5.2: a CAM's header carries its generation location
    ThreeDLocation l;
    l.latitude.value = f.source.latitude;
    l.longitude.value = f.source.longitude;
    l.elevation.value = 0xF000;  // ElevationInt unavailable (-409.6 m, 1609.2 6.4.23)
    where = l;
  }
  return gn::secure(plain, [&](const std::vector<std::uint8_t>& inner) { return signer.sign(inner, p, t, where); });
}

std::vector<std::uint8_t> innerOf(const std::uint8_t* data, std::size_t size, const std::vector<std::uint8_t>& secured,
                                  std::int64_t* psid) {
  const Ieee1609Dot2Data d = oer::decode<Ieee1609Dot2Data>(secured);
  const std::vector<std::uint8_t>* inner = nullptr;
  if (d.content.value.index() == 0) inner = &std::get<0>(d.content.value).bytes;
  if (d.content.value.index() == 1) {
    const auto& payload = std::get<1>(d.content.value).tbsData.payload.data;
    if (payload && payload->content.value.index() == 0) inner = &std::get<0>(payload->content.value).bytes;
    if (psid != nullptr) *psid = std::get<1>(d.content.value).tbsData.headerInfo.psid.value;
  }
  if (inner == nullptr) throw uper::DecodeError("a secured packet with neither unsecured nor signed data inside");
  return gn::unsecured(data, size, *inner);
}

std::optional<std::vector<std::uint8_t>> unverifiedInner(const std::uint8_t* data, std::size_t size, std::int64_t* psid) {
  const std::optional<std::vector<std::uint8_t>> secured = gn::securedPart(data, size);
  if (!secured) return std::nullopt;
  return innerOf(data, size, *secured, psid);
}

std::string signerLabel(const std::string& name, const HashedId8& digest) {
  return (name.empty() ? std::string("?") : name) + ' ' + toHex(digest.bytes);
}

FrameVerifier::FrameVerifier(Verifier verifier, bool require_signed)
    : verifier_(std::move(verifier)), require_signed_(require_signed) {}

OpenedFrame FrameVerifier::open(const std::uint8_t* data, std::size_t size, double now) {
  OpenedFrame out;
  std::optional<std::vector<std::uint8_t>> secured;
  try {
    secured = gn::securedPart(data, size);
  } catch (const gn::DecodeError&) {
    if (!require_signed_) {  // security off: the receiver judges it, as without this layer
      out.verdict = Verdict::kOk;
      out.frame.assign(data, data + size);
    }
    return counted(out);  // security on: kMalformed, not even a basic header
  }
  out.was_secured = secured.has_value();
  if (!secured) {
    out.verdict = require_signed_ ? Verdict::kUnsigned : Verdict::kOk;
    if (!require_signed_) out.frame.assign(data, data + size);
    return counted(out);
  }
  if (!require_signed_) {  // security off: the inner frame as it came, unverified (counted)
    try {
      out.frame = innerOf(data, size, *secured, &out.psid);
    } catch (const uper::DecodeError&) {
      return counted(out);  // kMalformed
    } catch (const gn::DecodeError&) {
      return counted(out);
    }
    unverified_++;
    out.verdict = Verdict::kOk;
    return counted(out);
  }
  Verified v = verifier_.verify(secured->data(), secured->size(), now);
  out.psid = v.psid;
  if (!v.signer.bytes.empty()) out.signer = signerLabel(v.signer_name, v.signer);
  out.signer_name = v.signer_name;
  out.verdict = v.verdict;
  if (v.verdict != Verdict::kOk) return counted(out);
  out.frame = gn::unsecured(data, size, v.payload);
  try {  // what it was signed for must be what it carries, from whom it says
    const gn::Frame g = gn::decode(out.frame);
    if (psidOfPort(g.destination_port) != v.psid) {
      out.verdict = Verdict::kPsidMismatch;
    } else if (!stations_.empty()) {
      const auto st = stations_.find(v.signer_name);
      const std::optional<std::uint32_t> id = stationIdOf(g.destination_port, g.payload);
      if (st == stations_.end() || !id || st->second != *id) out.verdict = Verdict::kStationMismatch;
    }
  } catch (const gn::DecodeError&) {
    out.verdict = Verdict::kMalformed;  // a signed packet whose inside is not a GN frame
  }
  if (out.verdict != Verdict::kOk) out.frame.clear();
  return counted(out);
}

}  // namespace sec
}  // namespace v2x
}  // namespace coopdrive
