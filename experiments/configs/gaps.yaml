# Every thesis planner against a certified lower bound: each run's excess over the best possible
# (`gap` = length / lower_bound - 1). About three minutes with --jobs 2:
#   build/bin/sensepath experiment experiments/configs/gaps.yaml --db gaps.sqlite --jobs 2
#   build/bin/sensepath report --db gaps.sqlite --metric gap
# The bound is computed once per scenario, after its runs, against the shortest of them.
name: gaps
description: Gap to the lower bound, 3-target thesis scenarios (§4.1.1), step 300 ft.
scenarios:
  generate: {targets: 3, count: 10, seed: 2003}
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
time_limit_s: 5
bound:
  time_limit_s: 10
