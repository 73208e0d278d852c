// av_stack: one automated vehicle as one process (launch/av.launch nodelets:=true, the
// default; docs/running.md "How the processes are laid out"). It is a nodelet manager
// that loads the AV's nodes itself, so an AV is this one process and nothing else: no
// `nodelet load` process per node (each of those was a ROS node of its own, with its
// own /clock subscription and bond heartbeat, idle but not free: 50 CPU-s of a 20-AV run).
//
//   ~nodelets  [string] the nodes, in load order, separated by spaces: `name` loads the
//              nodelet coopdrive/<name> as /<ns>/<name>; `name=pkg/type` another type
//              (the input faults: `state_fault=coopdrive/input_fault`)
//   ~remap     [dict]   per node, its remappings: {dmm: {vehicle_state: vehicle_state_faulty}}
//              (plain names relative to the AV's namespace, as a <remap> in its <node> tag;
//              a node not in ~nodelets is an error)
//   ~num_worker_threads  nodelet's own (default: one per core)
// Each node's parameters are /<ns>/<name>/..., as for the node run alone.
//
// A node that fails at start (its FATAL names it and says why) fails the whole process
// with exit code 1 after "av_stack: nodelet /<ns>/<name> ...", which coopdrive_tools.verdict
// reads to name the node in kpi.json. So does a node unloaded while the AV runs (the
// kill_node fault, scripts/fault_killer.py, through the manager's standard
// ~unload_nodelet service): an AV that lost a node is not an AV, the process ends.
// The manager's ROS API (~load_nodelet, ~unload_nodelet, ~list) stays, for debugging:
//   rosrun nodelet nodelet load coopdrive/dmm /av1/stack __name:=dmm __ns:=/av1
#include <algorithm>
#include <exception>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nodelet/loader.h>
#include <ros/ros.h>
#include <xmlrpcpp/XmlRpcValue.h>

namespace {

struct NodeletSpec {
  std::string name;  ///< relative: dmm
  std::string type;  ///< coopdrive/dmm
};

std::vector<NodeletSpec> parseNodelets(const std::string& list) {
  std::vector<NodeletSpec> out;
  std::istringstream in(list);
  std::string token;
  while (in >> token) {
    const auto eq = token.find('=');
    NodeletSpec s;
    s.name = token.substr(0, eq);
    s.type = eq == std::string::npos ? "coopdrive/" + s.name : token.substr(eq + 1);
    if (s.name.empty() || s.type.find('/') == std::string::npos || s.type.back() == '/')
      throw std::invalid_argument("~nodelets: '" + token + "' is not `name` or `name=pkg/type`");
    for (const auto& o : out)
      if (o.name == s.name) throw std::invalid_argument("~nodelets: '" + s.name + "' is listed twice");
    out.push_back(s);
  }
  if (out.empty()) throw std::invalid_argument("~nodelets is empty: the AV has no nodes");
  return out;
}

/// ~remap as resolved names per node (the form `nodelet load` sends its remappings in);
/// a node not in `specs` is an error (a typo, not a no-op).
std::map<std::string, nodelet::M_string> remapsOf(const ros::NodeHandle& pnh, const std::vector<NodeletSpec>& specs) {
  std::map<std::string, nodelet::M_string> out;
  for (const auto& s : specs) out[s.name];
  XmlRpc::XmlRpcValue all;
  if (!pnh.getParam("remap", all)) return out;
  if (all.getType() != XmlRpc::XmlRpcValue::TypeStruct)
    throw std::invalid_argument("~remap is not a dict {node: {from: to}}");
  const std::string& ns = ros::this_node::getNamespace();
  for (auto node = all.begin(); node != all.end(); ++node) {
    if (out.count(node->first) == 0)
      throw std::invalid_argument("~remap names '" + node->first + "', which is not in ~nodelets");
    if (node->second.getType() != XmlRpc::XmlRpcValue::TypeStruct)
      throw std::invalid_argument("~remap/" + node->first + " is not a dict {from: to}");
    for (auto it = node->second.begin(); it != node->second.end(); ++it) {
      if (it->second.getType() != XmlRpc::XmlRpcValue::TypeString)
        throw std::invalid_argument("~remap/" + node->first + "/" + it->first + " is not a name");
      out[node->first][ros::names::resolve(ns, it->first, false)] =
          ros::names::resolve(ns, static_cast<std::string>(it->second), false);
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "stack");
  ros::NodeHandle pnh("~");
  const std::string self = ros::this_node::getName();
  std::vector<NodeletSpec> specs;
  std::map<std::string, nodelet::M_string> remaps;
  try {
    std::string list;
    if (!pnh.getParam("nodelets", list)) throw std::invalid_argument("missing parameter '~nodelets'");
    specs = parseNodelets(list);
    remaps = remapsOf(pnh, specs);
  } catch (const std::exception& e) {
    ROS_FATAL("%s: %s", self.c_str(), e.what());
    return 1;
  }

  nodelet::Loader loader(true);  // the manager's ROS API and worker threads (~num_worker_threads)
  const std::string& ns = ros::this_node::getNamespace();
  std::vector<std::string> names;
  for (const auto& s : specs) {
    if (!ros::ok()) return 0;  // the run ends while the AV starts (another required node died): not this one's fault
    const std::string full = ros::names::resolve(ns, s.name, false);
    bool ok = false;
    try {
      ok = loader.load(full, s.type, remaps[s.name], nodelet::V_string{});
    } catch (const std::exception& e) {
      ROS_FATAL("%s: %s", full.c_str(), e.what());
    }
    if (!ok && !ros::ok()) return 0;
    if (!ok) {
      ROS_FATAL("av_stack: nodelet %s (%s) failed to start (its reason is above): the AV's process ends",
                full.c_str(), s.type.c_str());
      return 1;
    }
    names.push_back(full);
  }
  ROS_INFO("%s: the AV's %zu nodes are loaded, one process", self.c_str(), names.size());

  // A node gone while the AV runs (~unload_nodelet) ends the process, naming it.
  int exit_code = 0;
  ros::WallTimer watch = pnh.createWallTimer(ros::WallDuration(0.2), [&](const ros::WallTimerEvent&) {
    const auto loaded = loader.listLoadedNodelets();
    for (const auto& n : names) {
      if (std::find(loaded.begin(), loaded.end(), n) == loaded.end()) {
        ROS_FATAL("av_stack: nodelet %s was unloaded while the AV ran: the AV's process ends", n.c_str());
        exit_code = 1;
        ros::requestShutdown();
        return;
      }
    }
  });
  ros::spin();
  watch.stop();
  return exit_code;  // ~Loader unloads the nodes (their final reports: v2x_<av>.json)
}
