#pragma once
// The MAPEM the emulated RSU sends for one signalised junction (issue 20), built from the SUMO
// net: its ingress and egress lanes as node lists (offsets in cm east / north of the
// reference point, ingress lanes from the stop line upstream, egress lanes from the junction
// on), their connections with the maneuver and the signal group. Lane ids and signal groups
// are the MAPEM's own: lanes numbered 1.. (ingress first, by SUMO lane id), a signal group per
// distinct column of the program's states (links that always show the same colour), numbered
// 1.. by first link. SUMO's link indices stay inside the RSU (MapemLayout::signal_group_of_link).

// STL
#include <map>
#include <string>

#include "coopdrive/infra/rsu_layout.hpp"
#include "coopdrive/map/geo.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/v2x/its/mapem.hpp"

namespace coopdrive {
namespace infra {

struct MapemLayout {
  v2x::its::IntersectionGeometry intersection;
  std::map<std::string, int> lane_id;          ///< SUMO lane -> MAPEM laneID
  std::map<int, int> signal_group_of_link;     ///< SUMO link index -> signal group
  Eigen::Vector2d reference{0.0, 0.0};         ///< [m] the reference point in the map frame
};

struct MapemParams {
  int intersection_id = 1;        ///< IntersectionReferenceID.id (0..65535)
  double max_lane_length = 200.0; ///< [m] of each lane's shape described from the junction
  double node_spacing = 0.0;      ///< [m] > 0: at most this between nodes (0: the shape's own points)
};

/// @throws std::invalid_argument for a signal without links, more than 255 lanes or a
///         lane id / group the MAPEM cannot hold.
MapemLayout buildMapem(const map::HdMap& net, const RsuSignal& signal, const map::Projection& projection,
                       const MapemParams& params);

/// The map-frame points of a MAPEM lane's node list (the XY offsets accumulated from the
/// reference point, node-LatLon as it is), through `projection`.
std::vector<Eigen::Vector2d> lanePoints(const v2x::its::GenericLane& lane, const v2x::its::Position3D& reference,
                                        const map::Projection& projection);

}  // namespace infra
}  // namespace coopdrive
