# QUICK=1 variant of ../comparison.yaml: fewer scenarios and steps, 1 s per run, same planners.
# Comparison of the six discrete planners (thesis §4.3, Figs. 4.12-4.13) at dpsi = 0.177 rad,
# 3-target scenarios, one minute per run (thesis: 2,000 scenarios).
name: comparison
scenarios:
  generate: {targets: 3, count: 4, seed: 2003}
planners:
  - name: potential-single
  - potential-multi
  - branch-single
  - branch-multi
  - lrta
  - nilrta
  - optimal  # beyond the thesis: the exact A* over the same tree
steps_rad: [0.177]
time_limit_s: 5  # optimal builds its one-off step table (about 1 s) on its first run
