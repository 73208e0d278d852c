#pragma once
// The run's block of UDP ports on 127.0.0.1 (docs/v2x_wire_format.md), the one
// place its arithmetic lives: block = port_base (config/v2x.yaml) + the run's
// v2x_port_offset, then
//   block + 0      the v2x_channel node (the radio)
//   block + 1      the RSU (rsu_emulator)
//   block + 2 + i  the AV with index i in scenario.yaml's `avs` list
// ROS-free; the library coopdrive_v2x (header only).
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>

namespace coopdrive {
namespace v2x {

class V2xPorts {
 public:
  static constexpr int kRsuSender = -1;  ///< senderOf(): the RSU

  /// @throws std::invalid_argument if port_base + offset is not a port (1..65535)
  V2xPorts(int port_base, int offset)
      : block_(checked(static_cast<long long>(port_base) + offset, "the block's first port")) {}

  int block() const { return block_; }
  /// The channel's port. @throws std::invalid_argument beyond 65535
  int channel() const { return block_; }
  /// The RSU's port. @throws std::invalid_argument beyond 65535
  int rsu() const { return checked(static_cast<long long>(block_) + 1, "the RSU's port"); }
  /// The port of the AV with index `index` in scenario.yaml's avs.
  /// @throws std::invalid_argument beyond 65535
  int av(std::size_t index) const {
    return checked(static_cast<long long>(block_) + 2 + static_cast<long long>(index),
                   ("the port of AV index " + std::to_string(index)).c_str());
  }
  /// Who sends from source port `port`: kRsuSender, an AV index < av_count, or nothing.
  std::optional<int> senderOf(int port, std::size_t av_count) const {
    const long long k = static_cast<long long>(port) - block_;
    if (k == 1) return kRsuSender;
    if (k >= 2 && k < 2 + static_cast<long long>(av_count)) return static_cast<int>(k - 2);
    return std::nullopt;
  }

 private:
  static int checked(long long port, const char* what) {
    if (port < 1 || port > 65535)
      throw std::invalid_argument(std::string("[V2xPorts] ") + what + " " + std::to_string(port) +
                                  " is not a UDP port (1..65535): check port_base and v2x_port_offset");
    return static_cast<int>(port);
  }
  int block_;
};

}  // namespace v2x
}  // namespace coopdrive
