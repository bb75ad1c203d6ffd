# QUICK=1 variant of ../step-size.yaml: fewer scenarios and steps, 1 s per run, same planners.
# Step size study (thesis §4.2.1-4.2.3, Figs. 4.1-4.3, 4.6-4.9, 4.11): LRTA* and NILRTA*
# (run limit 10,000, and 100 for Fig. 4.11) over dpsi = 0.177 ... 0.706 rad in 0.059 rad
# increments, 3-target scenarios, one minute per run (§4.1.1). The thesis used 2,000
# scenarios; 200 keep the full figure set inside its time budget. potential-single is run too
# so the figures have data before the tree searches are registered.
name: step-size
scenarios:
  generate: {targets: 3, count: 4, seed: 2003}
planners:
  - lrta
  - {name: nilrta, options: {run_limit: 10000}}
  - {name: nilrta, label: nilrta-100, options: {run_limit: 100}}
  - name: potential-single
steps_rad: [0.294, 0.353, 0.412, 0.530]
time_limit_s: 1
