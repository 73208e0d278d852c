// dmm: the HMETC Decision Making Module of one AV (D3.3 3.2.1, docs/dmm.md):
// world model -> data extraction -> World Model Events -> T1..T19 ->
// Manoeuvre (with the object threat list). On VehicleState, ObjectList,
// /sumo/step (the signals) and v2x/inbox (the advice) of the same stamp t, and
// platoon_status of the step before (docs/architecture.md §2.3); the tactical
// decision follows its Manoeuvre of that stamp.
#include <memory>

#include <ros/ros.h>

#include "coopdrive/Manoeuvre.h"
#include "coopdrive/ObjectList.h"
#include "coopdrive/PlatoonStatus.h"
#include "coopdrive/SimStep.h"
#include "coopdrive/V2xInbox.h"
#include "coopdrive/VehicleState.h"
#include "coopdrive/dmm/dmm.hpp"
#include "coopdrive/dmm/extract.hpp"
#include "coopdrive/model/vehicle_geometry.hpp"
#include "coopdrive/world/world_model.hpp"
#include "av_context.hpp"
#include "nodelet_of.hpp"
#include "ros_params.hpp"
#include "stamp_sync.hpp"
#include "world_io.hpp"

namespace coopdrive {
namespace nodes {

class DmmRos {
 public:
  DmmRos(ros::NodeHandle& nh, ros::NodeHandle& pnh)
      : dm_(dmm::loadDmmParams(requireParam<std::string>(pnh, "dmm_config"))),
        sync_([this](const coopdrive::VehicleState& s, const coopdrive::ObjectList& o, const coopdrive::SimStep& step,
                     const coopdrive::V2xInbox& in) { onCycle(s, o, step, in); }) {
    const AvContext ctx = loadAvContext(pnh);
    const model::VehicleGeometry g = model::loadVehicleGeometry(requireParam<std::string>(pnh, "vehicle_urdf"));
    world_ = std::make_unique<world::WorldModel>(
        ctx.variants, loadWorldParams(requireParam<std::string>(pnh, "tactical_config"), g), ctx.projections);
    dm_.reset(ctx.depart_lane_id);
    xp_.range = dm_.params().obstacle_range;
    xp_.arrival_pos = ctx.spec.arrival_pos;
    // The platoon logic runs in tactical_decision; its predecessor sets the pace (not a slower OLV).
    // Its platoon_status of the step before: the cycle waits for it.
    platoon_sub_ = subscribeStep<coopdrive::PlatoonStatus>(nh, "platoon_status", 10, [this](const coopdrive::PlatoonStatus::ConstPtr& m) {
      platoon_ = m;
      sync_.retry();
    });
    sync_.gate([this](double last) { return last < 0.0 || (platoon_ && platoon_->header.stamp.toSec() >= last - 1e-6); });
    pub_ = nh.advertise<coopdrive::Manoeuvre>("manoeuvre", kKpiQueue, true);  // the bridge counts each; latched: the first one too
    sync_.onRepeat([this] {
      if (last_msg_) pub_.publish(last_msg_);
    });
    state_sub_ = subscribeStep<coopdrive::VehicleState>(nh,
        "vehicle_state", 10, [this](const coopdrive::VehicleState::ConstPtr& m) { sync_.on<0>(m); });
    obj_sub_ = subscribeStep<coopdrive::ObjectList>(nh, "objects", 10,
                                                   [this](const coopdrive::ObjectList::ConstPtr& m) { sync_.on<1>(m); });
    step_sub_ = subscribeStep<coopdrive::SimStep>(nh, "/sumo/step", 10,
                                                 [this](const coopdrive::SimStep::ConstPtr& m) { sync_.on<2>(m); });
    inbox_sub_ = subscribeStep<coopdrive::V2xInbox>(nh, "v2x/inbox", 10,
                                                   [this](const coopdrive::V2xInbox::ConstPtr& m) { sync_.on<3>(m); });
  }

 private:
  void onCycle(const coopdrive::VehicleState& s, const coopdrive::ObjectList& objs, const coopdrive::SimStep& step,
               const coopdrive::V2xInbox& in) {
    const double t = s.header.stamp.toSec();
    for (const coopdrive::SignalState& m : step.signals) world_->observeSignal(m.id, {m.state, m.header.stamp.toSec()});
    for (const coopdrive::GlosaAdvice& g : in.glosa) world_->receiveGlosa(toWorld(g));
    for (const coopdrive::LaneAdvice& l : in.lam) world_->receiveLam(toWorld(l));
    if (platoon_) {
      const coopdrive::PlatoonStatus& m = *platoon_;
      const bool following = (m.platooning == coopdrive::PlatoonStatus::FORMING ||
                              m.platooning == coopdrive::PlatoonStatus::IN_PLATOON) && !m.predecessor.empty();
      platoon_predecessor_ = following ? m.predecessor : "";
    }
    dmm::Snapshot snap;
    if (std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.speed)) {
      world_->update({t, s.x, s.y, s.speed}, toWorld(objs));
      const dmm::State st = dm_.state();
      const bool changing = st == dmm::State::kLeftLaneChange || st == dmm::State::kRightLaneChange;
      snap = dmm::extract(*world_, dm_.routeLane(), changing ? last_target_ : "", xp_);
      snap.platoon_predecessor = platoon_predecessor_;
      if (!snap.lam.ignored.empty()) ROS_WARN_THROTTLE(5.0, "dmm: LAM %s ignored", snap.lam.ignored.c_str());
    } else {
      ROS_ERROR_THROTTLE(1.0, "dmm: non-finite vehicle state: nothing fires this cycle");
      snap.t = t;
      snap.fresh = false;
    }
    const dmm::Decision d = dm_.step(snap);
    last_target_ = d.target_lane;
    if (d.transition != 0)
      ROS_INFO("dmm: t=%.1f T%d(%d) %s -> %s%s%s", t, d.transition, d.condition, dmm::toString(d.previous_state),
               dmm::toString(d.state), d.target_lane.empty() ? "" : " to ", d.target_lane.c_str());
    if (d.lam_status != last_lam_ && d.lam_status != dmm::LamStatus::kNone)
      ROS_INFO("dmm: t=%.1f LAM to %s %s", t, d.lam_target_lane.c_str(), dmm::toString(d.lam_status));
    last_lam_ = d.lam_status;
    last_msg_ = boost::make_shared<coopdrive::Manoeuvre>(toMsg(s.header, d));
    pub_.publish(last_msg_);  // shared: in the AV's process, no serialisation
  }

  static coopdrive::Manoeuvre toMsg(const std_msgs::Header& h, const dmm::Decision& d) {
    coopdrive::Manoeuvre m;
    m.header = h;
    m.state = static_cast<std::uint8_t>(d.state);
    m.previous_state = static_cast<std::uint8_t>(d.previous_state);
    m.transition = d.transition;
    m.condition = d.condition;
    m.route_lane = d.route_lane;
    m.target_lane = d.target_lane;
    m.abort = d.abort;
    m.obstacle_id = d.obstacle_id;
    m.obstacle_gap = d.obstacle_gap;
    m.obstacle_speed = d.obstacle_speed;
    m.keep_distance = d.keep_distance;
    m.stop_distance = d.stop_distance;
    m.lam_status = static_cast<std::uint8_t>(d.lam_status);
    m.lam_target_lane = d.lam_target_lane;
    m.events = d.eventsString();
    for (const dmm::Threat& th : d.threats) {
      coopdrive::Threat x;
      x.id = th.id;
      x.distance = th.distance;
      x.ttc = th.ttc;
      x.joining = th.joining;
      x.reasons = th.reasons;
      m.threats.push_back(x);
    }
    return m;
  }

  dmm::DecisionMaker dm_;
  StampSync<coopdrive::VehicleState, coopdrive::ObjectList, coopdrive::SimStep, coopdrive::V2xInbox> sync_;
  std::unique_ptr<world::WorldModel> world_;
  dmm::ExtractParams xp_;
  std::string last_target_;
  std::string platoon_predecessor_;  ///< from platoon_status: forming / in a platoon behind it
  coopdrive::PlatoonStatus::ConstPtr platoon_;  ///< the latest (the step before's when a cycle fires)
  dmm::LamStatus last_lam_ = dmm::LamStatus::kNone;
  coopdrive::Manoeuvre::ConstPtr last_msg_;  ///< published (and offered again) as is: never changed
  ros::Publisher pub_;
  ros::Subscriber state_sub_, obj_sub_, step_sub_, inbox_sub_, platoon_sub_;
};

}  // namespace nodes
}  // namespace coopdrive

COOPDRIVE_NODE(coopdrive::nodes::DmmRos, dmm)
