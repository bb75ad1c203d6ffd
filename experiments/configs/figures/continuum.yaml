# The continuum beside the tree (Fig. 4.7's true limit): `touring`, the shortest sensing path in
# the continuum of sensing configurations, on the very scenarios of step-size.yaml (same
# generator, count and seed), and the exact search of the 300 ft tree (`optimal`, 0.177 rad).
# touring's length is the limit the zero-step fit f(x) = a x^2 + b of step-size.yaml estimates
# with b; the step only sets the tree touring seeds open paths from. One minute per run.
name: continuum
scenarios:
  generate: {targets: 3, count: 40, seed: 2003}
planners:
  - name: touring
  - name: optimal
steps_rad: [0.177]
time_limit_s: 60
