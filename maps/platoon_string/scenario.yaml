# maps/platoon_string (D3.3 3.1.3.3; docs/platoon.md): 4 AVs, 45 m apart, on the right lane
# of a straight two-lane road: e1 (1400 m, 14 m/s) then e2 (8 m/s). They form one platoon
# (av1 leads) and close to 1.5 s on e1; at e2 the leader's speed steps 14 -> 8 m/s while the
# followers are still on e1: the platoon alone carries the step back (string stability).
# Made by scripts/make_platoon_scenarios.py.
name: platoon_string
sumo_config: road.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 150.0                   # [s]
avs:
  - id: av1
    route: [e1, e2]
    depart_lane: 0
    depart_pos: 145.0
    depart_speed: 10.0            # [m/s]
    arrival_pos: -1
    platoon: {capable: true, desire: true}
  - id: av2
    route: [e1, e2]
    depart_lane: 0
    depart_pos: 100.0
    depart_speed: 10.0            # [m/s]
    arrival_pos: -1
    platoon: {capable: true, desire: true}
  - id: av3
    route: [e1, e2]
    depart_lane: 0
    depart_pos: 55.0
    depart_speed: 10.0            # [m/s]
    arrival_pos: -1
    platoon: {capable: true, desire: true}
  - id: av4
    route: [e1, e2]
    depart_lane: 0
    depart_pos: 10.0
    depart_speed: 10.0            # [m/s]
    arrival_pos: -1
    platoon: {capable: true, desire: true}
