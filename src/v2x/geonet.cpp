#include "coopdrive/v2x/geonet.hpp"

// STL
#include <algorithm>
#include <cmath>

namespace coopdrive {
namespace v2x {
namespace gn {

namespace {
constexpr std::size_t kBasic = 4, kCommon = 8, kLpv = 24, kShbExt = kLpv + 4, kGbcExt = 4 + kLpv + 16, kBtp = 4;
constexpr std::uint8_t kHtGbc = 4, kHtTsb = 5, kNhCommon = 1, kNhSecured = 2, kNhBtpA = 1, kNhBtpB = 2;

class Out {
 public:
  void u8(std::uint32_t v) { b.push_back(static_cast<std::uint8_t>(v)); }
  void u16(std::uint32_t v) {
    u8(v >> 8);
    u8(v);
  }
  void u32(std::uint32_t v) {
    u16(v >> 16);
    u16(v);
  }
  std::vector<std::uint8_t> b;
};

class In {
 public:
  In(const std::uint8_t* d, std::size_t n) : d_(d), n_(n) {}
  std::uint32_t u8(const char* what) {
    if (pos_ >= n_) throw DecodeError(std::string("the frame ends in its ") + what + " (" + std::to_string(n_) + " octets)");
    return d_[pos_++];
  }
  std::uint32_t u16(const char* what) { return (u8(what) << 8) | u8(what); }
  std::uint32_t u32(const char* what) { return (u16(what) << 16) | u16(what); }
  std::size_t left() const { return n_ - pos_; }
  std::size_t pos() const { return pos_; }

 private:
  const std::uint8_t* d_;
  std::size_t n_, pos_ = 0;
};

void lpvOut(Out& o, const LongPositionVector& p) {
  if (p.address.station_type > 31) throw std::invalid_argument("[gn::encode] station type " + std::to_string(p.address.station_type) + " > 31");
  if (p.address.mid >> 48) throw std::invalid_argument("[gn::encode] MID wider than 48 bits");
  if (p.speed < -16384 || p.speed > 16383) throw std::invalid_argument("[gn::encode] speed outside 15 bits");
  if (p.heading > 3599) throw std::invalid_argument("[gn::encode] heading " + std::to_string(p.heading) + " > 3599");
  const std::uint64_t addr = (std::uint64_t{p.address.manual} << 63) | (std::uint64_t{p.address.station_type} << 58) | p.address.mid;
  o.u32(static_cast<std::uint32_t>(addr >> 32));
  o.u32(static_cast<std::uint32_t>(addr));
  o.u32(p.timestamp);
  o.u32(static_cast<std::uint32_t>(p.latitude));
  o.u32(static_cast<std::uint32_t>(p.longitude));
  o.u16((p.position_accurate ? 0x8000u : 0u) | (static_cast<std::uint16_t>(p.speed) & 0x7FFFu));
  o.u16(p.heading);
}

LongPositionVector lpvIn(In& in) {
  LongPositionVector p;
  const std::uint64_t addr = (std::uint64_t{in.u32("position vector")} << 32) | in.u32("position vector");
  p.address.manual = (addr >> 63) & 1u;
  p.address.station_type = static_cast<std::uint8_t>((addr >> 58) & 31u);
  p.address.mid = addr & 0xFFFFFFFFFFFFull;
  p.timestamp = in.u32("position vector");
  p.latitude = static_cast<std::int32_t>(in.u32("position vector"));
  p.longitude = static_cast<std::int32_t>(in.u32("position vector"));
  const std::uint32_t ps = in.u16("position vector");
  p.position_accurate = (ps & 0x8000u) != 0;
  // 15-bit two's complement speed
  p.speed = static_cast<std::int16_t>((ps & 0x4000u) ? static_cast<std::int32_t>(ps & 0x7FFFu) - 0x8000 : static_cast<std::int32_t>(ps & 0x7FFFu));
  p.heading = static_cast<std::uint16_t>(in.u16("position vector"));
  if (p.heading > 3599) throw DecodeError("position vector: heading " + std::to_string(p.heading) + " > 3599");
  if (p.latitude < -900000000 || p.latitude > 900000000) throw DecodeError("position vector: latitude outside +-90 degrees");
  if (p.longitude < -1800000000 || p.longitude > 1800000000) throw DecodeError("position vector: longitude outside +-180 degrees");
  return p;
}
}  // namespace

std::uint8_t lifetimeCode(double seconds) {
  static constexpr double kBase[] = {0.05, 1.0, 10.0, 100.0};
  if (!(seconds > 0.0) || !std::isfinite(seconds)) throw std::invalid_argument("[gn::lifetimeCode] lifetime must be > 0");
  for (int b = 0; b < 4; ++b) {
    const double m = std::round(seconds / kBase[b]);
    if (m <= 63.0) return static_cast<std::uint8_t>((static_cast<int>(std::max(1.0, m)) << 2) | b);
  }
  throw std::invalid_argument("[gn::lifetimeCode] lifetime above 6300 s");
}

double lifetimeSeconds(std::uint8_t code) {
  static constexpr double kBase[] = {0.05, 1.0, 10.0, 100.0};
  return (code >> 2) * kBase[code & 3u];
}

std::vector<std::uint8_t> encode(const Frame& f) {
  const std::size_t pl = kBtp + f.payload.size();
  if (pl > 0xFFFF) throw std::invalid_argument("[gn::encode] payload of " + std::to_string(f.payload.size()) + " octets");
  if (f.kind == Kind::kGeoBroadcast && static_cast<std::uint8_t>(f.area.shape) > 2)
    throw std::invalid_argument("[gn::encode] unknown GeoArea shape");
  Out o;
  // Basic header: version 1, next header = common header.
  o.u8((1u << 4) | kNhCommon);
  o.u8(0);
  o.u8(f.lifetime);
  o.u8(f.hop_limit);
  // Common header: next header BTP-B, header type / subtype, traffic class, flags, PL, MHL.
  o.u8(kNhBtpB << 4);
  if (f.kind == Kind::kSingleHopBroadcast)
    o.u8(kHtTsb << 4);  // TSB, subtype 0: single-hop broadcast
  else
    o.u8((kHtGbc << 4) | static_cast<std::uint8_t>(f.area.shape));
  o.u8(f.traffic_class);
  o.u8(f.mobile ? 0x80u : 0u);
  o.u16(static_cast<std::uint32_t>(pl));
  o.u8(f.max_hop_limit);
  o.u8(0);
  if (f.kind == Kind::kSingleHopBroadcast) {
    lpvOut(o, f.source);
    o.u32(0);  // media-dependent data
  } else {
    o.u16(f.sequence);
    o.u16(0);
    lpvOut(o, f.source);
    o.u32(static_cast<std::uint32_t>(f.area.latitude));
    o.u32(static_cast<std::uint32_t>(f.area.longitude));
    o.u16(f.area.distance_a);
    o.u16(f.area.distance_b);
    o.u16(f.area.angle);
    o.u16(0);
  }
  o.u16(f.destination_port);
  o.u16(f.destination_port_info);
  o.b.insert(o.b.end(), f.payload.begin(), f.payload.end());
  return o.b;
}

Frame decode(const std::uint8_t* data, std::size_t size) {
  In in(data, size);
  Frame f;
  const std::uint32_t vnh = in.u8("basic header");
  if ((vnh >> 4) != 1) throw DecodeError("basic header: GN version " + std::to_string(vnh >> 4) + ", not 1");
  if ((vnh & 15u) == kNhSecured) throw DecodeError("basic header: a secured packet (not read by this stack yet)");
  if ((vnh & 15u) != kNhCommon) throw DecodeError("basic header: next header " + std::to_string(vnh & 15u) + ", not the common header");
  in.u8("basic header");
  f.lifetime = static_cast<std::uint8_t>(in.u8("basic header"));
  f.hop_limit = static_cast<std::uint8_t>(in.u8("basic header"));
  const std::uint32_t nh = in.u8("common header") >> 4;
  if (nh == kNhBtpA) throw DecodeError("common header: BTP-A (interactive), not BTP-B");
  if (nh != kNhBtpB) throw DecodeError("common header: next header " + std::to_string(nh) + ", not BTP-B");
  const std::uint32_t hth = in.u8("common header");
  const std::uint32_t ht = hth >> 4, hst = hth & 15u;
  if (ht == kHtTsb && hst == 0) {
    f.kind = Kind::kSingleHopBroadcast;
  } else if (ht == kHtGbc && hst <= 2) {
    f.kind = Kind::kGeoBroadcast;
    f.area.shape = static_cast<Shape>(hst);
  } else {
    throw DecodeError("common header: header type " + std::to_string(ht) + "/" + std::to_string(hst) +
                      ", neither single-hop broadcast (5/0) nor GeoBroadcast (4/0..2)");
  }
  f.traffic_class = static_cast<std::uint8_t>(in.u8("common header"));
  f.mobile = (in.u8("common header") & 0x80u) != 0;
  const std::uint32_t pl = in.u16("common header");
  f.max_hop_limit = static_cast<std::uint8_t>(in.u8("common header"));
  in.u8("common header");
  if (f.kind == Kind::kSingleHopBroadcast) {
    f.source = lpvIn(in);
    in.u32("SHB header");
  } else {
    f.sequence = static_cast<std::uint16_t>(in.u16("GBC header"));
    in.u16("GBC header");
    f.source = lpvIn(in);
    f.area.latitude = static_cast<std::int32_t>(in.u32("GBC header"));
    f.area.longitude = static_cast<std::int32_t>(in.u32("GBC header"));
    f.area.distance_a = static_cast<std::uint16_t>(in.u16("GBC header"));
    f.area.distance_b = static_cast<std::uint16_t>(in.u16("GBC header"));
    f.area.angle = static_cast<std::uint16_t>(in.u16("GBC header"));
    in.u16("GBC header");
  }
  if (pl != in.left())
    throw DecodeError("common header: payload length " + std::to_string(pl) + ", the frame has " + std::to_string(in.left()) +
                      " octets after the GN headers");
  if (pl < kBtp) throw DecodeError("BTP-B header: " + std::to_string(pl) + " octets, needs 4");
  f.destination_port = static_cast<std::uint16_t>(in.u16("BTP-B header"));
  f.destination_port_info = static_cast<std::uint16_t>(in.u16("BTP-B header"));
  f.payload.assign(data + in.pos(), data + size);
  return f;
}

namespace {
void basicHeader(const std::uint8_t* data, std::size_t size) {
  if (size < kBasic) throw DecodeError("the frame ends in its basic header (" + std::to_string(size) + " octets)");
  if ((data[0] >> 4) != 1) throw DecodeError("basic header: GN version " + std::to_string(data[0] >> 4) + ", not 1");
}
}  // namespace

std::vector<std::uint8_t> secure(const std::vector<std::uint8_t>& plain,
                                 const std::function<std::vector<std::uint8_t>(const std::vector<std::uint8_t>&)>& sign) {
  basicHeader(plain.data(), plain.size());
  if ((plain[0] & 15u) != kNhCommon) throw DecodeError("basic header: not a plain frame (next header 1)");
  const std::vector<std::uint8_t> secured = sign(std::vector<std::uint8_t>(plain.begin() + kBasic, plain.end()));
  std::vector<std::uint8_t> out(kBasic + secured.size());
  out[0] = static_cast<std::uint8_t>((1u << 4) | kNhSecured);
  for (std::size_t i = 1; i < kBasic; ++i) out[i] = plain[i];
  std::copy(secured.begin(), secured.end(), out.begin() + kBasic);
  return out;
}

std::optional<std::vector<std::uint8_t>> securedPart(const std::uint8_t* data, std::size_t size) {
  basicHeader(data, size);
  if ((data[0] & 15u) != kNhSecured) return std::nullopt;
  return std::vector<std::uint8_t>(data + kBasic, data + size);
}

std::vector<std::uint8_t> unsecured(const std::uint8_t* data, std::size_t size, const std::vector<std::uint8_t>& inner) {
  basicHeader(data, size);
  std::vector<std::uint8_t> out(kBasic + inner.size());  // sized once (GCC 12 warns of insert after a range)
  out[0] = static_cast<std::uint8_t>((1u << 4) | kNhCommon);
  for (std::size_t i = 1; i < kBasic; ++i) out[i] = data[i];
  std::copy(inner.begin(), inner.end(), out.begin() + kBasic);
  return out;
}

}  // namespace gn
}  // namespace v2x
}  // namespace coopdrive
