#pragma once
// Signed GeoNetworking frames (issue 22, docs/security.md): what a station does to the frames it
// sends and a receiver to the frames it hears. ROS-free.
//
// Signing: the GN frame's secured packet (EN 302 636-4-1 9.4, gn::secure) is an Ieee1609Dot2Data
// signedData around its common header, extended header, BTP and message. The psid is the ITS-AID
// of the message by its BTP destination port (CAM 36, SPATEM 137, MAPEM 138, MAVEN's 10173); a
// CAM carries its generation location, the GN source position vector's.
//
// Opening: a secured frame is verified (sec::Verifier) and then checked against what it
// carries: a frame signed for one psid must carry that psid's message (else psid_mismatch: an
// AV ticket may sign a CAM, so a SPATEM inside its CAM-signed packet would pass the
// permission check). The plain frame (basic header with next header 1, the rest as verified)
// goes on to the receiver. With the run's stations bound (bindStations()), the message's
// ItsPduHeader stationID must also be the station of the ticket that signed it (else
// station_mismatch: one AV's ticket speaking for another AV or for the RSU). With
// `require_signed` false (security off) a secured frame's inner
// frame is taken unverified and an unsecured one as it came, as a receiver without security does.
//
// A station's PKI comes from a run's folder (sec/pki.hpp).

// STL
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "coopdrive/v2x/sec/secured.hpp"

namespace coopdrive {
namespace v2x {
namespace sec {

/// The ITS-AID a frame on BTP destination port `port` is signed for.
std::int64_t psidOfPort(std::uint16_t port);

/// The secured GN frame of `plain` (a GN frame of ours), generated at `t` [s].
/// @throws gn::DecodeError if `plain` is not one
std::vector<std::uint8_t> signFrame(Signer& signer, const std::vector<std::uint8_t>& plain, double t);

struct OpenedFrame {
  Verdict verdict = Verdict::kMalformed;
  std::vector<std::uint8_t> frame;  ///< the plain GN frame (kOk)
  bool was_secured = false;         ///< it came as a secured packet
  std::int64_t psid = -1;
  std::string signer;               ///< "<name> <HashedId8 hex>" of the ticket that signed it (when known)
  std::string signer_name;          ///< the ticket's name (when known)
};

class FrameVerifier {
 public:
  /// @param require_signed false: security off (nothing verified, every frame passes as kOk)
  FrameVerifier(Verifier verifier, bool require_signed);
  /// A received frame at `now` [s]. Never throws on input; counted by verdict.
  OpenedFrame open(const std::uint8_t* data, std::size_t size, double now);
  /// Each ticket's (by name) ITS station: a verified message must carry its ticket's station.
  void bindStations(std::map<std::string, std::uint32_t> station_of_ticket) { stations_ = std::move(station_of_ticket); }
  std::uint64_t count(Verdict v) const { return counts_[static_cast<std::size_t>(v)]; }
  std::uint64_t unverified() const { return unverified_; }  ///< secured frames taken without verifying (security off)
  const Verifier& verifier() const { return verifier_; }
  bool requireSigned() const { return require_signed_; }

 private:
  OpenedFrame counted(OpenedFrame f) {
    counts_[static_cast<std::size_t>(f.verdict)]++;
    return f;
  }
  Verifier verifier_;
  bool require_signed_;
  std::array<std::uint64_t, static_cast<std::size_t>(Verdict::kCount)> counts_{};
  std::uint64_t unverified_ = 0;
  std::map<std::string, std::uint32_t> stations_;  ///< empty: not bound
};

/// The plain frame inside a secured one, read without verifying it (a receiver with security off,
/// the spoofer, its_pcap read), and the psid it was signed for; nothing if the frame is not
/// secured. @throws gn::DecodeError / uper::DecodeError for a frame that does not decode
std::optional<std::vector<std::uint8_t>> unverifiedInner(const std::uint8_t* data, std::size_t size,
                                                         std::int64_t* psid = nullptr);
/// The same for a frame whose secured part (gn::securedPart) is at hand.
std::vector<std::uint8_t> innerOf(const std::uint8_t* data, std::size_t size, const std::vector<std::uint8_t>& secured,
                                  std::int64_t* psid = nullptr);

/// "<name> <HashedId8 hex>", as OpenedFrame::signer names a ticket.
std::string signerLabel(const std::string& name, const HashedId8& digest);

}  // namespace sec
}  // namespace v2x
}  // namespace coopdrive
