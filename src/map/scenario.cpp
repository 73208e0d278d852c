#include "coopdrive/map/scenario.hpp"

// STL
#include <sstream>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <stdexcept>

// pugixml
#include <pugixml.hpp>

#include "coopdrive/common/yaml.hpp"

namespace coopdrive {
namespace map {

namespace fs = std::filesystem;

Scenario loadScenario(const std::string& folder) {
  using common::requireNode;
  using common::requireValue;
  const fs::path dir = fs::absolute(folder);
  const std::string file = (dir / "scenario.yaml").string();
  if (!fs::is_regular_file(file)) throw std::invalid_argument("[loadScenario] no scenario.yaml in '" + dir.string() + "'");
  YAML::Node root;
  try {
    root = common::loadYamlFile(file);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());
  }
  Scenario sc;
  sc.folder = dir.string();
  sc.name = requireValue<std::string>(root, "name", file);
  sc.step_length = requireValue<double>(root, "step_length", file);
  sc.seed = requireValue<int>(root, "seed", file);
  sc.duration = requireValue<double>(root, "duration", file);
  if (!(sc.step_length > 0.0) || !std::isfinite(sc.step_length))
    throw std::invalid_argument("[loadScenario] " + file + ": step_length must be > 0");
  if (!(sc.duration > 0.0) || !std::isfinite(sc.duration))
    throw std::invalid_argument("[loadScenario] " + file + ": duration must be > 0");
  const std::string cfg = requireValue<std::string>(root, "sumo_config", file);
  sc.sumo_config = (dir / cfg).lexically_normal().string();
  if (!fs::is_regular_file(sc.sumo_config))
    throw std::invalid_argument("[loadScenario] " + file + ": sumo_config '" + cfg + "' does not exist");
  pugi::xml_document doc;
  if (!doc.load_file(sc.sumo_config.c_str()))
    throw std::invalid_argument("[loadScenario] cannot parse '" + sc.sumo_config + "'");
  // <configuration> or <sumoConfiguration>: SUMO takes either root.
  const pugi::xml_node input = doc.document_element().child("input");
  const std::string net = input.child("net-file").attribute("value").as_string();
  if (net.empty()) throw std::invalid_argument("[loadScenario] '" + sc.sumo_config + "' names no net-file");
  sc.net_file = (fs::path(sc.sumo_config).parent_path() / net).lexically_normal().string();
  if (!fs::is_regular_file(sc.net_file))
    throw std::invalid_argument("[loadScenario] net-file '" + sc.net_file + "' does not exist");
  // additional-files: comma (or space) separated, relative to the .sumocfg.
  std::string adds = input.child("additional-files").attribute("value").as_string();
  std::replace(adds.begin(), adds.end(), ',', ' ');
  std::istringstream add_list(adds);
  for (std::string a; add_list >> a;) {
    const std::string path = (fs::path(sc.sumo_config).parent_path() / a).lexically_normal().string();
    if (!fs::is_regular_file(path))
      throw std::invalid_argument("[loadScenario] additional file '" + path + "' of '" + sc.sumo_config + "' does not exist");
    sc.additional_files.push_back(path);
  }
  const YAML::Node avs = requireNode(root, "avs", file);
  if (!avs.IsSequence() || avs.size() == 0) throw std::invalid_argument("[loadScenario] " + file + ": avs must be a non-empty list");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < avs.size(); ++i) {
    const std::string ctx = file + ":avs[" + std::to_string(i) + "]";
    AvSpec av;
    av.id = requireValue<std::string>(avs[i], "id", ctx);
    av.route = requireValue<std::vector<std::string>>(avs[i], "route", ctx);
    av.depart_lane = requireValue<int>(avs[i], "depart_lane", ctx);
    av.depart_pos = requireValue<double>(avs[i], "depart_pos", ctx);
    av.depart_speed = requireValue<double>(avs[i], "depart_speed", ctx);
    av.arrival_pos = requireValue<double>(avs[i], "arrival_pos", ctx);
    if (av.route.empty()) throw std::invalid_argument("[loadScenario] " + ctx + ".route is empty");
    if (!ids.insert(av.id).second) throw std::invalid_argument("[loadScenario] " + ctx + ".id '" + av.id + "' twice");
    if (!(av.depart_speed >= 0.0)) throw std::invalid_argument("[loadScenario] " + ctx + ".depart_speed must be >= 0");
    sc.avs.push_back(std::move(av));
  }
  if (root["infrastructure"]) sc.infrastructure = root["infrastructure"];
  return sc;
}

}  // namespace map
}  // namespace coopdrive
