#pragma once
// When an AV generates a CAM (ETSI EN 302 637-2 V1.4.1, 6.1.3, the CA basic
// service's generation rule, without DCC): a CAM is generated when, since the
// last CAM, the heading changed by more than heading_deg, or the position by
// more than position_m, or the speed by more than speed_mps, with at least
// min_interval_s and at most max_interval_s between CAMs. While the AV is
// platooning (FORMING, IN_PLATOON or LEAVING) every min_interval_s (10 Hz):
// its platoon peers' CAM and message timeouts assume that (docs/platoon.md).
// Not modelled: T_GenCam's adaptation to the last dynamic interval for
// N_GenCam CAMs, and the low-frequency container's 500 ms. ROS-free; the
// v2x_interface node asks it for each CAM the tactical decision composes.

// STL
#include <cstdint>
#include <optional>

namespace coopdrive {
namespace v2x {

/// config/v2x.yaml `cam:` (units there).
struct CamTriggerParams {
  double heading_deg = 4.0;     ///< [deg] heading change since the last CAM that triggers one (> 0)
  double position_m = 4.0;      ///< [m] distance from the last CAM's position that triggers one (> 0)
  double speed_mps = 0.5;       ///< [m/s] speed change since the last CAM that triggers one (> 0)
  double min_interval_s = 0.1;  ///< [s] at least this between CAMs; the platooning rate (> 0)
  double max_interval_s = 1.0;  ///< [s] at most this between CAMs (>= min_interval_s)
  /// @throws std::invalid_argument "[CamTriggerParams::validate] <field> ...: <value>"
  void validate() const;
};

/// What the trigger looks at in a CAM.
struct CamSample {
  double t = 0.0;        ///< [s] simulation time (the CAM's stamp)
  double x = 0.0, y = 0.0;  ///< [m] map frame
  double heading = 0.0;  ///< [rad]
  double speed = 0.0;    ///< [m/s]
};

/// Why a CAM is generated (kNone: it is not).
enum class CamReason : std::uint8_t {
  kNone = 0,
  kFirst,        ///< no CAM yet (or the clock went back: a new simulation)
  kHeading,
  kPosition,
  kSpeed,
  kMaxInterval,  ///< max_interval_s since the last one
  kPlatoon,      ///< platooning: every min_interval_s
  kCount
};
const char* toString(CamReason r);

class CamTrigger {
 public:
  /// @throws std::invalid_argument on bad params
  explicit CamTrigger(const CamTriggerParams& params);

  /// Whether a CAM with these dynamics is due now, and why (the first reason
  /// in the enum's order). Does not change the state: call generated() once
  /// the CAM went out.
  CamReason check(const CamSample& s, bool platooning) const;
  /// The CAM of s was generated: the next check compares with it.
  void generated(const CamSample& s) { last_ = s; }
  /// check(), and generated() if due.
  CamReason update(const CamSample& s, bool platooning);

  const std::optional<CamSample>& last() const { return last_; }
  const CamTriggerParams& params() const { return p_; }

 private:
  CamTriggerParams p_;
  std::optional<CamSample> last_;
};

}  // namespace v2x
}  // namespace coopdrive
