# fleet_three: 3 AVs on the Bologna network (maps/bologna_acosta, its real demand and signals),
# written by coopdrive make-scenario fleet --avs 3 --seed 1 --min-length 300 --max-length 500 --per-route 1
# --depart-speed 8 --duration 90 --warmup 300. Each AV drives a route of the background demand
# (how many demand vehicles take it in brackets) without a lane change, all handed to SUMO at
# t = 0 (after the warm-up: the morning peak is flowing) on distinct first edges.
name: fleet_three
sumo_config: fleet.sumocfg
step_length: 0.1                  # [s]
seed: 1
warmup: 300.0                     # [s] the city alone first, at SUMO speed
duration: 90.0                   # [s]
avs:
  - id: av1                       # 488 m (782 demand vehicles)
    route: ["72[0]", "72[1]", "69", "161"]
    depart_lane: 1
    depart_pos: 30.0              # [m]
    depart_speed: 8.00            # [m/s]
    arrival_pos: -1
  - id: av2                       # 447 m (744 demand vehicles)
    route: ["113", "209"]
    depart_lane: 1
    depart_pos: 30.0              # [m]
    depart_speed: 8.00            # [m/s]
    arrival_pos: -1
  - id: av3                       # 481 m (413 demand vehicles)
    route: ["43[1]", "201", "201c", "204a[0]", "204b[0]"]
    depart_lane: 1
    depart_pos: 30.0              # [m]
    depart_speed: 8.00            # [m/s]
    arrival_pos: -1
infrastructure:
  signals: all
  broadcast_rate: 10.0            # [Hz]
  aglosa:
    zone_bounds: [0, 50, 100, 150, 200, 250, 300]  # [m] upstream of the stop line
    min_speed: 5.0                # [m/s]; below it: no advice
