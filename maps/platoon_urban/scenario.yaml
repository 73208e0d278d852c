# maps/platoon_urban (D3.3 3.1.3.3, figs. 14 / 15; docs/platoon.md): av1 and av2, 100 m behind it, on the
# right lane of a two-lane urban main road (a J1 b J2 c J3 d, 400 m each, 50 km/h; J1 and J2 signalised
# with a green wave for the platoon). Both desire a platoon: forming -> CLOSE (1.5 s) -> the car 'merger'
# on the left lane blinks right (t ~ av2 at 480 m) and changes into the platoon's lane at
# av2 640 m -> the GAP (3.0 s) opens before it changes in -> it turns right at J2 -> CLOSE
# again on c -> av2 turns right at J3 (routes diverge: LEAVING), av1 drives on to d's end.
# Made by coopdrive make-scenario platoon.
name: platoon_urban
sumo_config: urban.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 130.0                   # [s]
avs:
  - id: av1
    route: [a, b, c, d]
    depart_lane: 0
    depart_pos: 110.0             # [m] front bumper
    depart_speed: 10.0            # [m/s]
    arrival_pos: -1
    platoon: {capable: true, desire: true}
  - id: av2
    route: [a, b, c, s3out]
    depart_lane: 0
    depart_pos: 10.0              # [m] 100 m behind av1
    depart_speed: 10.0            # [m/s]
    arrival_pos: -1
    platoon: {capable: true, desire: true}
infrastructure:
  signals: [J1, J2]
  broadcast_rate: 10.0            # [Hz]
  aglosa:
    zone_bounds: [0, 50, 100, 150, 200, 250, 300]
    min_speed: 5.0
events:
  # The merger's lane-change intention (blinker), then the change itself: the gap must be open first.
  - {when: {av: av2, distance: 480.0}, vehicle: merger, signal: {side: right, duration: 30.0}}
  - {when: {av: av2, distance: 640.0}, vehicle: merger, lane: {index: 0, duration: 30.0}}
expect:                           # the promises beyond safety (kpi.json violations)
  avs: {av1: [platoon, arrive], av2: [platoon, arrive]}
