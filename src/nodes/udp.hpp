#pragma once
// Minimal UDP on loopback for the V2X nodes (POSIX sockets).
#include <arpa/inet.h>
#include <fcntl.h>
#include <poll.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace coopdrive {
namespace nodes {

class UdpSocket {
 public:
  /// A socket; bound to 127.0.0.1:port when port > 0 (receiver), unbound otherwise (sender).
  explicit UdpSocket(int port) {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
    if (port > 0) {
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_port = htons(static_cast<std::uint16_t>(port));
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0) {
        const std::string why = std::strerror(errno);
        ::close(fd_);
        throw std::runtime_error("cannot bind UDP 127.0.0.1:" + std::to_string(port) + ": " + why);
      }
    }
    ::fcntl(fd_, F_SETFL, O_NONBLOCK);
  }
  ~UdpSocket() { ::close(fd_); }
  /// Waits up to `timeout_ms` for a datagram to be readable (no busy polling).
  bool waitReadable(int timeout_ms) const {
    pollfd p{fd_, POLLIN, 0};
    return ::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN) != 0;
  }
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// Sends to 127.0.0.1:port; false if the kernel refused.
  bool sendTo(int port, const std::vector<std::uint8_t>& data) const {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return ::sendto(fd_, data.data(), data.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof(a)) ==
           static_cast<ssize_t>(data.size());
  }
  /// Asks the kernel for a receive buffer of `bytes`: beyond net.core.rmem_max
  /// (208 KiB on a stock Debian) when the process may (SO_RCVBUFFORCE, root),
  /// else up to rmem_max. A socket that takes bursts (a step's release) loses none.
  void setReceiveBuffer(int bytes) const {
    if (::setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &bytes, sizeof(bytes)) != 0)
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof(bytes));
  }
  /// One pending datagram (false = none); `source` gets "address:port", and
  /// `source_port` (if given) the sender's port.
  bool receive(std::vector<std::uint8_t>& out, std::string& source, int* source_port = nullptr) const {
    out.resize(65536);
    sockaddr_in a{};
    socklen_t len = sizeof(a);
    const ssize_t n = ::recvfrom(fd_, out.data(), out.size(), 0, reinterpret_cast<sockaddr*>(&a), &len);
    if (n < 0) return false;
    out.resize(static_cast<std::size_t>(n));
    char ip[INET_ADDRSTRLEN] = {0};
    ::inet_ntop(AF_INET, &a.sin_addr, ip, sizeof(ip));
    source = std::string(ip) + ":" + std::to_string(ntohs(a.sin_port));
    if (source_port != nullptr) *source_port = ntohs(a.sin_port);
    return true;
  }

 private:
  int fd_ = -1;
};

}  // namespace nodes
}  // namespace coopdrive
