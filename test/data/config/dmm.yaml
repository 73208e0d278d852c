# HMETC Decision Making Module (D3.3 3.2.1, fig. 16-20; LAM flow 3.2.2.1).
# Every key is required (dmm::loadDmmParams names a missing one). See docs/dmm.md.
dmm:
  # --- obstacle-related events (the own-lane leader, OLV)
  cruise_speed: 36.1         # [m/s] cap of the ego set speed v_set = min(speed_limit, cruise_speed) (130 km/h)
  static_speed: 0.5          # [m/s] an OLV slower than this is a static obstacle
  obstacle_range: 150.0      # [m] an OLV farther ahead is no obstacle (the tactical's front_range)
  slower_margin: 2.0         # [m/s] SLOWER_OBSTACLE iff v_olv < v_set - slower_margin
  faster_margin: 0.5         # [m/s] FASTER_OBSTACLE iff v_olv >= v_set - faster_margin (< slower_margin: hysteresis)
  keep_standstill: 10.0      # [m] keep_distance = keep_standstill + keep_time_gap * v_ego
  keep_time_gap: 3.0         # [s] (> the tactical's 1.8 s headway: a followed vehicle stays inside it)
  # --- gap check of fig. 20 (to start a change)
  gap_min: 5.0               # [m] bumper gap to LV / FV on top of the time gaps
  gap_time_front: 1.2        # [s] LV gap >= gap_min + gap_time_front * v_ego
  gap_time_rear: 1.2         # [s] FV gap >= gap_min + gap_time_rear * v_FV
  gap_ttc_min: 4.0           # [s] a closing LV / FV: gap / closing speed >= gap_ttc_min
  olv_gap_min: 5.0           # [m] gap to the OLV needed to pull out (<= stop_standoff)
  # --- lane-change progress (T15 / T19)
  abort_decel: 4.0           # [m/s^2] the LV braking harder (accel <= -abort_decel) aborts
  abort_gap_min: 2.0         # [m] abort if a gap < abort_gap_min + abort_gap_time * v (<= gap_min)
  abort_gap_time: 0.6        # [s] (half the start time gaps: no abort right after a start)
  done_offset: 0.3           # [m] completed when |offset from the target lane centre| < done_offset
  return_margin: 10.0        # [m] the overtaken vehicle this far behind (as the right FV) to return right
  change_timeout: 20.0       # [s] a change still running after this ends: completed if across the boundary, else aborted
  retry_after_abort: 3.0     # [s] no new change this long after an abort
  # --- stop and go, signals, destination
  stop_standoff: 8.0         # [m] S&G stop point this far behind a static OLV (>= 5; room to pull out around it: a 12 m transition from standstill passes it with 0.7 m to spare)
  stop_line_range: 100.0     # [m] a signalised stop line within this is being approached
  queue_range: 250.0         # [m] a static OLV before a signalised line this near is queued at it (no overtake), not broken down
  destination_min: 20.0      # [m] destination near iff d < max(destination_min, v^2 / (2 destination_decel)) + margin
  destination_decel: 1.5     # [m/s^2] comfortable deceleration to the arrival point
  destination_margin: 5.0    # [m]
  # --- object threat list
  threat_ttc: 4.0            # [s] REASON_TTC iff gap / closing speed < threat_ttc
  threat_distance: 5.0       # [m] REASON_DISTANCE iff gap < threat_distance + threat_time_gap * v_ego
  threat_time_gap: 0.5       # [s]
