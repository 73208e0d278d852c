// rsu_emulator: the emulated road-side unit. For each signal scenario.yaml
// names (infrastructure.signals), from SUMO's program (the net's, or the one an
// additional file of the .sumocfg loads) and /sumo/signals, the SPaT timing
// (min / likely / max end and confidence: infra::SignalPredictor, exact for
// fixed-time programs, predicted for actuated ones), the AGLOSA zones and
// speeds per ingress lane (infra::aglosaZones on the robust timing) and the LAM
// rules (scenario.yaml's infrastructure: infra::loadRsuLayout), encoded
// (v2x::encode) and sent over UDP at
// infrastructure.broadcast_rate: each datagram once, from the RSU's port of the
// run's block to the v2x_channel's port (src/nodes/v2x_ports.hpp), which
// forwards it to the AVs. In the run's step (docs/architecture.md §2.3): it
// reads the signals of /sumo/step t, and sends step t's datagrams as step
// frames followed by the step's end frame (v2x/step_frame.hpp), also when it
// has nothing to send; the step again (the bridge waiting) sends the same
// frames again. Nothing but end frames when the scenario has no
// infrastructure or ~enabled is false (the "advice off" runs).
#include <cmath>
#include <map>
#include <vector>

#include <ros/ros.h>

#include "coopdrive/SimStep.h"
#include "coopdrive/infra/aglosa.hpp"
#include "coopdrive/infra/rsu_layout.hpp"
#include "coopdrive/infra/spat.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/v2x/codec.hpp"
#include "coopdrive/v2x/step_frame.hpp"
#include "av_context.hpp"
#include "coopdrive/common/run_config.hpp"
#include "ros_params.hpp"
#include "udp.hpp"
#include "v2x_ports.hpp"

namespace coopdrive {
namespace nodes {

class RsuEmulatorRos {
 public:
  RsuEmulatorRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : cfg_(common::readV2xConfig(RosParamSource(pnh))),
        ports_(cfg_.port_base, requireParam<int>(pnh, "v2x_port_offset")),
        socket_(ports_.rsu()),
        channel_port_(ports_.channel()) {
    const map::Scenario sc = map::loadScenario(requireParam<std::string>(pnh, "scenario"));
    enabled_ = requireParam<bool>(pnh, "enabled");
    sub_ = nh.subscribe("/sumo/step", 10, &RsuEmulatorRos::onStep, this, stepHints());
    if (!sc.infrastructure || sc.infrastructure.IsNull() || !enabled_) {
      ROS_INFO("rsu_emulator: %s: end frames only", !enabled_ ? "disabled (advice off)" : "the scenario has no infrastructure");
      return;
    }
    map::HdMap m = *loadHdMap(sc.net_file);  // a copy: loadSignalPrograms adds to it
    for (const std::string& add : sc.additional_files) m.loadSignalPrograms(add);
    const infra::RsuLayout layout = *infra::loadRsuLayout(sc, m);  // scenario.yaml's infrastructure
    period_ = 1.0 / layout.broadcast_rate;
    const double tolerance = cfg_.prediction_tolerance;
    if (layout.aglosa) {
      aglosa_ = *layout.aglosa;
      aglosa_.horizon = cfg_.green_horizon;
      aglosa_.arrival_delay = cfg_.arrival_delay;
      aglosa_.validate();
      has_aglosa_ = true;
    }
    for (const infra::RsuSignal& sig : layout.signals) {
      signals_.emplace(sig.id, Signal{infra::SignalPredictor(sig.phases, sig.fixed_time, tolerance), sig.ingress, -1e9});
      ROS_INFO("rsu_emulator: %s program '%s' (%s): %s timing", sig.id.c_str(), sig.program_id.c_str(),
               sig.type.c_str(), sig.fixed_time ? "fixed" : "predicted");
    }
    lam_ = layout.lam;
  }

 private:
  struct Signal {
    infra::SignalPredictor predictor;
    std::vector<infra::RsuIngress> ingress;
    double last_sent = -1e9;
  };

  // Step t: every signal's datagrams, then the end frame; step t again: the same frames again.
  void onStep(const coopdrive::SimStep& step) {
    const double t = step.header.stamp.toSec();
    if (std::abs(t - last_step_) < 1e-6) {
      for (const auto& f : frames_) send(f);
      return;
    }
    if (t < last_step_) return;
    last_step_ = t;
    std::vector<std::vector<std::uint8_t>> datagrams;
    for (const coopdrive::SignalState& sig : step.signals) onSignal(sig, t, datagrams);
    frames_ = v2x::encodeStep(t, datagrams);
    for (const auto& f : frames_) send(f);
  }

  void onSignal(const coopdrive::SignalState& msg, double t, std::vector<std::vector<std::uint8_t>>& out) {
    const auto it = signals_.find(msg.id);
    if (it == signals_.end()) return;
    Signal& s = it->second;
    try {
      s.predictor.observe(t, msg.phase, msg.next_switch);  // every step: the phases' durations are learnt
      if (t - s.last_sent < period_ - 1e-6) return;
      s.last_sent = t;
      for (const infra::RsuIngress& in : s.ingress) {
        v2x::GlosaAdvice g;
        g.timestamp = t;
        g.intersection_id = msg.id;
        g.ingress_lane = in.lane;
        g.egress_lanes.assign(in.egress.begin(), in.egress.begin() + std::min<std::size_t>(in.egress.size(), 8));
        // The end of the link's own state (not of the program's phase): the
        // next green's start while red / amber, the green's end while green.
        const infra::LinkTiming lt = s.predictor.linkTiming(in.link_index);
        g.phase = lt.phase;
        g.min_end_time = lt.min_end;
        g.likely_end_time = lt.likely_end;
        g.max_end_time = lt.max_end;
        g.confidence = lt.confidence;
        g.stop_line_x = in.stop_line.x();
        g.stop_line_y = in.stop_line.y();
        if (has_aglosa_) g.zones = infra::aglosaZones(aglosa_, s.predictor.robustTiming(in.link_index), in.link_index, in.limit);
        out.push_back(v2x::encode(g));
      }
      for (v2x::LaneAdvice a : lam_)
        if (a.intersection_id == msg.id) {
          a.timestamp = t;
          out.push_back(v2x::encode(a));
        }
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(1.0, "rsu_emulator: %s: %s", msg.id.c_str(), e.what());
    }
  }

  // Once, to the channel: it fans the datagram out to the AVs.
  void send(const std::vector<std::uint8_t>& d) {
    if (!socket_.sendTo(channel_port_, d)) ROS_WARN_THROTTLE(1.0, "rsu_emulator: send to the channel's port %d failed", channel_port_);
  }

  const common::V2xConfig cfg_;  // first: the members below are built from it
  V2xPorts ports_;
  UdpSocket socket_;  // bound to the RSU's port: the channel knows the sender by it
  int channel_port_;
  bool enabled_ = true, has_aglosa_ = false;
  double period_ = 0.1;
  infra::AglosaParams aglosa_;
  std::map<std::string, Signal> signals_;
  std::vector<v2x::LaneAdvice> lam_;
  double last_step_ = -1e300;                     // [s] the last step sent
  std::vector<std::vector<std::uint8_t>> frames_;  // its frames, to send again
  ros::Subscriber sub_;
};

}  // namespace nodes
}  // namespace coopdrive

int main(int argc, char** argv) {
  return coopdrive::nodes::runNode<coopdrive::nodes::RsuEmulatorRos>(argc, argv, "rsu_emulator");
}
