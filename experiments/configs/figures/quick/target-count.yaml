# QUICK=1 variant of ../target-count.yaml: fewer scenarios and steps, 1 s per run, same planners.
# One to eight targets (thesis §4.3.1, Figs. 4.14-4.16) at dpsi = 0.235 rad, a fresh
# scenario set per target count (thesis: 2,000 per count).
name: target-count
scenarios:
  generate: {targets: [1, 2, 3, 4, 5, 6, 7, 8], count: 2, seed: 2003}
planners:
  - name: potential-single
  - potential-multi
  - branch-single
  - branch-multi
  - lrta
  - nilrta
steps_rad: [0.235]
time_limit_s: 1
