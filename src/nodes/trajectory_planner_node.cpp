// trajectory_planner: planning::MovingHorizonPlanner on the AV's route.
// On VehicleState and OcpRequest of the same stamp: plan, publish Trajectory
// (with source, solver status, iterations, solve time) and a nav_msgs/Path.
#include <limits>
#include <memory>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>

#include "coopdrive/OcpRequest.h"
#include "coopdrive/Trajectory.h"
#include "coopdrive/VehicleState.h"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/common/reference_path.hpp"
#include "coopdrive/model/single_track.hpp"
#include "coopdrive/planning/planner.hpp"
#include "av_context.hpp"
#include "nodelet_of.hpp"
#include "coopdrive/common/run_config.hpp"
#include "ros_params.hpp"
#include "stamp_sync.hpp"

namespace coopdrive {
namespace nodes {

nav_msgs::Path toPath(const std::vector<std::pair<double, double>>& xy, const ros::Time& stamp) {
  nav_msgs::Path p;
  p.header.stamp = stamp;
  p.header.frame_id = "map";
  for (const auto& q : xy) {
    geometry_msgs::PoseStamped ps;
    ps.header = p.header;
    ps.pose.position.x = q.first;
    ps.pose.position.y = q.second;
    ps.pose.orientation.w = 1.0;
    p.poses.push_back(ps);
  }
  return p;
}

class TrajectoryPlannerRos {
 public:
  TrajectoryPlannerRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : name_(pnh.getNamespace()),
        sync_([this](const coopdrive::VehicleState& s, const coopdrive::OcpRequest& r) { onCycle(s, r); }) {
    const AvContext ctx = loadAvContext(pnh);
    const map::Scenario& sc = ctx.scenario;
    const map::Route& route = ctx.route;
    planning::PlannerConfig cfg = planning::loadPlannerConfig(
        requireParam<std::string>(pnh, "planner_config"),
        model::loadVehicleGeometry(requireParam<std::string>(pnh, "vehicle_urdf")));
    // Lockstep (deterministic) runs wait for the solve: the budget then only
    // counts deadline misses, it does not change the plan (docs/architecture.md §2.5).
    budget_ms_ = 1e3 * cfg.solver.cpu_budget;
    const common::LockstepConfig lockstep = common::readLockstepConfig(RosParamSource(pnh));
    if (lockstep.lockstep) cfg.solver.cpu_budget = lockstep.lockstep_solve_limit;
    if (std::abs(cfg.moving_horizon.executed_portion - sc.step_length) > 1e-9)
      throw std::invalid_argument("moving_horizon.executed_portion must equal the scenario's step_length (lockstep)");
    planner_ = std::make_unique<planning::MovingHorizonPlanner>(cfg, route.path);
    planning::PlannerFaults faults;  // docs/faults.md: off (0) unless a run asks
    faults.fail_every = requireParam<int>(pnh, "fault/fail_every");
    faults.overrun_every = requireParam<int>(pnh, "fault/overrun_every");
    planner_->setFaults(faults);
    if (faults.fail_every > 0 || faults.overrun_every > 0)
      ROS_WARN("trajectory_planner: fault injection: every %d-th solve fails, every %d-th overruns (0 = never)",
               faults.fail_every, faults.overrun_every);
    variants_ = ctx.variants;
    reference_.lane = ctx.depart_lane_id;
    // Latched: the tactical decision's next cycle waits for it (joined at t - dt); a late
    // subscriber at start-up must still get the first one. The bridge counts every one in the
    // KPIs (and waits for it in its step: kKpiQueue).
    traj_pub_ = nh.advertise<coopdrive::Trajectory>("trajectory", kKpiQueue, true);
    path_pub_ = nh.advertise<nav_msgs::Path>("planned_path", 2);
    ref_pub_ = nh.advertise<nav_msgs::Path>("reference_path", 1, true);
    diag_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
    // The lockstep step again (the plant re-offering its state): offer the trajectory again, so
    // a controller that missed it gets the step too (in an AV's process a nodelet drops what
    // arrives while it is still starting).
    sync_.onRepeat([this] {
      if (last_traj_) traj_pub_.publish(last_traj_);
    });
    state_sub_ = subscribeStep<coopdrive::VehicleState>(nh, "vehicle_state", 10,
                                                       [this](const coopdrive::VehicleState::ConstPtr& m) { sync_.onA(m); });
    req_sub_ = subscribeStep<coopdrive::OcpRequest>(nh, "ocp_request", 10,
                                                   [this](const coopdrive::OcpRequest::ConstPtr& m) { sync_.onB(m); });
    publishReference(*route.path, ros::Time(0));
  }

 private:
  void publishReference(const common::ReferencePath& path, const ros::Time& stamp) {
    std::vector<std::pair<double, double>> ref;
    for (double s = 0.0; s < path.length(); s += 2.0) {
      const auto p = path.centreLine().position(s);
      ref.emplace_back(p.x(), p.y());
    }
    ref_pub_.publish(toPath(ref, stamp));
  }

  /// The reference the request names (3.1.3.1): a route variant, or a lateral
  /// transition onto it during a lane change. Kept while the request repeats it.
  /// Which reference the planner follows: a route variant, and during a lane
  /// change a lateral transition onto it (length 0 = none).
  struct Reference {
    std::string lane;
    double s = 0.0, offset = 0.0, length = 0.0;
    bool operator==(const Reference& o) const {
      return lane == o.lane && s == o.s && offset == o.offset && length == o.length;
    }
    std::string str() const {
      return length > 0.0 ? lane + " via a transition from s=" + std::to_string(s) + " m, offset " +
                                std::to_string(offset) + " m, over " + std::to_string(length) + " m"
                          : lane;
    }
  };

  /// The reference the request names (3.1.3.1). Kept while the request repeats it.
  void followRequestedReference(const coopdrive::OcpRequest& r) {
    Reference want{r.route_lane.empty() ? reference_.lane : r.route_lane, 0.0, 0.0, 0.0};
    if (r.transition_length > 0.0) {
      want.s = r.transition_s;
      want.offset = r.transition_offset;
      want.length = r.transition_length;
    }
    if (want == reference_) return;
    try {
      if (!std::isfinite(want.s) || !std::isfinite(want.offset) || !std::isfinite(want.length))
        throw std::invalid_argument("non-finite transition");
      const map::Route& route = variants_->lane(want.lane);
      auto path = want.length > 0.0 ? std::make_shared<const common::ReferencePath>(common::lateralTransition(
                                          *route.path, want.s, want.offset, want.length, variants_->resolution()))
                                    : route.path;
      planner_->setReferencePath(path);
      reference_ = want;
      publishReference(*path, r.header.stamp);
      ROS_INFO("trajectory_planner: reference %s", want.str().c_str());
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(1.0, "trajectory_planner: reference '%s' refused, keeping the current one: %s",
                         want.str().c_str(), e.what());
    }
  }

  void onCycle(const coopdrive::VehicleState& s, const coopdrive::OcpRequest& r) {
    // 1. Validate; 2. plan (never without a trajectory); 3. publish.
    const double t = s.header.stamp.toSec();
    followRequestedReference(r);
    planning::PlanResult res;
    try {
      const double stop_s = r.stop_s >= 0.0 ? r.stop_s : std::numeric_limits<double>::infinity();
      // The model's yaw for the car's measured course (model::modelYaw).
      const auto& vp = planner_->config().vehicle;
      const double psi = model::modelYaw(vp.lr, vp.wheelbase(), s.yaw, s.vx, s.vy, s.steering);
      const double stop_until = r.stop_until > 0.0 ? r.stop_until : std::numeric_limits<double>::infinity();
      res = planner_->plan(t, {s.x, s.y, psi, s.speed, 0.0}, r.desired_speed, stop_s, stop_until);
    } catch (const std::invalid_argument& e) {
      ROS_ERROR_THROTTLE(1.0, "trajectory_planner: bad input at t=%.2f: %s", t, e.what());
      return;
    }
    // A shared pointer: in the AV's process its nodes get it without serialisation.
    const coopdrive::Trajectory::Ptr mp = boost::make_shared<coopdrive::Trajectory>();
    coopdrive::Trajectory& m = *mp;
    m.header = s.header;
    m.source = planning::toString(res.source);
    m.solver_status = res.solve.status;
    m.safety_braking = res.safety_braking;
    m.iterations = res.solve.iterations;
    m.solve_time_ms = res.solve.solve_time_ms;
    m.deadline_missed = res.solve.solve_time_ms > budget_ms_ || res.solve.overrun;
    m.objective = res.solve.objective;
    std::vector<std::pair<double, double>> xy;
    for (const auto& p : res.trajectory) {
      coopdrive::TrajectoryPoint q;
      q.t = p.t;
      q.x = p.x[0];
      q.y = p.x[1];
      q.yaw = p.x[2];
      q.speed = p.x[3];
      q.s = p.x[4];
      q.steering = p.u[0];
      q.drive_force = p.u[1];
      m.points.push_back(q);
      xy.emplace_back(q.x, q.y);
    }
    last_traj_ = mp;
    traj_pub_.publish(last_traj_);
    path_pub_.publish(toPath(xy, s.header.stamp));
    const bool nominal = res.source == planning::PlanSource::kOptimal || res.source == planning::PlanSource::kHold;
    if (!nominal)
      ROS_WARN_THROTTLE(1.0, "trajectory_planner: %s at t=%.2f (%s)", m.source.c_str(), t, m.solver_status.c_str());
    if (res.safety_braking)
      ROS_WARN_THROTTLE(1.0, "trajectory_planner: safety braking at t=%.2f from %.2f m/s: %s", t, s.speed,
                        res.safety_reason.c_str());
    diagnostic_msgs::DiagnosticArray d;
    d.header.stamp = s.header.stamp;
    diagnostic_msgs::DiagnosticStatus st;
    st.name = name_;
    st.level = nominal ? st.OK : st.WARN;
    st.message = m.source + " / " + m.solver_status;
    diagnostic_msgs::KeyValue kv;
    kv.key = "solve_time_ms";
    kv.value = std::to_string(m.solve_time_ms);
    st.values.push_back(kv);
    kv.key = "iterations";
    kv.value = std::to_string(m.iterations);
    st.values.push_back(kv);
    d.status.push_back(st);
    diag_pub_.publish(d);
  }

  std::string name_;  ///< the node's: /<av>/trajectory_planner (a nodelet or a process)
  StampSync<coopdrive::VehicleState, coopdrive::OcpRequest> sync_;
  std::unique_ptr<planning::MovingHorizonPlanner> planner_;
  std::shared_ptr<RouteVariants> variants_;
  Reference reference_;  ///< the one followed now
  coopdrive::Trajectory::ConstPtr last_traj_;  ///< published (and offered again) as is: never changed
  double budget_ms_ = 0.0;
  ros::Publisher traj_pub_, path_pub_, ref_pub_, diag_pub_;
  ros::Subscriber state_sub_, req_sub_;
};

}  // namespace nodes
}  // namespace coopdrive

COOPDRIVE_NODE(coopdrive::nodes::TrajectoryPlannerRos, trajectory_planner)
