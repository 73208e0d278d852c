#include "coopdrive/sumo/sumo_outputs.hpp"

// STL
#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

// pugixml
#include <pugixml.hpp>

namespace coopdrive {
namespace sumo {

namespace fs = std::filesystem;

namespace {

// Options of a .sumocfg that name a file SUMO writes. Every "*-output" option
// (tripinfo-, summary-, vehroute-, emission-, queue-, statistic-output, ...)
// and these.
const std::set<std::string> kOutputOptions = {"netstate-dump", "ndump", "netstate", "full-output",
                                              "save-state.files", "log", "log-file", "message-log", "error-log"};
bool isOutputOption(const std::string& name) {
  if (kOutputOptions.count(name)) return true;
  const std::string tail = "-output";
  return name.find('.') == std::string::npos && name.size() > tail.size() &&
         name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
}

// Elements of additional files and the attribute that names their output.
const std::map<std::string, std::string> kOutputElements = {
    {"e1Detector", "file"}, {"inductionLoop", "file"},   {"instantInductionLoop", "file"},
    {"e2Detector", "file"}, {"laneAreaDetector", "file"}, {"e3Detector", "file"},
    {"entryExitDetector", "file"}, {"edgeData", "file"}, {"laneData", "file"},
    {"routeProbe", "file"}, {"vTypeProbe", "file"},      {"calibrator", "output"},
    {"timedEvent", "dest"}};
// ... and those that name an input (kept, made absolute).
const std::map<std::string, std::string> kInputElements = {
    {"rerouter", "file"}, {"variableSpeedSign", "file"}, {"include", "href"}};

bool switchedOff(const std::string& v) { return v == "/dev/null" || v == "NUL" || v == "nul"; }

// A SUMO file list: comma or space separated (as map::loadScenario reads it).
std::vector<std::string> splitList(std::string s) {
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream list(s);
  std::vector<std::string> out;
  for (std::string item; list >> item;) out.push_back(item);
  return out;
}

// Where the run puts the outputs: one file per distinct source path.
class Targets {
 public:
  explicit Targets(fs::path dir) : dir_(std::move(dir)) {}
  std::string operator()(const fs::path& resolved) {
    const std::string key = resolved.lexically_normal().string();
    auto it = by_source_.find(key);
    if (it != by_source_.end()) return it->second;
    std::string name = resolved.filename().string();
    if (name.empty()) name = "output";
    for (int n = 2; taken_.count(name); ++n) name = std::to_string(n) + "_" + resolved.filename().string();
    taken_.insert(name);
    const std::string to = (dir_ / name).string();
    by_source_[key] = to;
    return to;
  }

 private:
  fs::path dir_;
  std::map<std::string, std::string> by_source_;
  std::set<std::string> taken_;
};

fs::path resolve(const fs::path& base_dir, const std::string& p) {
  const fs::path q(p);
  return q.is_absolute() ? q : (base_dir / q).lexically_normal();
}

}  // namespace

RunFiles redirectOutputs(const std::string& sumo_config, const std::string& run_dir,
                         const std::vector<std::string>& own) {
  pugi::xml_document cfg;
  const pugi::xml_parse_result ok = cfg.load_file(sumo_config.c_str());
  if (!ok)
    throw std::invalid_argument("[redirectOutputs] cannot parse SUMO config '" + sumo_config + "': " +
                                ok.description());
  const std::string config_path = fs::absolute(fs::path(sumo_config)).lexically_normal().string();
  const fs::path cfg_dir = fs::path(config_path).parent_path();
  const fs::path out_dir = fs::absolute(fs::path(run_dir)) / "sumo_outputs";
  const fs::path in_dir = fs::absolute(fs::path(run_dir)) / "sumo_inputs";
  Targets target(out_dir);
  RunFiles r;
  std::vector<std::string> additional;
  std::set<std::string> copies;  // names of the rewritten additional files
  bool prefix = false;
  // Options sit in sections (<input>, <output>, <report>, ...) or at the root.
  auto option = [&](const pugi::xml_node& o) {
    const std::string name = o.name();
    const pugi::xml_attribute v = o.attribute("value");
    if (!v) return;
    const std::string value = v.value();
    if (name == "additional-files") {
      for (const std::string& a : splitList(value)) additional.push_back(resolve(cfg_dir, a).string());
    } else if (name == "output-prefix") {
      prefix = !value.empty();
    } else if (isOutputOption(name) && !value.empty() && !switchedOff(value)) {
      if (std::find(own.begin(), own.end(), name) != own.end()) {
        r.outputs.push_back({config_path, name, value, "(this run's own)"});
        return;
      }
      const std::string to = target(resolve(cfg_dir, value));
      r.args.insert(r.args.end(), {"--" + name, to});
      r.outputs.push_back({config_path, name, value, to});
    }
  };
  for (const pugi::xml_node& n : cfg.document_element().children()) {
    if (n.type() != pugi::node_element) continue;
    if (n.attribute("value")) option(n);
    for (const pugi::xml_node& o : n.children())
      if (o.type() == pugi::node_element) option(o);
  }
  // The prefix would go in front of this run's absolute paths (and SUMO puts
  // it between an additional file's folder and a relative output).
  if (prefix) r.args.insert(r.args.end(), {"--output-prefix", ""});

  for (const std::string& add : additional) {
    pugi::xml_document doc;
    const pugi::xml_parse_result aok = doc.load_file(add.c_str());
    if (!aok)
      throw std::invalid_argument("[redirectOutputs] cannot parse additional file '" + add + "' of '" +
                                  sumo_config + "': " + aok.description());
    const fs::path add_dir = fs::path(add).parent_path();
    bool rewritten = false;
    std::vector<std::pair<pugi::xml_node, std::string>> inputs;  // made absolute only in a rewritten copy
    // Depth-first over all elements.
    struct Walker : pugi::xml_tree_walker {
      std::vector<pugi::xml_node> nodes;
      bool for_each(pugi::xml_node& node) override {
        if (node.type() == pugi::node_element) nodes.push_back(node);
        return true;
      }
    } walker;
    doc.traverse(walker);
    for (pugi::xml_node& node : walker.nodes) {
      const std::string name = node.name();
      if (auto it = kOutputElements.find(name); it != kOutputElements.end()) {
        pugi::xml_attribute a = node.attribute(it->second.c_str());
        if (!a || std::string(a.value()).empty() || switchedOff(a.value())) continue;
        const std::string from = a.value();
        const std::string to = target(resolve(add_dir, from));
        a.set_value(to.c_str());
        const RedirectedOutput o{add, name + " " + it->second, from, to};
        if (std::none_of(r.outputs.begin(), r.outputs.end(), [&](const RedirectedOutput& q) {
              return q.source == o.source && q.what == o.what && q.from == o.from;
            }))
          r.outputs.push_back(o);  // once per file and kind: a detector file names one output 50 times
        rewritten = true;
      } else if (auto jt = kInputElements.find(name); jt != kInputElements.end()) {
        pugi::xml_attribute a = node.attribute(jt->second.c_str());
        if (a && !std::string(a.value()).empty() && !fs::path(a.value()).is_absolute())
          inputs.emplace_back(node, jt->second);
      }
    }
    if (!rewritten) {
      r.additional_files.push_back(add);
      continue;
    }
    for (auto& [node, attr] : inputs) {
      pugi::xml_attribute a = node.attribute(attr.c_str());
      a.set_value(resolve(add_dir, a.value()).string().c_str());
    }
    fs::create_directories(in_dir);
    std::string name = fs::path(add).filename().string();
    for (int n = 2; copies.count(name); ++n) name = std::to_string(n) + "_" + fs::path(add).filename().string();
    copies.insert(name);
    const fs::path copy = in_dir / name;
    if (!doc.save_file(copy.c_str(), "  "))
      throw std::runtime_error("[redirectOutputs] cannot write '" + copy.string() + "'");
    r.additional_files.push_back(copy.string());
  }
  if (!r.outputs.empty()) fs::create_directories(out_dir);
  return r;
}

}  // namespace sumo
}  // namespace coopdrive
