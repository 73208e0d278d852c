#pragma once
// The platoon logic (D3.3 sections 1-2, 3.1.3.2, 3.1.3.3, figs. 14, 15): one
// ROS-free library every automated vehicle uses, whatever its decision layer.
// Per cycle it takes what the ego knows of the other cooperative vehicles
// (their CAMs and platoon messages, and where the ego's sensors see them) and
// runs the four state machines of fig. 14:
//   platooning  NOT_IN_PLATOON -> FORMING -> IN_PLATOON -> LEAVING -> NOT_IN_PLATOON
//   message     CAM_ONLY / PLATOON_NO_TRAJECTORY / PLATOON_WITH_TRAJECTORY
//   distance    NORMAL / CLOSE / GAP
//   followers   who follows whom: the ego's predecessor and follower, members
// and returns the time-headway target and the platoon speed candidate for the
// tactical arbitration (3.1.3.2). docs/platoon.md says how the AVs agree.

// STL
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace coopdrive {
namespace platoon {

enum class PlatooningState : std::uint8_t { kNotInPlatoon = 0, kForming = 1, kInPlatoon = 2, kLeaving = 3 };
enum class MessageState : std::uint8_t { kCamOnly = 0, kPlatoonNoTrajectory = 1, kPlatoonWithTrajectory = 2 };
enum class DistanceState : std::uint8_t { kNormal = 0, kClose = 1, kGap = 2 };
/// The role as broadcast (v2x::PlatoonMessage::role): 0 none, 1 leader, 2 follower, 3 joiner, 4 leaver.
enum class Role : std::uint8_t { kNone = 0, kLeader = 1, kFollower = 2, kJoiner = 3, kLeaver = 4 };
const char* toString(PlatooningState s);  ///< NOT_IN_PLATOON | FORMING | IN_PLATOON | LEAVING
const char* toString(MessageState s);     ///< CAM_ONLY | PLATOON_NO_TRAJECTORY | PLATOON_WITH_TRAJECTORY
const char* toString(DistanceState s);    ///< NORMAL | CLOSE | GAP
const char* toString(Role r);             ///< NONE | LEADER | FOLLOWER | JOINER | LEAVER

/// Parameters (config/platoon.yaml, units there). validate() throws
/// std::invalid_argument naming the field.
struct Params {
  double min_common_route = 0.0;     ///< [m] route shared ahead to form (> 0)
  double leave_common_route = 0.0;   ///< [m] below this shared route ahead the follower leaves (>= 0, < min_common_route)
  double max_form_gap = 0.0;         ///< [m] bumper gap to the predecessor to start forming (> 0)
  double max_speed_difference = 0.0; ///< [m/s] |v_pred - v_ego| to start forming (> 0)
  double normal_headway = 0.0;       ///< [s] NORMAL: the usual safe time headway (> 0; = tactical.yaml speed.time_headway)
  double close_headway = 0.0;        ///< [s] CLOSE: 1.5 urban (> 0, < normal_headway)
  double gap_headway = 0.0;          ///< [s] GAP: 3.0 (> normal_headway)
  double standstill_gap = 0.0;       ///< [m] bumper gap at standstill on top of the headway (>= 0)
  double headway_gain = 0.0;         ///< [1/s] platoon speed per metre of spacing error (> 0)
  double max_brake = 0.0;            ///< [m/s^2] the CLOSE / GAP speed profile never asks more deceleration (> 0), D3.3: 3
  double brake_horizon = 0.0;        ///< [s] T_c: the candidate is >= ego_speed - max_brake * T_c (> 0)
  double max_catch_up = 0.0;         ///< [m/s] a follower closes at most this much faster than its predecessor (> 0)
  double leader_wait_speed = 0.0;    ///< [m/s] at most this much below its limit a member drives while its follower, held by the limit, closes (>= 0)
  /// [m/s^2] the wait changes at most this fast (> 0): it lets a follower held to the limit close over
  /// tens of seconds, it does not answer a follower's transient (a braking wave) within seconds.
  double leader_wait_rate = 0.0;
  double leader_wait_gain = 0.0;     ///< [1/s] the wait per metre its follower is behind its spacing (> 0)
  double platoon_headroom = 0.0;     ///< [m/s] a member drives this far below its limit per member behind it (>= 0)
  double leader_wait_start = 0.0;    ///< [m] the wait starts when the follower is this far behind its spacing (> leader_wait_stop)
  double leader_wait_stop = 0.0;     ///< [m] ... and ends within this of it (>= 0)
  double close_tolerance = 0.0;      ///< [s] |headway - target| within which the spacing is "reached" (> 0)
  double cam_timeout = 0.0;          ///< [s] a peer whose CAM is older is gone (> 0)
  double message_timeout = 0.0;      ///< [s] a predecessor's platoon message older -> NORMAL distance (> 0)
  double lost_timeout = 0.0;         ///< [s] ... older still -> LEAVING (>= message_timeout)
  double forming_timeout = 0.0;      ///< [s] FORMING without the predecessor's acceptance this long -> NOT_IN_PLATOON (> 0)
  double leaving_time = 0.0;         ///< [s] LEAVING lasts this long, then NOT_IN_PLATOON (> 0)
  double gap_hold_time = 0.0;        ///< [s] GAP is kept this long after the vehicle it was opened for merged or gave up (>= 0)
  /// [s] after leaving a predecessor (or a FORMING timeout with it) the ego does not form with it again
  /// for this long, unless it left because the routes diverged and they share min_common_route again (>= 0)
  double rejoin_hold = 0.0;
  double trajectory_lookahead = 0.0; ///< [s] the predecessor's planned speed this far ahead is the feed-forward (>= 0)
  void validate() const;
};
Params loadParams(const std::string& yaml_path);  ///< @throws naming the file and the missing / bad key

/// A point of a planned trajectory as a platoon message carries it.
struct TrajectorySample {
  double t = 0.0;      ///< [s] absolute simulation time
  double speed = 0.0;  ///< [m/s]
};

/// Another cooperative vehicle as the ego knows it this cycle: its messages
/// (as received) and, if its sensors see it, where it is relative to the ego.
struct Peer {
  std::string id;
  // --- its CAM (status) ---
  double cam_age = std::numeric_limits<double>::infinity();  ///< [s] now - its last CAM's timestamp
  bool capable = false, desire = false;
  double speed = 0.0, accel = 0.0;  ///< [m/s], [m/s^2] from its CAM
  // --- geometry, from the ego's world model ---
  bool same_lane = false;     ///< on the ego's lane now
  /// [m] bumper-to-bumper gap along the ego's route: > 0 ahead of the ego
  /// (its rear to the ego's front), < 0 behind (minus its front to the ego's
  /// rear); NaN if not seen / not on the route.
  double gap = std::numeric_limits<double>::quiet_NaN();
  double common_route = 0.0;  ///< [m] route ahead the two share (from here)
  /// Another vehicle (seen by the sensors) is between the ego and it on the ego's lane: no forming
  /// with it (the nearest vehicle ahead is someone else, whose CAM may not have arrived yet).
  bool others_between = false;
  // --- its platoon message (platoon_age = inf: none received) ---
  double platoon_age = std::numeric_limits<double>::infinity();  ///< [s]
  std::string platoon_id;     ///< empty: not in a platoon
  Role role = Role::kNone;
  std::uint8_t position = 0;  ///< its index in the platoon, leader 0
  std::string predecessor;    ///< whom it follows (empty: none)
  std::string follower;       ///< who follows it (empty: none)
  DistanceState distance = DistanceState::kNormal;
  std::vector<TrajectorySample> trajectory;  ///< its planned speed profile, empty = none sent
};

/// A vehicle that needs to change into the ego's lane ahead of the ego
/// (its turn signal in SUMO, or a lane-change intention in its CAM).
struct Merger {
  std::string id;
  double gap = 0.0;       ///< [m] along the ego's route, from the ego's front to its front (> 0: it may be beside the ego)
  bool in_lane = false;   ///< already in the ego's lane (between ego and predecessor)
};

/// One cycle's input.
struct Input {
  double now = 0.0;            ///< [s] simulation time
  std::string ego_id;
  double ego_speed = 0.0;      ///< [m/s]
  double speed_limit = 0.0;    ///< [m/s] where the ego is
  bool capable = false;        ///< the ego can platoon (scenario / vehicle)
  bool desire = false;         ///< the ego wants to platoon (tactical: scenario and route)
  bool has_trajectory = false; ///< the ego has a planned trajectory to send (PLATOON_WITH_TRAJECTORY)
  std::vector<Peer> peers;
  std::vector<Merger> mergers; ///< vehicles changing / changed into the ego's lane ahead, nearest first
};

/// One cycle's output: the states (msg/PlatoonStatus.msg) and what the
/// tactical and the sender use.
struct Output {
  PlatooningState platooning = PlatooningState::kNotInPlatoon;
  MessageState message = MessageState::kCamOnly;
  DistanceState distance = DistanceState::kNormal;
  Role role = Role::kNone;          ///< broadcast role (JOINER while forming, LEAVER while leaving)
  std::string platoon_id;           ///< the leader's id; empty = none
  std::uint8_t position = 0;
  std::string predecessor, follower;///< ego's (empty = none)
  std::vector<std::string> members; ///< the platoon in order, leader first, as known
  double headway_target = 0.0;      ///< [s] the time headway to the predecessor the tactical keeps
  /// [m/s] the platoon speed candidate (3.1.3.2), 0 = none: a follower in
  /// FORMING / IN_PLATOON with CLOSE / GAP distance and fresh messages; the
  /// leader while a follower still closes (limit - leader_wait_speed).
  double speed = 0.0;
  /// The platoon speed stands for the headway rule to this vehicle (the
  /// tactical drops its own headway candidate to it); empty = none.
  std::string speed_for;
  bool predecessor_fresh = false;   ///< its platoon message is within message_timeout
  bool used_trajectory = false;     ///< the feed-forward came from its planned trajectory
  double time_headway = std::numeric_limits<double>::quiet_NaN();  ///< [s] measured to the predecessor
  std::string last_transition;      ///< e.g. "FORMING->IN_PLATOON: accepted by av1", for logs and the CSV
  /// [s] `now` of the cycle last_transition was written (NaN: none yet); several changes in one cycle are
  /// joined with "; ".
  double last_transition_time = std::numeric_limits<double>::quiet_NaN();
  /// A follower's spacing headway (gap - standstill_gap) / ego_speed is within close_tolerance of headway_target.
  bool spacing_reached = false;
};

class PlatoonLogic {
 public:
  /// @throws std::invalid_argument from p.validate()
  explicit PlatoonLogic(const Params& p);
  /// One cycle (docs/platoon.md). Never throws: bad peers / mergers are
  /// ignored, a non-finite `now` keeps the states and withdraws the speed.
  Output step(const Input& in);
  const Output& last() const { return out_; }

 private:
  struct Cycle;  // this cycle's view of the peers (platoon.cpp)
  void runCycle(const Input& in);
  void stepNotInPlatoon(Cycle& c);
  void stepForming(Cycle& c);
  void stepInPlatoon(Cycle& c);
  void stepLeaving(Cycle& c);
  void manageFollower(Cycle& c);
  void updateDistance(Cycle& c);
  void computeSpeeds(Cycle& c);
  void enter(Cycle& c, PlatooningState to, const std::string& why);
  void leave(Cycle& c, const std::string& why, bool routes_diverged);

  /// The time headway target of a distance state (NORMAL / CLOSE / GAP).
  double headwayOf(DistanceState d) const;

  Params p_;
  Output out_;
  double state_since_ = 0.0;   ///< [s] when `platooning` last changed
  double gap_clear_since_ = -1.0;  ///< [s] when the merger the GAP is open for was last gone (gap_clearing_)
  bool gap_clearing_ = false;  ///< the GAP's merger is gone, gap_hold_time runs
  std::string gap_for_;        ///< the merger the GAP is open for
  std::string left_;           ///< the predecessor last left / that did not accept (held off, docs/platoon.md)
  bool left_for_route_ = false;///< left_ was left because the routes diverged
  double left_until_ = 0.0;    ///< [s] no re-forming with left_ before this
  /// [s] stamps of the predecessor's / follower's last platoon message (now - platoon_age), kept while
  /// the peer is missing from the input, so "lost" is measured from the message, not the CAM.
  double pred_msg_time_ = 0.0, follower_msg_time_ = 0.0;
  double wait_ = 0.0;          ///< [m/s] the wait applied (rate-limited towards its target)
  bool waiting_ = false;       ///< waiting for its follower (leader_wait_start / _stop hysteresis)
  double wait_time_ = -1.0;    ///< [s] when wait_ was last updated (< 0: never)
};

}  // namespace platoon
}  // namespace coopdrive
