# make sweep SWEEP=config/sweeps/smoke.yaml: a check of the sweep machinery in a
# few minutes (test/integration/test_sweep_smoke.py runs it in make test): two
# short scenarios x 2 seeds, one variant.
name: smoke
scenarios:
  - maps/aglosa_intersection      # ~94 s simulated, ~18 s wall
  - maps/lam_lane_change          # 45 s simulated
seeds: [1, 2]
timeout_s: 600
variants:
  default: {}
