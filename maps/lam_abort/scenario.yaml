# maps/lam_abort (D3.3 3.1.3.1 / 3.2.1 T15: a lane change aborted): maps/lam_lane_change (av1 on
# the right lane of in_W, 500 m before J1's stop line, L1, L2, L3 at 12 m/s on the left lane, a LAM
# in_W_0 -> in_W_1 from 400 m before the line, threshold 150 m) plus one event: when av1 (its centre)
# reaches s = 370.0 m - early in its change into the gap L2-L3, which runs 11.4-15.7 s in
# lam_lane_change (estimated, see README) - L2, the gap's leader, brakes at 7 m/s^2 to 3 m/s and stays. The gap
# ahead of av1 collapses: the change must be aborted (back to in_W_0).
# Made by coopdrive make-scenario lane-change.
name: lam_abort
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
  lam:
    - {signal: J1, ingress_lane: in_W_0, target_lane: in_W_1, trigger_distance: 400.0, threshold_distance: 150.0}
events:
  - {when: {av: av1, distance: 370.0}, vehicle: L2, speed: {speed: 3.0, decel: 7.0}}
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [lam_accepted, lane_change]}
