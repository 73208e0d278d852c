// dmm: the HMETC Decision Making Module of one AV (D3.3 3.2.1, docs/dmm.md):
// world model -> data extraction -> World Model Events -> T1..T19 ->
// Manoeuvre (with the object threat list). On VehicleState and ObjectList of
// the same stamp; the tactical decision follows its Manoeuvre of that stamp.
#include <memory>

#include <ros/ros.h>

#include "coopdrive/GlosaAdvice.h"
#include "coopdrive/LaneAdvice.h"
#include "coopdrive/Manoeuvre.h"
#include "coopdrive/PlatoonStatus.h"
#include "coopdrive/ObjectList.h"
#include "coopdrive/SignalState.h"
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
        sync_([this](const coopdrive::VehicleState& s, const coopdrive::ObjectList& o) { onCycle(s, o); }) {
    const AvContext ctx = loadAvContext(pnh);
    const model::VehicleGeometry g = model::loadVehicleGeometry(requireParam<std::string>(pnh, "vehicle_urdf"));
    world_ = std::make_unique<world::WorldModel>(
        ctx.variants, loadWorldParams(requireParam<std::string>(pnh, "tactical_config"), g), ctx.projections);
    dm_.reset(ctx.depart_lane_id);
    xp_.range = dm_.params().obstacle_range;
    xp_.arrival_pos = ctx.spec.arrival_pos;
    glosa_sub_ = nh.subscribe<coopdrive::GlosaAdvice>(
        "v2x/glosa", 100, [this](const coopdrive::GlosaAdvice::ConstPtr& m) { world_->receiveGlosa(toWorld(*m)); });
    lam_sub_ = nh.subscribe<coopdrive::LaneAdvice>(
        "v2x/lam", 100, [this](const coopdrive::LaneAdvice::ConstPtr& m) { world_->receiveLam(toWorld(*m)); });
    signal_sub_ = nh.subscribe<coopdrive::SignalState>("/sumo/signals", 100, [this](const coopdrive::SignalState::ConstPtr& m) {
      world_->observeSignal(m->id, {m->state, m->header.stamp.toSec()});
    });
    // The platoon logic runs in tactical_decision; its predecessor sets the pace (not a slower OLV).
    platoon_sub_ = nh.subscribe<coopdrive::PlatoonStatus>("platoon_status", 10, [this](const coopdrive::PlatoonStatus::ConstPtr& m) {
      const bool following = (m->platooning == coopdrive::PlatoonStatus::FORMING ||
                              m->platooning == coopdrive::PlatoonStatus::IN_PLATOON) && !m->predecessor.empty();
      platoon_predecessor_ = following ? m->predecessor : "";
    });
    pub_ = nh.advertise<coopdrive::Manoeuvre>("manoeuvre", 10);
    sync_.onRepeat([this] {
      if (last_msg_) pub_.publish(last_msg_);
    });
    state_sub_ = nh.subscribe<coopdrive::VehicleState>(
        "vehicle_state", 10, [this](const coopdrive::VehicleState::ConstPtr& m) { sync_.on<0>(m); });
    obj_sub_ = nh.subscribe<coopdrive::ObjectList>("objects", 10,
                                                   [this](const coopdrive::ObjectList::ConstPtr& m) { sync_.on<1>(m); });
  }

 private:
  void onCycle(const coopdrive::VehicleState& s, const coopdrive::ObjectList& objs) {
    const double t = s.header.stamp.toSec();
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
  StampSync<coopdrive::VehicleState, coopdrive::ObjectList> sync_;
  std::unique_ptr<world::WorldModel> world_;
  dmm::ExtractParams xp_;
  std::string last_target_;
  std::string platoon_predecessor_;  ///< from platoon_status: forming / in a platoon behind it
  dmm::LamStatus last_lam_ = dmm::LamStatus::kNone;
  coopdrive::Manoeuvre::ConstPtr last_msg_;  ///< published (and offered again) as is: never changed
  ros::Publisher pub_;
  ros::Subscriber state_sub_, obj_sub_, glosa_sub_, lam_sub_, signal_sub_, platoon_sub_;
};

}  // namespace nodes
}  // namespace coopdrive

COOPDRIVE_NODE(coopdrive::nodes::DmmRos, dmm)
