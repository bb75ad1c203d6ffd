# A sweep of a few planners on a few scenarios that runs in well under a minute:
#   build/bin/sensepath experiment experiments/configs/quick.yaml --db quick.sqlite
#   build/bin/sensepath report --db quick.sqlite
name: quick
description: Smoke sweep, 3-target thesis scenarios (§4.1.1), three step sizes.
scenarios:
  generate: {targets: 3, count: 20, seed: 1}
planners:
  - name: potential-single
  - {name: potential-single, label: potential-single-along, options: {sensing: along}}
  - {name: nilrta, options: {run_limit: 100}}
  - branch-single
  - dubins-bracket
steps_rad: [0.235, 0.294, 0.353]
seeds: [1]
time_limit_s: 2
