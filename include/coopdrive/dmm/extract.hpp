#pragma once
// The DMM's Data Extraction (D3.3 3.2.1, fig. 16): the world model's answers
// of one cycle in the terms of dmm::Snapshot.

// STL
#include <string>

#include "coopdrive/dmm/snapshot.hpp"
#include "coopdrive/world/world_model.hpp"

namespace coopdrive {
namespace dmm {

struct ExtractParams {
  double range = 0.0;        ///< [m] OLV / LV / FV farther than this are absent (> 0)
  double arrival_pos = -1.0; ///< [m] the AV's arrival_pos on its last edge, < 0 = none
  std::string vclass = "passenger";  ///< the ego's SUMO vehicle class (lane change permissions)
};

/// The snapshot of the world's current cycle (world::WorldModel::update done)
/// for an ego that drives the route variant of `route_lane`; `target_lane`
/// (empty = none) is the lane a change in progress goes to.
Snapshot extract(world::WorldModel& w, const std::string& route_lane, const std::string& target_lane,
                 const ExtractParams& p);

}  // namespace dmm
}  // namespace coopdrive
