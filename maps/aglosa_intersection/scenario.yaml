# maps/aglosa_intersection (Tostmannplatz-like): a signalised four-arm junction J1, two
# ingress lanes per arm, mixed traffic. av1 starts 500 m before the stop line at 50 km/h;
# its light (link 13) is red until t = 57 s (tlLogic offset 12 s in aglosa.net.xml). The RSU
# sends AGLOSA zones for every ingress lane.
name: aglosa_intersection
sumo_config: aglosa.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 120.0                   # [s]
avs:
  - id: av1
    route: [in_W, out_E]
    depart_lane: 0
    depart_pos: 189.6             # [m] = 689.6 - 500: 500 m before the stop line
    depart_speed: 13.89           # [m/s] 50 km/h
    arrival_pos: -1
infrastructure:
  signals: [J1]
  broadcast_rate: 10.0            # [Hz]
  aglosa:
    zone_bounds: [0, 50, 100, 150, 200, 250, 300]  # [m] upstream of the stop line
    min_speed: 5.0                # [m/s]; below it: no advice
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [arrive]}
