// sumo_bridge: SUMO as the world clock, in lockstep with the automated
// vehicles (docs/architecture.md §2.2). The judging (KPIs, verdict, red lights,
// arrival, contacts, the CSV log) is eval::RunRecorder's and the lockstep's
// bookkeeping eval::Lockstep's: this node reads, calls the cores and publishes.
// Per step t: publish /clock and each AV's
// objects; wait until every AV's vehicle_sim has integrated to t + dt; move
// the AVs in SUMO; step SUMO. Records the KPIs and writes kpi.json, SUMO's
// fcd.xml and tls_states.xml into ~output_dir. A SUMO failure or a node that
// stops answering ends the run with a clear error and a kpi.json marked failed.
// It also runs the scenario's scripted events (scenario.yaml events:, each once,
// on SUMO vehicles), judges arrival at an arrival_pos (docs/scenarios.md) and
// records the DMM's Manoeuvre per AV (<av>_log.csv columns, kpi.json dmm).
// ~av_ids (comma-separated, empty = all) names the scenario's AVs this run
// drives: only those are inserted and waited for. ~realtime paces the lockstep
// to the wall clock (for sumo-gui / RViz); with ~gui the view follows the
// first AV and every AV has its own colour.
// Warm-up and depart (docs/scenarios.md "Depart and warm-up"): SUMO first runs
// the city alone for scenario.yaml warmup seconds (ROS time 0 is its end); each
// AV is then handed to SUMO with its depart time, and SUMO inserts it by its
// own rule. From the step it appears, the AV joins the lockstep: its
// <av>/departure (latched) tells its vehicle_sim where its plant starts.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <iterator>
#include <sstream>
#include <thread>
#include <tuple>
#include <vector>

#include <unistd.h>

#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <visualization_msgs/MarkerArray.h>

#include "coopdrive/Departure.h"
#include "coopdrive/Manoeuvre.h"
#include "coopdrive/PlatoonStatus.h"
#include "coopdrive/ObjectList.h"
#include "coopdrive/OcpRequest.h"
#include "coopdrive/SignalState.h"
#include "coopdrive/SimStep.h"
#include "coopdrive/Trajectory.h"
#include "coopdrive/VehicleState.h"
#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/scenario.hpp"
#include "coopdrive/model/vehicle_geometry.hpp"
#include "coopdrive/sumo/fleet.hpp"
#include "coopdrive/eval/lockstep.hpp"
#include "coopdrive/eval/run_recorder.hpp"
#include "coopdrive/sumo/sumo_outputs.hpp"
#include "coopdrive/sumo/sumo_session.hpp"
#include "av_context.hpp"
#include "coopdrive/common/run_config.hpp"
#include "ros_params.hpp"
#include "v2x_ports.hpp"

namespace coopdrive {
namespace nodes {

namespace fs = std::filesystem;

// sumo-gui: the zoom [%] of the view that follows the first AV (100 = the whole
// network) and its window [px]. Display choices, not behaviour.
constexpr double kGuiZoom = 1500.0;
constexpr const char* kGuiWindow = "1280,800";

/// How long ago [s] the parent process (roslaunch) started, from /proc; < 0 when
/// unknown (not Linux, no parent). The start-up figure is measured from it.
double parentAge() {
  std::ifstream self("/proc/self/stat");
  std::string st((std::istreambuf_iterator<char>(self)), std::istreambuf_iterator<char>());
  const auto close = st.rfind(')');
  if (close == std::string::npos) return -1.0;
  std::istringstream fields(st.substr(close + 2));  // state ppid ...
  std::string state;
  long ppid = 0;
  if (!(fields >> state >> ppid) || ppid <= 1) return -1.0;
  std::ifstream parent("/proc/" + std::to_string(ppid) + "/stat");
  std::string pst((std::istreambuf_iterator<char>(parent)), std::istreambuf_iterator<char>());
  const auto pclose = pst.rfind(')');
  if (pclose == std::string::npos) return -1.0;
  std::istringstream pf(pst.substr(pclose + 2));
  std::string f;
  for (int i = 3; i < 22 && pf >> f;) ++i;  // fields 3..21: state .. itrealvalue
  unsigned long long start_ticks = 0;
  double uptime = 0.0;
  if (!(pf >> start_ticks) || !(std::ifstream("/proc/uptime") >> uptime)) return -1.0;
  return uptime - static_cast<double>(start_ticks) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

class SumoBridgeRos {
 public:
  SumoBridgeRos(ros::NodeHandle& nh, ros::NodeHandle& pnh) : nh_(nh), launch_age_at_start_(parentAge()) {
    // The config files loaded as ROS parameters, each against its reader (its schema): a key
    // nothing reads is an error naming the file and the closest known key. Checked once per
    // run, here: the bridge is the run's judge, and the first to fail the run at start.
    common::checkRosparamFiles(requireParam<std::string>(pnh, "config_dir"));
    const common::BridgeConfig bridge = common::readBridgeConfig(RosParamSource(pnh));
    const common::RouteConfig route = common::readRouteConfig(RosParamSource(pnh));
    scenario_ = map::loadScenario(requireParam<std::string>(pnh, "scenario"));
    out_dir_ = requireParam<std::string>(pnh, "output_dir");
    gui_ = requireParam<bool>(pnh, "gui");
    // TraCI on the TCP port of the number of the run's reserved V2X block (its first
    // port, src/nodes/v2x_ports.hpp): unique among the runs on this machine.
    traci_port_ = V2xPorts(common::readV2xConfig(RosParamSource(ros::NodeHandle(pnh, "v2x"))).port_base,
                           requireParam<int>(pnh, "v2x_port_offset"))
                      .block();
    pacer_ = sumo::RealTimePacer(requireParam<bool>(pnh, "realtime"));
    // The AVs this run drives: the scenario's, in its order, or those of ~av_ids.
    {
      std::vector<std::string> ids;
      for (const map::AvSpec& av : scenario_.avs) ids.push_back(av.id);
      std::vector<map::AvSpec> driven;
      try {
        for (std::size_t i : sumo::selectAvs(ids, sumo::parseAvIds(requireParam<std::string>(pnh, "av_ids"))))
          driven.push_back(scenario_.avs[i]);
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(pnh.resolveName("av_ids") + " ('" + requireParam<std::string>(pnh, "av_ids") +
                                    "') against " + scenario_.folder + "/scenario.yaml: " + e.what());
      }
      if (driven.empty()) throw std::invalid_argument(scenario_.folder + "/scenario.yaml lists no AV to drive");
      scenario_.avs = driven;
    }
    // The traffic seed: the scenario's unless the launch overrides it (seed:=N, for seed sweeps).
    const int seed = requireParam<int>(pnh, "seed");
    if (seed >= 0) scenario_.seed = seed;
    sensor_range_ = bridge.sensor_range;
    timeout_ = bridge.lockstep_timeout;
    insertion_timeout_ = bridge.insertion_timeout;
    if (!(insertion_timeout_ >= 0.0)) throw std::invalid_argument("insertion_timeout must be >= 0 [s]");
    republish_ = route.republish_period;
    geometry_ = model::loadVehicleGeometry(requireParam<std::string>(pnh, "vehicle_urdf"));
    const double resolution = route.route_resolution;
    const int smoothing = route.route_smoothing;
    map_ = loadHdMap(scenario_.net_file);  // through the run's map cache, as the AVs' nodes
    map::validateAgainstNet(scenario_, *map_);
    for (map::AvSpec& av : scenario_.avs) av.depart_lane = map::departLaneIndex(av, *map_);  // `best` resolved once
    {  // The run's judge: scenario.yaml expect, else sumo_bridge.yaml's floor, are its promises.
      eval::Promises promises;
      promises.asked_duration = scenario_.duration;
      promises.headway_floor = scenario_.expect.headway_floor > 0.0 ? scenario_.expect.headway_floor
                                                                    : bridge.headway_floor;
      promises.headway_grace = bridge.headway_grace;
      if (!(promises.headway_grace >= 0.0)) throw std::invalid_argument("headway_grace must be >= 0 [s]");
      promises.safety_braking_window = bridge.safety_braking_window;
      if (!(promises.safety_braking_window >= 0.0))
        throw std::invalid_argument("safety_braking_window must be >= 0 [s]");
      for (const auto& [av, kinds] : scenario_.expect.avs) promises.expect[av] = kinds;
      eval::RunParams rp;
      rp.lane_half_width = bridge.lane_half_width;
      rp.arrival_margin = bridge.arrival_margin;
      rp.vehicle_length = geometry_.length;
      rp.front_offset = geometry_.front_offset;
      rp.contact_range = bridge.contact_range;
      rp.contact_tolerance = bridge.contact_tolerance;
      judge_ = std::make_unique<eval::RunRecorder>(scenario_, map_, rp, promises, resolution, smoothing);
    }
    std::vector<std::string> ids;
    for (const map::AvSpec& av : scenario_.avs) ids.push_back(av.id);
    lockstep_ = std::make_unique<eval::Lockstep>(ids);
    event_fired_.assign(scenario_.events.size(), false);
    for (std::size_t i = 0; i < scenario_.events.size(); ++i) {
      const map::ScenarioEvent& ev = scenario_.events[i];
      if (ev.trigger != map::ScenarioEvent::Trigger::kDistance) continue;
      const bool driven = std::any_of(scenario_.avs.begin(), scenario_.avs.end(),
                                      [&](const map::AvSpec& a) { return a.id == ev.av; });
      if (!driven) {  // its AV is not in this run: it cannot come (kpi.json events_not_fired)
        event_fired_[i] = true;
        ROS_WARN("sumo_bridge: scenario.yaml events[%zu] waits for %s, which this run does not drive: it never fires",
                 i, ev.av.c_str());
      }
    }
    for (const map::AvSpec& av : scenario_.avs) {
      Av a;
      a.spec = av;
      a.route = &judge_->route(av.id);
      a.objects_pub = nh.advertise<coopdrive::ObjectList>(av.id + "/objects", 10);
      a.departure_pub = nh.advertise<coopdrive::Departure>(av.id + "/departure", 1, true);
      a.state_sub = subscribeStep<coopdrive::VehicleState>(nh,
          av.id + "/vehicle_state", 20, [this, id = av.id](const coopdrive::VehicleState::ConstPtr& m) {
            if (!std::isfinite(m->header.stamp.toSec())) return;
            avs_[id].state = m;
            lockstep_->answer(id, m->header.stamp.toSec());
          });
      a.traj_sub = subscribeStep<coopdrive::Trajectory>(nh,
          av.id + "/trajectory", kKpiQueue, [this, id = av.id](const coopdrive::Trajectory::ConstPtr& m) {
            Av& me = avs_[id];
            if (me.arrived) return;  // after its arrival an AV's stack no longer counts (others may drive on)
            if (m->header.stamp.toSec() > me.last_traj) {
              me.last_traj = m->header.stamp.toSec();
              me.last_solve_ms = m->solve_time_ms;
              me.last_source = m->source;
              if (m->safety_braking) judge_->kpi().safetyBraking(id);
              if (m->source == "hold")
                judge_->kpi().hold(id);  // standing at a stop point: no OCP solved, nothing missed
              else
                judge_->kpi().solve(id, m->solve_time_ms, m->deadline_missed, m->source != "optimal");
            }
          });
      a.request_sub = subscribeStep<coopdrive::OcpRequest>(nh,
          av.id + "/ocp_request", 20, [this, id = av.id](const coopdrive::OcpRequest::ConstPtr& m) { avs_[id].request = m; });
      a.manoeuvre_sub = subscribeStep<coopdrive::Manoeuvre>(nh,
          av.id + "/manoeuvre", kKpiQueue, [this, id = av.id](const coopdrive::Manoeuvre::ConstPtr& m) {
            Av& me = avs_[id];
            if (me.arrived) return;
            me.manoeuvre = m;
            const double t = m->header.stamp.toSec();
            if (t <= me.last_dmm_stamp) return;  // a republished cycle
            me.last_dmm_stamp = t;
            eval::DmmCycle c;
            c.t = t;
            c.s = me.last_s;
            c.state = m->state;
            c.previous_state = m->previous_state;
            c.transition = m->transition;
            c.condition = m->condition;
            c.abort = m->abort;
            c.lam_status = m->lam_status;
            judge_->kpi().dmmCycle(id, c);
          });
      a.platoon_sub = subscribeStep<coopdrive::PlatoonStatus>(nh,
          av.id + "/platoon_status", kKpiQueue, [this, id = av.id](const coopdrive::PlatoonStatus::ConstPtr& m) {
            Av& me = avs_[id];
            if (me.arrived) return;
            me.platoon = m;
            judge_->kpi().platoonCycle(id, m->header.stamp.toSec(), m->platooning, m->distance, m->last_transition);
          });
      avs_[av.id] = std::move(a);
    }
    clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    signal_pub_ = nh.advertise<coopdrive::SignalState>("/sumo/signals", 50);
    step_pub_ = nh.advertise<coopdrive::SimStep>("/sumo/step", 10, true);  // latched: a late subscriber gets the step
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("/sumo/objects_markers", 2);
  }

  /// Runs the scenario to its end. Returns the process exit code.
  int run() {
    const auto wall0 = std::chrono::steady_clock::now();
    auto step0 = wall0;  // the first lockstep step: the pacing's start
    int rc = 0;
    double t = 0.0;
    bool finished = false;
    try {
      fs::create_directories(out_dir_);
      startSumo();
      const double dt = scenario_.step_length;
      for (; t < scenario_.duration - 1e-9 && ros::ok(); t += dt) {
        // 1. The world at t.
        publishWorld(t);
        // 2. Wait for every AV's plant to have integrated to t + dt.
        waitForStates(t + dt, t);
        joined_now_ = false;
        if (t == 0.0) {
          // Start-up: roslaunch's start (the bridge's parent) to the first lockstep step.
          step0 = std::chrono::steady_clock::now();
          const double bridge = std::chrono::duration<double>(step0 - constructed_).count();
          const double startup = bridge + std::max(0.0, launch_age_at_start_);
          ROS_INFO("sumo_bridge: every AV (%zu) answered: the first lockstep step, startup %.2f s after %s%s",
                   avs_.size(), startup, launch_age_at_start_ >= 0.0 ? "roslaunch started" : "the bridge started",
                   pacer_.enabled() ? " (real-time pacing)" : "");
        }
        // 2b. Real time: the step to t + dt not before t + dt of wall time since the first step.
        paceTo(t + dt, step0);
        // 3. Record, move the AVs, step SUMO, collisions.
        bool all_arrived = true;
        for (auto& [id, a] : avs_) {
          if (!a.joined) {  // still to come
            all_arrived = false;
            continue;
          }
          if (a.arrived) continue;  // SUMO drives it off its route's end; its KPIs are final
          const auto& s = *a.state;
          record(id, a, s);
          if (!a.arrived) {
            session_->moveEgo(id, s.x, s.y, s.yaw, s.speed);
            all_arrived = false;
          } else {
            session_->removeEgo(id);  // arrived: out of the world (others drive on)
          }
        }
        fireEvents(t);
        addFree(t + dt);
        session_->step();
        checkDemand();
        joinInserted(t + dt);
        // Contacts at t + dt: SUMO's collisions of the step and our box check over SUMO's placement.
        for (const eval::ContactEpisode& e : judge_->contacts(t + dt, footprints(), session_->collisionPairs()))
          ROS_ERROR("sumo_bridge: contact between %s and %s at t=%.1f s (%s%s%s, %.2f m deep)", e.a.c_str(),
                    e.b.c_str(), t + dt, e.box ? "box overlap" : "", e.box && e.sumo ? ", " : "",
                    e.sumo ? "SUMO collision" : "", e.depth);
        if (all_arrived) {
          finished = true;
          break;
        }
      }
      if (t >= scenario_.duration - 1e-9) finished = true;
      if (!finished) throw std::runtime_error("the run was shut down before its end (a required node died?)");
      std::string never;
      for (const auto& [id, a] : avs_)
        if (!a.joined) never += " " + id + " (depart " + std::to_string(a.spec.depart) + " s)";
      if (!never.empty())
        throw std::runtime_error("SUMO never inserted" + never + " before the run's end: no room at the depart "
                                 "position (kpi.json per_av inserted_s)");
    } catch (const std::exception& e) {
      ROS_ERROR("sumo_bridge: run failed at t=%.2f s: %s", t, e.what());
      judge_->kpi().fail(e.what());
      rc = 1;
    }
    // Over the stepping loop (start-up apart): with real-time pacing it comes out at ~1.
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - step0).count();
    judge_->kpi().setRealTimeFactor(wall > 0.0 && step0 != wall0 ? t / wall : 0.0);
    judge_->kpi().setSimulated(t);
    session_.reset();  // closes SUMO: its outputs are complete after this
    if (rc == 0) {  // SUMO's error log is complete only now
      try {
        checkDemand(sumo::demandWarnings((fs::path(out_dir_) / "sumo_messages.log").string()));
      } catch (const std::exception& e) {
        ROS_ERROR("sumo_bridge: run failed: %s", e.what());
        judge_->kpi().fail(e.what());
        rc = 1;
      }
    }
    finishOutputs();
    ROS_INFO("sumo_bridge: %s after %.1f s simulated (%.1fx real time), KPIs in %s/kpi.json",
             rc == 0 ? "done" : "FAILED", t, wall > 0.0 ? t / wall : 0.0, out_dir_.c_str());
    return rc;
  }

 private:
  struct Av {
    map::AvSpec spec;
    const map::Route* route = nullptr;       ///< the depart lane's route (the judge's): s of objects
    ros::Publisher objects_pub;
    ros::Subscriber state_sub, traj_sub, request_sub, manoeuvre_sub, platoon_sub;
    coopdrive::PlatoonStatus::ConstPtr platoon;  ///< the platoon logic's last cycle (msg/PlatoonStatus)
    coopdrive::VehicleState::ConstPtr state;
    coopdrive::OcpRequest::ConstPtr request;
    coopdrive::Manoeuvre::ConstPtr manoeuvre;  ///< the DMM's last cycle (none without a DMM)
    double last_dmm_stamp = -1.0;
    double last_s = 0.0;                       ///< [m] its s on the route at the last record
    double last_solve_ms = 0.0;
    std::string last_source;
    coopdrive::ObjectList last_objects;
    double last_traj = -1.0;
    bool arrived = false;
    bool added = false;           ///< handed to SUMO (addEgo): it inserts it when there is room
    bool inserted = false;        ///< SUMO has inserted it (noteInserted)
    std::string insert_lane;      ///< where: its lane,
    double insert_pos = 0.0;      ///< [m] its front bumper's lane position,
    double insert_speed = 0.0;    ///< [m/s] its speed
    bool joined = false;          ///< SUMO inserted it and it is in the lockstep
    ros::Publisher departure_pub; ///< latched coopdrive/Departure once it joined
  };

  /// The AV as SUMO gets it: its scenario.yaml depart lane and place, its URDF's body, its colour.
  sumo::EgoSpec egoSpec(const map::AvSpec& s) const {
    sumo::EgoSpec e;
    e.id = s.id;
    e.route = s.route;
    e.depart_lane = s.depart_lane;
    // SUMO places a vehicle by its front bumper: the AV's reference point at depart_pos.
    e.depart_pos = std::min(s.depart_pos + geometry_.front_offset, departLaneLength(s));
    if (s.depart_pos_mode == map::AvSpec::DepartPos::kBase) e.depart_pos_word = "base";
    e.depart_speed = s.depart_speed;
    e.length = geometry_.length;
    e.width = geometry_.width;
    e.front_offset = geometry_.front_offset;
    e.color = sumo::avColor(map::avIndex(scenario_, s.id));  // the scenario's order: av i gets colour i
    return e;
  }

  const std::string& departLane(const map::AvSpec& s) const {
    return map_->edge(s.route.front()).lanes.at(static_cast<std::size_t>(s.depart_lane));
  }
  double departLaneLength(const map::AvSpec& s) const { return map_->lane(departLane(s)).length; }

  /// depart_pos `free`: each AV whose depart comes by `t` [s] and is not handed to
  /// SUMO yet goes to the middle of its depart lane's longest free stretch
  /// (sumo::freeDepartPos) once there is one; SUMO inserts it there in the step to t.
  void addFree(double t) {
    for (const map::AvSpec& s : scenario_.avs) {
      Av& a = avs_.at(s.id);
      if (a.added || s.depart_pos_mode != map::AvSpec::DepartPos::kFree || t + 1e-9 < s.depart) continue;
      const std::optional<double> front = sumo::freeDepartPos(session_->laneOccupants(departLane(s)), departLaneLength(s),
                                                              geometry_.length, session_->egoMinGap());
      if (!front) continue;  // no room on the lane now: again at the next step (insertion_timeout)
      sumo::EgoSpec e = egoSpec(s);
      e.depart_pos = *front;
      session_->addEgo(e);
      a.added = true;
    }
  }

  /// Where SUMO inserted the AVs that are new in the network since the last call:
  /// their lane, front bumper position and speed then.
  void noteInserted() {
    for (auto& [id, a] : avs_)
      if (!a.joined && !a.inserted && session_->hasVehicle(id)) {
        std::tie(a.insert_lane, a.insert_pos) = session_->lanePosition(id);
        a.insert_speed = session_->vehicleSpeed(id);
        a.inserted = true;
      }
  }

  /// The AVs SUMO has inserted join the lockstep at `t` [s]: their surroundings
  /// subscribed, their departure published (their plant starts there). An AV
  /// still waiting insertion_timeout after its depart fails the run.
  void joinInserted(double t) {
    noteInserted();
    for (const map::AvSpec& spec : scenario_.avs) {
      Av& a = avs_.at(spec.id);
      if (a.joined) continue;
      if (!a.inserted) {
        if (t > spec.depart + insertion_timeout_ + 1e-9)
          throw std::runtime_error("SUMO has not inserted '" + spec.id + "' " + std::to_string(insertion_timeout_) +
                                   " s after its depart (" + std::to_string(spec.depart) +
                                   " s): its depart position stays blocked (sumo_bridge.yaml insertion_timeout; "
                                   "depart_pos: free lets SUMO choose the position)");
        continue;
      }
      session_->subscribeSurroundings(spec.id, sensor_range_);
      const std::string& lane = a.insert_lane;
      const double pos = a.insert_pos;
      coopdrive::Departure d;
      d.header.stamp = ros::Time(t);
      d.header.frame_id = "map";
      // The plant's reference point: a given depart_pos exactly (SUMO was asked for
      // the front bumper front_offset ahead of it), else front_offset behind the
      // front bumper SUMO placed. On the first edge, so lane position = route s.
      d.s = spec.depart_pos_mode == map::AvSpec::DepartPos::kGiven ? spec.depart_pos
                                                                  : std::max(0.0, pos - geometry_.front_offset);
      if (pos < geometry_.front_offset - 1e-6)  // cannot happen with base / free / a given depart_pos
        ROS_WARN("sumo_bridge: %s entered with its front %.2f m into its lane: its plant starts at the lane's start",
                 spec.id.c_str(), pos);
      d.speed = a.insert_speed;
      d.lane = lane;
      a.departure_pub.publish(d);
      a.joined = true;
      joined_now_ = true;
      lockstep_->join(spec.id);
      judge_->kpi().departed(spec.id, spec.depart, t);
      if (t > spec.depart + scenario_.step_length + 1e-9)
        ROS_WARN("sumo_bridge: %s entered at t=%.1f s, %.1f s after its depart (no room before)", spec.id.c_str(), t,
                 t - spec.depart);
      else
        ROS_INFO("sumo_bridge: %s entered at t=%.1f s on %s at %.1f m", spec.id.c_str(), t, lane.c_str(), pos);
    }
  }

  /// Real-time pacing: waits (spinning, so nothing queues up) until `sim_time`
  /// [s] of wall time since `wall0` have passed; returns at once when off.
  /// (real_time_factor stays measured over the whole run, SUMO's start included.)
  void paceTo(double sim_time, std::chrono::steady_clock::time_point wall0) {
    for (;;) {
      const double wait =
          pacer_.waitBefore(sim_time, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
      if (wait <= 0.0 || !ros::ok()) return;
      ros::spinOnce();
      std::this_thread::sleep_for(std::chrono::duration<double>(std::min(wait, 0.005)));
    }
  }

  /// A SUMO warning that dropped or moved demand fails the run with SUMO's text (issue 11).
  void checkDemand() { checkDemand(session_->demandWarnings()); }
  void checkDemand(const std::vector<std::string>& w) {
    if (w.empty()) return;
    std::string text = w.front();
    if (w.size() > 1) text += " (and " + std::to_string(w.size() - 1) + " more)";
    throw std::runtime_error("the scenario's demand is broken: SUMO: " + text + " (all in " + out_dir_ +
                             "/sumo_messages.log)");
  }

  void startSumo() {
    sumo::SessionParams p;
    p.binary = gui_ ? "sumo-gui" : "sumo";
    p.config_file = scenario_.sumo_config;
    p.step_length = scenario_.step_length;
    p.seed = scenario_.seed;
    p.port = traci_port_;
    p.extra_args = {"--fcd-output", (fs::path(out_dir_) / "fcd.xml").string(), "--quit-on-end", "true"};
    if (scenario_.warmup > 0.0) {  // fcd.xml from the warm-up's end: the run's world (Bologna: 360 MB otherwise)
      std::ostringstream w;
      w.precision(17);
      w << scenario_.begin + scenario_.warmup;
      p.extra_args.insert(p.extra_args.end(), {"--device.fcd.begin", w.str()});
    }
    p.error_log = (fs::path(out_dir_) / "sumo_messages.log").string();
    if (gui_) p.extra_args.insert(p.extra_args.end(), {"--start", "true", "--window-size", kGuiWindow});
    // Whatever the scenario's .sumocfg and additional files write (tripinfo,
    // logs, detectors) goes into the run folder, never next to the scenario.
    const sumo::RunFiles files = sumo::redirectOutputs(scenario_.sumo_config, out_dir_, {"fcd-output", "error-log"});
    p.extra_args.insert(p.extra_args.end(), files.args.begin(), files.args.end());
    std::vector<eval::KpiRecorder::RedirectedFile> redirected;
    for (const sumo::RedirectedOutput& o : files.outputs) redirected.push_back({o.source, o.what, o.from, o.to});
    judge_->kpi().setSumoOutputs(std::move(redirected));
    std::vector<std::string> adds = files.additional_files;
    const auto& progs = map_->signalPrograms();
    has_tls_ = !progs.empty();
    if (has_tls_) {
      const std::string add = (fs::path(out_dir_) / "tls_output.add.xml").string();
      std::ofstream f(add);
      f << "<additional>\n";
      for (const auto& [id, prog] : progs)
        f << "  <timedEvent type=\"SaveTLSStates\" source=\"" << id << "\" dest=\"tls_states.xml\"/>\n";
      f << "</additional>\n";
      adds.push_back(add);
    }
    // On SUMO's command line --additional-files replaces the .sumocfg's list:
    // the scenario's own additional files (vTypes, detectors, programs) go first.
    if (!adds.empty()) {
      std::string list;
      for (const std::string& a : adds) list += (list.empty() ? "" : ",") + a;
      p.extra_args.insert(p.extra_args.end(), {"--additional-files", list});
    }
    session_ = std::make_unique<sumo::SumoSession>(p);
    for (auto& [id, a] : avs_)
      judge_->openLog(id, std::make_unique<std::ofstream>(fs::path(out_dir_) / (id + "_log.csv")));
    // The warm-up: the city alone, at SUMO's own speed.
    if (scenario_.warmup > 0.0) {
      const auto w0 = std::chrono::steady_clock::now();
      session_->runUntil(session_->time() + scenario_.warmup);
      checkDemand();
      ROS_INFO("sumo_bridge: warm-up of %.0f s simulated in %.1f s, SUMO at t=%.1f s", scenario_.warmup,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count(), session_->time());
    }
    // ROS time 0 is two steps on: the AVs of depart 0 inserted, their subscriptions filled.
    const double t0 = session_->time() + 2.0 * scenario_.step_length;
    for (const map::AvSpec& s : scenario_.avs) {
      lockstep_->hold(s.id);
      if (s.depart_pos_mode == map::AvSpec::DepartPos::kFree) continue;  // handed over at its depart (addFree)
      sumo::EgoSpec e = egoSpec(s);
      if (s.depart > 0.0) e.depart_time = t0 + s.depart;
      session_->addEgo(e);
      avs_.at(s.id).added = true;
    }
    addFree(0.0);
    session_->step();  // inserts the AVs of depart 0 (when there is room)
    noteInserted();
    session_->step();  // the step before ROS time 0 (the AVs stay where SUMO put them)
    checkDemand();
    sumo_t0_ = session_->time();
    joinInserted(0.0);
    if (gui_) {
      const std::string& first = scenario_.avs.front().id;
      try {
        session_->trackInGui(first, kGuiZoom);
      } catch (const std::exception& e) {  // a view by another name: the run goes on untracked
        ROS_WARN("sumo_bridge: sumo-gui cannot follow %s: %s", first.c_str(), e.what());
      }
    }
  }

  void publishWorld(double t) {
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(t);
    clock_pub_.publish(c);
    // The step: the signals and the AVs in the world at t, in one message that the
    // RSU, the channel and the AVs' decision layers join by stamp (docs/architecture.md §2.3).
    coopdrive::SimStep step;
    step.header.stamp = ros::Time(t);
    last_signals_.clear();
    for (const sumo::SignalInfo& s : session_->signals()) {
      last_signals_[s.id] = s.state;
      coopdrive::SignalState m;
      m.header.stamp = ros::Time(t);
      m.id = s.id;
      m.state = s.state;
      m.phase = s.phase;
      m.next_switch = s.next_switch - sumo_t0_;
      step.signals.push_back(m);
    }
    std::map<std::string, coopdrive::ObjectList> lists;
    for (const map::AvSpec& spec : scenario_.avs) {  // scenario order: the channel's sender order
      Av& a = avs_.at(spec.id);
      if (a.arrived || !a.joined) continue;  // out of the network: its stack gets no (more) objects
      coopdrive::ObjectList& ol = lists[spec.id];
      ol.header.stamp = ros::Time(t);
      ol.header.frame_id = "map";
      bool placed = false;
      for (const sumo::VehicleInfo& v : session_->surroundings(spec.id, true)) {
        if (v.id == spec.id) {  // the AV itself: where SUMO has it at t (the channel's position)
          step.avs.push_back(spec.id);
          step.x.push_back(v.x);
          step.y.push_back(v.y);
          placed = true;
          continue;
        }
        coopdrive::Object o;
        o.id = v.id;
        o.x = v.x;
        o.y = v.y;
        o.yaw = v.yaw;
        o.speed = v.speed;
        o.accel = v.accel;
        o.length = v.length;
        o.width = v.width;
        o.lane_id = v.lane_id;
        o.turn_signal = static_cast<uint8_t>(v.turn_signal);  // Object::SIGNAL_NONE / LEFT / RIGHT
        double d = 0.0;
        o.s = a.route->path->centreLine().project({v.x, v.y}, &d);
        o.d = d;
        ol.objects.push_back(o);
      }
      if (!placed) {  // not in its own context subscription (cannot happen for an AV SUMO has): radio unknown
        step.avs.push_back(spec.id);
        step.x.push_back(std::numeric_limits<double>::quiet_NaN());
        step.y.push_back(std::numeric_limits<double>::quiet_NaN());
      }
    }
    step_pub_.publish(step);
    if (signal_pub_.getNumSubscribers() > 0)  // for tools and bags (the stack reads /sumo/step)
      for (const coopdrive::SignalState& m : step.signals) signal_pub_.publish(m);
    for (auto& [id, ol] : lists) {
      Av& a = avs_.at(id);
      a.last_objects = ol;
      a.objects_pub.publish(ol);
    }
    if (marker_pub_.getNumSubscribers() > 0) publishMarkers(t);
  }

  /// Every AV's surrounding vehicles as one marker array (each vehicle once, the
  /// AVs themselves left out: RViz draws them from their URDF).
  void publishMarkers(double t) {
    std::map<std::string, const coopdrive::Object*> seen;
    for (const auto& [id, a] : avs_)
      if (!a.arrived)
        for (const auto& o : a.last_objects.objects)
          if (!avs_.count(o.id)) seen.emplace(o.id, &o);
    visualization_msgs::MarkerArray ma;
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    ma.markers.push_back(clear);
    int n = 0;
    for (const auto& [oid, op] : seen) {
      const coopdrive::Object& o = *op;
      visualization_msgs::Marker m;
      m.header.stamp = ros::Time(t);
      m.header.frame_id = "map";
      m.ns = "objects";
      m.id = n++;
      m.type = visualization_msgs::Marker::CUBE;
      m.pose.position.x = o.x;
      m.pose.position.y = o.y;
      m.pose.position.z = 0.75;
      m.pose.orientation.z = std::sin(0.5 * o.yaw);
      m.pose.orientation.w = std::cos(0.5 * o.yaw);
      m.scale.x = o.length;
      m.scale.y = o.width;
      m.scale.z = 1.5;
      m.color.b = 1.0;
      m.color.a = 0.8;
      ma.markers.push_back(m);
    }
    marker_pub_.publish(ma);
  }

  void waitForStates(double target, double t) {
    const auto start = std::chrono::steady_clock::now();
    // The first step also waits for every AV's stack to start: with many AVs on a
    // few cores that takes longer than one step may, so lockstep_timeout per AV then.
    // So does the step an AV joins at (a later depart: its stack answers for the first time).
    const double limit = t == 0.0 || joined_now_ ? timeout_ * static_cast<double>(avs_.size()) : timeout_;
    auto last_pub = start;
    for (;;) {
      ros::spinOnce();
      // An arrived AV is out of the world: not waited for. The step's trajectory(t) is
      // waited for too (it came before vehicle_state(t + dt) in the AV's chain, but on
      // another connection): the KPIs count every planning cycle, at start-up as well
      // (a latched trajectory published before this subscription connected).
      const std::string no_traj = trajectoriesMissing(t);
      if (lockstep_->ready(target) && no_traj.empty()) return;
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - start).count() > limit) {
        std::string missing;
        for (const std::string& id : lockstep_->missing(target)) missing += " " + id;
        throw std::runtime_error("lockstep timeout: " +
                                 (missing.empty() ? std::string() : "no vehicle_state for t=" + std::to_string(target) +
                                                                        " from" + missing + "; ") +
                                 (no_traj.empty() ? std::string() : "no trajectory for t=" + std::to_string(t) +
                                                                        " from" + no_traj + "; ") +
                                 "within " + std::to_string(limit) + " s (a node died or hangs)");
      }
      if (std::chrono::duration<double>(now - last_pub).count() > republish_) {
        publishWorld(t);  // a late subscriber gets the step again (nodes ignore duplicates)
        last_pub = now;
      }
      if (!ros::ok()) throw std::runtime_error("ROS shut down during the run");
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
  }

  /// The AVs in the world whose trajectory of step t has not come (" av1 av3"; empty: none).
  std::string trajectoriesMissing(double t) const {
    std::string out;
    for (const auto& [id, a] : avs_)
      if (a.joined && !a.arrived && a.last_traj < t - 1e-6) out += " " + id;
    return out;
  }

  /// The AV's step for the judge: plain structs from the last messages.
  void record(const std::string& id, Av& a, const coopdrive::VehicleState& s) {
    eval::AvStep in;
    in.t = s.header.stamp.toSec();
    in.x = s.x;
    in.y = s.y;
    in.yaw = s.yaw;
    in.speed = s.speed;
    in.long_accel = s.long_accel;
    in.lat_accel = s.lat_accel;
    in.solve_ms = a.last_solve_ms;
    in.plan_source = a.last_source;
    if (a.request) {
      const coopdrive::OcpRequest& r = *a.request;
      eval::RequestSeen q;
      q.lane_change_state = r.lane_change_state;
      q.route_lane = r.route_lane;
      q.target_lane = r.target_lane;
      q.speed_source = r.speed_source;
      q.gap_preceding = r.gap_preceding;
      q.gap_following = r.gap_following;
      q.desired_speed = r.desired_speed;
      q.aglosa_speed = r.aglosa_speed;
      q.merge_speed = r.merge_speed;
      q.gap_index = r.gap_index;
      in.request = q;
    }
    if (a.manoeuvre) {
      const coopdrive::Manoeuvre& m = *a.manoeuvre;
      in.manoeuvre = eval::ManoeuvreSeen{m.state, m.transition, m.condition, m.lam_status, m.events,
                                         static_cast<int>(m.threats.size())};
    }
    if (a.platoon) {
      const coopdrive::PlatoonStatus& p = *a.platoon;
      eval::PlatoonSeen ps;
      ps.platooning = p.platooning;
      ps.distance = p.distance;
      ps.role = p.role;
      ps.predecessor = p.predecessor;
      ps.last_transition = p.last_transition;
      ps.headway_target = p.headway_target;
      ps.time_headway = p.time_headway;
      ps.speed = p.speed;
      ps.predecessor_fresh = p.predecessor_fresh;
      in.platoon = ps;
    }
    for (const coopdrive::Object& o : a.last_objects.objects)
      in.objects.push_back({o.id, o.x, o.y, o.s, o.d, o.speed, o.length});
    const eval::AvStepResult r = judge_->step(id, in, last_signals_);
    a.last_s = r.s;
    if (r.unknown_route_lane)
      ROS_ERROR_THROTTLE(1.0, "sumo_bridge: %s follows lane '%s', which is not on its route", id.c_str(),
                         a.request->route_lane.c_str());
    if (r.red_lights > 0) ROS_ERROR("sumo_bridge: %s passed a red light at t=%.1f", id.c_str(), in.t);
    if (!r.arrived) return;
    a.arrived = true;
    lockstep_->retire(id);
    if (a.spec.arrival_pos >= 0.0)
      ROS_INFO("sumo_bridge: %s arrived at t=%.1f s, front %.2f m %s its arrival point%s", id.c_str(), in.t,
               std::abs(r.destination_error), r.destination_error >= 0.0 ? "past" : "before",
               r.standing_arrival ? "" : " (overshot, not standing)");
  }

  /// Every vehicle near an AV as SUMO placed it (the AVs too), for the contact check.
  std::vector<eval::Footprint> footprints() const {
    std::vector<eval::Footprint> out;
    std::set<std::string> seen;
    for (const auto& [id, a] : avs_) {
      if (a.arrived || !session_->hasVehicle(id)) continue;
      for (const sumo::VehicleInfo& v : session_->surroundings(id, true))
        if (seen.insert(v.id).second)
          out.push_back({v.id, v.x + 0.5 * v.length * std::cos(v.yaw), v.y + 0.5 * v.length * std::sin(v.yaw), v.yaw,
                         v.length, v.width});
    }
    return out;
  }

  /// The scripted events whose trigger has come, each once (before SUMO steps
  /// from t): a vehicle that is not in the network then fails the run.
  void fireEvents(double t) {
    for (std::size_t i = 0; i < scenario_.events.size(); ++i) {
      if (event_fired_[i]) continue;
      const map::ScenarioEvent& ev = scenario_.events[i];
      bool due = false;
      std::string why;
      if (ev.trigger == map::ScenarioEvent::Trigger::kTime) {
        due = t + 1e-9 >= ev.at;
        why = "t >= " + std::to_string(ev.at) + " s";
      } else {
        const Av& a = avs_.at(ev.av);
        due = a.state && a.last_s >= ev.distance;
        why = ev.av + " at s = " + std::to_string(a.last_s) + " m >= " + std::to_string(ev.distance) + " m";
      }
      if (!due) continue;
      event_fired_[i] = true;
      const std::string what = "scenario.yaml events[" + std::to_string(i) + "] (" + ev.actionName() + " on '" +
                               ev.vehicle + "', " + why + ")";
      if (!session_->hasVehicle(ev.vehicle))
        throw std::runtime_error(what + ": vehicle '" + ev.vehicle +
                                 "' is not in the SUMO network at its trigger (not departed yet, or arrived): the "
                                 "scenario cannot do what it scripts");
      switch (ev.action) {
        case map::ScenarioEvent::Action::kStop:
        case map::ScenarioEvent::Action::kSpeed:
          session_->changeSpeed(ev.vehicle, ev.speed, ev.decel);
          break;
        case map::ScenarioEvent::Action::kLane:
          session_->changeLane(ev.vehicle, ev.lane_index, ev.duration);
          break;
        case map::ScenarioEvent::Action::kResume:
          session_->resumeVehicle(ev.vehicle);
          break;
        case map::ScenarioEvent::Action::kSignal:
          session_->setTurnSignal(ev.vehicle, ev.left, ev.duration);
          break;
        case map::ScenarioEvent::Action::kReckless:
          session_->driveReckless(ev.vehicle, ev.speed);
          break;
      }
      judge_->kpi().event(static_cast<int>(i), t, ev.vehicle, ev.actionName());
      ROS_INFO("sumo_bridge: event %zu fired at t=%.2f s: %s", i, t, what.c_str());
    }
  }

  void finishOutputs() {
    const fs::path dir(out_dir_);
    judge_->finish();  // an arrival point never reached: where it ended; the CSV logs closed
    if (!has_tls_ || !fs::exists(dir / "tls_states.xml")) std::ofstream(dir / "tls_states.xml") << "<tlsStates/>\n";
    try {
      judge_->kpi().write((dir / "kpi.json").string());
    } catch (const std::exception& e) {
      ROS_ERROR("sumo_bridge: %s", e.what());
    }
  }

  ros::NodeHandle nh_;
  map::Scenario scenario_;
  std::shared_ptr<const map::HdMap> map_;
  std::unique_ptr<sumo::SumoSession> session_;
  std::unique_ptr<eval::RunRecorder> judge_;
  std::unique_ptr<eval::Lockstep> lockstep_;
  std::map<std::string, Av> avs_;
  ros::Publisher clock_pub_, signal_pub_, step_pub_, marker_pub_;
  std::string out_dir_;
  bool gui_ = false, has_tls_ = false;
  int traci_port_ = -1;  // TraCI TCP port: the number of the run's V2X block
  sumo::RealTimePacer pacer_{false};
  std::chrono::steady_clock::time_point constructed_ = std::chrono::steady_clock::now();
  double launch_age_at_start_ = -1.0;  ///< [s] roslaunch's age when the bridge was constructed (< 0: unknown)
  double sensor_range_ = 0, timeout_ = 0, republish_ = 0, sumo_t0_ = 0, insertion_timeout_ = 0;
  bool joined_now_ = false;  ///< an AV joined at the step being waited for
  model::VehicleGeometry geometry_;
  std::map<std::string, std::string> last_signals_;
  std::vector<bool> event_fired_;
};

}  // namespace nodes
}  // namespace coopdrive

int main(int argc, char** argv) {
  ros::init(argc, argv, "sumo_bridge");
  ros::NodeHandle nh, pnh("~");
  int rc = 1;
  try {
    coopdrive::nodes::SumoBridgeRos bridge(nh, pnh);
    rc = bridge.run();
  } catch (const std::exception& e) {
    return coopdrive::nodes::failAtStart("sumo_bridge", e);
  }
  ros::shutdown();
  return rc;
}
