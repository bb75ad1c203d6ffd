# Validation of the LRTA* tree search (thesis §4.2, Figs. 4.4-4.5) over a seeded set, not one
# example: with the footprint narrowed to 0.21 Rt x 0.029 Rt (357 x 49.3 ft) LRTA* should
# match the brute-force constrained-end global search (thesis: 0.049 Rt apart); with the full
# footprint it should beat it (thesis: 33 % shorter on its example).
# This config: the full footprint; validation-narrow.yaml: the narrowed one.
name: validation-full
scenarios:
  generate: {targets: 3, count: 10, seed: 42}
planners:
  - lrta
  - {name: dubins-global, options: {resolution_deg: 1, threads: 1}}  # §4.2: one degree; one thread per run (--jobs runs in parallel)
steps_rad: [0.177]
time_limit_s: 60
