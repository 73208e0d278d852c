// v2x_channel: the radio between the AVs and from the RSU (docs/architecture.md §4.1,
// v2x::Channel). It binds the channel's port of the run's block
// (src/nodes/v2x_ports.hpp), knows a datagram's sender by its source port (the
// RSU's or an AV's port of the block; anything else: unknown sender, counted,
// dropped), and sends each datagram to every other AV of the run the channel
// lets it reach (range, loss, latency, jitter; seeded), on that AV's port:
// one datagram per receiver in range, found with the channel core's grid.
// Simulation time: positions from /<av>/vehicle_state (an AV with no state yet
// is out of range), due deliveries released on every /clock tick and right
// after each socket poll (wall timer, poll_period). Counters on /diagnostics
// and in <output_dir>/v2x_channel.json (every second, and at shutdown).
// Faults (docs/faults.md): duplication, reordering, corruption in the channel
// core; ~channel/spoof a spoofing sender that forges from every RSU GLOSA
// datagram (v2x::Spoofer) and is heard like the RSU.
//   ~scenario ~v2x_port_offset ~port_base ~poll_period ~channel/{range,
//   rsu_range, latency, jitter, loss, duplicate, duplicate_delay, reorder,
//   reorder_delay, corrupt, spoof} ~seed (-1: scenario.yaml's) ~av_ids
//   (comma-separated; empty: all of scenario.yaml's) ~output_dir
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>

#include "coopdrive/VehicleState.h"
#include "coopdrive/common/atomic_file.hpp"
#include "coopdrive/infra/rsu_layout.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/v2x/channel.hpp"
#include "coopdrive/v2x/spoof.hpp"
#include "ros_params.hpp"
#include "udp.hpp"
#include "v2x_ports.hpp"

namespace coopdrive {
namespace nodes {

namespace {

/// The AVs of this run: `av_ids` (comma-separated) or, empty, all of the scenario's.
/// @throws std::invalid_argument naming an id the scenario does not have
std::vector<bool> activeAvs(const map::Scenario& sc, const std::string& av_ids) {
  std::vector<bool> active(sc.avs.size(), av_ids.find_first_not_of(" ,") == std::string::npos);
  std::stringstream list(av_ids);
  for (std::string id; std::getline(list, id, ',');) {
    id.erase(0, id.find_first_not_of(' '));
    id.erase(id.find_last_not_of(' ') + 1);
    if (!id.empty()) active[avIndex(sc, id)] = true;
  }
  return active;
}

/// Where the RSU transmits from: per signal it serves (infrastructure.signals,
/// or all), the centroid of its ingress lanes' stop lines (infra::RsuLayout).
std::vector<v2x::ChannelPoint> rsuSites(const map::Scenario& sc) {
  std::vector<v2x::ChannelPoint> sites;
  const auto layout = infra::loadRsuLayout(sc, map::HdMap::fromNetFile(sc.net_file));
  if (layout)
    for (const Eigen::Vector2d& p : layout->sites()) sites.push_back({p.x(), p.y()});
  return sites;
}

}  // namespace

class V2xChannelRos {
 public:
  V2xChannelRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : scenario_(map::loadScenario(requireParam<std::string>(pnh, "scenario"))),
        ports_(requireParam<int>(pnh, "port_base"), requireParam<int>(pnh, "v2x_port_offset")),
        socket_(ports_.channel()),
        channel_(params(pnh, scenario_), activeAvs(scenario_, requireParam<std::string>(pnh, "av_ids")),
                 requireParam<double>(pnh, "channel/rsu_range") > 0.0 ? rsuSites(scenario_)
                                                                      : std::vector<v2x::ChannelPoint>{}),
        spoofer_(makeSpoofer(requireParam<std::string>(pnh, "channel/spoof"), scenario_)),
        output_dir_(requireParam<std::string>(pnh, "output_dir")) {
    socket_.setReceiveBuffer(4 << 20);
    const double poll_period = requireParam<double>(pnh, "poll_period");
    active_ = activeAvs(scenario_, requireParam<std::string>(pnh, "av_ids"));
    for (std::size_t i = 0; i < scenario_.avs.size(); ++i) {
      const int port = ports_.av(i);  // throws if the block runs past 65535
      if (!active_[i]) continue;
      state_subs_.push_back(nh.subscribe<coopdrive::VehicleState>(
          "/" + scenario_.avs[i].id + "/vehicle_state", 10, [this, i](const coopdrive::VehicleState::ConstPtr& s) {
            channel_.setPosition(i, v2x::ChannelPoint{s->x, s->y});  // the channel's grid: O(1)
          }));
      ROS_INFO("v2x_channel: %s on port %d", scenario_.avs[i].id.c_str(), port);
    }
    std::filesystem::create_directories(output_dir_);
    now_ = ros::Time::now().toSec();
    clock_sub_ = nh.subscribe("/clock", 10, &V2xChannelRos::onClock, this);
    poll_ = nh.createWallTimer(ros::WallDuration(poll_period), [this](const ros::WallTimerEvent&) {
      poll();
      release();
    });
    diag_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
    diag_ = nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) {
      diagnostics();
      writeReport();
    });
    const v2x::ChannelParams& p = channel_.params();
    ROS_INFO("v2x_channel: port %d (RSU %d), range %.0f m, rsu_range %.0f m, latency %.3f s, jitter %.3f s, "
             "loss %.3f, seed %llu; faults: duplicate %.3f, reorder %.3f, corrupt %.3f, spoof %s",
             ports_.channel(), ports_.rsu(), p.range, p.rsu_range, p.latency, p.jitter, p.loss,
             static_cast<unsigned long long>(p.seed), p.duplicate, p.reorder, p.corrupt, v2x::toString(spoofer_.kind()));
  }

  /// <output_dir>/v2x_channel.json: counters and parameters (written via a
  /// temporary file, so a reader never sees half of it).
  void writeReport() const {
    const v2x::ChannelCounters& c = channel_.counters();
    const v2x::ChannelParams& p = channel_.params();
    std::ostringstream j;
    j.precision(17);
    j << "{\n  \"counters\": {\"received\": " << c.received << ", \"delivered\": " << c.delivered
      << ", \"dropped_loss\": " << c.dropped_loss << ", \"dropped_range\": " << c.dropped_range
      << ", \"unknown_sender\": " << c.unknown_sender << ", \"pending\": " << channel_.pending()
      << ", \"send_failed\": " << send_failed_ << ", \"duplicated\": " << c.duplicated
      << ", \"reordered\": " << c.reordered << ", \"corrupted\": " << c.corrupted
      << ", \"spoofed\": " << spoofer_.forged() << "},\n";
    // The grid's work: deliveries scheduled (one per receiver in range), distances computed.
    j << "  \"work\": {\"scheduled\": " << c.scheduled << ", \"range_checks\": " << c.range_checks << "},\n";
    j << "  \"params\": {\"range\": " << p.range << ", \"rsu_range\": " << p.rsu_range << ", \"latency\": " << p.latency
      << ", \"jitter\": " << p.jitter << ", \"loss\": " << p.loss << ", \"duplicate\": " << p.duplicate
      << ", \"reorder\": " << p.reorder << ", \"corrupt\": " << p.corrupt << ", \"spoof\": \""
      << v2x::toString(spoofer_.kind()) << "\", \"seed\": " << p.seed << "},\n";
    j << "  \"ports\": {\"channel\": " << ports_.channel() << ", \"rsu\": " << ports_.rsu() << ", \"avs\": {";
    bool first = true;
    for (std::size_t i = 0; i < scenario_.avs.size(); ++i) {
      if (!active_[i]) continue;
      j << (first ? "" : ", ") << "\"" << scenario_.avs[i].id << "\": " << ports_.av(i);
      first = false;
    }
    j << "}},\n  \"sim_time\": " << now_ << "\n}\n";
    const std::string path = output_dir_ + "/v2x_channel.json";
    if (!common::writeFileAtomically(path, j.str()))
      ROS_ERROR_THROTTLE(10.0, "v2x_channel: cannot write %s", path.c_str());
  }

 private:
  static v2x::ChannelParams params(const ros::NodeHandle& pnh, const map::Scenario& sc) {
    v2x::ChannelParams p;
    p.range = requireParam<double>(pnh, "channel/range");
    p.rsu_range = requireParam<double>(pnh, "channel/rsu_range");
    p.latency = requireParam<double>(pnh, "channel/latency");
    p.jitter = requireParam<double>(pnh, "channel/jitter");
    p.loss = requireParam<double>(pnh, "channel/loss");
    p.duplicate = requireParam<double>(pnh, "channel/duplicate");
    p.duplicate_delay = requireParam<double>(pnh, "channel/duplicate_delay");
    p.reorder = requireParam<double>(pnh, "channel/reorder");
    p.reorder_delay = requireParam<double>(pnh, "channel/reorder_delay");
    p.corrupt = requireParam<double>(pnh, "channel/corrupt");
    const int seed = requireParam<int>(pnh, "seed");
    p.seed = static_cast<std::uint64_t>(seed >= 0 ? seed : sc.seed);
    p.validate();
    return p;
  }

  /// The spoofing sender of ~channel/spoof; lam_blocked forges into the lane
  /// next to the advised one (index + 1, else - 1, on the same edge).
  static v2x::Spoofer makeSpoofer(const std::string& kind_name, const map::Scenario& sc) {
    const v2x::SpoofKind kind = v2x::parseSpoofKind(kind_name);
    if (kind != v2x::SpoofKind::kLamBlocked) return v2x::Spoofer(kind);
    auto net = std::make_shared<const map::HdMap>(map::HdMap::fromNetFile(sc.net_file));
    return v2x::Spoofer(kind, [net](const std::string& lane) -> std::string {
      const auto us = lane.rfind('_');
      if (us == std::string::npos) return "";
      int index = 0;
      try {
        index = std::stoi(lane.substr(us + 1));
      } catch (const std::exception&) {
        return "";
      }
      for (int d : {1, -1}) {
        const std::string n = lane.substr(0, us + 1) + std::to_string(index + d);
        if (index + d >= 0 && net->hasLane(n)) return n;
      }
      return "";
    });
  }

  // The tick's datagrams were sent before it: they get the previous tick's time.
  void onClock(const rosgraph_msgs::Clock& c) {
    poll();
    now_ = c.clock.toSec();
    release();
  }

  void poll() {
    std::vector<std::uint8_t> data;
    std::string source;
    int port = 0;
    while (socket_.receive(data, source, &port)) {
      const std::optional<int> sender = ports_.senderOf(port, scenario_.avs.size());
      channel_.submit(sender ? (*sender == V2xPorts::kRsuSender ? v2x::Channel::kRsu : *sender)
                             : v2x::Channel::kUnknown,
                      data, now_);
      if (!sender)
        ROS_WARN_THROTTLE(5.0, "v2x_channel: datagram from %s, not a port of the block: dropped", source.c_str());
      // The spoofer hears the RSU and answers at once, heard like the RSU.
      if (sender && *sender == V2xPorts::kRsuSender && spoofer_.kind() != v2x::SpoofKind::kNone)
        for (const auto& forged : spoofer_.forge(data, now_)) channel_.submit(v2x::Channel::kRsu, forged, now_);
    }
  }

  void release() {
    for (const v2x::Delivery& d : channel_.due(now_)) {
      const int port = ports_.av(d.receiver);
      if (!socket_.sendTo(port, d.data)) {
        send_failed_++;
        ROS_WARN_THROTTLE(1.0, "v2x_channel: send to port %d failed", port);
      }
    }
  }

  void diagnostics() {
    const v2x::ChannelCounters& c = channel_.counters();
    diagnostic_msgs::DiagnosticArray d;
    d.header.stamp = ros::Time::now();
    diagnostic_msgs::DiagnosticStatus st;
    st.name = ros::this_node::getName();
    st.level = c.unknown_sender > 0 || send_failed_ > 0 ? st.WARN : st.OK;
    st.message = std::to_string(c.received) + " received, " + std::to_string(c.delivered) + " delivered";
    auto add = [&](const std::string& key, std::uint64_t value) {
      diagnostic_msgs::KeyValue kv;
      kv.key = key;
      kv.value = std::to_string(value);
      st.values.push_back(kv);
    };
    add("received", c.received);
    add("delivered", c.delivered);
    add("dropped_loss", c.dropped_loss);
    add("dropped_range", c.dropped_range);
    add("unknown_sender", c.unknown_sender);
    add("pending", channel_.pending());
    add("send_failed", send_failed_);
    d.status.push_back(st);
    diag_pub_.publish(d);
  }

  map::Scenario scenario_;
  V2xPorts ports_;
  UdpSocket socket_;
  v2x::Channel channel_;
  v2x::Spoofer spoofer_;
  std::string output_dir_;
  std::vector<bool> active_;
  double now_ = 0.0;  // [s] simulation time of the last /clock tick
  std::uint64_t send_failed_ = 0;
  std::vector<ros::Subscriber> state_subs_;
  ros::Subscriber clock_sub_;
  ros::Publisher diag_pub_;
  ros::WallTimer poll_, diag_;
};

}  // namespace nodes
}  // namespace coopdrive

// init, construct, spin; then the final report (the counters at shutdown).
int main(int argc, char** argv) {
  ros::init(argc, argv, "v2x_channel");
  ros::NodeHandle nh, pnh("~");
  try {
    coopdrive::nodes::V2xChannelRos node(nh, pnh);
    ros::spin();
    node.writeReport();
  } catch (const std::exception& e) {
    return coopdrive::nodes::failAtStart("v2x_channel", e);
  }
  return 0;
}
