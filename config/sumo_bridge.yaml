# sumo_bridge: SUMO in lockstep with the automated vehicles.
sensor_range: 150.0     # [m] surrounding vehicles within this distance become Objects
lockstep_timeout: 20.0  # [s] wall time to wait for a vehicle_state before the run fails
insertion_timeout: 120.0  # [s] simulated: an AV that SUMO has not inserted this long after its depart (no room at its depart position) fails the run; until then it waits, as SUMO's own vehicles do (kpi.json per_av insertion_delay_s)
lane_half_width: 1.6    # [m] |d| within which a vehicle counts as in the ego lane (KPIs)
arrival_margin: 15.0    # [m] the AV has arrived this close to its route's end
headway_floor: 0.5     # [s] a run whose AV follows closer than this time headway is not safe (kpi.json violations; scenario.yaml expect.headway_floor overrides)
safety_braking_window: 1.0  # [s] jerk samples this soon after a safety-braking cycle are left out of kpi.json comfort_jerk (they stay in max_abs_jerk)
headway_grace: 3.0     # [s] ... counted once the same leader has been ahead this long: a car cutting in close gives the AV this long to open the gap
contact_range: 30.0    # [m] every pair of vehicles with one this close to an AV (front bumpers) is checked for contact (oriented boxes, eval::findContacts)
contact_tolerance: 0.0 # [m] a box overlap deeper than this is a contact, counted as a collision naming both ids
