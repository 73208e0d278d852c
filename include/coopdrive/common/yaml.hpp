#pragma once

// STL
#include <stdexcept>
#include <string>
#include <vector>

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

/// The known key closest to `key` by edit distance, or "" when none is
/// within max(1, |key| / 3) edits ("expct" -> "expect").
std::string closestKey(const std::string& key, const std::vector<std::string>& known);

/// Every key of the mapping `node` must be one of `known`.
/// @throws std::invalid_argument "<context>: unknown key 'expct' (did you mean 'expect'?)"
///         (the known keys listed when none is close), or if `node` is not a mapping.
void requireKnownKeys(const YAML::Node& node, const std::vector<std::string>& known, const std::string& context);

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
