# Step size study (thesis §4.2.1-4.2.3, Figs. 4.1-4.3, 4.6-4.9, 4.11): LRTA* and NILRTA*
# (run limit 10,000, and 100 for Fig. 4.11) over dpsi = 0.177 ... 0.706 rad in 0.059 rad
# increments, 3-target scenarios, one minute per run (§4.1.1). The thesis used 2,000
# scenarios; 40 aim to keep the full figure set inside 60 minutes on 2 cores (LRTA* at 0.177 rad
# averaged 33 s a run in a first trial, half the runs reaching the minute). potential-single is run too
# so the figures have data before the tree searches are registered.
name: step-size
scenarios:
  generate: {targets: 3, count: 40, seed: 2003}
planners:
  - lrta
  - {name: nilrta, options: {run_limit: 10000}}
  - {name: nilrta, label: nilrta-100, options: {run_limit: 100}}
  - name: potential-single
steps_rad: [0.177, 0.235, 0.294, 0.353, 0.412, 0.471, 0.530, 0.589, 0.647, 0.706]
time_limit_s: 60
