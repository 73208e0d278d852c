#pragma once

// The stack's own contact check (issue 18): every pair of vehicles near an AV
// whose oriented boxes overlap, inside and outside junctions. SUMO's own
// collision check misses contacts (in 1.15 it does not look inside junctions
// by default, and a vehicle placed with moveToXY can stand across lanes), so
// the verdict counts the union of SUMO's collisions and these overlaps.

// STL
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace coopdrive {
namespace eval {

/// A vehicle's box as SUMO places it: the centre of its front bumper, its
/// heading and its size (SUMO's VAR_POSITION, VAR_ANGLE, length, width).
struct Footprint {
  std::string id;
  double front_x = 0.0, front_y = 0.0;  ///< [m] front bumper centre, map frame
  double yaw = 0.0;                     ///< [rad] ENU heading (0 = east, counter-clockwise)
  double length = 0.0, width = 0.0;     ///< [m] (> 0)
};

/// Two boxes that overlap: `a` < `b` (by id), `depth` [m] the smallest
/// translation that separates them (separating-axis theorem).
struct Contact {
  std::string a, b;
  double depth = 0.0;
};

/// The two boxes overlap (touching edges count as no contact: depth must
/// exceed `tolerance` [m]). `depth` receives the penetration depth when given.
/// @throws std::invalid_argument for a non-finite pose or a size <= 0.
bool overlaps(const Footprint& p, const Footprint& q, double tolerance = 0.0, double* depth = nullptr);

/// Every overlapping pair of `vehicles` (each id once; a repeated id is
/// ignored after its first entry) in which at least one vehicle is within
/// `near_range` [m] of a vehicle of `avs` (front bumpers). Sorted by (a, b).
/// Sort-and-sweep on x: about n log n + the pairs whose x spans meet.
std::vector<Contact> findContacts(const std::vector<Footprint>& vehicles, const std::set<std::string>& avs,
                                  double near_range, double tolerance = 0.0);

/// One contact episode: a pair in contact from `t_begin` on, as seen by our
/// box check and/or SUMO's collision check.
struct ContactEpisode {
  std::string a, b;      ///< a < b
  double t_begin = 0.0;  ///< [s]
  double depth = 0.0;    ///< [m] the deepest overlap seen in the episode (0: SUMO only)
  bool box = false;      ///< our oriented-box check saw it
  bool sumo = false;     ///< SUMO's collision check reported it
};

/// Turns per-step contacts into episodes: a pair counts once while it stays
/// in contact, and again only after a step without contact. SUMO's and our
/// reports of one pair in one step are the same episode.
class ContactTracker {
 public:
  /// The contacts of the step at `t`: ours (`boxes`) and SUMO's (`sumo`, pairs
  /// of ids in any order). @return the episodes that began in this step.
  std::vector<ContactEpisode> step(double t, const std::vector<Contact>& boxes,
                                   const std::vector<std::pair<std::string, std::string>>& sumo);
  /// Every episode so far, in the order they began (the last ones updated
  /// while they last: `box` / `sumo` / `depth` of a pair seen later by the other check).
  const std::vector<ContactEpisode>& episodes() const { return episodes_; }

 private:
  std::map<std::pair<std::string, std::string>, std::size_t> open_;  ///< pair -> index in episodes_
  std::vector<ContactEpisode> episodes_;
};

}  // namespace eval
}  // namespace coopdrive
