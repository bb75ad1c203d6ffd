# A sweep to split into shards (README, Experiments): 3-target thesis scenarios, the fast tree
# searchers at three steps. `--shard K/8` keeps every eighth run.
name: big
scenarios:
  generate: {targets: 3, count: 40, seed: 11}
planners:
  - potential-single
  - branch-single
  - {name: nilrta, options: {run_limit: 500}}
steps_rad: [0.235, 0.294, 0.353]
time_limit_s: 10
