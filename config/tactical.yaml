# Tactical decision (D3.3 3.1.3): speed candidates. Lateral comfort, the stop profile's
# deceleration and the braking jerk are vehicle.yaml's limits (beside this file), the planner's too.
speed:
  curvature_lookahead: 80.0  # [m] curvature ahead that limits the speed
  curvature_step: 2.0        # [m] sampling of the look-ahead
  comfort_decel: 1.0         # [m/s^2] a curve at distance d allows sqrt(v_c^2 + 2 a d)
  time_headway: 1.8          # [s] to the vehicle ahead (kept >= 1.0 s, the test's floor)
  standstill_gap: 4.0        # [m]
  headway_gain: 0.3          # [1/s] speed per metre of gap error
  lane_half_width: 1.6       # [m] |d| within which a vehicle is on a lane (the ego's, the target of a change, the world model's)
  front_range: 150.0         # [m] vehicles farther ahead are ignored
  max_stop_decel: 4.0        # [m/s^2] an amber light is run when stopping needs more (the braking built up at vehicle.yaml limits.jerk)
  stop_margin: 1.5           # [m] the front bumper stops this far before the line
  advice_timeout: 1.0        # [s] GLOSA advice older than this is treated as absent
  glosa_arrival_margin: 1.0  # [s] inside an AGLOSA zone the ego aims at the line this long after green starts
  red_end_margin: 0.5        # [s] a red's stop point binds the plan until this long after its latest end (SPaT maxEndTime)
  leader_decel: 4.0          # [m/s^2] safe distance: were the vehicle ahead to brake this hard now ...
  follow_stop_decel: 3.0     # [m/s^2] ... and standing behind it needs more than this, a hard stop point there

# Gap analysis and lane change (D3.3 3.1.3.1, fig. 10/11).
lane_change:
  range_ahead: 150.0         # [m] target-lane vehicles this far ahead are considered
  range_behind: 100.0        # [m] ... and this far behind
  standstill_gap: 5.0        # [m] bumper gap on top of the headways (>= dmm.yaml gap_min: the fitting position is a gap the DMM calls safe)
  start_headway_front: 1.2   # [s] to the gap's preceding vehicle, to start the change
  start_headway_rear: 1.2    # [s] of the gap's following vehicle, to start the change
  w_distance: 0.05           # [1/m] gap cost per metre the ego must move to fit in
  w_speed: 0.2               # [s/m] gap cost per m/s of speed difference to the gap
  w_headway: 1.0             # [s] gap cost per 1/s of inverse slack time
  switch_margin: 0.2         # [-] another gap must be 20 % cheaper ...
  switch_time: 1.0           # [s] ... for this long before the choice changes
  merge_gain: 0.2            # [1/s] merging speed per metre to the gap's fitting position
  fit_margin: 3.0            # [m] that position lies this far inside the gap's window
  duration: 5.0              # [s] lateral transition (3.2 m: peak a_lat 5.77 d / T^2 = 0.74 m/s^2 at constant speed; 4 s gave 2.4-2.6 m/s^2 closed loop when the ego accelerated through it)
  transition_lat_accel: 1.0  # [m/s^2] the speed along a transition keeps its peak lateral acceleration below this
  min_transition_speed: 2.4  # [m/s] transition length = max(v, this) * duration (12 m from standstill: pulls out around a car standing 8 m ahead)
  done_offset: 0.3           # [m] done when this close to the target lane's centre

# The AV's path as a sequence of SUMO lanes (map::PathLanes).
path:
  max_join_length: 150.0     # [m] a lane whose successors reach the path within this is a joining lane
  foe_min_speed: 1.0         # [m/s] a junction foe slower than this (waiting) is not yielded to
  foe_range: 60.0            # [m] junction foes count when the junction is at most this far ahead
  pass_clearance: 0.4        # [m] a lane change passes a vehicle on the lane it leaves (a standing car) with this lateral clearance, else it is ahead
  foe_yield_time: 6.0        # [s] critical gap: a priority vehicle reaching the junction before the ego + this is yielded to (HCM: ~6.2 s minor right turn)

# The platoon logic's inputs and outputs in the tactical (the logic's own parameters: config/platoon.yaml).
platoon:
  merge_margin: 10.0         # [m] a vehicle blinking towards the ego's lane up to this far beyond the predecessor's rear is a merger (GAP opens for it)
  trajectory_samples: 20     # [-] planned speed samples a platoon message carries (<= 50)
  route_ahead_edges: 16      # [-] route edges a CAM carries (<= 16)
