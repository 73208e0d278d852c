# maps/griesheim_track: the straight test track of D3.3 fig. 24 (Griesheim): one
# lane, 50 km/h, a mobile traffic light J with its stop line 850 m from the start
# (green 0-40 s, amber, red 43-75 s, green at 75 s: track.tll.xml). The RSU sends
# AGLOSA for it. record_glosa.launch records a session here; replay_glosa.launch
# drives it again with the recorded advice and no RSU.
name: griesheim_track
sumo_config: track.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 90.0                    # [s]
avs:
  - id: av1
    route: [in, out]
    depart_lane: 0
    depart_pos: 5.0               # [m]: 845 m before the stop line
    depart_speed: 8.0             # [m/s]
    arrival_pos: -1
infrastructure:
  signals: [J]
  broadcast_rate: 10.0            # [Hz]
  aglosa:
    zone_bounds: [0, 50, 100, 150, 200, 250, 300]  # [m] upstream of the stop line
    min_speed: 5.0                # [m/s]; below it: no advice
