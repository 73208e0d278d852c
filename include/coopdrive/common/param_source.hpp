#pragma once
// Where a reader of a rosparam-loaded config file (config/v2x.yaml, route.yaml,
// sumo_bridge.yaml, lockstep.yaml) takes its values from (docs/architecture.md §5.4):
// the ROS parameter server in the nodes (nodes::RosParamSource, src/nodes/ros_params.hpp),
// the file itself in the start-up check (YamlParamSource). One reader per file is its
// schema: the nodes read what it reads, and the check refuses every other key of the file.

// STL
#include <string>
#include <vector>

// yaml-cpp
#include <yaml-cpp/yaml.h>

namespace coopdrive {
namespace common {

class ParamSource {
 public:
  virtual ~ParamSource() = default;
  /// The value of `name` ("cam/heading_deg": a key inside the mapping cam).
  /// @throws std::invalid_argument naming it if missing or of another type.
  virtual bool boolean(const std::string& name) const = 0;
  virtual int integer(const std::string& name) const = 0;
  virtual double number(const std::string& name) const = 0;  ///< an integer is a number too
  virtual std::string text(const std::string& name) const = 0;
};

/// A config file as the nodes would see it once rosparam has loaded it. Records every
/// name read, so that checkKnown() can refuse the rest without a second list of names.
class YamlParamSource : public ParamSource {
 public:
  /// @throws std::runtime_error naming the file if it cannot be read or parsed, or is not a mapping.
  explicit YamlParamSource(std::string path);
  bool boolean(const std::string& name) const override;
  int integer(const std::string& name) const override;
  double number(const std::string& name) const override;
  std::string text(const std::string& name) const override;
  /// @throws std::invalid_argument "<file>: unknown key 'channel/los' (did you mean
  /// 'channel/loss'?)" for the first key of the file (depth first, in the file's order)
  /// that no read named.
  void checkKnown() const;
  const std::string& path() const { return path_; }

 private:
  YAML::Node scalar(const std::string& name) const;
  template <class T>
  T as(const std::string& name, const char* kind) const;

  std::string path_;
  YAML::Node root_;
  mutable std::vector<std::string> read_;
};

}  // namespace common
}  // namespace coopdrive
