// rsu_emulator: the emulated road-side unit. For each signal scenario.yaml
// names (infrastructure.signals), from SUMO's program (the net's, or the one an
// additional file of the .sumocfg loads) and /sumo/signals: its MAPEM (built
// from the net, the MAPEM's own lane ids and signal groups), its SPATEM (per
// signal group the min / likely / max end and confidence: infra::SignalPredictor,
// exact for fixed-time programs, predicted for actuated ones; with AGLOSA the
// zone speeds as AdvisorySpeed) and its LAM rules (MAVEN's LAM), each in a
// GeoNetworking single-hop broadcast frame with BTP-B (infra::RsuBroadcaster,
// docs/v2x_wire_format.md), sent over UDP: each frame once, from the RSU's port
// of the run's block to the v2x_channel's port (src/nodes/v2x_ports.hpp), which
// forwards it to the AVs. SPATEM and LAM at infrastructure.broadcast_rate, the
// MAPEM every its.mapem_interval. In the run's step (docs/architecture.md
// §2.3): it reads the signals of /sumo/step t, and sends step t's frames as
// step frames followed by the step's end frame (v2x/step_frame.hpp), also when
// it has nothing to send; the step again (the bridge waiting) sends the same
// frames again. Nothing but end frames when the scenario has no
// infrastructure or ~enabled is false (the "advice off" runs). With v2x.yaml security/enabled
// every frame is a secured packet signed with the RSU's ticket of the run's PKI (~pki_dir, made
// there if missing; docs/security.md).
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include <ros/ros.h>

#include "coopdrive/SimStep.h"
#include "coopdrive/infra/aglosa.hpp"
#include "coopdrive/infra/rsu_broadcast.hpp"
#include "coopdrive/infra/rsu_layout.hpp"
#include "coopdrive/infra/spat.hpp"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/v2x/step_frame.hpp"
#include "av_context.hpp"
#include "coopdrive/common/run_config.hpp"
#include "ros_params.hpp"
#include "its_config.hpp"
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
    if (cfg_.security.enabled) {  // every frame signed with the RSU's ticket of the run's PKI (docs/security.md)
      const std::string pki = requireParam<std::string>(pnh, "pki_dir");
      signer_.emplace(runSigner(cfg_, sc, pki, kRsuTicket));
      ROS_INFO("rsu_emulator: signing with the ticket '%s' of %s", kRsuTicket, pki.c_str());
    }
    sub_ = nh.subscribe("/sumo/step", 10, &RsuEmulatorRos::onStep, this, stepHints());
    if (!sc.infrastructure || sc.infrastructure.IsNull() || !enabled_) {
      ROS_INFO("rsu_emulator: %s: end frames only", !enabled_ ? "disabled (advice off)" : "the scenario has no infrastructure");
      return;
    }
    map::HdMap m = *loadHdMap(sc.net_file);  // a copy: loadSignalPrograms adds to it
    for (const std::string& add : sc.additional_files) m.loadSignalPrograms(add);
    const infra::RsuLayout layout = *infra::loadRsuLayout(sc, m);  // scenario.yaml's infrastructure
    std::optional<infra::AglosaParams> aglosa;
    if (layout.aglosa) {
      aglosa = *layout.aglosa;
      aglosa->horizon = cfg_.green_horizon;
      aglosa->arrival_delay = cfg_.arrival_delay;
      aglosa->validate();
    }
    rsu_.emplace(m, layout, aglosa, runProjection(cfg_, sc.net_file), rsuParams(cfg_));
    for (const infra::RsuSignal& sig : layout.signals)
      ROS_INFO("rsu_emulator: %s program '%s' (%s): %s timing", sig.id.c_str(), sig.program_id.c_str(),
               sig.type.c_str(), sig.fixed_time ? "fixed" : "predicted");
    for (const infra::RsuBroadcaster::Served& s : rsu_->served())
      ROS_INFO("rsu_emulator: %s is MAPEM intersection %d: %zu lanes, %zu signal groups, %zu LAM rules", s.id.c_str(),
               static_cast<int>(s.mapem.intersection.id.id), s.mapem.lane_id.size(), s.link_of_group.size(), s.lam.size());
  }

 private:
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
    if (signer_) sign(datagrams, t);
    frames_ = v2x::encodeStep(t, datagrams);
    for (const auto& f : frames_) send(f);
  }

  void onSignal(const coopdrive::SignalState& msg, double t, std::vector<std::vector<std::uint8_t>>& out) {
    if (!rsu_) return;
    try {
      rsu_->observe(msg.id, t, msg.phase, msg.next_switch, out);
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(1.0, "rsu_emulator: %s: %s", msg.id.c_str(), e.what());
    }
  }

  // Each frame as a secured packet, generated at t (one that cannot be signed is not sent).
  void sign(std::vector<std::vector<std::uint8_t>>& datagrams, double t) {
    for (auto it = datagrams.begin(); it != datagrams.end();) {
      try {
        *it = v2x::sec::signFrame(*signer_, *it, t);
        ++it;
      } catch (const std::exception& e) {
        ROS_ERROR_THROTTLE(1.0, "rsu_emulator: a frame not signed (not sent): %s", e.what());
        it = datagrams.erase(it);
      }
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
  bool enabled_ = true;
  std::optional<infra::RsuBroadcaster> rsu_;  // none: end frames only
  std::optional<v2x::sec::Signer> signer_;     // security on: the RSU's ticket
  double last_step_ = -1e300;                     // [s] the last step sent
  std::vector<std::vector<std::uint8_t>> frames_;  // its frames, to send again
  ros::Subscriber sub_;
};

}  // namespace nodes
}  // namespace coopdrive

int main(int argc, char** argv) {
  return coopdrive::nodes::runNode<coopdrive::nodes::RsuEmulatorRos>(argc, argv, "rsu_emulator");
}
