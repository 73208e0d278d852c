#pragma once
// Parameter reading for the wrappers: no silent defaults (docs/architecture.md §5.4).
#include <stdexcept>
#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <ros/ros.h>

#include "coopdrive/common/param_source.hpp"
#include "coopdrive/common/yaml.hpp"

namespace coopdrive {
namespace nodes {

/// What a parameter of type T must be, in words (requireParam's message).
template <class T>
const char* paramKind() {
  if constexpr (std::is_same_v<T, bool>) return "true or false";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else return "of the type its config documents";
}

/// " (the namespace has '<ns>/channel/los': misspelt in its config file?)" when a parameter
/// of nh's namespace is a near miss of `name` (common::closestKey), else "".
inline std::string closeParamHint(const ros::NodeHandle& nh, const std::string& name) {
  std::vector<std::string> all, mine;
  if (!ros::param::getParamNames(all)) return "";
  const std::string ns = nh.resolveName("") + "/";
  for (const std::string& p : all)
    if (p.rfind(ns, 0) == 0) mine.push_back(p.substr(ns.size()));
  const std::string close = common::closestKey(name, mine);
  return close.empty() ? "" : " (the namespace has '" + ns + close + "': misspelt in its config file?)";
}

/// The private parameter `name`; throws naming it (with the node's namespace) if
/// missing or of another type.
template <class T>
T requireParam(const ros::NodeHandle& nh, const std::string& name) {
  T value;
  if (nh.getParam(name, value)) return value;
  if (nh.hasParam(name))
    throw std::invalid_argument("parameter '" + nh.resolveName(name) + "' has the wrong type: it must be " + paramKind<T>());
  throw std::invalid_argument("missing parameter '" + nh.resolveName(name) + "'" + closeParamHint(nh, name));
}

/// A node's parameters as a common::ParamSource: the readers of the rosparam-loaded config
/// files (common/run_config.hpp) read the node's namespace through it, with requireParam's
/// messages (the full name of a missing or mistyped parameter).
class RosParamSource : public common::ParamSource {
 public:
  explicit RosParamSource(ros::NodeHandle nh) : nh_(std::move(nh)) {}
  bool boolean(const std::string& name) const override { return requireParam<bool>(nh_, name); }
  int integer(const std::string& name) const override { return requireParam<int>(nh_, name); }
  double number(const std::string& name) const override { return requireParam<double>(nh_, name); }
  std::string text(const std::string& name) const override { return requireParam<std::string>(nh_, name); }

 private:
  ros::NodeHandle nh_;
};

/// Queue size [messages] of the topics sumo_bridge records each message of in the KPIs
/// (trajectory, manoeuvre, platoon_status), publisher and subscriber side. The bridge waits
/// in its step for vehicle_state and trajectory; manoeuvre and platoon_status it reads as
/// they come, so their reading may lag behind an AV process that runs far ahead of real
/// time (RTF 20-30 at one AV): roscpp drops the oldest beyond the queue.
constexpr std::uint32_t kKpiQueue = 200;

/// Subscribes as the step's chain must: with TCP_NODELAY. A step's messages are small and
/// each waits for the one before (the lockstep), so Nagle's algorithm holding a segment
/// for the peer's delayed ACK stalls the whole run (one AV, a process per node: RTF 6 instead of 11).
/// Within one AV process (nodelets) messages do not touch TCP; this is for the others.
inline ros::TransportHints stepHints() { return ros::TransportHints().tcpNoDelay(); }

template <class M, class F>
ros::Subscriber subscribeStep(ros::NodeHandle& nh, const std::string& topic, std::uint32_t queue, F&& callback) {
  return nh.subscribe<M>(topic, queue,
                         boost::function<void(const boost::shared_ptr<M const>&)>(std::forward<F>(callback)),
                         ros::VoidConstPtr(), stepHints());
}

/// Exit code of a node that failed at start: the reason goes to the log.
inline int failAtStart(const std::string& node, const std::exception& e) {
  ROS_FATAL("%s: %s", node.c_str(), e.what());
  return 1;
}

/// Node has finalReport(), written once at shutdown (v2x_interface's counters).
template <class Node, class = void>
struct HasFinalReport : std::false_type {};
template <class Node>
struct HasFinalReport<Node, std::void_t<decltype(std::declval<Node&>().finalReport())>> : std::true_type {};

/// main() of a node that spins: init, construct, spin (docs/architecture.md §5.2); then its
/// final report, if it has one.
template <class Node>
int runNode(int argc, char** argv, const char* name) {
  ros::init(argc, argv, name);
  ros::NodeHandle nh, pnh("~");
  try {
    Node node(nh, pnh);
    ros::spin();
    if constexpr (HasFinalReport<Node>::value) node.finalReport();
  } catch (const std::exception& e) {
    return failAtStart(name, e);
  }
  return 0;
}

}  // namespace nodes
}  // namespace coopdrive
