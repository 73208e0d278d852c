#pragma once
// What the emulated road-side unit puts on the air (issue 20): for each signal it serves, ETSI
// messages in GeoNetworking single-hop broadcast frames with BTP-B (docs/v2x_wire_format.md):
//  - a MAPEM (port 2003) of the junction, built from the SUMO net (infra::buildMapem: the
//    MAPEM's own lane ids, signal groups and reference point), every `mapem_interval`;
//  - a SPATEM (port 2004) at the layout's broadcast rate: one MovementState per signal group,
//    its current state's min / likely / max end and confidence (infra::SignalPredictor) and,
//    with AGLOSA, the zone speeds as AdvisorySpeed entries (its::movementEvent);
//  - the LAM rules of the signal (scenario.yaml's lam) in MAVEN's LAM (port 2190, its/lam.hpp),
//    with the same rate as the SPATEM.
// SUMO's link indices stay here: a signal group's timing is that of its first link, and its
// AGLOSA zones are planned for the lowest speed limit of the lanes it controls. ROS-free.

// STL
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coopdrive/infra/aglosa.hpp"
#include "coopdrive/infra/mapem.hpp"
#include "coopdrive/infra/rsu_layout.hpp"
#include "coopdrive/infra/spat.hpp"
#include "coopdrive/map/geo.hpp"
#include "coopdrive/v2x/its/lam.hpp"
#include "coopdrive/v2x/its/spat_timing.hpp"

namespace coopdrive {
namespace infra {

struct RsuBroadcastParams {
  std::uint32_t station_id = 1;   ///< ItsPduHeader.stationID and GN_ADDR MID of the RSU
  double mapem_interval = 1.0;    ///< [s] simulation time between a signal's MAPEMs (> 0)
  double prediction_tolerance = 2.0;  ///< [s] infra::SignalPredictor
  v2x::its::SpatClock clock;      ///< the simulation on UTC
  MapemParams mapem;              ///< intersection_id is the signal's (1.., in the layout's order)
};

class RsuBroadcaster {
 public:
  /// One signal as served.
  struct Served {
    std::string id;                      ///< SUMO traffic light
    MapemLayout mapem;
    std::map<int, int> link_of_group;    ///< signal group -> its first SUMO link
    std::map<int, double> limit_of_group;  ///< [m/s] the lowest limit of its ingress lanes
    std::vector<v2x::its::LaneAdviceItem> lam;  ///< the signal's LAM rules in MAPEM lane ids
    Eigen::Vector2d site{0.0, 0.0};      ///< [m] where it transmits from (map frame)
  };

  /// @param aglosa validated AGLOSA parameters, or nullopt (no zone speeds).
  /// @throws std::invalid_argument naming the signal: a MAPEM it cannot build, a LAM lane that
  ///         is not one of the signal's ingress lanes, a non-positive mapem_interval.
  RsuBroadcaster(const map::HdMap& net, const RsuLayout& layout, std::optional<AglosaParams> aglosa,
                 std::shared_ptr<const map::Projection> projection, const RsuBroadcastParams& params);

  /// Signal `id` at step t (SUMO's phase index and next switch): learnt every step; its GN
  /// frames appended to `out` when due. A signal not served: nothing.
  /// @throws std::invalid_argument for a timing the SPATEM cannot state (the caller logs it).
  void observe(const std::string& id, double t, int phase, double next_switch,
               std::vector<std::vector<std::uint8_t>>& out);

  const std::vector<Served>& served() const { return served_; }

 private:
  struct State {
    SignalPredictor predictor;
    double last_spat = -1e300, last_mapem = -1e300;  ///< [s]
    std::vector<std::uint8_t> mapem_payload;         ///< the UPER MAPEM (built once)
  };
  std::vector<std::uint8_t> frame(std::uint16_t port, const Served& s, double t,
                                  std::vector<std::uint8_t> payload) const;
  std::vector<std::uint8_t> spatem(const Served& s, const State& st, double t) const;
  std::vector<std::uint8_t> lam(const Served& s, double t) const;

  std::shared_ptr<const map::Projection> projection_;
  RsuBroadcastParams params_;
  std::optional<AglosaParams> aglosa_;
  double period_ = 0.1;  ///< [s] SPATEM / LAM
  std::vector<Served> served_;
  std::vector<State> state_;
  std::map<std::string, std::size_t> index_;
};

}  // namespace infra
}  // namespace coopdrive
