# maps/bologna_acosta: the Andrea Costa area of Bologna (public SUMO scenario
# DLR-TS/sumo-scenarios bologna/acosta, EPL-2.0, see README.md, NOTICE.md, LICENSE)
# with its real morning-peak demand (unscaled) and the real fixed-time signal
# programs "utopia" (acosta_tls.add.xml; they replace the net's programs "0" when
# SUMO loads them). av1 drives ~1.2 km eastbound, turns right (south) at junction 3
# and drives ~0.8 km south: 4 tlLogics, 7 signalised junctions (219: 9; 220: 53, 15,
# 52; 221: 3 (right turn); 210: 27, 34; straight through the others), starting
# 233 m before the first stop line on lane 1 of edge 85 (lane 0 of 72[0] ends
# without a connection). Along the route every connection continues the lane of
# the previous one (85_1, 72[0]_1, then lane 0 from 72[1] on): no lane change.
# The city runs alone for 300 s first (warmup): av1 enters its morning peak as it flows.
# Edge 85 is queued then: SUMO inserts av1 (and its own car, the baseline) about 58 s after
# the warm-up, when there is room, and the trip takes about 270 s (seed 1: av1 271.6 s, 1
# stop; SUMO's driver 268.7 s, 2 stops). From an empty city (no warm-up) SUMO's car needs
# 175-177 s (seeds 1-5), one stop (at 27, tl 210).
name: bologna_acosta
baseline: true                    # kpi.json gets SUMO's own driver on the same route, depart and seed (coopdrive_tools.sumo.baseline)
sumo_config: run.sumocfg
step_length: 0.1                  # [s]
seed: 1
warmup: 300.0                     # [s] SUMO alone first, at its own speed
duration: 420.0                   # [s] the insertion wait (~60 s) + ~1.3 x 270 s
avs:
  - id: av1
    route: ["85", "72[0]", "72[1]", "69", "161", "122", "3", "2", "202", "34", "113", "209"]
    depart_lane: 1
    depart_pos: 100.0             # [m] on 85 (333.15 m): 233 m before the stop line of junction 9
    depart_speed: 13.89           # [m/s] 50 km/h
    arrival_pos: -1
infrastructure:
  signals: all                    # every tlLogic (av1 passes 219, 220, 221, 210)
  broadcast_rate: 10.0            # [Hz]
  aglosa:
    zone_bounds: [0, 50, 100, 150, 200, 250, 300]  # [m] upstream of the stop line
    min_speed: 5.0                # [m/s]; below it: no advice
