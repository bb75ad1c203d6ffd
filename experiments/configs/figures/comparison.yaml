# Comparison of the six discrete planners (thesis §4.3, Figs. 4.12-4.13) at dpsi = 0.177 rad,
# 3-target scenarios, one minute per run (thesis: 2,000 scenarios; 50 here: LRTA* averaged 33 s a
# run at this step, and the full figure set must finish in 60 minutes on 2 cores).
name: comparison
scenarios:
  generate: {targets: 3, count: 50, seed: 2003}
planners:
  - name: potential-single
  - potential-multi
  - branch-single
  - branch-multi
  - lrta
  - nilrta
  - optimal  # beyond the thesis: the exact A* over the same tree
steps_rad: [0.177]
time_limit_s: 60
