# maps/red_light: the aglosa_intersection network without any advice. av1 arrives at J1 on
# red (green for it from t = 57 s): it stops 0.5-5 m before the line and goes on green.
name: red_light
sumo_config: aglosa.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 120.0                   # [s]
avs:
  - id: av1
    route: [in_W, out_E]
    depart_lane: 0
    depart_pos: 189.6             # [m] 500 m before the stop line
    depart_speed: 13.89           # [m/s]
    arrival_pos: -1
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [arrive]}
