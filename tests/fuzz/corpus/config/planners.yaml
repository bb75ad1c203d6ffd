name: every
scenarios:
  generate: {targets: 2, count: 1}
planners:
  - {name: dubins-nlopt, options: {algorithm: LN_BOBYQA, max_evaluations: 50}}
  - {name: linkage-bracket, options: {offset: free, initial_step_deg: 90}}
  - {name: lrta, options: {heuristic: table, cull: listing, clean_tree: true}}
  - nothing
steps_ft: [300, 400.5]
seeds: 9
