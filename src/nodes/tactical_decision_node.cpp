// tactical_decision: the speed candidates of 3.1.3 and the lane change's
// gap analysis and execution (3.1.3.1) -> OcpRequest, following the DMM's
// manoeuvre (docs/dmm.md). On VehicleState, ObjectList, Manoeuvre, /sumo/step
// (the signals) and v2x/inbox (advice, CAMs, platoon messages) of the same
// stamp t, and its planner's trajectory of the step before (docs/architecture.md
// §2.3). Read -> world::WorldModel + platoon::PlatoonLogic +
// tactical::TacticalCore -> publish. It also runs the AV's platoon logic
// (docs/platoon.md) on the CAMs and platoon messages received, publishes its
// state (platoon_status), and composes what v2x_interface sends
// (tactical::composeCam / composePlatoonMessage) as one v2x/out per cycle:
// the AV's CAM (v2x_interface's CamTrigger picks which go out) and, while
// forming, in or leaving a platoon, its platoon message with its planned
// speed profile.
#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ros/ros.h>

#include "coopdrive/Cam.h"
#include "coopdrive/Misbehaviour.h"
#include "coopdrive/PlatoonMessage.h"
#include "coopdrive/PlatoonStatus.h"
#include "coopdrive/Trajectory.h"
#include "coopdrive/Manoeuvre.h"
#include "coopdrive/ObjectList.h"
#include "coopdrive/OcpRequest.h"
#include "coopdrive/SimStep.h"
#include "coopdrive/V2xInbox.h"
#include "coopdrive/V2xOut.h"
#include "coopdrive/VehicleState.h"
#include "coopdrive/model/vehicle_geometry.hpp"
#include "coopdrive/common/yaml.hpp"
#include "coopdrive/platoon/platoon.hpp"
#include "coopdrive/tactical_core/platoon_input.hpp"
#include "coopdrive/tactical_core/tactical_core.hpp"
#include "coopdrive/tactical_core/v2x_compose.hpp"
#include "coopdrive/world/world_model.hpp"
#include "av_context.hpp"
#include "nodelet_of.hpp"
#include "ros_params.hpp"
#include "stamp_sync.hpp"
#include "v2x_convert.hpp"
#include "world_io.hpp"

namespace coopdrive {
namespace nodes {

class TacticalDecisionRos {
 public:
  TacticalDecisionRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : sync_([this](const coopdrive::VehicleState& s, const coopdrive::ObjectList& o, const coopdrive::Manoeuvre& m,
                     const coopdrive::SimStep& step, const coopdrive::V2xInbox& inbox) { onCycle(s, o, m, step, inbox); }) {
    const std::string cfg = requireParam<std::string>(pnh, "tactical_config");
    const AvContext ctx = loadAvContext(pnh);
    const model::VehicleGeometry g = model::loadVehicleGeometry(requireParam<std::string>(pnh, "vehicle_urdf"));
    core_ = std::make_unique<tactical::TacticalCore>(tactical::loadSpeedParams(cfg), tactical::loadLaneChangeParams(cfg),
                                                     ctx.depart_lane_id, g.length, g.front_offset);
    world_ = std::make_unique<world::WorldModel>(ctx.variants, loadWorldParams(cfg, g), ctx.projections);
    platoon_ = std::make_unique<platoon::PlatoonLogic>(platoon::loadParams(requireParam<std::string>(pnh, "platoon_config")));
    {
      const YAML::Node root = common::loadYamlFile(cfg);
      // tactical.yaml's sections, each read by its own loader (speed, lane_change: the
      // tactical core; path: the world model; platoon: here): any other is a typo.
      common::requireKnownKeys(root, {"speed", "lane_change", "path", "platoon"}, cfg);
      const YAML::Node pn = common::requireNode(root, "platoon", cfg);
      common::KnownKeys known(pn, cfg + ":platoon");  // a key not read below is refused
      merge_margin_ = common::requireValue<double>(pn, "merge_margin", cfg + ":platoon");
      trajectory_samples_ = common::requireValue<int>(pn, "trajectory_samples", cfg + ":platoon");
      route_ahead_edges_ = common::requireValue<int>(pn, "route_ahead_edges", cfg + ":platoon");
      known.check();
      if (!(merge_margin_ >= 0.0)) throw std::invalid_argument(cfg + ":platoon.merge_margin must be >= 0");
      if (trajectory_samples_ < 2 || trajectory_samples_ > 50)
        throw std::invalid_argument(cfg + ":platoon.trajectory_samples must be in [2, 50] (MAVEN's platoon message's limit)");
      if (route_ahead_edges_ < 1 || route_ahead_edges_ > 16)
        throw std::invalid_argument(cfg + ":platoon.route_ahead_edges must be in [1, 16] (MAVEN's awareness message's limit)");
    }
    ego_.id = ctx.spec.id;
    ego_.capable = ctx.spec.platoon_capable;
    ego_.desire = ctx.spec.platoon_desire;
    ego_.merge_margin = merge_margin_;
    length_ = g.length;
    width_ = g.width;
    route_ahead_ = std::make_unique<tactical::RouteAhead>(ctx.spec.route, route_ahead_edges_);
    // The planner's trajectory of the step before: the cycle waits for it.
    traj_sub_ = subscribeStep<coopdrive::Trajectory>(nh, "trajectory", 10, [this](const coopdrive::Trajectory::ConstPtr& m) {
      trajectory_ = m;
      sync_.retry();
    });
    sync_.gate([this](double last) { return last < 0.0 || (trajectory_ && trajectory_->header.stamp.toSec() >= last - 1e-6); });
    // Latched: the DMM's next cycle waits for platoon_status, the channel for v2x/out's end of
    // the step. A subscriber that connects after the first one was published (20 stacks
    // starting on 2 cores) must still get it, or the run waits for ever (docs/architecture.md §2.5).
    status_pub_ = nh.advertise<coopdrive::PlatoonStatus>("platoon_status", kKpiQueue, true);  // the bridge counts each
    out_pub_ = nh.advertise<coopdrive::V2xOut>("v2x/out", 10, true);
    pub_ = nh.advertise<coopdrive::OcpRequest>("ocp_request", 10);
    // Advice the world model found contradicting the light, with its signer: v2x_interface
    // reports it (v2x_<av>.json misbehaviour).
    misbehaviour_pub_ = nh.advertise<coopdrive::Misbehaviour>("v2x/misbehaviour", 1000);
    sync_.onRepeat([this] {
      if (last_) pub_.publish(last_);
      if (last_out_) out_pub_.publish(last_out_);  // v2x_interface sends the step's frames again
    });
    state_sub_ = subscribeStep<coopdrive::VehicleState>(nh,
        "vehicle_state", 10, [this](const coopdrive::VehicleState::ConstPtr& m) { sync_.on<0>(m); });
    obj_sub_ = subscribeStep<coopdrive::ObjectList>(nh, "objects", 10,
                                                   [this](const coopdrive::ObjectList::ConstPtr& m) { sync_.on<1>(m); });
    man_sub_ = subscribeStep<coopdrive::Manoeuvre>(nh, "manoeuvre", 10,
                                                  [this](const coopdrive::Manoeuvre::ConstPtr& m) { sync_.on<2>(m); });
    step_sub_ = subscribeStep<coopdrive::SimStep>(nh, "/sumo/step", 10,
                                                 [this](const coopdrive::SimStep::ConstPtr& m) { sync_.on<3>(m); });
    inbox_sub_ = subscribeStep<coopdrive::V2xInbox>(nh, "v2x/inbox", 10,
                                                   [this](const coopdrive::V2xInbox::ConstPtr& m) { sync_.on<4>(m); });
  }

 private:
  void onCycle(const coopdrive::VehicleState& s, const coopdrive::ObjectList& objs, const coopdrive::Manoeuvre& m,
               const coopdrive::SimStep& step, const coopdrive::V2xInbox& inbox) {
    for (const coopdrive::SignalState& sig : step.signals)
      world_->observeSignal(sig.id, {sig.state, sig.header.stamp.toSec()});
    for (const coopdrive::GlosaAdvice& g : inbox.glosa) world_->receiveGlosa(toWorld(g));
    for (const coopdrive::Cam& c : inbox.cam) onCam(c);
    for (const coopdrive::PlatoonMessage& p : inbox.platoon) onPlatoon(p);
    if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.speed)) {
      ROS_ERROR_THROTTLE(1.0, "tactical_decision: non-finite vehicle state ignored");
      skipCycle(s.header);
      return;
    }
    if (m.state > coopdrive::Manoeuvre::DESTINATION || m.lam_status > coopdrive::Manoeuvre::LAM_ABORTED) {
      ROS_ERROR_THROTTLE(1.0, "tactical_decision: a Manoeuvre with unknown state %d / LAM status %d ignored", m.state,
                         m.lam_status);
      skipCycle(s.header);
      return;
    }
    const double now = s.header.stamp.toSec();
    world_->update({now, s.x, s.y, s.speed}, toWorld(objs));
    // The platoon logic first: its speed and headway enter this cycle's arbitration.
    ego_.has_trajectory = trajectory_ && !trajectory_->points.empty() && trajectory_->points.back().t > now;
    const platoon::Output& po = platoon_->step(tactical::buildPlatoonInput(
        *world_, core_->routeLane(), ego_, cams_, messages_, platoon_->last().predecessor));
    if (!po.last_transition.empty() && po.last_transition != last_transition_)
      ROS_INFO("tactical_decision: t=%.1f platoon %s", now, po.last_transition.c_str());
    last_transition_ = po.last_transition;
    tactical::PlatoonCommand pc;
    pc.speed = po.speed;
    const bool following = !po.predecessor.empty() && po.predecessor_fresh && po.distance != platoon::DistanceState::kNormal;
    if (following) {
      pc.predecessor = po.predecessor;
      pc.headway = po.headway_target;
    }
    tactical::ManoeuvreInput in;
    in.state = static_cast<dmm::State>(m.state);
    in.route_lane = m.route_lane;
    in.target_lane = m.target_lane;
    in.lam_status = static_cast<dmm::LamStatus>(m.lam_status);
    in.lam_target_lane = m.lam_target_lane;
    in.stop_distance = m.stop_distance;
    const std::string before = core_->originLane();
    const tactical::Request q = core_->cycle(*world_, in, pc);
    publishMisbehaviour();
    if (q.lane_change.state == tactical::LaneChangeState::kDone)
      ROS_INFO("tactical_decision: lane change %s -> %s done at t=%.1f", before.c_str(), q.route_lane.c_str(),
               s.header.stamp.toSec());
    const tactical::SpeedDecision& d = q.speed;
    const tactical::LaneChangeOutput& lc = q.lane_change;
    coopdrive::OcpRequest r;
    r.header = s.header;
    r.desired_speed = d.desired_speed;
    r.speed_source = tactical::toString(d.source);
    r.speed_limit = d.speed_limit;
    r.headway_speed = d.headway_speed;
    r.comfort_speed = d.comfort_speed;
    r.aglosa_speed = d.aglosa_speed;
    r.stop_speed = d.stop_speed > 0.0 || d.manoeuvre_speed <= 0.0 ? d.stop_speed : d.manoeuvre_speed;
    r.stop_s = d.stop_s;
    r.stop_until = d.stop_s >= 0.0 && std::isfinite(d.stop_until) ? now + d.stop_until : 0.0;
    r.merge_speed = d.merge_speed;
    r.platoon_speed = d.platoon_speed;
    r.advice_rejected = d.advice_rejected;
    r.reference_lane = q.reference_lane;
    r.route_lane = q.route_lane;
    if (lc.transition) {
      r.transition_s = lc.transition_s;
      r.transition_offset = lc.transition_offset;
      r.transition_length = lc.transition_length;
    }
    r.lane_change_state = tactical::toString(lc.state);
    r.target_lane = q.target_lane;
    r.gap_index = lc.gap_index;
    r.gap_preceding = lc.gap.preceding;
    r.gap_following = lc.gap.following;
    r.gap_cost = std::isfinite(lc.gap.cost) ? lc.gap.cost : -1.0;
    last_ = boost::make_shared<const coopdrive::OcpRequest>(std::move(r));
    pub_.publish(last_);  // shared: in the AV's process, no serialisation
    publishPlatoon(s, q, m, po);
  }

  void publishMisbehaviour() {
    for (const world::Misbehaviour& b : world_->takeMisbehaviour()) {
      ROS_WARN("tactical_decision: misbehaviour: t=%.1f a GLOSA advice of %.1f s for %s lane %s says %s, the light "
               "shows %s (%s), signed by %s", b.t, b.advice_stamp, b.intersection_id.c_str(), b.ingress_lane.c_str(),
               v2x::toString(b.advised), v2x::toString(b.seen), b.reason.c_str(),
               b.signer.empty() ? "nobody (unsigned)" : b.signer.c_str());
      coopdrive::Misbehaviour m;
      m.header.stamp = ros::Time(b.t);
      m.reason = b.reason;
      m.signer = b.signer;
      m.message_stamp = b.advice_stamp;
      m.intersection_id = b.intersection_id;
      m.ingress_lane = b.ingress_lane;
      m.advised_phase = static_cast<std::uint8_t>(b.advised);
      m.seen_phase = static_cast<std::uint8_t>(b.seen);
      misbehaviour_pub_.publish(m);
    }
  }

  /// A cycle that decides nothing still ends the step for those joined on it: the last
  /// platoon status restamped (the DMM's next cycle waits for it) and a v2x/out with
  /// nothing to send (the channel waits for the step's end).
  void skipCycle(const std_msgs::Header& h) {
    coopdrive::PlatoonStatus st = last_status_;
    st.header = h;
    status_pub_.publish(st);
    auto out = boost::make_shared<coopdrive::V2xOut>();
    out->header = h;
    out->platooning = st.platooning != coopdrive::PlatoonStatus::NOT_IN_PLATOON;
    last_out_ = out;
    out_pub_.publish(last_out_);
  }

  void onCam(const coopdrive::Cam& m) {
    if (m.sender_id.empty() || m.sender_id == ego_.id) return;
    tactical::CamInfo& c = cams_[m.sender_id];
    if (m.header.stamp.toSec() < c.stamp) return;  // reordered: keep the newest
    c.id = m.sender_id;
    c.stamp = m.header.stamp.toSec();
    c.capable = m.platoon_capable;
    c.desire = m.platoon_desire;
    c.speed = m.speed;
    c.accel = m.accel;
    c.route_ahead = m.route_ahead;
  }

  void onPlatoon(const coopdrive::PlatoonMessage& m) {
    if (m.sender_id.empty() || m.sender_id == ego_.id) return;
    if (m.role > coopdrive::PlatoonMessage::ROLE_LEAVER || m.distance_state > coopdrive::PlatoonMessage::DISTANCE_GAP ||
        m.trajectory_t.size() != m.trajectory_speed.size()) {
      ROS_WARN_THROTTLE(5.0, "tactical_decision: a platoon message of '%s' with an unknown role / distance state or a "
                        "malformed trajectory ignored", m.sender_id.c_str());
      return;
    }
    tactical::PlatoonInfo& p = messages_[m.sender_id];
    if (m.header.stamp.toSec() < p.stamp) return;
    p.id = m.sender_id;
    p.stamp = m.header.stamp.toSec();
    p.platoon_id = m.platoon_id;
    p.predecessor = m.predecessor;
    p.follower = m.follower;
    p.role = static_cast<platoon::Role>(m.role);
    p.position = m.position;
    p.distance = static_cast<platoon::DistanceState>(m.distance_state);
    p.trajectory.clear();
    for (std::size_t i = 0; i < m.trajectory_t.size(); ++i) p.trajectory.push_back({m.trajectory_t[i], m.trajectory_speed[i]});
  }

  /// platoon_status, and what v2x_interface sends: the CAM, the platoon message.
  void publishPlatoon(const coopdrive::VehicleState& s, const tactical::Request& q, const coopdrive::Manoeuvre& m,
                      const platoon::Output& po) {
    coopdrive::PlatoonStatus st;
    st.header = s.header;
    st.platooning = static_cast<std::uint8_t>(po.platooning);
    st.message = static_cast<std::uint8_t>(po.message);
    st.distance = static_cast<std::uint8_t>(po.distance);
    st.role = static_cast<std::uint8_t>(po.role);
    st.platoon_id = po.platoon_id;
    st.position = po.position;
    st.predecessor = po.predecessor;
    st.follower = po.follower;
    st.members = po.members;
    st.headway_target = po.headway_target;
    st.time_headway = po.time_headway;
    st.speed = po.speed;
    st.predecessor_fresh = po.predecessor_fresh;
    st.used_trajectory = po.used_trajectory;
    st.capable = ego_.capable;
    st.desire = ego_.desire;
    st.last_transition = po.last_transition;
    status_pub_.publish(st);
    last_status_ = st;
    auto out = boost::make_shared<coopdrive::V2xOut>();
    out->header = s.header;
    out->platooning = po.platooning != platoon::PlatooningState::kNotInPlatoon;

    const tactical::EgoKinematics k{s.header.stamp.toSec(), s.x, s.y, s.yaw, s.speed, s.long_accel};
    const v2x::Cam c = tactical::composeCam(k, {ego_.id, length_, width_, ego_.capable, ego_.desire},
                                            route_ahead_->from(q.reference_lane), static_cast<dmm::State>(m.state));
    coopdrive::Cam cam = toMsg(c);  // v2x_convert.hpp: the one msg <-> v2x place
    cam.header = s.header;
    out->cam.push_back(cam);

    std::vector<v2x::TrajectorySample> planned;
    if (po.message == platoon::MessageState::kPlatoonWithTrajectory && trajectory_)
      for (const auto& point : trajectory_->points) planned.push_back({point.t, point.speed});
    const std::optional<v2x::PlatoonMessage> p = tactical::composePlatoonMessage(k, ego_.id, po, planned, trajectory_samples_);
    if (p) {
      out->platoon.push_back(toMsg(*p));
      out->platoon.back().header = s.header;
    }
    last_out_ = out;
    out_pub_.publish(last_out_);  // shared: in the AV's process, no serialisation
  }

  StampSync<coopdrive::VehicleState, coopdrive::ObjectList, coopdrive::Manoeuvre, coopdrive::SimStep, coopdrive::V2xInbox>
      sync_;
  std::unique_ptr<tactical::TacticalCore> core_;
  std::unique_ptr<world::WorldModel> world_;
  std::unique_ptr<platoon::PlatoonLogic> platoon_;
  tactical::PlatoonEgo ego_;
  std::map<std::string, tactical::CamInfo> cams_;
  std::map<std::string, tactical::PlatoonInfo> messages_;
  coopdrive::Trajectory::ConstPtr trajectory_;
  std::unique_ptr<tactical::RouteAhead> route_ahead_;
  std::string last_transition_;
  double merge_margin_ = 0.0, length_ = 0.0, width_ = 0.0;
  int trajectory_samples_ = 0, route_ahead_edges_ = 0;
  coopdrive::OcpRequest::ConstPtr last_;  ///< published (and offered again) as is: never changed
  coopdrive::V2xOut::ConstPtr last_out_;   ///< the same
  coopdrive::PlatoonStatus last_status_;
  ros::Publisher pub_, status_pub_, out_pub_, misbehaviour_pub_;
  ros::Subscriber state_sub_, obj_sub_, man_sub_, step_sub_, inbox_sub_, traj_sub_;
};

}  // namespace nodes
}  // namespace coopdrive

COOPDRIVE_NODE(coopdrive::nodes::TacticalDecisionRos, tactical_decision)
