# The reduced copy of gaps.yaml the tests run (a few seconds): fewer scenarios, shorter limits,
# the same planners and bound.
name: gaps-quick
description: Gap to the lower bound, 3-target thesis scenarios (§4.1.1), step 300 ft, reduced.
scenarios:
  generate: {targets: 3, count: 3, seed: 2003}
planners:
  - lrta
  - nilrta
  - potential-single
  - potential-multi
  - branch-single
  - dubins-bracket
  - linkage-bracket
  - optimal
  - touring
steps_ft: [300]
seeds: [1]
time_limit_s: 1
bound:
  time_limit_s: 2
