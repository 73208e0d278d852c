#pragma once
// What the emulated road-side unit serves, read from scenario.yaml's
// `infrastructure:` section (docs/scenarios.md) over the scenario's network:
// the signals (`signals: all` or a list), per signal its program's phases and
// its ingress lanes (one advice per lane: its straight link if it has one),
// the AGLOSA zones and the LAM rules; and where the RSU transmits from. One
// parser for the rsu_emulator and the v2x_channel (its RSU sites). ROS-free.

// STL
#include <optional>
#include <string>
#include <vector>

// Eigen
#include <Eigen/Core>

#include "coopdrive/infra/spat.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/v2x/messages.hpp"

namespace coopdrive {
namespace infra {

/// One ingress lane of a signal, as the RSU advises it.
struct RsuIngress {
  std::string lane;
  int link_index = -1;              ///< its straight link if it has one, else its first
  double limit = 0.0;               ///< [m/s] the lane's speed limit
  Eigen::Vector2d stop_line{0.0, 0.0};  ///< [m] the lane's end
  std::vector<std::string> egress;  ///< the lanes its links lead to, in the net's order
};

/// One signal the RSU serves.
struct RsuSignal {
  std::string id;
  std::string program_id, type;  ///< SUMO's program id and type (static, actuated, ...)
  bool fixed_time = true;
  std::vector<PhaseBounds> phases;
  std::vector<RsuIngress> ingress;  ///< by lane id
  /// [m] where the RSU transmits from for it: the centroid of the stop lines of
  /// its links from non-internal lanes (one per link); nullopt if it has none.
  std::optional<Eigen::Vector2d> site;
};

struct RsuLayout {
  double broadcast_rate = 0.0;  ///< [Hz] infrastructure.broadcast_rate (> 0)
  std::vector<RsuSignal> signals;  ///< in the net's signal order
  /// infrastructure.aglosa (optional): the zone bounds [m] and the minimum speed [m/s];
  /// horizon and arrival_delay stay 0 (config/v2x.yaml's, the caller's).
  std::optional<AglosaParams> aglosa;
  std::vector<v2x::LaneAdvice> lam;  ///< infrastructure.lam, timestamps 0
  /// The signals' sites, in signal order (those without one left out).
  std::vector<Eigen::Vector2d> sites() const;
};

/// One traffic light of `net` as the RSU serves it (program, phases, ingress lanes, site).
/// @throws std::out_of_range if `net` has no program `id`.
RsuSignal rsuSignal(const map::HdMap& net, const std::string& id);

/// The scenario's infrastructure over `net` (the scenario's net, with the
/// signal programs of its additional files if the caller loaded them);
/// nullopt when the scenario has none (no or a null `infrastructure:`).
/// @throws std::invalid_argument naming scenario.yaml and the key: a missing
///         broadcast_rate / signals / aglosa or lam field, a rate <= 0, a signal
///         the net does not have, a LAM lane the net does not have or a LAM
///         the wire would refuse.
std::optional<RsuLayout> loadRsuLayout(const map::Scenario& sc, const map::HdMap& net);

}  // namespace infra
}  // namespace coopdrive
