// v2x_replay: the HMETC emulation approach (D3.3 3.2.2): the raw V2X datagrams
// of a recorded session (a bag of coopdrive/V2xDatagram) are fed into
// v2x/replay, where v2x_interface decodes them like datagrams from the air,
// each when the simulation clock reaches its recorded reception time (+
// ~time_offset). `rosbag play` runs on wall time; this runs on /clock, so a
// lockstep run that is faster or slower than real time still gets the advice
// at the right simulated moment.
// A pcap (a file ending in .pcap, v2x_interface's pcap:=true or any capture of
// GeoNetworking frames over Ethernet) is read the same way: each frame at its
// capture time (v2x/pcap.hpp, through config/v2x.yaml's its clock).
//   ~bag          the bag or pcap file (absolute path)
//   ~topic        the recorded datagram topic in it, e.g. /av1/v2x/raw
//   ~time_offset  [s] added to the recorded times
#include <algorithm>
#include <stdexcept>
#include <vector>

#include <ros/ros.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <rosgraph_msgs/Clock.h>

#include "coopdrive/V2xDatagram.h"
#include "coopdrive/common/run_config.hpp"
#include "coopdrive/v2x/pcap.hpp"
#include "its_config.hpp"
#include "ros_params.hpp"

namespace coopdrive {
namespace nodes {

class V2xReplayRos {
 public:
  V2xReplayRos(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    const std::string file = requireParam<std::string>(pnh, "bag");
    const std::string topic = requireParam<std::string>(pnh, "topic");
    offset_ = requireParam<double>(pnh, "time_offset");
    const bool pcap = file.size() > 5 && file.compare(file.size() - 5, 5, ".pcap") == 0;
    if (pcap) {
      const v2x::PcapContents c = v2x::readPcap(file, runClock(common::readV2xConfig(RosParamSource(pnh))));
      for (const v2x::CapturedFrame& f : c.frames) {
        coopdrive::V2xDatagram d;
        d.header.stamp = ros::Time(std::max(0.0, f.t));
        d.source = "pcap";
        d.data = f.data;
        datagrams_.push_back(std::move(d));
      }
      if (c.skipped > 0) ROS_WARN("v2x_replay: %s: %llu frames that are not GeoNetworking skipped", file.c_str(),
                                  static_cast<unsigned long long>(c.skipped));
      if (datagrams_.empty()) throw std::runtime_error("pcap '" + file + "' has no GeoNetworking frame");
    } else {
      rosbag::Bag bag;
      try {
        bag.open(file, rosbag::bagmode::Read);
      } catch (const rosbag::BagException& e) {
        throw std::runtime_error("cannot read bag '" + file + "': " + e.what());
      }
      rosbag::View view(bag, rosbag::TopicQuery(topic));
      for (const rosbag::MessageInstance& m : view) {
        const auto d = m.instantiate<coopdrive::V2xDatagram>();
        if (!d) throw std::runtime_error("bag '" + file + "': topic '" + topic + "' is not coopdrive/V2xDatagram");
        datagrams_.push_back(*d);
      }
      bag.close();
    }
    if (datagrams_.empty()) throw std::runtime_error("bag '" + file + "' has no message on '" + topic + "'");
    std::stable_sort(datagrams_.begin(), datagrams_.end(), [](const auto& a, const auto& b) {
      return a.header.stamp < b.header.stamp;
    });
    ROS_INFO("v2x_replay: %zu datagrams from %s (%s), %.1f s to %.1f s", datagrams_.size(), file.c_str(),
             topic.c_str(), datagrams_.front().header.stamp.toSec(), datagrams_.back().header.stamp.toSec());
    pub_ = nh.advertise<coopdrive::V2xDatagram>("v2x/replay", 1000);
    clock_sub_ = nh.subscribe("/clock", 100, &V2xReplayRos::onClock, this, stepHints());
  }

 private:
  void onClock(const rosgraph_msgs::Clock& c) {
    const double t = c.clock.toSec();
    while (next_ < datagrams_.size() && datagrams_[next_].header.stamp.toSec() + offset_ <= t + 1e-9) {
      coopdrive::V2xDatagram d = datagrams_[next_++];
      d.header.stamp = ros::Time(std::max(0.0, d.header.stamp.toSec() + offset_));
      pub_.publish(d);
    }
    if (next_ == datagrams_.size() && !reported_) {
      ROS_INFO("v2x_replay: all %zu datagrams replayed at t=%.1f s", datagrams_.size(), t);
      reported_ = true;
    }
  }

  std::vector<coopdrive::V2xDatagram> datagrams_;
  std::size_t next_ = 0;
  double offset_ = 0.0;
  bool reported_ = false;
  ros::Publisher pub_;
  ros::Subscriber clock_sub_;
};

}  // namespace nodes
}  // namespace coopdrive

int main(int argc, char** argv) {
  return coopdrive::nodes::runNode<coopdrive::nodes::V2xReplayRos>(argc, argv, "v2x_replay");
}
