#pragma once

// STL
#include <string>
#include <vector>

// yaml-cpp
#include <yaml-cpp/yaml.h>

namespace coopdrive {
namespace map {

/// One automated vehicle of a scenario (DESIGN section 3).
struct AvSpec {
  std::string id;
  std::vector<std::string> route;  ///< SUMO edge ids
  int depart_lane = 0;             ///< lane index on the first edge
  double depart_pos = 0.0;         ///< [m] along the first edge
  double depart_speed = 0.0;       ///< [m/s]
  double arrival_pos = -1.0;       ///< [m] on the last edge, -1 = its end
};

/// A scenario folder: SUMO files plus scenario.yaml.
struct Scenario {
  std::string name;
  std::string folder;        ///< absolute
  std::string sumo_config;   ///< absolute path of the .sumocfg
  std::string net_file;      ///< absolute path of the .net.xml the .sumocfg names
  std::vector<std::string> additional_files;  ///< absolute paths of its additional-files (e.g. tlLogic programs)
  double step_length = 0.0;  ///< [s]
  int seed = 0;
  double duration = 0.0;     ///< [s] simulated
  std::vector<AvSpec> avs;
  YAML::Node infrastructure; ///< optional section, null when absent
};

/// Loads `<folder>/scenario.yaml` and the .sumocfg it names.
/// @throws std::invalid_argument naming the file and the key (missing or bad
///         key, missing file, .sumocfg without a net-file).
Scenario loadScenario(const std::string& folder);

}  // namespace map
}  // namespace coopdrive
