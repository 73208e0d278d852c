#pragma once

// STL
#include <stdexcept>
#include <string>

// yaml-cpp
#include <yaml-cpp/yaml.h>

namespace coopdrive {
namespace common {

/// Loads a YAML file. @throws std::runtime_error naming the file if it cannot
/// be read or parsed.
YAML::Node loadYamlFile(const std::string& path);

/// The child `key` of `node`, which must exist. `context` names the file and
/// the enclosing section for the error text.
/// @throws std::invalid_argument "missing key '<context>.<key>'".
YAML::Node requireNode(const YAML::Node& node, const std::string& key, const std::string& context);

/// The value of the child `key`, converted to T.
/// @throws std::invalid_argument naming the key if it is missing or of the wrong type.
template <class T>
T requireValue(const YAML::Node& node, const std::string& key, const std::string& context) {
  const YAML::Node child = requireNode(node, key, context);
  try {
    return child.as<T>();
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("[requireValue] key '" + context + "." + key +
                                "' has the wrong type: " + e.what());
  }
}

/// Returns `params` after its validate(); the error text is prefixed with the
/// file it was read from.
template <class P>
P validatedFrom(const std::string& path, P params) {
  try {
    params.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return params;
}

}  // namespace common
}  // namespace coopdrive
