# make sweep SWEEP=config/sweeps/regression.yaml: every shipped scenario folder
# with a scenario.yaml (maps/demo_roads is the planner demo's, not a SUMO
# scenario) x 20 seeds, the default configuration. 400 runs: about
# 20 x 20 x 25 s / (number of Ray workers) of wall time. maps/junction_contact is left out:
# it is NOT SAFE by design (a car driven into the AV; contact.test).
name: regression
scenarios:
  - maps/actuated_intersection
  - maps/aglosa_intersection
  - maps/bologna_acosta
  - maps/curvy_road
  - maps/destination
  - maps/fleet_three
  - maps/griesheim_track          # the replay's track, with its RSU here (coopdrive run drives it live)
  - maps/lam_abort
  - maps/lam_blocked
  - maps/lam_aglosa
  - maps/lam_lane_change
  - maps/lam_refused
  - maps/lane_add_junction        # issue 19: two AVs side by side through diagonal internal lanes
  - maps/merge_follow
  - maps/platoon_string
  - maps/platoon_urban
  - maps/priority_yield
  - maps/red_light
  - maps/slow_leader
  - maps/static_obstacle
seeds: {from: 1, to: 20}
timeout_s: 1200
variants:
  default: {}
