# maps/actuated_intersection: a four-arm junction J1, two ingress lanes per arm, 50 km/h,
# with SUMO's vehicle-actuated signal program (phases with minDur/maxDur, extended by
# SUMO's own induction loops) and random cross traffic on all arms. av1 starts
# 400 m before the stop line on the right lane of in_W and goes straight
# (link 13). Made by coopdrive make-scenario actuated-intersection.
name: actuated_intersection
baseline: true                    # kpi.json gets SUMO's own driver on the same route, depart and seed (coopdrive_tools.sumo.baseline)
sumo_config: actuated.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 150.0                   # [s]
avs:
  - id: av1
    route: [in_W, out_E]
    depart_lane: 0
    depart_pos: 109.6             # [m] = 509.60 - 400: 400 m before the stop line
    depart_speed: 13.89           # [m/s] 50 km/h
    arrival_pos: -1
infrastructure:
  signals: all
  broadcast_rate: 10.0            # [Hz]
  aglosa:
    zone_bounds: [0, 50, 100, 150, 200, 250, 300]  # [m] upstream of the stop line
    min_speed: 5.0                # [m/s]; below it: no advice
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [arrive]}
