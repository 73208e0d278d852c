#pragma once

// STL
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "coopdrive/v2x/messages.hpp"

namespace coopdrive {
namespace infra {

/// A signal program as SUMO runs it: phases with durations and states.
struct ProgramPhase {
  double duration = 0.0;  ///< [s] (> 0)
  std::string state;      ///< one character per link index (G, g green; y amber; r red; ...)
};

/// Where the program is now.
struct SignalTiming {
  std::vector<ProgramPhase> phases;
  int current_phase = 0;
  double now = 0.0;          ///< [s] simulation time
  double next_switch = 0.0;  ///< [s] simulation time the current phase ends
};

/// The next green window [begin, end) of one link from `timing` on, looking
/// at most `horizon` [s] ahead; `begin` = now while it is green.
/// @throws std::invalid_argument on an empty program, a phase of duration <= 0
///         or a state too short for the link index.
std::optional<std::pair<double, double>> nextGreen(const SignalTiming& timing, int link_index, double horizon);

/// All green windows of one link starting within `horizon` [s] from now, in order.
std::vector<std::pair<double, double>> greenWindows(const SignalTiming& timing, int link_index, double horizon);

/// SUMO's state character of a link as a phase: G g green, y Y amber,
/// r R s and u (red-amber) red, anything else (o O off) unknown. The one
/// decoder of signal characters in infra.
v2x::SignalPhase signalPhase(char c);

/// Phase of one link now (signalPhase of its character).
v2x::SignalPhase linkPhase(const SignalTiming& timing, int link_index);

/// AGLOSA parameters (scenario.yaml, infrastructure.aglosa).
struct AglosaParams {
  std::vector<double> zone_bounds;  ///< [m] upstream of the stop line, increasing, first 0
  double min_speed = 0.0;           ///< [m/s] below it: no advice (0)
  double horizon = 0.0;             ///< [s] how far ahead greens are searched (> 0)
  double arrival_delay = 0.0;       ///< [s] advised speeds aim this long after green starts (>= 0)
  void validate() const;
};

/// AGLOSA dynamic zones (D3.3 3.1.3.2): for each zone [from, to), the speed
/// that, kept from the zone's upstream edge `to`, reaches the stop line inside
/// the first green it can still reach at the lane's limit (arriving as that
/// green starts, or at the limit when that is later); 0 (no advice) when that
/// speed would be below min_speed or no green is in reach.
std::vector<v2x::GlosaZone> aglosaZones(const AglosaParams& params, const SignalTiming& timing, int link_index,
                                        double speed_limit);

}  // namespace infra
}  // namespace coopdrive
