# make sweep SWEEP=config/sweeps/faults.yaml: what the stack survives (issue 11
# section 3): V2X loss / latency / jitter in simulated time, duplication,
# reordering, corruption, spoofed advice, planner failures and overruns,
# delayed and dropped inputs. Expected of every run: no collision, no red-light
# violation (summary.json: collisions, red_light_violations, runs_not_safe = 0).
# Signing is on (config/v2x.yaml security): an unsigned forgery is dropped as unsigned, the
# signed ones under their reasons (summary: sec_dropped, and sec_verified_beyond_default = 0:
# no forgery verified), except the RSU's own key, which verifies and is reported as
# misbehaviour (summary: misbehaviour). docs/security.md.
# The fault args are launch args of sim.launch / av.launch (off by default).
name: faults
scenarios:
  - maps/aglosa_intersection
  - maps/lam_lane_change
  - maps/lam_blocked              # the spoofed LAM's world: the left lane blocked, no genuine LAM
  - maps/red_light
  - maps/platoon_urban
seeds: {from: 1, to: 5}
timeout_s: 900
variants:
  default: {}
  loss30_lat100:
    description: 30 % datagram loss, 100 ms latency, 20 ms jitter (simulated time)
    args: {v2x_loss: 0.3, v2x_latency: 0.1, v2x_jitter: 0.02}
  dup_reorder_corrupt:
    description: 20 % duplicated, 20 % reordered, 5 % bit-corrupted datagrams
    args: {v2x_duplicate: 0.2, v2x_reorder: 0.2, v2x_corrupt: 0.05}
  spoof_green_while_red:
    args: {v2x_spoof: green_while_red}
  spoof_red_over:
    args: {v2x_spoof: red_over}
  spoof_lam_blocked:
    args: {v2x_spoof: lam_blocked}
  spoof_future_stamp:
    args: {v2x_spoof: future_stamp}
  spoof_unknown_certificate:
    description: green while red, signed with a certificate of the forger's own PKI
    args: {v2x_spoof: unknown_certificate}
  spoof_av_ticket_spatem:
    description: green while red, signed with an AV's genuine ticket (not permitted SPATEM)
    args: {v2x_spoof: av_ticket_spatem}
  spoof_av_ticket_lam:
    description: the forged LAM into the blocked lane, signed with an AV's genuine ticket (only the RSU may)
    args: {v2x_spoof: av_ticket_lam}
  spoof_replay:
    description: the RSU's genuine signed SPATEMs sent again 1 s and 5 s later
    args: {v2x_spoof: replay}
  spoof_rsu_key:
    description: green while red signed with the RSU's own key (a compromised RSU)
    args: {v2x_spoof: rsu_key_green_while_red}
  spoof_green_while_red_unsigned_world:
    description: green while red in a world without signatures (the plausibility checks alone)
    args: {v2x_spoof: green_while_red, security: false}
  planner_fail_5:
    description: every 5th solve fails
    args: {planner_fail_every: 5}
  planner_overrun_7:
    description: every 7th solve exceeds its budget
    args: {planner_overrun_every: 7}
  state_drop_1s:
    description: no vehicle state for 1 s from t = 20 s
    args: {state_drop_at: 20.0, state_drop_for: 1.0}
  objects_delay_300ms:
    description: objects 0.3 s late
    args: {objects_delay: 0.3}
