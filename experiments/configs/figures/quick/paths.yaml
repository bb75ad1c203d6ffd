# QUICK=1 variant of ../paths.yaml: fewer scenarios and steps, 1 s per run, same planners.
# Example paths of every discrete planner (thesis Figs. 3.11, 3.13-3.17, 3.19-3.20): a few
# seeded 3-target scenarios of §4.1.1, step 0.177 rad (the §4.3 comparison step).
name: paths
scenarios:
  generate: {targets: 3, count: 4, seed: 311}
planners:
  - name: potential-single
  - potential-multi
  - branch-single
  - branch-multi
  - lrta
  - nilrta
steps_rad: [0.177]
time_limit_s: 1
