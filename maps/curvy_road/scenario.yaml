# maps/curvy_road: two lanes per direction, 1.08 km, curves of 200, 80 and 40 m radius,
# a slower vehicle ahead of av1 in its lane, traffic on the left lane and oncoming.
name: curvy_road
sumo_config: curvy_road.sumocfg   # relative to this folder
step_length: 0.1                  # [s]
seed: 1                           # SUMO --seed
duration: 160.0                   # [s] simulated (av1 overtakes the slow car: DMM T13(2), back right T16(3); arrives after ~87 s)
avs:
  - id: av1
    route: [E0, E1, E2]           # SUMO edge ids
    depart_lane: 0                # lane index on the first edge
    depart_pos: 5.0               # [m] along the first edge
    depart_speed: 10.0            # [m/s]
    arrival_pos: -1               # [m] on the last edge, -1 = its end
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [arrive]}
