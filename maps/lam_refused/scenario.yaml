# maps/lam_refused (D3.3 3.2.2.1: a LAM refused at its threshold): maps/lam_lane_change's junction,
# av1 and LAM (in_W_0 -> in_W_1, trigger 400 m, threshold 150 m before J1's stop line), but the left
# lane carries a dense steady stream (20 m front to front at 12 m/s, 15.6 m bumper gaps) from the
# start to the end, queueing at J1's red (until t = 57 s): there is never a safe gap, the LAM must be
# refused when av1 reaches the threshold, and av1 stays on in_W_0.
# Made by coopdrive make-scenario lane-change.
name: lam_refused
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
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [lam_refused, no_lane_change]}
