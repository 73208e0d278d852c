#include "coopdrive/map/scenario.hpp"

// STL
#include <sstream>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>

// pugixml
#include <pugixml.hpp>

#include "coopdrive/common/yaml.hpp"
#include "coopdrive/map/hd_map.hpp"

namespace coopdrive {
namespace map {

namespace fs = std::filesystem;

std::string ScenarioEvent::actionName() const {
  switch (action) {
    case Action::kStop: return "stop";
    case Action::kSpeed: return "speed";
    case Action::kLane: return "lane";
    case Action::kResume: return "resume";
    case Action::kSignal: return "signal";
    case Action::kReckless: return "reckless";
  }
  return "?";
}

namespace {

[[noreturn]] void eventError(const std::string& ctx, const std::string& what) {
  throw std::invalid_argument("[loadScenario] " + ctx + what);
}

/// A finite number under `node[key]` (ctx names the event: "<file>: events[i]").
double eventNumber(const YAML::Node& node, const std::string& key, const std::string& ctx, const std::string& path) {
  const YAML::Node v = node[key];
  if (!v) eventError(ctx, "." + path + key + " missing");
  double x = 0.0;
  try {
    x = v.as<double>();
  } catch (const YAML::Exception&) {
    eventError(ctx, "." + path + key + " must be a number");
  }
  if (!std::isfinite(x)) eventError(ctx, "." + path + key + " must be finite");
  return x;
}

ScenarioEvent parseEvent(const YAML::Node& e, const std::string& ctx, const std::set<std::string>& av_ids) {
  if (!e.IsMap()) eventError(ctx, " must be a map (at/when, vehicle, one action)");
  try {
    common::requireKnownKeys(e, {"at", "when", "vehicle", "stop", "speed", "lane", "resume", "signal", "reckless", "comment"},
                             ctx);
  } catch (const std::invalid_argument& err) {
    throw std::invalid_argument(std::string("[loadScenario] ") + err.what());
  }
  ScenarioEvent ev;
  // Trigger: exactly one of at / when.
  if (e["at"] && e["when"]) eventError(ctx, ": both 'at' and 'when' (one trigger)");
  if (e["at"]) {
    ev.trigger = ScenarioEvent::Trigger::kTime;
    ev.at = eventNumber(e, "at", ctx, "");
    if (ev.at < 0.0) eventError(ctx, ".at must be >= 0");
  } else if (e["when"]) {
    const YAML::Node w = e["when"];
    if (!w.IsMap()) eventError(ctx, ".when must be a map {av: <id>, distance: <m>}");
    if (!w["av"]) eventError(ctx, ".when.av missing");
    try {
      ev.av = w["av"].as<std::string>();
    } catch (const YAML::Exception&) {
      eventError(ctx, ".when.av must be a string");
    }
    if (!av_ids.count(ev.av)) eventError(ctx, ".when.av '" + ev.av + "' is not in avs");
    ev.trigger = ScenarioEvent::Trigger::kDistance;
    ev.distance = eventNumber(w, "distance", ctx, "when.");
  } else {
    eventError(ctx, ": no trigger (at: <s> or when: {av, distance})");
  }
  if (!e["vehicle"]) eventError(ctx, ".vehicle missing");
  try {
    ev.vehicle = e["vehicle"].as<std::string>();
  } catch (const YAML::Exception&) {
    eventError(ctx, ".vehicle must be a string");
  }
  if (ev.vehicle.empty()) eventError(ctx, ".vehicle is empty");
  if (av_ids.count(ev.vehicle)) eventError(ctx, ".vehicle '" + ev.vehicle + "' is an AV (events act on SUMO vehicles)");
  // Action: exactly one.
  int n = 0;
  for (const char* a : {"stop", "speed", "lane", "resume", "signal", "reckless"}) n += e[a] ? 1 : 0;
  if (n == 0) eventError(ctx, ": no action (stop, speed, lane, resume, signal or reckless)");
  if (n > 1) eventError(ctx, ": more than one action (one of stop, speed, lane, resume, signal, reckless per event)");
  auto actionMap = [&](const char* key) {
    const YAML::Node a = e[key];
    if (!a.IsMap() && !a.IsNull()) eventError(ctx, "." + std::string(key) + " must be a map");
    return a;
  };
  if (e["stop"]) {
    const YAML::Node a = actionMap("stop");
    ev.action = ScenarioEvent::Action::kStop;
    ev.speed = 0.0;
    ev.decel = eventNumber(a, "decel", ctx, "stop.");
    if (!(ev.decel > 0.0)) eventError(ctx, ".stop.decel must be > 0");
  } else if (e["speed"]) {
    const YAML::Node a = actionMap("speed");
    ev.action = ScenarioEvent::Action::kSpeed;
    ev.speed = eventNumber(a, "speed", ctx, "speed.");
    ev.decel = eventNumber(a, "decel", ctx, "speed.");
    if (ev.speed < 0.0) eventError(ctx, ".speed.speed must be >= 0");
    if (!(ev.decel > 0.0)) eventError(ctx, ".speed.decel must be > 0");
  } else if (e["lane"]) {
    const YAML::Node a = actionMap("lane");
    ev.action = ScenarioEvent::Action::kLane;
    const double idx = eventNumber(a, "index", ctx, "lane.");
    if (idx < 0.0 || idx != std::floor(idx)) eventError(ctx, ".lane.index must be an integer >= 0");
    ev.lane_index = static_cast<int>(idx);
    ev.duration = eventNumber(a, "duration", ctx, "lane.");
    if (!(ev.duration > 0.0)) eventError(ctx, ".lane.duration must be > 0");
  } else if (e["reckless"]) {
    const YAML::Node a = actionMap("reckless");
    ev.action = ScenarioEvent::Action::kReckless;
    ev.speed = eventNumber(a, "speed", ctx, "reckless.");
    if (!(ev.speed > 0.0)) eventError(ctx, ".reckless.speed must be > 0");
  } else if (e["signal"]) {
    const YAML::Node a = actionMap("signal");
    ev.action = ScenarioEvent::Action::kSignal;
    if (!a["side"]) eventError(ctx, ".signal.side missing (left or right)");
    std::string side;
    try {
      side = a["side"].as<std::string>();
    } catch (const YAML::Exception&) {
      eventError(ctx, ".signal.side must be left or right");
    }
    if (side != "left" && side != "right") eventError(ctx, ".signal.side must be left or right, not '" + side + "'");
    ev.left = side == "left";
    ev.duration = eventNumber(a, "duration", ctx, "signal.");
    if (!(ev.duration > 0.0)) eventError(ctx, ".signal.duration must be > 0");
  } else {
    const YAML::Node a = actionMap("resume");
    if (a.IsMap() && a.size() > 0) eventError(ctx, ".resume takes no arguments: resume: {}");
    ev.action = ScenarioEvent::Action::kResume;
  }
  return ev;
}

}  // namespace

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
  // A key the loader does not know is a mistake, not an option: `expct:` would
  // drop the run's promises unseen (docs/scenarios.md).
  auto known = [](const YAML::Node& n, const std::vector<std::string>& keys, const std::string& ctx) {
    try {
      common::requireKnownKeys(n, keys, ctx);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("[loadScenario] ") + e.what());
    }
  };
  if (!root.IsMap()) throw std::invalid_argument("[loadScenario] " + file + " is not a mapping");
  known(root, {"name", "sumo_config", "step_length", "seed", "duration", "warmup", "baseline", "avs", "infrastructure",
               "events", "expect"},
        file);
  Scenario sc;
  sc.folder = dir.string();
  sc.name = requireValue<std::string>(root, "name", file);
  // The name names the run's output folder (out/<name>): one path component.
  if (sc.name.find_first_not_of(" \t") == std::string::npos || sc.name == "." || sc.name == ".." ||
      sc.name.find_first_of("/\t\n") != std::string::npos)
    throw std::invalid_argument("[loadScenario] " + file + ": name: '" + sc.name +
                                "' must be a non-empty name without slashes, tabs or line breaks (it names the "
                                "output folder out/<name>)");
  sc.step_length = requireValue<double>(root, "step_length", file);
  sc.seed = requireValue<int>(root, "seed", file);
  sc.duration = requireValue<double>(root, "duration", file);
  if (!(sc.step_length > 0.0) || !std::isfinite(sc.step_length))
    throw std::invalid_argument("[loadScenario] " + file + ": step_length must be > 0");
  if (!(sc.duration > 0.0) || !std::isfinite(sc.duration))
    throw std::invalid_argument("[loadScenario] " + file + ": duration must be > 0");
  if (root["baseline"]) sc.baseline = requireValue<bool>(root, "baseline", file);
  if (root["warmup"]) {
    sc.warmup = requireValue<double>(root, "warmup", file);
    if (!(sc.warmup >= 0.0) || !std::isfinite(sc.warmup))
      throw std::invalid_argument("[loadScenario] " + file + ": warmup must be >= 0 [s]");
  }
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
  if (const pugi::xml_node begin = doc.document_element().child("time").child("begin")) {
    const std::string v = begin.attribute("value").as_string();
    char* end = nullptr;
    sc.begin = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || !std::isfinite(sc.begin))  // SUMO also takes 12:00:00; we do not
      throw std::invalid_argument("[loadScenario] '" + sc.sumo_config + "': <begin value=\"" + v +
                                  "\"> is not a number of seconds");
  }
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
    if (avs[i].IsMap())
      known(avs[i], {"id", "route", "depart", "depart_lane", "depart_pos", "depart_speed", "arrival_pos", "platoon"},
            ctx);
    AvSpec av;
    av.id = requireValue<std::string>(avs[i], "id", ctx);
    av.route = requireValue<std::vector<std::string>>(avs[i], "route", ctx);
    // depart_lane: an index or `best`; depart_pos: metres, `free` or `base` (SUMO's words).
    const std::string lane = requireValue<std::string>(avs[i], "depart_lane", ctx);
    const std::string pos = requireValue<std::string>(avs[i], "depart_pos", ctx);
    if (lane == "best") {
      av.depart_lane = AvSpec::kBestLane;
    } else {
      try {
        av.depart_lane = requireValue<int>(avs[i], "depart_lane", ctx);
      } catch (const std::invalid_argument&) {
        av.depart_lane = -1;
      }
      if (av.depart_lane < 0)
        throw std::invalid_argument("[loadScenario] " + ctx + ".depart_lane: '" + lane +
                                    "' is neither a lane index (>= 0) nor 'best'");
    }
    if (pos == "free" || pos == "base") {
      av.depart_pos_mode = pos == "free" ? AvSpec::DepartPos::kFree : AvSpec::DepartPos::kBase;
    } else {
      try {
        av.depart_pos = requireValue<double>(avs[i], "depart_pos", ctx);
      } catch (const std::invalid_argument&) {
        throw std::invalid_argument("[loadScenario] " + ctx + ".depart_pos: '" + pos +
                                    "' is neither metres nor 'free' / 'base'");
      }
    }
    av.depart_speed = requireValue<double>(avs[i], "depart_speed", ctx);
    if (avs[i]["depart"]) {
      av.depart = requireValue<double>(avs[i], "depart", ctx);
      if (!(av.depart >= 0.0) || !(av.depart < sc.duration))
        throw std::invalid_argument("[loadScenario] " + ctx + ".depart must be in [0, duration) [s after the warm-up]");
    }
    av.arrival_pos = requireValue<double>(avs[i], "arrival_pos", ctx);
    if (av.route.empty()) throw std::invalid_argument("[loadScenario] " + ctx + ".route is empty");
    // The id is the AV's ROS namespace (/av1/...) and its SUMO vehicle id: a ROS base name.
    const bool ros_name = !av.id.empty() && std::isalpha(static_cast<unsigned char>(av.id[0])) &&
                          std::all_of(av.id.begin(), av.id.end(), [](char c) {
                            return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
                          });
    if (!ros_name)
      throw std::invalid_argument("[loadScenario] " + ctx + ".id '" + av.id +
                                  "': a letter, then letters, digits or '_' (it is the AV's ROS namespace)");
    if (!ids.insert(av.id).second) throw std::invalid_argument("[loadScenario] " + ctx + ".id '" + av.id + "' twice");
    if (!(av.depart_speed >= 0.0)) throw std::invalid_argument("[loadScenario] " + ctx + ".depart_speed must be >= 0");
    if (const YAML::Node pl = avs[i]["platoon"]) {
      if (!pl.IsMap()) throw std::invalid_argument("[loadScenario] " + ctx + ".platoon must be a map {capable: bool, desire: bool}");
      known(pl, {"capable", "desire"}, ctx + ".platoon");
      av.platoon_capable = requireValue<bool>(pl, "capable", ctx + ".platoon");
      av.platoon_desire = requireValue<bool>(pl, "desire", ctx + ".platoon");
      if (av.platoon_desire && !av.platoon_capable)
        throw std::invalid_argument("[loadScenario] " + ctx + ".platoon: desire without capable");
    }
    sc.avs.push_back(std::move(av));
  }
  if (root["infrastructure"]) sc.infrastructure = root["infrastructure"];
  if (const YAML::Node ex = root["expect"]) {
    const std::string ctx = "[loadScenario] " + file + ": expect";
    if (!ex.IsMap()) throw std::invalid_argument(ctx + " must be a map {headway_floor, avs}");
    known(ex, {"headway_floor", "avs"}, file + ": expect");
    if (ex["headway_floor"]) {
      try {
        sc.expect.headway_floor = ex["headway_floor"].as<double>();
      } catch (const YAML::Exception&) {
        throw std::invalid_argument(ctx + ".headway_floor: not a number");
      }
      if (!std::isfinite(sc.expect.headway_floor) || sc.expect.headway_floor <= 0.0)
        throw std::invalid_argument(ctx + ".headway_floor must be > 0 [s]");
    }
    if (const YAML::Node avs = ex["avs"]) {
      if (!avs.IsMap()) throw std::invalid_argument(ctx + ".avs must be a map {<av id>: [kinds]}");
      for (const auto& kv : avs) {
        const std::string av = kv.first.as<std::string>();
        if (!ids.count(av)) throw std::invalid_argument(ctx + ".avs." + av + ": not an AV of avs");
        if (!kv.second.IsSequence()) throw std::invalid_argument(ctx + ".avs." + av + " must be a list");
        std::vector<std::string> kinds;
        for (std::size_t i = 0; i < kv.second.size(); ++i) {
          const std::string k = kv.second[i].as<std::string>();
          const auto& known = expectKinds();
          if (std::find(known.begin(), known.end(), k) == known.end()) {
            std::string list;
            for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
            throw std::invalid_argument(ctx + ".avs." + av + "[" + std::to_string(i) + "]: unknown '" + k + "' (" +
                                        list + ")");
          }
          kinds.push_back(k);
        }
        sc.expect.avs.emplace_back(av, kinds);
      }
    }
  }
  if (const YAML::Node events = root["events"]) {
    if (!events.IsSequence() && !events.IsNull())
      throw std::invalid_argument("[loadScenario] " + file + ": events must be a list");
    for (std::size_t i = 0; events.IsSequence() && i < events.size(); ++i)
      sc.events.push_back(parseEvent(events[i], file + ": events[" + std::to_string(i) + "]", ids));
  }
  return sc;
}

const std::vector<std::string>& expectKinds() {
  static const std::vector<std::string> k = {"arrive", "lane_change", "no_lane_change", "lam_accepted",
                                             "lam_refused", "platoon", "destination"};
  return k;
}

void validateAgainstNet(const Scenario& s, const HdMap& net) {
  const std::string file = (fs::path(s.folder) / "scenario.yaml").string();
  auto num = [](double x) {
    std::ostringstream o;
    o << x;
    return o.str();
  };
  for (std::size_t i = 0; i < s.avs.size(); ++i) {
    const AvSpec& a = s.avs[i];
    const std::string ctx = file + ": avs[" + std::to_string(i) + "]";
    auto fail = [&](const std::string& what) { throw std::invalid_argument(ctx + what); };
    if (a.route.empty()) fail(".route is empty");
    for (std::size_t k = 0; k < a.route.size(); ++k)
      if (!net.hasEdge(a.route[k]))
        fail(".route[" + std::to_string(k) + "]: unknown route edge '" + a.route[k] + "' (not in " + s.net_file + ")");
    const Edge& first = net.edge(a.route.front());
    const Edge& last = net.edge(a.route.back());
    if (a.depart_lane != AvSpec::kBestLane &&
        (a.depart_lane < 0 || a.depart_lane >= static_cast<int>(first.lanes.size())))
      fail(".depart_lane: " + std::to_string(a.depart_lane) + " but edge '" + first.id + "' has " +
           std::to_string(first.lanes.size()) + " lane(s)");
    int lane = 0;
    try {
      lane = departLaneIndex(a, net);
    } catch (const std::exception& e) {
      fail(".route: " + std::string(e.what()));
    }
    const double first_len = net.lane(first.lanes[static_cast<std::size_t>(lane)]).length;
    if (a.depart_pos_mode == AvSpec::DepartPos::kGiven && (!(a.depart_pos >= 0.0) || a.depart_pos > first_len))
      fail(".depart_pos: " + num(a.depart_pos) + " m is not on edge '" + first.id + "' (0 .. " +
           num(first_len) + " m)");
    const double last_len = net.lane(last.lanes.front()).length;
    if (a.arrival_pos > last_len)
      fail(".arrival_pos: " + num(a.arrival_pos) + " m is beyond edge '" + last.id + "' (" +
           num(last_len) + " m; -1 = its end)");
    try {
      net.route(a.route, lane, 5.0, 0);  // connections between the edges
    } catch (const std::exception& e) {
      fail(".route: " + std::string(e.what()));
    }
  }
}

int departLaneIndex(const AvSpec& av, const HdMap& net) {
  return av.depart_lane == AvSpec::kBestLane ? net.bestDepartLane(av.route) : av.depart_lane;
}

std::size_t avIndex(const Scenario& scenario, const std::string& id) {
  for (std::size_t i = 0; i < scenario.avs.size(); ++i)
    if (scenario.avs[i].id == id) return i;
  throw std::invalid_argument("[avIndex] AV '" + id + "' is not in " + scenario.folder + "/scenario.yaml's avs");
}

}  // namespace map
}  // namespace coopdrive
