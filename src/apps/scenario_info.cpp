// scenario_info: a scenario folder as the stack reads it (map::loadScenario, the
// one parser of scenario.yaml), for the Python tools: they call this instead of
// parsing the file again (coopdrive_tools.scenario).
//
//   scenario_info <folder> [--net]
//
// Prints JSON (absolute paths, every default filled in). --net also checks the
// AVs against the scenario's network (map::validateAgainstNet) and resolves
// depart_lane `best`. Exit 0; 1 with the loader's message on stderr for a bad
// scenario; 2 for bad arguments.
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "coopdrive/common/json.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"

namespace {
using coopdrive::common::jsonNumber;
using coopdrive::common::jsonQuoted;
namespace map = coopdrive::map;

std::string num(double v) { return jsonNumber(v, 17); }

std::string list(const std::vector<std::string>& v) {
  std::string o = "[";
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + jsonQuoted(v[i]);
  return o + "]";
}

std::string json(const map::Scenario& sc, const map::HdMap* net) {
  std::ostringstream o;
  o << "{\"name\": " << jsonQuoted(sc.name) << ", \"folder\": " << jsonQuoted(sc.folder)
    << ", \"sumo_config\": " << jsonQuoted(sc.sumo_config) << ", \"net_file\": " << jsonQuoted(sc.net_file)
    << ", \"additional_files\": " << list(sc.additional_files) << ", \"begin\": " << num(sc.begin)
    << ", \"warmup\": " << num(sc.warmup) << ", \"start_time\": " << num(sc.startTime())
    << ", \"step_length\": " << num(sc.step_length) << ", \"seed\": " << sc.seed
    << ", \"duration\": " << num(sc.duration) << ", \"baseline\": " << (sc.baseline ? "true" : "false")
    << ", \"avs\": [";
  for (std::size_t i = 0; i < sc.avs.size(); ++i) {
    const map::AvSpec& a = sc.avs[i];
    const bool best = a.depart_lane == map::AvSpec::kBestLane;
    std::string lane = best ? "null" : std::to_string(a.depart_lane);
    if (best && net != nullptr) lane = std::to_string(map::departLaneIndex(a, *net));
    const std::string pos = a.depart_pos_mode == map::AvSpec::DepartPos::kGiven  ? num(a.depart_pos)
                            : a.depart_pos_mode == map::AvSpec::DepartPos::kFree ? "\"free\""
                                                                                 : "\"base\"";
    o << (i ? ", " : "") << "{\"id\": " << jsonQuoted(a.id) << ", \"route\": " << list(a.route)
      << ", \"depart\": " << num(a.depart) << ", \"depart_lane\": " << lane
      << ", \"depart_lane_best\": " << (best ? "true" : "false") << ", \"depart_pos\": " << pos
      << ", \"depart_speed\": " << num(a.depart_speed) << ", \"arrival_pos\": " << num(a.arrival_pos)
      << ", \"platoon_capable\": " << (a.platoon_capable ? "true" : "false")
      << ", \"platoon_desire\": " << (a.platoon_desire ? "true" : "false") << "}";
  }
  o << "]}";
  return o.str();
}
}  // namespace

int main(int argc, char** argv) {
  const std::string usage =
      "usage: scenario_info <folder> [--net]\n"
      "  prints <folder>/scenario.yaml as the stack reads it (JSON, absolute paths, defaults filled in);\n"
      "  --net: also checks the AVs against the scenario's network and resolves depart_lane best\n";
  std::vector<std::string> args(argv + 1, argv + argc);
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << usage;
      return 0;
    }
  bool with_net = false;
  std::optional<std::string> folder;
  for (const std::string& a : args) {
    if (a == "--net") {
      with_net = true;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "scenario_info: unknown option '" << a << "'\n" << usage;
      return 2;
    } else if (folder) {
      std::cerr << "scenario_info: one folder only\n" << usage;
      return 2;
    } else {
      folder = a;
    }
  }
  if (!folder) {
    std::cerr << usage;
    return 2;
  }
  try {
    const map::Scenario sc = map::loadScenario(*folder);
    std::unique_ptr<map::HdMap> net;
    if (with_net) {
      net = std::make_unique<map::HdMap>(map::HdMap::fromNetFile(sc.net_file));
      map::validateAgainstNet(sc, *net);
    }
    std::cout << json(sc, net.get()) << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "scenario_info: " << e.what() << "\n";
    return 1;
  }
}
