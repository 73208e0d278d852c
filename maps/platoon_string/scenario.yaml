# maps/platoon_string (D3.3 3.1.3.3; docs/platoon.md): 4 AVs, 45 m apart,
# of a straight one-lane road (1600 m, 14 m/s), behind a pace car. They form one platoon (av1 leads,
# following the pace car at the usual headway) and close to 1.5 s; at t = 50 s the pace car slows
# 14 -> 8 m/s: the leader's speed step, which only the platoon carries back (string stability).
# Made by coopdrive make-scenario platoon.
name: platoon_string
sumo_config: road.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 120.0                   # [s]
avs:
  - id: av1
    route: [e1]
    depart_lane: 0
    depart_pos: 145.0
    depart_speed: 14.0            # [m/s] at the limit: no one is a slower car to overtake
    arrival_pos: -1
    platoon: {capable: true, desire: true}
  - id: av2
    route: [e1]
    depart_lane: 0
    depart_pos: 100.0
    depart_speed: 14.0            # [m/s] at the limit: no one is a slower car to overtake
    arrival_pos: -1
    platoon: {capable: true, desire: true}
  - id: av3
    route: [e1]
    depart_lane: 0
    depart_pos: 55.0
    depart_speed: 14.0            # [m/s] at the limit: no one is a slower car to overtake
    arrival_pos: -1
    platoon: {capable: true, desire: true}
  - id: av4
    route: [e1]
    depart_lane: 0
    depart_pos: 10.0
    depart_speed: 14.0            # [m/s] at the limit: no one is a slower car to overtake
    arrival_pos: -1
    platoon: {capable: true, desire: true}
events:
  - {at: 50.0, vehicle: pace, speed: {speed: 8.0, decel: 3.0}}
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [platoon], av2: [platoon], av3: [platoon], av4: [platoon]}
