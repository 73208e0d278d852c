# maps/lam_aglosa (D3.3 fig. 25: lane change and AGLOSA at one junction): maps/lam_lane_change's
# av1, cars and LAM (in_W_0 -> in_W_1, trigger 400 m, threshold 150 m before J1's stop line) with
# maps/aglosa_intersection's AGLOSA zones for J1 (red for in_W until t = 57 s): av1 must change
# into the gap L2-L3 and follow the AGLOSA advice of its new lane to pass J1 on green.
# Made by coopdrive make-scenario lane-change.
name: lam_aglosa
sumo_config: lam.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 110.0                   # [s]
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
  aglosa:
    zone_bounds: [0, 50, 100, 150, 200, 250, 300]  # [m] upstream of the stop line
    min_speed: 5.0                # [m/s]; below it: no advice
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [lam_accepted, lane_change, arrive]}
