# sensepath::bounds: certified lower bounds on the length of every path that senses all targets
# (cells of the sensing sets, the generalized Dubins interval problem between cells, the relaxed
# tour over them and its refinement).
sensepath_add_library(bounds
  SOURCES src/edge_bound.cc src/tour_bound.cc
  PUBLIC_DEPS sensepath::core
  PRIVATE_DEPS sensepath::dubins)
