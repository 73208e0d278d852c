# maps/priority_yield: an unsignalised priority junction J. av1 comes from the side road
# (side_in, priority 1) and turns right onto main_out; two cars on the main road
# (priority 3) reach J at about the same time. The net's right of way
# (<request response>) says av1's link yields: av1 must let both pass first.
name: priority_yield
sumo_config: yield.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 90.0                    # [s]
avs:
  - id: av1
    route: [side_in, main_out]
    depart_lane: 0
    depart_pos: 60.0              # [m] ~230 m before J
    depart_speed: 10.0            # [m/s]
    arrival_pos: -1
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [arrive]}
