# The tactical decision's reformulation of the OCP (D3.3 3.1.3).
Header header
float64 desired_speed    # [m/s] v_des of eq. 13
string speed_source      # which candidate won: speed_limit | headway | lateral_comfort | ...
float64 speed_limit      # [m/s] candidate values, 0 = no candidate
float64 headway_speed    # [m/s]
float64 comfort_speed    # [m/s]
string reference_lane    # SUMO lane id the OCP follows
float64 aglosa_speed     # [m/s] the AGLOSA zone's advised speed, 0 = none
float64 stop_speed       # [m/s] the stop-point profile's speed, 0 = no stop point
float64 stop_s           # [m] hard stop point on the reference path (the planner's s bound), <= 0 = none
float64 stop_until       # [s] simulation time: stop_s binds the plan until then only (a red's latest end, SPaT maxEndTime); 0 = throughout
float64 merge_speed      # [m/s] merging speed of a lane change (the gap's follower), 0 = none
float64 platoon_speed    # [m/s] platoon speed (the platoon logic), 0 = none
bool advice_rejected     # the AGLOSA speed conflicted with the safe distance to the vehicle ahead
# Lane change (D3.3 3.1.3.1). The OCP follows the route variant that starts on
# route_lane (map::HdMap::laneRoute of the AV's route), or, when
# transition_length > 0, common::lateralTransition onto it from transition_s
# (its s) where the ego was transition_offset from its centre line (left > 0).
string route_lane
float64 transition_s       # [m]
float64 transition_offset  # [m]
float64 transition_length  # [m], 0 = none
string lane_change_state   # idle | merging | changing | aborting | done | failed
string target_lane         # the LAM's target lane, empty = none
int32 gap_index            # chosen gap, 0 = the frontmost on the target lane, -1 = none
string gap_preceding       # its vehicles' ids, empty = open end
string gap_following
float64 gap_cost
