# The platoon logic (D3.3 3.1.3.2, 3.1.3.3; docs/platoon.md), one per AV.
# The whole file is read by coopdrive::platoon::loadParams: every key at the
# top level (no section), key = the field of platoon::Params; a missing key
# fails at start naming it, validate() names a value out of range.

# --- forming / leaving (followers state machine)
min_common_route: 300.0      # [m] route shared ahead with the vehicle in front to start forming (> 0)
leave_common_route: 50.0     # [m] a follower sharing less route ahead with its predecessor leaves (>= 0, < min_common_route)
max_form_gap: 150.0          # [m] bumper gap to the vehicle in front to start forming (> 0)
max_speed_difference: 5.0    # [m/s] |v_front - v_ego| to start forming (> 0)

# --- distance state machine: time headway targets (fig. 15)
normal_headway: 1.8          # [s] NORMAL: the usual safe headway (= tactical.yaml speed.time_headway)
close_headway: 1.5           # [s] CLOSE: urban platoon headway, D3.3: 1.5 with 3 m/s^2 braking (> 0, < normal_headway)
gap_headway: 3.0             # [s] GAP: opened for a vehicle changing in, D3.3: 3.0 (> normal_headway)
standstill_gap: 4.0          # [m] the platoon spacing is max(standstill_gap, headway * v) (docs/platoon.md)

# --- platoon speed candidate (3.1.3.2)
headway_gain: 0.3            # [1/s] speed per metre of spacing error (> 0)
max_brake: 3.0               # [m/s^2] the CLOSE / GAP profile never asks more deceleration, D3.3: 3 (> 0)
brake_horizon: 1.0           # [s] T_c: candidate >= ego_speed - max_brake * T_c (> 0)
max_catch_up: 5.0            # [m/s] a follower closes at most this much faster than its predecessor's feed-forward (> 0)
trajectory_lookahead: 0.5    # [s] the predecessor's planned speed this far ahead is the feed-forward (>= 0)
leader_wait_rate: 2.0        # [m/s^2] the wait changes at most this fast: it does not answer a braking wave's transient (> 0)
leader_wait_speed: 5.0       # [m/s] a member drives up to this much below its limit while its follower, held by the limit, is behind its spacing (>= 0)
leader_wait_gain: 0.3        # [1/s] ... by this much per metre it is behind (> 0)
platoon_headroom: 0.3        # [m/s] a member drives this far below its limit per member behind it: a follower held by the same limit can still close a small error (>= 0)
leader_wait_start: 10.0      # [m] the wait starts when the follower is this far behind its spacing: closing from afar, not a braking wave's transient (> leader_wait_stop)
leader_wait_stop: 1.0        # [m] ... and ends within this of it (>= 0)
close_tolerance: 0.1         # [s] |spacing headway - target| within which the spacing is reached (> 0)

# --- timing
cam_timeout: 1.0             # [s] a peer whose CAM is older is ignored (> 0). A platoon peer (capable and with
                             #     the desire) sends CAMs at 10 Hz (v2x.yaml cam.min_interval_s) whether in a
                             #     platoon or seeking one: this outlasts several lost CAMs plus latency
                             #     (platoon_lossy: 100 +- 20 ms). 2.5 s made platoon_string form late (flaky)
message_timeout: 0.5         # [s] predecessor's platoon message older -> NORMAL distance, no platoon speed (> 0)
lost_timeout: 3.0            # [s] ... older than this -> LEAVING; a follower's -> dropped (>= message_timeout)
forming_timeout: 10.0        # [s] FORMING without the predecessor's acceptance this long -> NOT_IN_PLATOON (> 0)
leaving_time: 2.0            # [s] LEAVING lasts this long, then NOT_IN_PLATOON (> 0)
gap_hold_time: 2.0           # [s] GAP kept this long after its merger merged and left the gap, or gave up (>= 0)
rejoin_hold: 5.0             # [s] no forming again with the vehicle just left / not answering for this long (>= 0)
