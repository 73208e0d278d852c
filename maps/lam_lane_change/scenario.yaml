# maps/lam_lane_change (D3.3 fig. 10 / 11): av1 on the right lane of in_W, 500 m
# before J1's stop line, three cars on the left lane (lam.rou.xml). The RSU's
# LAM asks for the left lane from 400 m before the line on; the change must be
# done before the threshold, 150 m before the line. J1 is the AGLOSA junction
# (red for in_W until t = 57 s); no AGLOSA here: only the lane change is tested.
name: lam_lane_change
sumo_config: lam.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 45.0                    # [s]
avs:
  - id: av1
    route: [in_W, out_E]
    depart_lane: 0
    depart_pos: 189.6             # [m] 500 m before the stop line
    depart_speed: 12.0            # [m/s]
    arrival_pos: -1
infrastructure:
  signals: [J1]
  broadcast_rate: 10.0            # [Hz]
  lam:
    - {signal: J1, ingress_lane: in_W_0, target_lane: in_W_1, trigger_distance: 400.0, threshold_distance: 150.0}
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [lam_accepted, lane_change]}
