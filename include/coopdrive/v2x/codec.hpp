#pragma once

// STL
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "coopdrive/v2x/messages.hpp"

namespace coopdrive {
namespace v2x {

/// The UDP wire format (docs/v2x_wire_format.md). A datagram is a 16-byte
/// header then the payload, all little-endian:
///   uint32 magic = 0x58564443 ("CDVX")   uint8 version = 2   uint8 type
///   uint16 reserved = 0                  uint32 payload length [bytes]
///   uint32 CRC-32 (IEEE 802.3, zlib's) of the payload
/// Payload fields: float64 (IEEE 754) in SI units; uint8 / uint16 integers;
/// strings as uint16 length + bytes (printable ASCII, <= 64); lists as uint8
/// count + items; booleans as uint8 0 / 1. Anything else is dropped and counted.
/// Types: 1 GlosaAdvice, 2 LaneAdvice, 3 PlatoonMessage, 4 Cam.
constexpr std::uint32_t kMagic = 0x58564443u;
/// 2: GlosaAdvice carries max_end_time and confidence (SPaT timing of
/// actuated signals); version 1 datagrams are dropped as bad_version. Types 3
/// (extended with predecessor, follower, distance state and trajectory) and 4
/// (Cam) came later within version 2: no type 3 datagram had been sent before.
constexpr std::uint8_t kVersion = 2;
constexpr std::size_t kHeaderSize = 16;
constexpr std::size_t kMaxDatagram = 4096;
enum class MessageType : std::uint8_t { kGlosaAdvice = 1, kLaneAdvice = 2, kPlatoonMessage = 3, kCam = 4 };
constexpr std::size_t kMaxString = 64;        ///< [bytes] per string
constexpr std::size_t kMaxEgressLanes = 8;    ///< GlosaAdvice::egress_lanes
constexpr std::size_t kMaxZones = 16;         ///< GlosaAdvice::zones
constexpr std::size_t kMaxTrajectory = 50;    ///< PlatoonMessage::trajectory samples
constexpr std::size_t kMaxRouteAhead = 16;    ///< Cam::route_ahead edges

/// Why a datagram was dropped.
enum class DecodeError : std::uint8_t {
  kShort = 0,       ///< shorter than the header, or than the header says
  kLong,            ///< longer than the header says, or than kMaxDatagram
  kBadMagic,
  kBadVersion,
  kUnknownType,
  kBadCrc,
  kMalformed,       ///< payload does not parse (truncated field, bad string, trailing bytes)
  kNonFinite,       ///< NaN or infinity in a field
  kOutOfRange,      ///< a value outside its documented range
  kFutureStamp,     ///< stamped later than the receiver's clock + its skew (it would never expire)
  kCount
};
const char* toString(DecodeError e);

using Message = std::variant<GlosaAdvice, LaneAdvice, PlatoonMessage, Cam>;

/// Encodes a message. @throws std::invalid_argument if it would not decode
/// (a value out of range, a string too long): the encoder never sends garbage.
std::vector<std::uint8_t> encode(const Message& msg);

/// Decodes datagrams and counts what it drops. Never throws on input.
class Decoder {
 public:
  /// The message, or nothing (then `error`, if given, says why).
  std::optional<Message> decode(const std::uint8_t* data, std::size_t size, DecodeError* error = nullptr);
  /// The same, and a message stamped after `now` + `max_future_skew` [s]
  /// (simulation time of the receiver) is dropped as kFutureStamp: an age
  /// check (now - stamp <= timeout) would pass it for ever. A non-finite
  /// `now` skips the check.
  std::optional<Message> decode(const std::uint8_t* data, std::size_t size, double now, double max_future_skew,
                                DecodeError* error = nullptr);
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t dropped(DecodeError e) const { return dropped_[static_cast<std::size_t>(e)]; }
  std::uint64_t droppedTotal() const;

 private:
  std::uint64_t accepted_ = 0;
  std::array<std::uint64_t, static_cast<std::size_t>(DecodeError::kCount)> dropped_{};
};

/// Checks the documented ranges; returns the first violation as text, or empty.
std::string validate(const Message& msg);

}  // namespace v2x
}  // namespace coopdrive
