#pragma once
// The world model both decision layers read (the tactical decision and the
// DMM, D3.3 2.2 / 3.2.1 "Data extraction"): given the AV's route variants, its
// state, the objects, the signals and the V2X advice of one cycle, it answers
// "what is where". One function per question; ROS-free (nodes copy their
// messages into the plain structs below).

// STL
#include <atomic>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <mutex>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "coopdrive/map/hd_map.hpp"
#include "coopdrive/map/path_lanes.hpp"
#include "coopdrive/world/perception.hpp"
#include "coopdrive/v2x/messages.hpp"

namespace coopdrive {
namespace world {

/// The AV's route variants by the lane they start on (a lane change follows
/// another one); built on first use.
class RouteVariants {
 public:
  RouteVariants(std::shared_ptr<const map::HdMap> m, std::vector<std::string> edges, double resolution,
                int smoothing);
  /// The route from `lane_id` on: its path starts on that lane.
  /// @throws std::invalid_argument if the lane is not on the route, or the route cannot go on
  ///         from it (no connection of its own lane on: the map's path would run on another lane).
  const map::Route& lane(const std::string& lane_id);
  /// The variant exists (the lane is on the route and carries it on to its end).
  bool carries(const std::string& lane_id);
  /// The lanes of that variant's path and those that join it (map::PathLanes).
  const map::PathLanes& pathLanes(const std::string& lane_id, double max_join_length);
  const map::HdMap& hdMap() const { return *map_; }
  const std::vector<std::string>& edges() const { return edges_; }
  double resolution() const { return resolution_; }

 private:
  std::shared_ptr<const map::HdMap> map_;
  std::vector<std::string> edges_;
  double resolution_;
  int smoothing_;
  // Built on first use. One RouteVariants serves every node of an AV's process (the
  // nodelets of launch/av.launch, on the manager's threads): the caches under a lock.
  // std::map keeps references valid across insertions, so what lane() / pathLanes()
  // return stays valid without it.
  std::mutex mutex_;
  std::map<std::string, map::Route> cache_;
  std::map<std::string, std::string> refused_;  ///< lanes without a variant, and why
  std::map<std::string, map::PathLanes> paths_;
};

/// A point on a route: arc length and offset from its centre line (left > 0).
struct Frenet {
  double s = 0.0, d = 0.0;  ///< [m]
};
Frenet project(const map::Route& r, double x, double y);
/// The route's lane at arc length s (the last one beyond its end).
std::string laneAt(const map::Route& r, double s);
/// The first stop line at or beyond arc length s.
const map::StopLine* nextStopLine(const map::Route& r, double s);

/// The ego of one cycle.
struct Ego {
  double t = 0.0;           ///< [s]
  double x = 0.0, y = 0.0;  ///< [m] centre of gravity, map frame
  double speed = 0.0;       ///< [m/s]
};

/// A road user around the ego (SUMO's subscription stands for the sensors).
struct Object {
  std::string id;
  double x = 0.0, y = 0.0;  ///< [m] centre, map frame
  double speed = 0.0;       ///< [m/s]
  double accel = 0.0;       ///< [m/s^2]
  double length = 0.0;      ///< [m]
  std::string lane;         ///< SUMO lane
  double width = 0.0;       ///< [m]
  enum class Signal : std::uint8_t { kNone = 0, kLeft = 1, kRight = 2 };
  Signal turn_signal = Signal::kNone;  ///< its blinker: a lane-change intention
};

/// A light's state string (SUMO characters) with the time it was observed.
struct SignalObservation {
  std::string state;
  double stamp = 0.0;  ///< [s]
};

/// A GLOSA advice (3.2.2.1) as received.
struct GlosaAdvice {
  std::string intersection_id, ingress_lane;
  std::string egress_lane;  ///< the connection's (the SPaT of its signal group); "" = the lane's as a whole
  std::vector<std::string> egress_lanes;  ///< every connection its signal group controls (as received)
  v2x::SignalPhase phase = v2x::SignalPhase::kUnknown;
  double min_end_time = 0.0, likely_end_time = 0.0, max_end_time = 0.0;  ///< [s] simulation time
  double confidence = 0.0;
  std::vector<std::pair<std::pair<double, double>, double>> zones;  ///< [from, to) upstream of the line [m] -> speed
  double stamp = 0.0;  ///< [s]
  std::string signer;  ///< the certificate that signed it, "<name> <HashedId8>" ("": unsigned, security off)
  bool reported = false;  ///< already reported as misbehaviour (WorldModel)
};

/// An advice that contradicts the light the ego sees, not explained by the advice's timing
/// (issue 22): the light has shown its phase for advice_timeout before the advice's generation.
/// Reported with the certificate that signed it: a signature proves who sent it, not that it
/// is true.
struct Misbehaviour {
  double t = 0.0;             ///< [s] when found (the ego's clock)
  double advice_stamp = 0.0;  ///< [s] the advice's generation
  std::string intersection_id, ingress_lane, signer;
  std::string reason;         ///< "phase": another phase than the light's; "red_over": a red's latest end past while red
  v2x::SignalPhase advised = v2x::SignalPhase::kUnknown, seen = v2x::SignalPhase::kUnknown;
};

/// A LAM (3.2.2.1) as received.
struct LaneAdvice {
  std::string intersection_id, ingress_lane, target_lane;
  double trigger_distance = 0.0, threshold_distance = 0.0;  ///< [m] upstream of the stop line
  double stamp = 0.0;  ///< [s]
};

struct WorldParams {
  double advice_timeout = 0.0;   ///< [s] advice and light observations older than this are absent
  double lane_half_width = 0.0;  ///< [m] |d| within which a vehicle is on a lane
  double max_join_length = 0.0;  ///< [m] map::PathLanes
  map::FoeParams foe;            ///< junction foes (map::PathLanes::yieldPoint)
  double ego_length = 0.0;       ///< [m]
  double ego_width = 0.0;        ///< [m]
  double front_offset = 0.0;     ///< [m] centre of gravity to front bumper
  double pass_clearance = 0.0;   ///< [m] during a lane change, a vehicle on the other lane that the planned
                                 ///< path passes with this lateral clearance (bodies) is beside it, not ahead
};

/// A lane change's lateral transition on the route it follows
/// (common::lateralTransition): from offset d0 at s_start to 0 over length.
struct LateralPlan {
  double s_start = 0.0, d0 = 0.0, length = 0.0;  ///< [m]
};

/// The next signalised stop line on a route with what the car knows of it.
struct StopLineView {
  const map::StopLine* line = nullptr;  ///< null = none ahead
  double to_front = 0.0;                ///< [m] from the front bumper to the line (< 0: over it)
  bool seen = false;                    ///< the light was observed within advice_timeout
  v2x::SignalPhase phase = v2x::SignalPhase::kUnknown;  ///< as observed (kUnknown if not seen)
  const GlosaAdvice* advice = nullptr;  ///< fresh advice for this line's ingress lane and signal, or null
};

/// A vehicle on one lane's route relative to the ego: who leads, who follows.
struct LaneNeighbour {
  const Object* object = nullptr;  ///< null = none within range
  double s = 0.0;                  ///< [m] its centre on that route
  double gap = std::numeric_limits<double>::infinity();  ///< [m] bumper to bumper (>= 0 when apart)
  double ttc = std::numeric_limits<double>::infinity();  ///< [s] gap / closing speed, inf if not closing
};
struct LaneTraffic {
  LaneNeighbour leader, follower;
};

/// What a LAM asks of the ego this cycle.
struct LamView {
  const LaneAdvice* advice = nullptr;   ///< null: none for the ego's ingress lane within its trigger distance
  const map::StopLine* line = nullptr;  ///< the stop line it is for
  double to_line = 0.0;                 ///< [m] ego centre to that line
  double to_threshold = 0.0;            ///< [m] to_line - threshold_distance
  std::string invalid;                  ///< non-empty: why the target lane cannot be taken (not on the edge, does not carry the route)
};

/// The projections of one cycle (the ego and each object on each route
/// variant, computed on first use), shared by the world models of one AV that
/// see the same cycle: in an AV's process (its nodelet manager) the DMM and the
/// tactical decision read one projection per cycle, not one each. A model joins
/// the cycle another one started when its ego and objects are the same (same
/// stamp and content); else it starts its own. Thread-safe.
class ProjectionCache {
 public:
  struct Projection {
    Frenet ego;
    std::vector<std::optional<Frenet>> objects;
  };
  struct Cycle {
    Ego ego;
    std::vector<Object> objects;
    std::mutex mutex;  ///< guards proj (filled on first use)
    std::map<std::string, Projection> proj;
  };
  /// The cycle of `ego` and `objects`: a recent one with the same, or a new one.
  std::shared_ptr<Cycle> cycle(const Ego& ego, const std::vector<Object>& objects);
  std::uint64_t started() const { return started_; }  ///< cycles begun
  std::uint64_t joined() const { return joined_; }    ///< cycles a second model took as they were
  static constexpr std::size_t kKept = 4;             ///< recent cycles one can join

 private:
  std::mutex mutex_;
  std::deque<std::shared_ptr<Cycle>> recent_;  ///< newest last
  std::atomic<std::uint64_t> started_{0}, joined_{0};
};

/// One cycle's world. Projections are computed once per route variant and
/// cycle (and, given a ProjectionCache, once for every model of the AV that
/// shares it); the asynchronous streams (signals, advice) keep their latest.
class WorldModel {
 public:
  WorldModel(std::shared_ptr<RouteVariants> variants, const WorldParams& params,
             std::shared_ptr<ProjectionCache> shared = nullptr);

  void observeSignal(const std::string& tl, const SignalObservation& s);
  /// Keeps the last kGlosaKept advices per ingress lane: a forged one
  /// arriving after the genuine one must not push it out (nextSignal picks
  /// the newest that agrees with the light).
  void receiveGlosa(const GlosaAdvice& a) {
    auto& kept = glosa_[a.ingress_lane];
    kept.push_back(a);
    while (kept.size() > kGlosaKept) kept.pop_front();
  }
  static constexpr std::size_t kGlosaKept = 16;  // per ingress lane: 4 SPATEMs of up to 4 connections
  void receiveLam(const LaneAdvice& a) { lam_[a.ingress_lane] = a; }
  /// Starts a cycle: the ego and the objects of one stamp (non-finite objects dropped).
  void update(const Ego& ego, std::vector<Object> objects);

  const Ego& ego() const { return ego_; }
  const std::vector<Object>& objects() const { return objects_; }
  RouteVariants& variants() { return *variants_; }
  const WorldParams& params() const { return p_; }

  /// The route that starts on `lane` (a variant of the AV's route).
  const map::Route& route(const std::string& lane) { return variants_->lane(lane); }
  /// The ego on that route.
  Frenet egoOn(const std::string& lane);
  /// Object i on that route.
  Frenet objectOn(std::size_t i, const std::string& lane);

  /// The objects in the path of the route that starts on `lane`, as the
  /// speed decision takes them: on the lane (|d| <= lane_half_width), on a
  /// lane joining the path ahead (at the join, less its distance to it), or
  /// a junction foe to yield to (a standing obstacle at the junction's
  /// entry). `between`: the ego is between `lane` and `other_lane` (a change
  /// or its abort), so vehicles on either lane count as in its lane, except a
  /// vehicle on the other lane that the planned transition `plan` passes
  /// beside with pass_clearance (a change pulling out around a standing car).
  /// One entry per objects() entry, in its order.
  std::vector<RouteObject> pathObjects(const std::string& lane, const std::string& other_lane = "",
                                                 bool between = false, const LateralPlan* plan = nullptr);
  /// Leader and follower of the ego on the route of `lane` (|d| <= lane_half_width), within `range`.
  LaneTraffic laneTraffic(const std::string& lane, double range);

  /// The next signalised stop line on the route of `lane`, its light and advice.
  /// The newest fresh advice that agrees with the light seen: one that
  /// contradicts it (another phase; a red whose latest end is already past
  /// while the light is still red; stamped more than advice_timeout after the
  /// ego's clock) is not used, spoofed or stale (issue 11); a cycle whose
  /// newest advice is such is counted in inconsistentAdvice().
  StopLineView nextSignal(const std::string& lane);
  /// How many nextSignal() calls set aside the newest advice as contradicting the light.
  std::uint64_t inconsistentAdvice() const { return inconsistent_advice_; }
  /// Misbehaviour found by nextSignal() since the last call, each advice once (then cleared).
  std::vector<Misbehaviour> takeMisbehaviour() { return std::exchange(misbehaviour_, {}); }
  std::uint64_t misbehaviourCount() const { return misbehaviour_count_; }
  /// The tactical's view of that line (StopLineInput): a light not
  /// seen counts as red; the advice's green start is planned robustly
  /// (infra::plannedGreenStart). front_crossed_on_green is left false (the
  /// tactical's CrossingMemory sets it). Null if no line is ahead.
  std::optional<StopLineInput> stopLineInput(const std::string& lane) { return stopLineInput(nextSignal(lane)); }
  /// The same from a nextSignal() answer already at hand.
  std::optional<StopLineInput> stopLineInput(const StopLineView& v) const;

  /// A fresh LAM for the ego's current ingress lane on the route of `lane`
  /// whose stop line is next and within its trigger distance.
  LamView laneAdvice(const std::string& lane);

  /// Distance from the ego's front bumper to arrival_pos on the route's last
  /// edge (SUMO's arrivalPos: the front position along that edge), along the
  /// route of `lane`; nullopt if arrival_pos < 0.
  std::optional<double> destinationDistance(const std::string& lane, double arrival_pos);

 private:
  using Projection = ProjectionCache::Projection;
  /// The lane's projection of this cycle; the caller holds cycle_->mutex.
  Projection& projection(const std::string& lane);

  std::shared_ptr<RouteVariants> variants_;
  WorldParams p_;
  std::shared_ptr<ProjectionCache> shared_;  ///< null: projections of its own
  Ego ego_;
  std::vector<Object> objects_;
  std::shared_ptr<ProjectionCache::Cycle> cycle_;  ///< this cycle's projections (shared or its own)
  std::map<std::string, SignalObservation> signals_;
  std::map<std::string, std::deque<GlosaAdvice>> glosa_;  ///< oldest first
  std::map<std::string, LaneAdvice> lam_;
  std::uint64_t inconsistent_advice_ = 0;
  std::map<std::string, std::vector<double>> phase_since_;  ///< per light, per link: [s] since when it shows its phase
  std::vector<Misbehaviour> misbehaviour_;                  ///< not yet taken (at most kMisbehaviourKept)
  std::uint64_t misbehaviour_count_ = 0;
  static constexpr std::size_t kMisbehaviourKept = 1000;
};

}  // namespace world
}  // namespace coopdrive
