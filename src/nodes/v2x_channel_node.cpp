// v2x_channel: the radio between the AVs and from the RSU (docs/architecture.md §4.1,
// v2x::Channel). It binds the channel's port of the run's block
// (src/nodes/v2x_ports.hpp), knows a datagram's sender by its source port (the
// RSU's or an AV's port of the block; anything else: unknown sender, counted,
// dropped), and sends each datagram to every other AV of the run the channel
// lets it reach (range, loss, latency, jitter; seeded), on that AV's port:
// one datagram per receiver in range, found with the channel core's grid.
// In the run's step (docs/architecture.md §2.3, v2x::SteppedChannel): every
// datagram comes and goes in a step frame (v2x/step_frame.hpp). What the
// senders (the RSU if ~rsu, every AV in the world) sent during step t is
// offered when each of them has ended step t, at the AVs' positions of
// /sumo/step t, and what is due at the next step t + dt is released at once
// to each AV in the world at t, tagged t + dt, with an end frame (also when
// nothing is due): while the bridge steps SUMO, before the AVs need it.
// A receive thread blocks on the socket. Counters on /diagnostics and in
// <output_dir>/v2x_channel.json (every second, and at shutdown).
// Faults (docs/faults.md): duplication, reordering, corruption in the channel
// core; ~channel/spoof a spoofing sender that forges from every RSU SPATEM
// (v2x::Spoofer) and is heard like the RSU.
//   ~scenario ~v2x_port_offset ~port_base ~poll_period ~step_frame_wait ~rsu ~channel/{range,
//   rsu_range, latency, jitter, loss, duplicate, duplicate_delay, reorder,
//   reorder_delay, corrupt, spoof} ~seed (-1: scenario.yaml's) ~av_ids
//   (comma-separated; empty: all of scenario.yaml's) ~output_dir
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>

#include "coopdrive/SimStep.h"
#include "coopdrive/common/atomic_file.hpp"
#include "coopdrive/infra/rsu_layout.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/v2x/channel.hpp"
#include "coopdrive/v2x/spoof.hpp"
#include "its_config.hpp"
#include "coopdrive/v2x/stepped_channel.hpp"
#include "coopdrive/common/run_config.hpp"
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
      : cfg_(common::readV2xConfig(RosParamSource(pnh))),
        scenario_(map::loadScenario(requireParam<std::string>(pnh, "scenario"))),
        ports_(cfg_.port_base, requireParam<int>(pnh, "v2x_port_offset")),
        socket_(ports_.channel()),
        spoofer_(makeSpoofer(cfg_.channel.spoof, cfg_, scenario_, pnh)),
        stepped_(v2x::Channel(params(cfg_.channel, requireParam<int>(pnh, "seed"), scenario_),
                              activeAvs(scenario_, requireParam<std::string>(pnh, "av_ids")),
                              cfg_.channel.rsu_range > 0.0 ? rsuSites(scenario_) : std::vector<v2x::ChannelPoint>{}),
                 scenario_.avs.size(), requireParam<bool>(pnh, "rsu"), scenario_.step_length, forger()),
        output_dir_(requireParam<std::string>(pnh, "output_dir")) {
    socket_.setReceiveBuffer(4 << 20);
    const double poll_period = cfg_.poll_period;
    active_ = activeAvs(scenario_, requireParam<std::string>(pnh, "av_ids"));
    for (std::size_t i = 0; i < scenario_.avs.size(); ++i) {
      const int port = ports_.av(i);  // throws if the block runs past 65535
      if (active_[i]) ROS_INFO("v2x_channel: %s on port %d", scenario_.avs[i].id.c_str(), port);
    }
    std::filesystem::create_directories(output_dir_);
    step_sub_ = nh.subscribe("/sumo/step", 10, &V2xChannelRos::onStep, this, stepHints());
    // A receive thread blocks on the socket: a step is released as soon as its last end frame is in.
    const int wait_ms = std::max(1, static_cast<int>(std::lround(poll_period * 1000.0)));
    step_frame_wait_ = cfg_.step_frame_wait;
    if (!(step_frame_wait_ > 0.0)) throw std::invalid_argument("step_frame_wait must be > 0 [s]");
    rx_ = std::thread([this, wait_ms] {
      while (!stop_ && ros::ok()) {
        const bool readable = socket_.waitReadable(wait_ms);
        std::lock_guard<std::mutex> lock(mutex_);
        if (readable) poll();
        release();
      }
    });
    diag_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
    diag_ = nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) {
      std::lock_guard<std::mutex> lock(mutex_);
      diagnostics();
      writeReport();
    });
    const v2x::ChannelParams& p = stepped_.channel().params();
    ROS_INFO("v2x_channel: port %d (RSU %d%s), range %.0f m, rsu_range %.0f m, latency %.3f s, jitter %.3f s, "
             "loss %.3f, seed %llu; faults: duplicate %.3f, reorder %.3f, corrupt %.3f, spoof %s",
             ports_.channel(), ports_.rsu(), requireParam<bool>(pnh, "rsu") ? "" : ", no RSU in the run", p.range,
             p.rsu_range, p.latency, p.jitter, p.loss, static_cast<unsigned long long>(p.seed), p.duplicate, p.reorder,
             p.corrupt, v2x::toString(spoofer_.kind()));
  }

  ~V2xChannelRos() {
    stop_ = true;
    if (rx_.joinable()) rx_.join();
  }

  void finalReport() {
    std::lock_guard<std::mutex> lock(mutex_);
    writeReport();
  }

  /// <output_dir>/v2x_channel.json: counters and parameters (written via a
  /// temporary file, so a reader never sees half of it).
  void writeReport() const {
    const v2x::Channel& channel = stepped_.channel();
    const v2x::ChannelCounters& c = channel.counters();
    const v2x::SteppedCounters& sc = stepped_.counters();
    const v2x::ChannelParams& p = channel.params();
    std::ostringstream j;
    j.precision(17);
    j << "{\n  \"counters\": {\"received\": " << c.received << ", \"delivered\": " << c.delivered
      << ", \"dropped_loss\": " << c.dropped_loss << ", \"dropped_range\": " << c.dropped_range
      << ", \"unknown_sender\": " << c.unknown_sender << ", \"pending\": " << channel.pending()
      << ", \"send_failed\": " << send_failed_ << ", \"duplicated\": " << c.duplicated
      << ", \"reordered\": " << c.reordered << ", \"corrupted\": " << c.corrupted
      << ", \"spoofed\": " << spoofer_.forged() << ", \"bare\": " << sc.bare << ", \"late\": " << sc.late
      << ", \"lost\": " << sc.lost << ", \"bad_fcs\": " << sc.bad_fcs << ", \"receiver_gone\": " << sc.receiver_gone << "},\n";
    // The step (docs/architecture.md §2.3): steps released, and the last one.
    j << "  \"steps\": {\"released\": " << sc.steps << ", \"last\": " << (stepped_.last() ? stepped_.last()->step : -1.0)
      << "},\n";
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
    j << "}},\n  \"sim_time\": " << stepped_.current().value_or(0.0) << "\n}\n";
    const std::string path = output_dir_ + "/v2x_channel.json";
    if (!common::writeFileAtomically(path, j.str()))
      ROS_ERROR_THROTTLE(10.0, "v2x_channel: cannot write %s", path.c_str());
  }

 private:
  /// The radio of v2x.yaml's channel (a launch arg may override a value), seeded by ~seed
  /// (< 0: the scenario's seed).
  static v2x::ChannelParams params(const common::V2xConfig::Channel& c, int seed, const map::Scenario& sc) {
    v2x::ChannelParams p;
    p.range = c.range;
    p.rsu_range = c.rsu_range;
    p.latency = c.latency;
    p.jitter = c.jitter;
    p.loss = c.loss;
    p.duplicate = c.duplicate;
    p.duplicate_delay = c.duplicate_delay;
    p.reorder = c.reorder;
    p.reorder_delay = c.reorder_delay;
    p.corrupt = c.corrupt;
    p.seed = static_cast<std::uint64_t>(seed >= 0 ? seed : sc.seed);
    p.validate();
    return p;
  }

  /// The spoofing sender of ~channel/spoof (lam_blocked forges into the lane next to each
  /// ingress lane of the RSU's MAPEMs, v2x::Spoofer).
  /// The signed kinds: av_ticket_spatem / av_ticket_lam sign with the first AV's ticket of the run's PKI,
  /// rsu_key_green_while_red with the RSU's (~pki_dir), unknown_certificate with a PKI of its own.
  static v2x::Spoofer makeSpoofer(const std::string& kind_name, const common::V2xConfig& cfg, const map::Scenario& sc,
                                  const ros::NodeHandle& pnh) {
    v2x::Spoofer s(v2x::parseSpoofKind(kind_name), runClock(cfg));
    if (v2x::needsRunKey(s.kind())) {
      const bool av = s.kind() != v2x::SpoofKind::kRsuKeyGreenWhileRed;
      if (av && sc.avs.empty())
        throw std::invalid_argument(std::string("channel/spoof ") + v2x::toString(s.kind()) +
                                    " needs an AV in the scenario (its ticket)");
      const std::string who = av ? sc.avs.front().id : std::string(kRsuTicket);
      s.setSigner(runSigner(cfg, sc, requireParam<std::string>(pnh, "pki_dir"), who));
      ROS_WARN("v2x_channel: the spoofer signs with the genuine ticket '%s' of the run's PKI", who.c_str());
    }
    return s;
  }

  /// The spoofing fault: forged datagrams for each RSU datagram, heard like the RSU.
  v2x::SteppedChannel::Forger forger() {
    if (spoofer_.kind() == v2x::SpoofKind::kNone) return {};
    return [this](const std::vector<std::uint8_t>& d, double t) { return spoofer_.forge(d, t); };
  }

  // The bridge's step: the first one is released at once, a later one's senders are waited
  // for; the same one again (the bridge waiting) sends the last release again, for an AV
  // whose socket was not bound yet (receivers drop what they already have).
  void onStep(const coopdrive::SimStep::ConstPtr& m) {
    v2x::WorldStep w;
    w.t = m->header.stamp.toSec();
    if (m->x.size() != m->avs.size() || m->y.size() != m->avs.size()) {
      ROS_ERROR_THROTTLE(1.0, "v2x_channel: /sumo/step with %zu AVs and %zu / %zu positions ignored", m->avs.size(),
                         m->x.size(), m->y.size());
      return;
    }
    for (std::size_t k = 0; k < m->avs.size(); ++k) {
      const auto it = std::find_if(scenario_.avs.begin(), scenario_.avs.end(),
                                   [&](const map::AvSpec& a) { return a.id == m->avs[k]; });
      if (it == scenario_.avs.end()) continue;
      const std::size_t i = static_cast<std::size_t>(it - scenario_.avs.begin());
      if (active_[i]) w.avs.push_back({i, v2x::ChannelPoint{m->x[k], m->y[k]}});
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (stepped_.step(w)) {
      release();
      return;
    }
    if (stepped_.last()) send(*stepped_.last());
    if (!stepped_.waitingFor().empty()) {
      std::string who;
      for (int s : stepped_.waitingFor()) who += " " + (s == v2x::Channel::kRsu ? std::string("rsu") : scenario_.avs[s].id);
      ROS_WARN_THROTTLE(5.0, "v2x_channel: step %.2f waits for the end of the step before from%s", w.t, who.c_str());
    }
  }

  void poll() {
    std::vector<std::uint8_t> data;
    std::string source;
    int port = 0;
    while (socket_.receive(data, source, &port)) {
      const std::optional<int> sender = ports_.senderOf(port, scenario_.avs.size());
      if (!sender) {
        stepped_.unknown(data);
        ROS_WARN_THROTTLE(5.0, "v2x_channel: datagram from %s, not a port of the block: dropped", source.c_str());
        continue;
      }
      const int who = *sender == V2xPorts::kRsuSender ? v2x::Channel::kRsu : *sender;
      const std::optional<v2x::StepFrame> f = v2x::decodeFrame(data.data(), data.size());
      if (!f) {
        stepped_.bare();
        ROS_WARN_THROTTLE(5.0, "v2x_channel: a datagram from %s without a step frame: dropped", source.c_str());
        continue;
      }
      if (who >= 0 && !active_[static_cast<std::size_t>(who)]) {  // an AV of the scenario this run does not drive
        if (f->kind == v2x::FrameKind::kData) stepped_.unknown(f->payload);
        continue;
      }
      stepped_.frame(who, *f);
    }
  }

  // The step once every sender has ended the step before; if the only ones missing have
  // ended it but some of their frames never came (a full socket buffer) for step_frame_wait
  // of wall time, without them (counted lost): the run goes on, no longer reproducible.
  void release() {
    while (std::optional<v2x::StepRelease> r = stepped_.release()) {
      incomplete_since_.reset();
      send(*r);
    }
    std::optional<v2x::StepRelease> r;
    {
      const std::vector<int> missing = stepped_.incomplete();
      if (missing.empty() || missing.size() != stepped_.waitingFor().size()) {
        incomplete_since_.reset();
        return;
      }
      const auto now = std::chrono::steady_clock::now();
      if (!incomplete_since_) incomplete_since_ = now;
      if (std::chrono::duration<double>(now - *incomplete_since_).count() < step_frame_wait_) return;
      ROS_ERROR("v2x_channel: step %.2f: %zu sender(s) ended the step before without all of its frames for %.1f s: "
                "released without them (lost; this run is no longer reproducible)",
                stepped_.current().value_or(0.0), missing.size(), step_frame_wait_);
      r = stepped_.release(true);
    }
    incomplete_since_.reset();
    if (r) {
      send(*r);
      release();  // what waited behind it
    }
  }

  void send(const v2x::StepRelease& r) {
    for (const auto& [receiver, datagrams] : r.receivers) {
      const int port = ports_.av(receiver);
      for (const std::vector<std::uint8_t>& frame : v2x::encodeStep(r.step, datagrams))
        if (!socket_.sendTo(port, frame)) {
          send_failed_++;
          ROS_WARN_THROTTLE(1.0, "v2x_channel: send to port %d failed", port);
        }
    }
  }

  void diagnostics() {
    const v2x::ChannelCounters& c = stepped_.channel().counters();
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
    add("pending", stepped_.channel().pending());
    add("bare", stepped_.counters().bare);
    add("late", stepped_.counters().late);
    add("steps", stepped_.counters().steps);
    add("send_failed", send_failed_);
    d.status.push_back(st);
    diag_pub_.publish(d);
  }

  const common::V2xConfig cfg_;  // first: the members below are built from it
  map::Scenario scenario_;
  V2xPorts ports_;
  UdpSocket socket_;
  v2x::Spoofer spoofer_;  // before stepped_: its forger calls it
  v2x::SteppedChannel stepped_;
  std::string output_dir_;
  std::vector<bool> active_;
  std::uint64_t send_failed_ = 0;
  double step_frame_wait_ = 1.0;  // [s] wall time
  std::optional<std::chrono::steady_clock::time_point> incomplete_since_;
  ros::Subscriber step_sub_;
  ros::Publisher diag_pub_;
  ros::WallTimer diag_;
  std::mutex mutex_;  // stepped_ and the counters: the receive thread and the ROS callbacks
  std::atomic<bool> stop_{false};
  std::thread rx_;  // last: started after everything it uses, joined first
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
    node.finalReport();
  } catch (const std::exception& e) {
    return coopdrive::nodes::failAtStart("v2x_channel", e);
  }
  return 0;
}
