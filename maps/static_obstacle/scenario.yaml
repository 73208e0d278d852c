# maps/static_obstacle (D3.3 3.2.1 STOP_AND_GO behind a static obstacle, then LEFT_LANE_CHANGE):
# a straight two-lane road E0 (700 m, 50 km/h). A broken-down car stands in the right lane
# with its front at 250 m (rear 245.5 m), 200 m ahead of av1. The left lane
# carries a steady stream (every 24 m at 12 m/s: 19.5 m bumper gaps, none to merge into
# from standstill) until its last car passes the obstacle at t = 88.8 s; then it is free. av1 must
# stop behind the car (t ~ 25 s), wait >= 60 s, change left, pass and reach the road's end.
# Made by coopdrive make-scenario lane-change.
name: static_obstacle
sumo_config: road.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 150.0                   # [s]
avs:
  - id: av1
    route: [E0]
    depart_lane: 0
    depart_pos: 50.0              # [m] front bumper, right lane: 200 m behind the obstacle's front
    depart_speed: 13.89           # [m/s] 50 km/h
    arrival_pos: -1
events:
  # The car has broken down: it stands from the start and stays (SUMO would drive it on otherwise).
  - {at: 0.0, vehicle: broken_down, stop: {decel: 4.5}}
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [lane_change, arrive]}
