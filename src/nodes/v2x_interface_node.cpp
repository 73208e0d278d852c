// v2x_interface: the AV's V2X receiver. Datagrams on 127.0.0.1:~port are
// published raw (v2x/raw) and decoded (v2x/glosa, v2x/lam, v2x/platoon);
// datagrams on v2x/replay (a recorded bag's v2x/raw, remapped) go through the
// same decoder. Dropped datagrams are counted by reason in /diagnostics.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>

#include "coopdrive/GlosaAdvice.h"
#include "coopdrive/LaneAdvice.h"
#include "coopdrive/PlatoonMessage.h"
#include "coopdrive/V2xDatagram.h"
#include "coopdrive/v2x/codec.hpp"
#include "ros_params.hpp"
#include "udp.hpp"

namespace coopdrive {
namespace nodes {

class V2xInterfaceRos {
 public:
  V2xInterfaceRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : socket_(requireParam<int>(pnh, "av_ports/" + requireParam<std::string>(pnh, "av_id")) +
                requireParam<int>(pnh, "v2x_port_offset")) {
    raw_pub_ = nh.advertise<coopdrive::V2xDatagram>("v2x/raw", 100);
    glosa_pub_ = nh.advertise<coopdrive::GlosaAdvice>("v2x/glosa", 100);
    lam_pub_ = nh.advertise<coopdrive::LaneAdvice>("v2x/lam", 100);
    platoon_pub_ = nh.advertise<coopdrive::PlatoonMessage>("v2x/platoon", 100);
    diag_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
    replay_sub_ = nh.subscribe("v2x/replay", 100, &V2xInterfaceRos::onReplay, this);
    poll_ = nh.createWallTimer(ros::WallDuration(requireParam<double>(pnh, "poll_period")),
                               [this](const ros::WallTimerEvent&) { poll(); });
    diag_ = nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { diagnostics(); });
  }

 private:
  void poll() {
    std::vector<std::uint8_t> data;
    std::string source;
    while (socket_.receive(data, source)) {
      coopdrive::V2xDatagram raw;
      raw.header.stamp = ros::Time::now();
      raw.source = source;
      raw.data = data;
      raw_pub_.publish(raw);
      handle(data);
    }
  }
  void onReplay(const coopdrive::V2xDatagram& d) { handle(d.data); }

  // Decoded messages carry the sender's timestamp, not the reception time.
  void handle(const std::vector<std::uint8_t>& data) {
    const auto m = decoder_.decode(data.data(), data.size());
    if (!m) return;
    if (const auto* g = std::get_if<v2x::GlosaAdvice>(&*m)) {
      coopdrive::GlosaAdvice o;
      o.header.stamp = ros::Time(g->timestamp);
      o.intersection_id = g->intersection_id;
      o.ingress_lane = g->ingress_lane;
      o.egress_lanes = g->egress_lanes;
      o.phase = static_cast<std::uint8_t>(g->phase);
      o.min_end_time = g->min_end_time;
      o.likely_end_time = g->likely_end_time;
      o.max_end_time = g->max_end_time;
      o.confidence = g->confidence;
      o.stop_line_x = g->stop_line_x;
      o.stop_line_y = g->stop_line_y;
      for (const auto& z : g->zones) {
        coopdrive::GlosaZone q;
        q.from = z.from;
        q.to = z.to;
        q.speed = z.speed;
        o.zones.push_back(q);
      }
      glosa_pub_.publish(o);
    } else if (const auto* l = std::get_if<v2x::LaneAdvice>(&*m)) {
      coopdrive::LaneAdvice o;
      o.header.stamp = ros::Time(l->timestamp);
      o.intersection_id = l->intersection_id;
      o.ingress_lane = l->ingress_lane;
      o.target_lane = l->target_lane;
      o.trigger_distance = l->trigger_distance;
      o.threshold_distance = l->threshold_distance;
      lam_pub_.publish(o);
    } else if (const auto* p = std::get_if<v2x::PlatoonMessage>(&*m)) {
      coopdrive::PlatoonMessage o;
      o.header.stamp = ros::Time(p->timestamp);
      o.sender_id = p->sender_id;
      o.platoon_id = p->platoon_id;
      o.role = p->role;
      o.position = p->position;
      o.x = p->x;
      o.y = p->y;
      o.speed = p->speed;
      o.accel = p->accel;
      o.time_gap = p->time_gap;
      platoon_pub_.publish(o);
    }
  }

  void diagnostics() {
    diagnostic_msgs::DiagnosticArray d;
    d.header.stamp = ros::Time::now();
    diagnostic_msgs::DiagnosticStatus st;
    st.name = ros::this_node::getName();
    st.level = decoder_.droppedTotal() > 0 ? st.WARN : st.OK;
    st.message = std::to_string(decoder_.accepted()) + " accepted, " + std::to_string(decoder_.droppedTotal()) + " dropped";
    for (int e = 0; e < static_cast<int>(v2x::DecodeError::kCount); ++e) {
      diagnostic_msgs::KeyValue kv;
      kv.key = std::string("dropped_") + v2x::toString(static_cast<v2x::DecodeError>(e));
      kv.value = std::to_string(decoder_.dropped(static_cast<v2x::DecodeError>(e)));
      st.values.push_back(kv);
    }
    d.status.push_back(st);
    diag_pub_.publish(d);
  }

  UdpSocket socket_;
  v2x::Decoder decoder_;
  ros::Publisher raw_pub_, glosa_pub_, lam_pub_, platoon_pub_, diag_pub_;
  ros::Subscriber replay_sub_;
  ros::WallTimer poll_, diag_;
};

}  // namespace nodes
}  // namespace coopdrive

int main(int argc, char** argv) {
  return coopdrive::nodes::runNode<coopdrive::nodes::V2xInterfaceRos>(argc, argv, "v2x_interface");
}
