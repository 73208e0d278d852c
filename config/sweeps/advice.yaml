# make sweep SWEEP=config/sweeps/advice.yaml: the scenarios with infrastructure
# advice (AGLOSA, LAM), with and without it (advice:=false: the RSU sends
# nothing), over 10 seeds. plots/advice_on_off.png compares them seed by seed.
name: advice
scenarios:
  - maps/aglosa_intersection
  - maps/actuated_intersection
  - maps/griesheim_track
  - maps/red_light
  - maps/lam_lane_change
  - maps/lam_aglosa
seeds: {from: 1, to: 10}
timeout_s: 900
variants:
  advice_on: {}
  advice_off: {args: {advice: false}}
