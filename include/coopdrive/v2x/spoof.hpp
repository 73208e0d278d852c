#pragma once
// A spoofing sender within radio range (issue 11 fault injection): from each
// genuine road-side-unit frame it hears (GeoNetworking + BTP-B, issue 20) it
// forges a valid-looking one (the RSU's GN header, a SPATEM or LAM that encodes
// and decodes, every field in range) that contradicts the signal. It learns the
// junctions' lanes from the RSU's MAPEMs. The v2x_channel node sends the
// forgeries to the AVs as if from the RSU. ROS-free.
//
// Signed variants (issue 22, docs/security.md), against a run whose RSU signs: the forger reads
// the genuine secured frames (their inner frame; it cannot verify, and need not), and signs its
// green_while_red SPATEM with a key that is not the RSU's ticket (an unknown certificate, an AV's
// genuine ticket) or with the RSU's own (a compromised RSU: only the plausibility check can catch
// it); or it sends the genuine signed SPATEMs again 1 s and 5 s later (replay, stale).

// STL
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "coopdrive/v2x/its/spat_timing.hpp"
#include "coopdrive/v2x/sec/secured.hpp"

namespace coopdrive {
namespace v2x {

enum class SpoofKind : std::uint8_t {
  kNone = 0,
  kGreenWhileRed,  ///< a SPATEM with each red signal group green for 30 s more, its zones at 13.89 m/s
  kRedOver,        ///< a SPATEM with each red group's red already over (end times 1 s ago), zones at 13.89 m/s
  kLamBlocked,     ///< for each SPATEM a LAM from every ingress lane into its neighbour of the same approach
                   ///< (the MAPEM's next lane id, else the one before: the spoofer's choice, maybe occupied)
  kFutureStamp,    ///< kRedOver stamped 1e6 s in the future (it would never expire)
  // Signed (the RSU signs; a forgery is kGreenWhileRed's SPATEM):
  kUnknownCertificate,  ///< signed with a ticket of the forger's own PKI (a root no one trusts)
  kAvTicketSpatem,      ///< signed with an AV's genuine ticket (it may send CAMs, not SPATEMs)
  kAvTicketLam,         ///< kLamBlocked's LAM signed with an AV's genuine ticket (only the RSU may advise a lane)
  kReplay,              ///< each genuine (signed) SPATEM sent again 1 s later and 5 s later, unchanged
  kRsuKeyGreenWhileRed, ///< signed with the RSU's own ticket: verifies; the light contradicts it
};

/// Whether a kind signs its forgeries with a key the run's PKI must provide (setSigner()).
bool needsRunKey(SpoofKind kind);

/// "none", "green_while_red", "red_over", "lam_blocked", "future_stamp", "unknown_certificate",
/// "av_ticket_spatem", "av_ticket_lam", "replay", "rsu_key_green_while_red".
/// @throws std::invalid_argument listing the valid names.
SpoofKind parseSpoofKind(const std::string& name);
const char* toString(SpoofKind kind);

class Spoofer {
 public:
  /// @param clock the run's UTC clock (the forged TimeMarks and stamps)
  /// kUnknownCertificate makes its own PKI (a root, an AA, a ticket for SPATEM) here.
  explicit Spoofer(SpoofKind kind, its::SpatClock clock = {});
  Spoofer(Spoofer&&) noexcept;
  Spoofer& operator=(Spoofer&&) noexcept;
  ~Spoofer();
  /// The key of kAvTicketSpatem / kRsuKeyGreenWhileRed (an AV's, the RSU's ticket of the run).
  void setSigner(sec::Signer signer);

  /// The forgeries (GN frames) for one genuine frame heard at `now` [s] (empty: none to make
  /// from it, e.g. a CAM, a MAPEM (learnt), a SPATEM without a red group for kGreenWhileRed, garbage).
  std::vector<std::vector<std::uint8_t>> forge(const std::vector<std::uint8_t>& genuine, double now);

  SpoofKind kind() const { return kind_; }
  std::uint64_t forged() const { return forged_; }

 private:
  SpoofKind kind_;
  its::SpatClock clock_;
  /// (region, id) -> ingress lanes -> their approach, from the MAPEMs heard
  std::map<std::pair<int, int>, std::map<int, int>> ingress_;
  std::uint64_t forged_ = 0;
  std::unique_ptr<sec::Signer> signer_;  ///< the signed kinds' key
  struct Heard {
    double t = 0.0;                  ///< [s] when heard
    std::vector<std::uint8_t> frame; ///< as heard (signed)
    int sent = 0;                    ///< times sent again (1 s, then 5 s after)
  };
  std::deque<Heard> heard_;  ///< kReplay: the genuine SPATEM frames of the last 5 s
  /// The forgeries of a plain (unsecured) genuine frame, unsigned.
  void forgePlain(const std::vector<std::uint8_t>& genuine, double now, std::vector<std::vector<std::uint8_t>>& out);
  void replay(const std::vector<std::uint8_t>& genuine, std::uint16_t port, double now,
              std::vector<std::vector<std::uint8_t>>& out);
};

}  // namespace v2x
}  // namespace coopdrive
