// vehicle_controller: control::TrajectoryTracker. On Trajectory and
// VehicleState of the same stamp: publish the ActuatorCommand for that stamp.
#include <memory>

#include <ros/ros.h>

#include "coopdrive/ActuatorCommand.h"
#include "coopdrive/Trajectory.h"
#include "coopdrive/VehicleState.h"
#include "coopdrive/control/trajectory_tracker.hpp"
#include "coopdrive/model/single_track.hpp"
#include "coopdrive/model/vehicle_geometry.hpp"
#include "nodelet_of.hpp"
#include "ros_params.hpp"
#include "stamp_sync.hpp"

namespace coopdrive {
namespace nodes {

class VehicleControllerRos {
 public:
  VehicleControllerRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : geometry_(model::loadVehicleGeometry(requireParam<std::string>(pnh, "vehicle_urdf"))),
        tracker_(control::loadTrackerParams(requireParam<std::string>(pnh, "controller_config"), geometry_)),
        sync_([this](const coopdrive::Trajectory& t, const coopdrive::VehicleState& s) { onCycle(t, s); }) {
    pub_ = nh.advertise<coopdrive::ActuatorCommand>("actuator_cmd", 10);
    // The lockstep step again (the plant re-offering its state): offer the command again, so a
    // plant that missed it steps (in an AV's process a nodelet drops what arrives while it is
    // still starting).
    sync_.onRepeat([this] {
      if (last_) pub_.publish(last_);
    });
    traj_sub_ = subscribeStep<coopdrive::Trajectory>(nh, "trajectory", 10,
                                                    [this](const coopdrive::Trajectory::ConstPtr& m) { sync_.onA(m); });
    state_sub_ = subscribeStep<coopdrive::VehicleState>(nh, "vehicle_state", 10,
                                                       [this](const coopdrive::VehicleState::ConstPtr& m) { sync_.onB(m); });
  }

 private:
  void onCycle(const coopdrive::Trajectory& tr, const coopdrive::VehicleState& s) {
    std::vector<control::ReferencePoint> ref;
    for (const auto& p : tr.points) ref.push_back({p.t, p.x, p.y, p.yaw, p.speed, p.steering, p.drive_force});
    control::Command c;
    try {
      // The plan's yaw is the model's: compared with the measured course mapped into it.
      const double psi = model::modelYaw(geometry_.lr, geometry_.wheelbase(), s.yaw, s.vx, s.vy, s.steering);
      c = tracker_.compute(ref, s.header.stamp.toSec(), {s.x, s.y, psi, s.speed});
    } catch (const std::invalid_argument& e) {
      // Safe fallback: straight wheels, braking at vehicle.yaml limits.braking_decel.
      ROS_ERROR_THROTTLE(1.0, "vehicle_controller: %s; braking", e.what());
      c = tracker_.fallback();
    }
    // A shared pointer: in the AV's process vehicle_sim gets it without serialisation.
    const coopdrive::ActuatorCommand::Ptr mp = boost::make_shared<coopdrive::ActuatorCommand>();
    coopdrive::ActuatorCommand& m = *mp;
    m.header = s.header;
    m.steering = c.steering;
    m.drive_force = c.force;
    m.lateral_error = c.lateral_error;
    m.heading_error = c.heading_error;
    m.speed_error = c.speed_error;
    last_ = mp;
    pub_.publish(last_);
  }

  model::VehicleGeometry geometry_;  // before tracker_: its steering limit is the URDF's
  control::TrajectoryTracker tracker_;
  StampSync<coopdrive::Trajectory, coopdrive::VehicleState> sync_;
  coopdrive::ActuatorCommand::ConstPtr last_;  ///< published (and offered again) as is: never changed
  ros::Publisher pub_;
  ros::Subscriber traj_sub_, state_sub_;
};

}  // namespace nodes
}  // namespace coopdrive

COOPDRIVE_NODE(coopdrive::nodes::VehicleControllerRos, vehicle_controller)
