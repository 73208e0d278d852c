#pragma once

// Many automated vehicles in one SUMO (docs/architecture.md §2.6): which of a
// scenario's AVs a run drives, how each is told apart in sumo-gui, and the
// real-time pacing of the lockstep.

// STL
#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace coopdrive {
namespace sumo {

/// An RGBA colour, 0..255 per channel (SUMO's TraCIColor).
struct Rgba {
  int r = 255, g = 0, b = 0, a = 255;
  bool operator==(const Rgba& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
  bool operator!=(const Rgba& o) const { return !(*this == o); }
};

/// The colour of the AV at position `index` of a run's AV list: a palette of
/// saturated colours none of which SUMO gives background traffic by default
/// (yellow), repeating after its 10 entries.
inline Rgba avColor(std::size_t index) {
  static const std::array<Rgba, 10> kPalette = {{{230, 25, 75, 255},     // red
                                                 {0, 130, 200, 255},     // blue
                                                 {60, 180, 75, 255},     // green
                                                 {145, 30, 180, 255},    // purple
                                                 {245, 130, 48, 255},    // orange
                                                 {70, 240, 240, 255},    // cyan
                                                 {240, 50, 230, 255},    // magenta
                                                 {0, 128, 128, 255},     // teal
                                                 {128, 0, 0, 255},       // maroon
                                                 {0, 0, 128, 255}}};     // navy
  return kPalette[index % kPalette.size()];
}

/// The AV ids of a comma-separated list ("av1, av3"; spaces around ids are
/// ignored, empty = none). @throws std::invalid_argument for an empty entry
/// ("av1,,av2") or an id given twice.
inline std::vector<std::string> parseAvIds(const std::string& csv) {
  std::vector<std::string> ids;
  auto trim = [](const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return std::string();
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
  };
  if (trim(csv).empty()) return ids;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = csv.find(',', start);
    const std::string id = trim(csv.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (id.empty()) throw std::invalid_argument("[parseAvIds] empty AV id in '" + csv + "'");
    if (std::find(ids.begin(), ids.end(), id) != ids.end())
      throw std::invalid_argument("[parseAvIds] AV id '" + id + "' given twice in '" + csv + "'");
    ids.push_back(id);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return ids;
}

/// The positions in `scenario_ids` (the scenario's AVs, in file order) of the
/// AVs a run drives: `wanted` empty = all of them; otherwise those of `wanted`,
/// in the scenario's order. @throws std::invalid_argument naming an id of
/// `wanted` the scenario does not have.
inline std::vector<std::size_t> selectAvs(const std::vector<std::string>& scenario_ids,
                                          const std::vector<std::string>& wanted) {
  for (const std::string& w : wanted)
    if (std::find(scenario_ids.begin(), scenario_ids.end(), w) == scenario_ids.end())
      throw std::invalid_argument("[selectAvs] AV '" + w + "' is not in the scenario's avs");
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < scenario_ids.size(); ++i)
    if (wanted.empty() || std::find(wanted.begin(), wanted.end(), scenario_ids[i]) != wanted.end()) out.push_back(i);
  return out;
}

/// Real-time pacing of the lockstep: with it on, simulation time never runs
/// ahead of the wall time since the run's start (sumo-gui and RViz show the
/// drive at its real speed); off, the run is as fast as the stack is.
class RealTimePacer {
 public:
  explicit RealTimePacer(bool enabled) : enabled_(enabled) {}
  bool enabled() const { return enabled_; }
  /// The wall time [s] to wait before a step that brings the simulation to
  /// `sim_time_after` [s], `wall_elapsed` [s] after the start: 0 when off or
  /// when the wall clock is already there (a slow stack is never sped up).
  double waitBefore(double sim_time_after, double wall_elapsed) const {
    return enabled_ ? std::max(0.0, sim_time_after - wall_elapsed) : 0.0;
  }

 private:
  bool enabled_;
};

}  // namespace sumo
}  // namespace coopdrive
