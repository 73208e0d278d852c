#pragma once
// The AV's side of a MAPEM (issue 20, D3.3 3.2.2 "V2X ingressing lane IDs"): which of its HD
// map lanes each MAPEM lane is, found by geometry, never by shared ids. The RSU's lane ids,
// signal groups and reference point are its own; its reference point may be off by metres and
// degrees (a survey of its own), so the MAPEM's lanes are first fitted to the map as a whole
// (a rigid 2D transform: a coarse rotation and shift that most lanes' first nodes agree on,
// then iterated closest points over every lane's points), then each MAPEM lane is scored against each
// map lane: mean distance of its nodes to the map lane, the heading of its first segment,
// ingress lanes against the map lane's end (the stop line) and egress lanes against its start.
// A MAPEM lane that matches nothing, or two map lanes equally well, is reported and not used.

// STL
#include <optional>
#include <string>
#include <vector>

#include "coopdrive/map/geo.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/v2x/its/mapem.hpp"

namespace coopdrive {
namespace world {

struct MapemMatchParams {
  double max_mean_distance = 1.0;  ///< [m] a lane's nodes from the map lane, after the fit
  double max_end_distance = 3.0;   ///< [m] its first node from the map lane's stop line / start
  double max_heading = 20.0;       ///< [degree] its first segment against the map lane's direction there
  double ambiguity_margin = 0.3;   ///< [m] a second map lane within this of the best: ambiguous
  double search_radius = 250.0;    ///< [m] map lanes with an end this close to the reference point
  double max_rotation = 10.0;      ///< [degree] the RSU frame's rotation the fit searches
  double max_shift = 6.0;          ///< [m] ... and its shift (3 lanes or half, all of a 2-lane MAPEM, must agree on one)
  int fit_iterations = 8;
};

struct LaneMatch {
  int mapem_lane = 0;
  std::string lane;            ///< the HD map lane
  bool ingress = false;
  double mean_distance = 0.0;  ///< [m] after the fit
};

struct MapemMatch {
  std::vector<LaneMatch> lanes;        ///< matched, by MAPEM lane id
  std::vector<std::string> problems;   ///< "lane 7: matches nothing (nearest ... m)", "lane 3: ambiguous (...)"
  double fit_rotation = 0.0;           ///< [degree] the fitted rotation of the MAPEM onto the map
  Eigen::Vector2d fit_translation{0.0, 0.0};  ///< [m]
  /// The HD map lane of a MAPEM lane id, or "" if it was not matched.
  std::string laneOf(int mapem_lane) const;
  /// The MAPEM lane id of an HD map lane, or nullopt.
  std::optional<int> mapemLaneOf(const std::string& lane) const;
  /// The signal group of the connection from HD map lane `from` to `to` in `geometry`, or nullopt.
  std::optional<int> signalGroup(const v2x::its::IntersectionGeometry& geometry, const std::string& from,
                                 const std::string& to) const;
};

MapemMatch matchMapem(const v2x::its::IntersectionGeometry& geometry, const map::HdMap& net,
                      const map::Projection& projection, const MapemMatchParams& params);

}  // namespace world
}  // namespace coopdrive
