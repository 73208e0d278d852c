#pragma once
// Parameter reading for the wrappers: no silent defaults (CONVENTIONS 4).
#include <stdexcept>
#include <string>

#include <ros/ros.h>

namespace coopdrive {
namespace nodes {

/// The private parameter `name`; throws naming it (with the node's namespace) if missing.
template <class T>
T requireParam(const ros::NodeHandle& nh, const std::string& name) {
  T value;
  if (!nh.getParam(name, value))
    throw std::invalid_argument("missing parameter '" + nh.resolveName(name) + "'");
  return value;
}

/// Exit code of a node that failed at start: the reason goes to the log.
inline int failAtStart(const std::string& node, const std::exception& e) {
  ROS_FATAL("%s: %s", node.c_str(), e.what());
  return 1;
}

/// main() of a node that spins: init, construct, spin (CONVENTIONS 2).
template <class Node>
int runNode(int argc, char** argv, const char* name) {
  ros::init(argc, argv, name);
  ros::NodeHandle nh, pnh("~");
  try {
    Node node(nh, pnh);
    ros::spin();
  } catch (const std::exception& e) {
    return failAtStart(name, e);
  }
  return 0;
}

}  // namespace nodes
}  // namespace coopdrive
