# The DMM's feasible manoeuvre for one cycle (D3.3 3.2.1, fig. 19); the
# tactical decision follows it. Stamp = the world's (VehicleState / ObjectList).
Header header
uint8 LANE_KEEP=0
uint8 DISTANCE_KEEP=1
uint8 STOP_AND_GO=2
uint8 LEFT_LANE_CHANGE=3
uint8 RIGHT_LANE_CHANGE=4
uint8 DESTINATION=5
uint8 state
uint8 previous_state
uint8 transition          # T1..T19 fired this cycle, 0 = none
uint8 condition           # its numbered condition (1..3), 0 = none
string route_lane         # the lane whose route variant the ego keeps (the origin during a change)
string target_lane        # LEFT/RIGHT_LANE_CHANGE: the lane changed to; empty otherwise
bool abort                # LEFT/RIGHT change aborted this cycle (T15/T19 condition 2): back to route_lane
# DISTANCE_KEEP / STOP_AND_GO: the obstacle (empty = none, e.g. a red light)
string obstacle_id
float64 obstacle_gap      # [m] bumper gap
float64 obstacle_speed    # [m/s]
float64 keep_distance     # [m] the distance-keep threshold at the ego speed
# STOP_AND_GO behind a static obstacle / DESTINATION: where the ego's front
# bumper stops, as a distance from it now [m]; < 0 = no stop point from the DMM
float64 stop_distance
# The LAM of 3.2.2.1
uint8 LAM_NONE=0
uint8 LAM_PENDING=1       # requested; no safe gap yet, retried every cycle
uint8 LAM_ACCEPTED=2      # T12 / T16 fired for it
uint8 LAM_REFUSED=3       # the threshold came with no safe gap: refused for good
uint8 LAM_DONE=4
uint8 LAM_ABORTED=5
uint8 lam_status
string lam_target_lane
string events             # the World Model Events SET this cycle, '|'-separated (for logs)
Threat[] threats
