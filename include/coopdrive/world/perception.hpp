#pragma once

// What the ego perceives of its route, as the world model hands it to both
// decision layers (docs/architecture.md §1.2): the library coopdrive_world
// owns these types; tactical and dmm read them.

// STL
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace coopdrive {
namespace world {

/// A vehicle on the ego route: arc length and offset from its centre line.
struct RouteObject {
  std::string id;
  double s = 0.0, d = 0.0;  ///< [m]
  double speed = 0.0;       ///< [m/s]
  double length = 0.0;      ///< [m]
};

/// The next signalised stop line on the route, as the vehicle knows it.
/// `red` / `amber` are the light as the car observes it (SUMO's signal state
/// stands for the camera); the advice fields only shape the approach speed.
struct StopLineInput {
  double s = 0.0;               ///< arc length of the stop line on the route [m]
  bool signal_known = false;    ///< the light's state is seen
  bool red = false;             ///< red or amber now
  bool amber = false;           ///< amber now
  /// The front bumper passed the line while the light showed green or amber
  /// (CrossingMemory): only then may a car over the line clear the junction.
  bool front_crossed_on_green = false;
  bool advice = false;          ///< a fresh GLOSA advice for this ingress lane exists
  /// [s] from now, from the advice: when green starts if it says red / amber;
  /// +inf if it says green (nothing to wait for) or does not know.
  double green_start = std::numeric_limits<double>::infinity();
  /// [s] from now, from the advice: the latest end of a red it says (SPaT
  /// maxEndTime; <= 0: already behind, the light still seen red); +inf
  /// otherwise (amber, green, unknown).
  double red_until = std::numeric_limits<double>::infinity();
  std::vector<std::pair<std::pair<double, double>, double>> zones;  ///< [from, to) -> speed, from the advice
};

}  // namespace world
}  // namespace coopdrive
