# NILRTA* run limit (thesis §4.2.3, Fig. 4.10): trials without improvement before stopping,
# 100 ... 10,000, at dpsi = 0.177 rad on 3-target scenarios (thesis: 2,000 scenarios).
name: run-limit
scenarios:
  generate: {targets: 3, count: 100, seed: 2003}
planners:
  - {name: nilrta, label: nilrta-100, options: {run_limit: 100}}
  - {name: nilrta, label: nilrta-500, options: {run_limit: 500}}
  - {name: nilrta, label: nilrta-1000, options: {run_limit: 1000}}
  - {name: nilrta, label: nilrta-5000, options: {run_limit: 5000}}
  - {name: nilrta, label: nilrta-10000, options: {run_limit: 10000}}
steps_rad: [0.177]
time_limit_s: 60
