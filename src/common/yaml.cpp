#include "coopdrive/common/yaml.hpp"

// STL
#include <algorithm>
#include <fstream>

namespace coopdrive {
namespace common {

YAML::Node loadYamlFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    // yaml-cpp's text for a tab ("end of map not found") does not say what is wrong with the line.
    std::string hint;
    if (!e.mark.is_null()) {
      std::ifstream in(path);
      std::string line;
      for (int i = 0; i <= e.mark.line && std::getline(in, line); ++i) {
      }
      if (line.find('\t') != std::string::npos) hint = " (line " + std::to_string(e.mark.line + 1) + " has a tab: YAML indents with spaces)";
    }
    throw std::runtime_error("[loadYamlFile] cannot read '" + path + "': " + e.what() + hint);
  }
}

namespace {
thread_local std::vector<KnownKeys*> g_known;  // the live recorders, innermost last
}  // namespace

KnownKeys::KnownKeys(const YAML::Node& node, std::string context) : node_(node), context_(std::move(context)) {
  g_known.push_back(this);
}
KnownKeys::~KnownKeys() { g_known.erase(std::remove(g_known.begin(), g_known.end(), this), g_known.end()); }
void KnownKeys::also(const std::vector<std::string>& keys) { read_.insert(read_.end(), keys.begin(), keys.end()); }
void KnownKeys::check() const { requireKnownKeys(node_, read_, context_); }
void KnownKeys::record(const YAML::Node& node, const std::string& key) {
  for (KnownKeys* k : g_known)
    if (k->node_.is(node)) k->read_.push_back(key);
}

YAML::Node optionalNode(const YAML::Node& node, const std::string& key) {
  KnownKeys::record(node, key);
  return node.IsMap() ? node[key] : YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node requireNode(const YAML::Node& node, const std::string& key, const std::string& context) {
  KnownKeys::record(node, key);
  if (!node.IsMap()) {
    throw std::invalid_argument("[requireNode] '" + context + "' is not a mapping (looking for '" +
                                key + "')");
  }
  const YAML::Node child = node[key];
  if (!child.IsDefined() || child.IsNull()) {
    throw std::invalid_argument("[requireNode] missing key '" + context + "." + key + "'");
  }
  return child;
}

namespace {
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}
}  // namespace

std::string closestKey(const std::string& key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(1, key.size() / 3) + 1;
  for (const std::string& k : known) {
    const std::size_t d = editDistance(key, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

void requireKnownKeys(const YAML::Node& node, const std::vector<std::string>& known, const std::string& context) {
  if (!node.IsMap()) throw std::invalid_argument("[requireKnownKeys] '" + context + "' is not a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    const std::string near = closestKey(key, known);
    std::string hint;
    if (!near.empty()) {
      hint = " (did you mean '" + near + "'?)";
    } else {
      for (const std::string& k : known) hint += (hint.empty() ? " (known: " : ", ") + k;
      hint += ")";
    }
    throw std::invalid_argument(context + ": unknown key '" + key + "'" + hint);
  }
}

}  // namespace common
}  // namespace coopdrive
