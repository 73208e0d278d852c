# maps/merge_follow (issue #8, the Bologna junction collision in small): av1 follows a slow
# van (5 m/s) on a (1 lane); at J1 the lanes split and the van must take lane 1 of b
# (lane 0 disallows it), beside av1's lane 0; inside J2 both lanes merge into c_0.
# A stack that looks only at its own lane loses the van on b and meets it again in J2.
name: merge_follow
sumo_config: merge.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 185.0                   # [s] 850 m at the van's 5 m/s
avs:
  - id: av1
    route: [a, b, c]
    depart_lane: 0
    depart_pos: 30.0              # [m] 60 m behind the van
    depart_speed: 8.0             # [m/s]
    arrival_pos: -1
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [arrive]}
