# QUICK=1 variant of ../continuum.yaml: the scenarios of quick/step-size.yaml, shorter limit.
# The continuum beside the tree (Fig. 4.7's true limit): `touring`, the shortest sensing path in
# the continuum of sensing configurations, on the very scenarios of step-size.yaml (same
# generator, count and seed), and the exact search of the 300 ft tree (`optimal`, 0.177 rad).
name: continuum
scenarios:
  generate: {targets: 3, count: 4, seed: 2003}
planners:
  - name: touring
  - name: optimal
steps_rad: [0.177]
time_limit_s: 5  # optimal builds its one-off step table (about 1 s) on its first run
