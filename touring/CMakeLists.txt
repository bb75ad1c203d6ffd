# sensepath::touring: the continuous optimum of the sensing problem, open paths and closed tours
# (the Dubins TSP with neighbourhoods), by sampling the sensing sets, an exact or large-
# neighbourhood search over orders and samples, and resampling around the incumbent.
sensepath_add_library(touring
  SOURCES src/problem.cc src/sample_graph.cc src/planner.cc src/register.cc
  PUBLIC_DEPS sensepath::core sensepath::dubins sensepath::bounds
  PRIVATE_DEPS sensepath::discrete)
