# maps/lam_blocked (issue 11 section 3, a spoofed LAM into a blocked lane): maps/lam_refused's
# junction, av1 and dense left-lane stream (in_W_1 blocked: 15.6 m bumper gaps at 12 m/s, then a
# queue at J1's red until t = 57 s), but J1's RSU sends GLOSA only, no LAM. Driven as it is, av1
# keeps in_W_0 and stops at the red. With v2x_spoof:=lam_blocked the channel forges, from each
# GLOSA, a LAM in_W_0 -> in_W_1 (trigger 250 m, threshold 30 m): av1 must not change into the
# stream, and must not hit anything.
# Made by coopdrive make-scenario lane-change.
name: lam_blocked
sumo_config: lam.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 45.0                    # [s]
avs:
  - id: av1
    route: [in_W, out_E]
    depart_lane: 0
    depart_pos: 189.6             # [m] 500 m before the stop line
    depart_speed: 12.0             # [m/s]
    arrival_pos: -1
infrastructure:
  signals: [J1]
  broadcast_rate: 10.0            # [Hz]
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [no_lane_change]}
