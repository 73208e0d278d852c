# maps/slow_leader (D3.3 3.2.1 DISTANCE_KEEP, LEFT_LANE_CHANGE, RIGHT_LANE_CHANGE): a straight
# two-lane road E0 (1600 m, 50 km/h). A slower leader (7 m/s, sigma 0) drives in the right
# lane 100 m ahead of av1. The left lane carries a steady 12 m/s stream (every 24 m)
# that overtakes both; beside av1 (following the leader) it is free from about t = 44 s on.
# av1 should keep its distance, overtake on the left when the lane is free, return right and
# reach the end. Made by coopdrive make-scenario lane-change.
name: slow_leader
sumo_config: road.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 160.0                   # [s]
avs:
  - id: av1
    route: [E0]
    depart_lane: 0
    depart_pos: 50.0              # [m] front bumper, right lane
    depart_speed: 13.89           # [m/s] 50 km/h
    arrival_pos: -1
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [lane_change, arrive]}
