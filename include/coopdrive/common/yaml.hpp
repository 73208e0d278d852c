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

/// The keys a loader reads from one mapping, recorded while this lives (every
/// requireNode / requireValue / optionalNode on that node), so that check()
/// can refuse any other key of it without a second list of names:
///   const YAML::Node n = requireNode(root, "controller", path);
///   common::KnownKeys keys(n, path + ":controller");
///   ... requireValue<double>(n, "lateral_gain", ctx) ...
///   keys.check();  // "...: unknown key 'lateral_gian' (did you mean 'lateral_gain'?)"
class KnownKeys {
 public:
  KnownKeys(const YAML::Node& node, std::string context);
  ~KnownKeys();
  KnownKeys(const KnownKeys&) = delete;
  KnownKeys& operator=(const KnownKeys&) = delete;
  /// Keys of this mapping that another loader reads (known all the same).
  void also(const std::vector<std::string>& keys);
  /// @throws std::invalid_argument (requireKnownKeys) on a key that was not read.
  void check() const;
  /// Called by requireNode and optionalNode for each read.
  static void record(const YAML::Node& node, const std::string& key);

 private:
  YAML::Node node_;
  std::string context_;
  std::vector<std::string> read_;
};

/// node[key] (undefined if absent), recorded as read for KnownKeys.
YAML::Node optionalNode(const YAML::Node& node, const std::string& key);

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
