# maps/doerpfeldstr: Doerpfeldstrasse, Berlin-Adlershof (public SUMO scenario
# DLR-TS/sumo-scenarios Doerpfeldstr/, EPL-2.0, see NOTICE.md, LICENSE), its files
# unchanged: a shopping street with trams, bicycles, parking traffic and 9 signal
# programs (7 actuated), begin 50300 s. Built with SUMO 1.18: Debian's SUMO 1.15
# aborts in its first step (bidirectional lanes), so it runs on the current SUMO:
#   SUMO_HOME=$(scripts/sumo_current.sh) make run SCENARIO=maps/doerpfeldstr
# av1 joins after a 300 s warm-up on the route of the demand's first car
# (samplertrips.rou.xml vehicle "0"), 0.93 km, 9 junctions.
name: doerpfeldstr
sumo_config: all_modes.sumocfg
step_length: 0.1                  # [s]
seed: 1
warmup: 300.0                     # [s] the city alone first: the run starts at SUMO time 50600.2 s
duration: 240.0                   # [s]
baseline: true
avs:
  - id: av1
    route: ["23913523#5", "19589130#3", "19589130#4", "1072269112#0", "178028203#1", "178028203#2",
            "178028204#1", "178028204#4", "178028204#9", "178028204#9.13", "166142947#1", "-152839428",
            "-152839428.39", "679901152#0", "206889086#1", "152839448#0", "541676219"]
    depart_lane: best
    depart_pos: free
    depart_speed: 0.0
    arrival_pos: -1
infrastructure:
  signals: all
  broadcast_rate: 10.0            # [Hz]
  aglosa:
    zone_bounds: [0, 50, 100, 150, 200, 250, 300]  # [m] upstream of the stop line
    min_speed: 5.0                # [m/s]
