#pragma once
// One node class, two ways to run it (docs/running.md "How the processes are laid out"):
//  - as a nodelet in its AV's process (/<av>/stack, av_stack, launch/av.launch
//    nodelets:=true, the default): NodeletOf<Node> constructs Node(nh, pnh) in onInit();
//  - alone, as its own process (rosrun coopdrive <node>, nodelets:=false): runNode<Node>.
// Each node file ends in COOPDRIVE_NODE(Class, name): it exports the nodelet
// coopdrive/<name> (nodelet_plugins.xml) and the function the executable <name>
// runs (src/nodes/node_main.cpp), so both run the same compiled code.
#include <exception>
#include <memory>
#include <string>

#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>

#include "ros_params.hpp"

namespace coopdrive {
namespace nodes {

/// The nodelet that runs one node class. Its callbacks come from the nodelet's
/// single-threaded queue (getNodeHandle(): one callback of a node at a time, as
/// with ros::spin() in its own process); nodes of one AV run on the manager's
/// worker threads in parallel.
template <class Node>
class NodeletOf : public nodelet::Nodelet {
 public:
  NodeletOf() = default;
  ~NodeletOf() override {
    if constexpr (HasFinalReport<Node>::value) {
      if (node_) node_->finalReport();
    }
  }

 private:
  /// A failure at start (a missing parameter, a bad scenario, ...) is logged as the
  /// process of the node logs it (failAtStart: "<node>: <reason>", FATAL) and fails
  /// the load: the AV's process (av_stack, src/nodes/av_stack_node.cpp) then ends
  /// naming /<av>/<node>, and that process is required (launch/av.launch): roslaunch
  /// ends the run.
  void onInit() override {
    try {
      node_ = std::make_unique<Node>(getNodeHandle(), getPrivateNodeHandle());
    } catch (const std::exception& e) {
      failAtStart(getName(), e);
      throw;
    }
  }

  std::unique_ptr<Node> node_;
};

}  // namespace nodes
}  // namespace coopdrive

/// Ends a node's file: the nodelet coopdrive::nodelets::<name> (plugin coopdrive/<name>)
/// and coopdrive_main_<name>(argc, argv), the main() of the executable <name>.
#define COOPDRIVE_NODE(NodeClass, name)                                                            \
  namespace coopdrive {                                                                            \
  namespace nodelets {                                                                             \
  class name : public coopdrive::nodes::NodeletOf<NodeClass> {                                     \
  };                                                                                               \
  }                                                                                                \
  }                                                                                                \
  PLUGINLIB_EXPORT_CLASS(coopdrive::nodelets::name, nodelet::Nodelet)                              \
  extern "C" int coopdrive_main_##name(int argc, char** argv) {                                    \
    return coopdrive::nodes::runNode<NodeClass>(argc, argv, #name);                                \
  }
