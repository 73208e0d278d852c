# Tactical decision (D3.3 3.1.3): speed candidates.
speed:
  max_lateral_accel: 2.0     # [m/s^2] lateral comfort (3.1.3.2)
  curvature_lookahead: 80.0  # [m] curvature ahead that limits the speed
  curvature_step: 2.0        # [m] sampling of the look-ahead
  comfort_decel: 1.0         # [m/s^2] a curve at distance d allows sqrt(v_c^2 + 2 a d)
  time_headway: 1.8          # [s] to the vehicle ahead (kept >= 1.0 s, the test's floor)
  standstill_gap: 4.0        # [m]
  headway_gain: 0.3          # [1/s] speed per metre of gap error
  lane_half_width: 1.6       # [m] |d| within which a vehicle is in the ego lane
  front_range: 150.0         # [m] vehicles farther ahead are ignored
  stop_decel: 2.0            # [m/s^2] stop-point speed profile sqrt(2 a d)
  max_stop_decel: 4.0        # [m/s^2] an amber light is run when stopping needs more
  stop_margin: 1.5           # [m] the front bumper stops this far before the line
  green_margin: 0.5          # [s] no stop point when green starts this long before arrival
  advice_timeout: 1.0        # [s] GLOSA advice older than this is treated as absent
  glosa_arrival_margin: 1.0  # [s] inside an AGLOSA zone the ego aims at the line this long after green starts
