// input_fault: a fault stage between a producer and the planning stack
// (issue 11, docs/faults.md). Republishes ~input on ~output through
// common::DelayDropStage in simulation time: each message's content `~delay`
// [s] old under the current stamp (lockstep consumers pair by stamp), the
// content frozen in [~drop_at, ~drop_at + ~drop_for) (every stamp still goes
// on: the lockstep needs it). ~kind: vehicle_state | objects.
// Logs its counts (passed / held) at shutdown.
#include <memory>
#include <string>

#include <ros/ros.h>

#include "coopdrive/ObjectList.h"
#include "coopdrive/VehicleState.h"
#include "coopdrive/common/delay_drop.hpp"
#include "nodelet_of.hpp"
#include "ros_params.hpp"

namespace coopdrive {
namespace nodes {

class InputFaultRos {
 public:
  InputFaultRos(ros::NodeHandle& nh, ros::NodeHandle& pnh) : kind_(requireParam<std::string>(pnh, "kind")) {
    const std::string in = requireParam<std::string>(pnh, "input"), out = requireParam<std::string>(pnh, "output");
    const double delay = requireParam<double>(pnh, "delay"), drop_at = requireParam<double>(pnh, "drop_at"),
                 drop_for = requireParam<double>(pnh, "drop_for");
    if (kind_ == "vehicle_state") {
      sub_ = relay<coopdrive::VehicleState>(nh, in, out, delay, drop_at, drop_for, state_);
    } else if (kind_ == "objects") {
      sub_ = relay<coopdrive::ObjectList>(nh, in, out, delay, drop_at, drop_for, objects_);
    } else {
      throw std::invalid_argument("~kind must be vehicle_state or objects, got '" + kind_ + "'");
    }
    ROS_WARN("input_fault: %s -> %s: delay %.3f s, dropped from %.2f s for %.2f s", nh.resolveName(in).c_str(),
             nh.resolveName(out).c_str(), delay, drop_at, drop_for);
  }
  ~InputFaultRos() {
    const auto report = [&](auto& stage) {
      if (stage) ROS_INFO("input_fault: %s: %llu passed, %llu held (older content)", kind_.c_str(),
                          static_cast<unsigned long long>(stage->passed()), static_cast<unsigned long long>(stage->held()));
    };
    report(state_);
    report(objects_);
  }

 private:
  template <class Msg>
  ros::Subscriber relay(ros::NodeHandle& nh, const std::string& in, const std::string& out, double delay,
                        double drop_at, double drop_for, std::unique_ptr<common::DelayDropStage<Msg>>& stage) {
    stage = std::make_unique<common::DelayDropStage<Msg>>(delay, drop_at, drop_for);
    pub_ = nh.advertise<Msg>(out, 10);
    auto* s = stage.get();
    return subscribeStep<Msg>(nh, in, 10, [this, s](const typename Msg::ConstPtr& m) {
      const std::uint64_t held = s->held();
      const boost::shared_ptr<Msg> o = boost::make_shared<Msg>(s->push(m->header.stamp.toSec(), *m));  // shared: no serialisation in-process
      if (s->held() == held && held > logged_held_) {  // fresh content again after held steps: say so while running
        ROS_WARN("input_fault: %s: %llu held in all, fresh at %.2f s", kind_.c_str(),
                 static_cast<unsigned long long>(held), m->header.stamp.toSec());
        logged_held_ = held;
      }
      o->header.stamp = m->header.stamp;  // stale content under the current stamp
      pub_.publish(o);
    });
  }

  std::string kind_;
  std::uint64_t logged_held_ = 0;
  std::unique_ptr<common::DelayDropStage<coopdrive::VehicleState>> state_;
  std::unique_ptr<common::DelayDropStage<coopdrive::ObjectList>> objects_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
};

}  // namespace nodes
}  // namespace coopdrive

COOPDRIVE_NODE(coopdrive::nodes::InputFaultRos, input_fault)
