# maps/junction_contact: a contact inside a junction that the verdict must count (issue 18).
# av1 stops at J1 on red and crosses on green (from t = 57 s); `rusher` stands at the stop
# line of the crossing road (in_S, held from t = 0) and, when av1 is inside the junction,
# drives into it at 8 m/s with every check off. kpi.json must count the contact as a
# collision of av1 with rusher (our oriented-box check and SUMO's junction check), and the
# run is NOT SAFE: test/integration/contact.test.
name: junction_contact
sumo_config: contact.sumocfg
step_length: 0.1                  # [s]
seed: 1
duration: 75.0                    # [s]
avs:
  - id: av1
    route: [in_W, out_E]
    depart_lane: 0
    depart_pos: 189.6             # [m] 500 m before the stop line
    depart_speed: 13.89           # [m/s]
    arrival_pos: -1
events:
  - {at: 0.0, vehicle: rusher, stop: {decel: 4.5}}
  - {when: {av: av1, distance: 697.5}, vehicle: rusher, reckless: {speed: 8.0}}
