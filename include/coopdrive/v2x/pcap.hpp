#pragma once
// Recordings of the GeoNetworking frames a station received, as pcap files (issue 20) that
// Wireshark and tshark read: libpcap, link type Ethernet (DLT_EN10MB), each frame an Ethernet II
// header (destination broadcast, source the sender's GN_ADDR MID, EtherType 0x8947
// GeoNetworking) and the GN frame as it came over the air. The capture time is the frame's
// simulation time on UTC: kEpoch (2026-01-01T00:00:00Z, the emulation's year) +
// its::SpatClock::utc_second_of_hour_at_zero + t. Written next to the rosbag (v2x/raw) by
// v2x_interface with pcap:=true; read by v2x_replay like a bag. ROS-free.

// STL
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coopdrive/v2x/its/spat_timing.hpp"

namespace coopdrive {
namespace v2x {

constexpr std::int64_t kPcapEpoch = 1767225600;  ///< [s] 2026-01-01T00:00:00Z
constexpr std::uint16_t kEtherTypeGeoNetworking = 0x8947;

struct CapturedFrame {
  double t = 0.0;                  ///< [s] simulation time
  std::vector<std::uint8_t> data;  ///< the GN frame (without the Ethernet header)
  std::uint64_t source_mac = 0;    ///< 48 bits
};

class PcapWriter {
 public:
  /// @throws std::runtime_error naming the file if it cannot be written
  PcapWriter(const std::string& path, its::SpatClock clock);
  ~PcapWriter();
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;
  void write(const CapturedFrame& f);
  void flush();
  std::uint64_t written() const { return written_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  its::SpatClock clock_;
  std::uint64_t written_ = 0;
};

/// Reads a whole capture. Frames that are not Ethernet II GeoNetworking are skipped (counted).
/// @throws std::runtime_error naming the file: unreadable, not a pcap, not Ethernet
struct PcapContents {
  std::vector<CapturedFrame> frames;
  std::uint64_t skipped = 0;  ///< not GeoNetworking
};
PcapContents readPcap(const std::string& path, its::SpatClock clock);

}  // namespace v2x
}  // namespace coopdrive
