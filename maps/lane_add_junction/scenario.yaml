# maps/lane_add_junction (issue 19): a straight 2-lane road ("in") becomes 3 lanes ("out") at the
# priority junction J, both laid around the same edge line; both lanes keep their index, so each
# internal lane shifts 1.6 m to the right over 8.2 m, its polyline 19 degrees off the road's
# direction at its middle. av1 (lane 0) and av2 (lane 1) drive side by side through J from
# 10 m/s. test/integration/lane_add.test:
# each car within 15 degrees of its lane's direction, its lateral deviation under 0.3 m, and
# the two oriented boxes never overlap.
name: lane_add_junction
sumo_config: lane_add.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 40.0                    # [s]
avs:
  - id: av1
    route: [in, out]
    depart_lane: 0
    depart_pos: 150.0             # [m] 96 m before J
    depart_speed: 10.0            # [m/s]
    arrival_pos: -1
  - id: av2
    route: [in, out]
    depart_lane: 1
    depart_pos: 150.0             # [m]
    depart_speed: 10.0            # [m/s]
    arrival_pos: -1
