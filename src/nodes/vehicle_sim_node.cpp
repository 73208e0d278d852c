// vehicle_sim: the ego "real vehicle" (sim::VehiclePlant) in lockstep.
// Publishes VehicleState stamped t; integrates [t, t + dt] on the
// ActuatorCommand stamped t; publishes the state stamped t + dt (which is
// what the sumo_bridge waits for before it steps SUMO). tf map -> base_link
// (~base_frame, e.g. av1/base_link), and the URDF's fixed joints as static
// transforms between its links with the same prefix (av1/front_axle, ...), and
// its revolute joints (the steered front wheels) on /tf at the plant's steering
// angle, so RViz draws the body of every AV from its robot_description.
// The plant starts when the AV enters the world: on the bridge's latched
// <av>/departure (coopdrive/Departure: its time, s on the route, speed), on the
// lane centre there. Before that it publishes nothing (the AV is not driving).
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <geometry_msgs/TransformStamped.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include "coopdrive/ActuatorCommand.h"
#include "coopdrive/Departure.h"
#include "coopdrive/VehicleState.h"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/model/urdf_frames.hpp"
#include "coopdrive/model/vehicle_geometry.hpp"
#include "coopdrive/sim/vehicle_plant.hpp"
#include "av_context.hpp"
#include "nodelet_of.hpp"
#include "coopdrive/common/run_config.hpp"
#include "ros_params.hpp"

namespace coopdrive {
namespace nodes {

/// One URDF joint's frame as a transform with the given rotation (x, y, z, w).
geometry_msgs::TransformStamped frameTransform(const model::StaticFrame& f, const std::array<double, 4>& q) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = f.parent_frame;
  t.child_frame_id = f.child_frame;
  t.transform.translation.x = f.xyz[0];
  t.transform.translation.y = f.xyz[1];
  t.transform.translation.z = f.xyz[2];
  t.transform.rotation.x = q[0];
  t.transform.rotation.y = q[1];
  t.transform.rotation.z = q[2];
  t.transform.rotation.w = q[3];
  return t;
}

/// The URDF's fixed joints as static transforms (model::loadStaticFrames).
std::vector<geometry_msgs::TransformStamped> urdfStaticTransforms(const std::string& urdf_path,
                                                                  const std::string& base_frame) {
  std::vector<geometry_msgs::TransformStamped> out;
  for (const model::StaticFrame& f : model::loadStaticFrames(urdf_path, base_frame))
    out.push_back(frameTransform(f, f.quaternion));
  return out;
}

class VehicleSimRos {
 public:
  VehicleSimRos(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    const AvContext ctx = loadAvContext(pnh);
    route_ = ctx.route;
    dt_ = ctx.scenario.step_length;
    const model::VehicleGeometry g = model::loadVehicleGeometry(requireParam<std::string>(pnh, "vehicle_urdf"));
    params_ = sim::loadPlantParams(requireParam<std::string>(pnh, "plant_config"), g);
    frame_ = requireParam<std::string>(pnh, "base_frame");
    // The body's frames for RViz: static, latched once.
    static_tf_.sendTransform(urdfStaticTransforms(requireParam<std::string>(pnh, "vehicle_urdf"), frame_));
    steered_ = model::loadRevoluteFrames(requireParam<std::string>(pnh, "vehicle_urdf"), frame_);  // the front wheels
    pub_ = nh.advertise<coopdrive::VehicleState>("vehicle_state", 10);
    sub_ = nh.subscribe("actuator_cmd", 10, &VehicleSimRos::onCommand, this, stepHints());
    departure_sub_ = nh.subscribe("departure", 1, &VehicleSimRos::onDeparture, this, stepHints());
    // Until the chain has answered, the current state is offered again: a
    // subscriber that connected late must not stall the lockstep.
    timer_ = nh.createWallTimer(ros::WallDuration(common::readRouteConfig(RosParamSource(pnh)).republish_period),
                                [this](const ros::WallTimerEvent&) {
                                  if (plant_) publish();
                                });
  }

 private:
  /// The AV entered the world: the plant starts on the lane centre at s, with its speed, at the stamp.
  void onDeparture(const coopdrive::Departure& d) {
    if (plant_) return;  // once (a latched message comes again on a reconnect)
    const double t0 = d.header.stamp.toSec();
    if (!std::isfinite(t0) || !std::isfinite(d.s) || !std::isfinite(d.speed) || d.speed < 0.0) {
      ROS_ERROR("vehicle_sim: departure with a non-finite time, s or speed ignored");
      return;
    }
    const double s0 = std::clamp(d.s, 0.0, route_.path->centreLine().length());
    sim::PlantState x0;
    const auto p = route_.path->centreLine().position(s0);
    x0.x = p.x();
    x0.y = p.y();
    x0.psi = route_.path->centreLine().heading(s0);
    x0.vx = d.speed;
    plant_ = std::make_unique<sim::VehiclePlant>(params_, x0, t0);
    publish();
  }

  void onCommand(const coopdrive::ActuatorCommand& cmd) {
    if (!plant_) return;  // not in the world yet
    // 1. Only the command for the current state's time advances the plant.
    if (std::abs(cmd.header.stamp.toSec() - plant_->time()) > 1e-6) return;
    if (!std::isfinite(cmd.steering) || !std::isfinite(cmd.drive_force)) {
      ROS_ERROR_THROTTLE(1.0, "vehicle_sim: non-finite command ignored, holding the previous one");
    } else {
      steering_ = cmd.steering;
      force_ = cmd.drive_force;
    }
    // 2. Integrate one step and publish the new state.
    plant_->step(dt_, steering_, force_);
    publish();
  }

  void publish() {
    const sim::PlantState& s = plant_->state();
    const auto a = plant_->acceleration();
    // A shared pointer: in the AV's process its nodes get it without serialisation.
    const coopdrive::VehicleState::Ptr mp = boost::make_shared<coopdrive::VehicleState>();
    coopdrive::VehicleState& m = *mp;
    m.header.stamp = ros::Time(plant_->time());
    m.header.frame_id = "map";
    m.x = s.x;
    m.y = s.y;
    m.yaw = s.psi;
    m.speed = plant_->speed();
    m.vx = s.vx;
    m.vy = s.vy;
    m.yaw_rate = s.yaw_rate;
    m.long_accel = a[0];
    m.lat_accel = a[1];
    m.steering = s.delta;
    m.drive_force = s.force;
    pub_.publish(mp);
    geometry_msgs::TransformStamped tf;
    tf.header = m.header;
    tf.child_frame_id = frame_;
    tf.transform.translation.x = s.x;
    tf.transform.translation.y = s.y;
    tf.transform.rotation.z = std::sin(0.5 * s.psi);
    tf.transform.rotation.w = std::cos(0.5 * s.psi);
    std::vector<geometry_msgs::TransformStamped> tfs = {tf};
    for (const model::RevoluteFrame& w : steered_) {  // the wheels at the actual steering angle
      tfs.push_back(frameTransform(w, w.rotationAt(s.delta)));
      tfs.back().header.stamp = m.header.stamp;
    }
    tf_.sendTransform(tfs);
  }

  map::Route route_;
  sim::PlantParams params_;
  std::unique_ptr<sim::VehiclePlant> plant_;
  double dt_ = 0.1, steering_ = 0.0, force_ = 0.0;
  std::string frame_;
  std::vector<model::RevoluteFrame> steered_;
  ros::Publisher pub_;
  ros::Subscriber sub_, departure_sub_;
  ros::WallTimer timer_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
};

}  // namespace nodes
}  // namespace coopdrive

COOPDRIVE_NODE(coopdrive::nodes::VehicleSimRos, vehicle_sim)
