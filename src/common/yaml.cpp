#include "coopdrive/common/yaml.hpp"

namespace coopdrive {
namespace common {

YAML::Node loadYamlFile(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("[loadYamlFile] cannot read '" + path + "': " + e.what());
  }
}

YAML::Node requireNode(const YAML::Node& node, const std::string& key, const std::string& context) {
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

}  // namespace common
}  // namespace coopdrive
