# One to eight targets (thesis §4.3.1, Figs. 4.14-4.16) at dpsi = 0.235 rad, a fresh
# scenario set per target count (thesis: 2,000 per count; 10 here to stay inside the 60-minute
# budget of the full figure set on 2 cores).
name: target-count
scenarios:
  generate: {targets: [1, 2, 3, 4, 5, 6, 7, 8], count: 10, seed: 2003}
planners:
  - name: potential-single
  - potential-multi
  - branch-single
  - branch-multi
  - lrta
  - nilrta
steps_rad: [0.235]
time_limit_s: 60
