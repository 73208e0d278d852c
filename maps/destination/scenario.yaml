# maps/destination (D3.3 3.2.1 DESTINATION): a straight two-lane road E0 (400 m) + E1
# (400 m), 50 km/h. av1's route ends 150 m into E1 (arrival_pos, its front bumper
# like SUMO's arrivalPos): it must stop there (|error| <= 2 m standing = destination_reached).
# A slower car (9 m/s) ahead of av1 changes to the left lane at t = 5 s (event 0) and leaves
# av1's lane. Made by coopdrive make-scenario lane-change.
name: destination
sumo_config: road.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 70.0                    # [s]
avs:
  - id: av1
    route: [E0, E1]
    depart_lane: 0
    depart_pos: 50.0              # [m] front bumper, right lane of E0
    depart_speed: 13.89           # [m/s] 50 km/h
    arrival_pos: 150.0            # [m] front bumper on E1: s = 400 + 150 = 550 m on the route
events:
  # The slower car leaves av1's lane (SUMO's lane-change model does it when safe).
  - {at: 5.0, vehicle: slower, lane: {index: 1, duration: 200.0}}
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [destination]}
