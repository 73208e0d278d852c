#pragma once
// GeoNetworking (ETSI EN 302 636-4-1 V1.4.1) and BTP-B (EN 302 636-5-1) framing of the ETSI ITS
// messages (issue 20): one GN frame carries one BTP-B packet carrying one UPER message, the
// well-known BTP ports of TS 103 248 telling which. Between the stack's processes the carrier
// stays UDP, one GN frame per datagram (docs/v2x_wire_format.md).
//
// Supported: the basic header (version 1, next header = common header; a secured packet is
// refused), the common header, the single-hop broadcast (SHB) and GeoBroadcast (GBC: circle,
// rectangle, ellipse) extended headers with their long position vector, and BTP-B. All
// fields big-endian, as on the air.

// STL
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace coopdrive {
namespace v2x {
namespace gn {

/// A frame that is not a GN + BTP-B frame this stack reads: the text says which field.
struct DecodeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// BTP-B destination ports (ETSI TS 103 248).
namespace port {
constexpr std::uint16_t kCam = 2001, kDenm = 2002, kMapem = 2003, kSpatem = 2004, kIvim = 2006, kCpm = 2009;
/// MAVEN's own messages (docs/v2x_wire_format.md): ports TS 103 248 does not assign.
constexpr std::uint16_t kMavenLam = 2190, kMavenAwareness = 2191, kMavenPlatoon = 2192;
}  // namespace port

/// GN_ADDR: M (manual), ST (ITS station type, as the CAM's StationType), MID (48-bit link-layer address).
struct Address {
  bool manual = false;
  std::uint8_t station_type = 5;  ///< 0..31 (5 passenger car, 15 roadside unit)
  std::uint64_t mid = 0;          ///< 48 bits
  bool operator==(const Address& o) const { return manual == o.manual && station_type == o.station_type && mid == o.mid; }
};

/// Long position vector (EN 302 636-4-1 9.5.2): the sender at a time.
struct LongPositionVector {
  Address address;
  std::uint32_t timestamp = 0;  ///< TST: ms since 2004-01-01 TAI, mod 2^32
  std::int32_t latitude = 0;    ///< 0.1 micro-degree
  std::int32_t longitude = 0;   ///< 0.1 micro-degree
  bool position_accurate = false;  ///< PAI
  std::int16_t speed = 0;       ///< 0.01 m/s, 15 bits signed (-16384..16383)
  std::uint16_t heading = 0;    ///< 0.1 degree from north, clockwise (0..3599)
  bool operator==(const LongPositionVector& o) const {
    return address == o.address && timestamp == o.timestamp && latitude == o.latitude && longitude == o.longitude &&
           position_accurate == o.position_accurate && speed == o.speed && heading == o.heading;
  }
};

enum class Shape : std::uint8_t { kCircle = 0, kRectangle = 1, kEllipse = 2 };

/// The GeoBroadcast destination area (centre, half axes a / b [m], angle [degree from north]).
struct GeoArea {
  Shape shape = Shape::kCircle;
  std::int32_t latitude = 0, longitude = 0;  ///< 0.1 micro-degree
  std::uint16_t distance_a = 0, distance_b = 0, angle = 0;
  bool operator==(const GeoArea& o) const {
    return shape == o.shape && latitude == o.latitude && longitude == o.longitude && distance_a == o.distance_a &&
           distance_b == o.distance_b && angle == o.angle;
  }
};

enum class Kind : std::uint8_t { kSingleHopBroadcast, kGeoBroadcast };

struct Frame {
  // Basic header
  std::uint8_t lifetime = 0x1A;     ///< LT: multiplier (6 bits) and base (2 bits: 50 ms, 1 s, 10 s, 100 s); 0x1A = 60 s
  std::uint8_t hop_limit = 1;       ///< RHL
  // Common header
  Kind kind = Kind::kSingleHopBroadcast;
  std::uint8_t traffic_class = 2;
  bool mobile = true;               ///< the sender moves (an RSU: false)
  std::uint8_t max_hop_limit = 1;   ///< MHL
  // Extended header
  std::uint16_t sequence = 0;       ///< GBC only
  LongPositionVector source;
  GeoArea area;                     ///< GBC only
  // BTP-B
  std::uint16_t destination_port = port::kCam;
  std::uint16_t destination_port_info = 0;
  std::vector<std::uint8_t> payload;  ///< the UPER message
};

/// Lifetime code of a lifetime [s] (the smallest base that holds it), and back.
std::uint8_t lifetimeCode(double seconds);
double lifetimeSeconds(std::uint8_t code);

/// The GN frame's octets. @throws std::invalid_argument for a value its field cannot hold.
std::vector<std::uint8_t> encode(const Frame& f);

/// @throws DecodeError naming the field: truncated, version != 1, a secured packet, a header
///         type other than SHB / GBC, BTP-A or IPv6, a payload length that is not the frame's.
Frame decode(const std::uint8_t* data, std::size_t size);
inline Frame decode(const std::vector<std::uint8_t>& d) { return decode(d.data(), d.size()); }

/// A secured packet (EN 302 636-4-1 9.4: basic header with next header 2, then the secured
/// packet, an EtsiTs103097Data whose payload is the common header, the extended header and BTP):
/// the frame `plain` (from encode()) with its part after the basic header replaced by
/// `secure(that part)`. @throws DecodeError if `plain` is not a GN frame of ours
std::vector<std::uint8_t> secure(const std::vector<std::uint8_t>& plain,
                                 const std::function<std::vector<std::uint8_t>(const std::vector<std::uint8_t>&)>& secure);
/// The secured packet of a frame (the octets after its basic header), or nothing if the frame is
/// not secured (next header 1). @throws DecodeError for a frame too short for a basic header,
/// or of a GN version other than 1
std::optional<std::vector<std::uint8_t>> securedPart(const std::uint8_t* data, std::size_t size);
/// The plain frame of a secured one whose secured packet verified: its basic header (next
/// header 1) and `inner`, the verified payload. @throws DecodeError as securedPart()
std::vector<std::uint8_t> unsecured(const std::uint8_t* data, std::size_t size, const std::vector<std::uint8_t>& inner);

}  // namespace gn
}  // namespace v2x
}  // namespace coopdrive
