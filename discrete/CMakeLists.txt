sensepath_add_library(discrete
  SOURCES src/tree.cc src/potential_single.cc src/potential_multi.cc src/branch.cc src/heuristic.cc src/sensing_table.cc src/lrta.cc
          src/optimal.cc src/register.cc
  PUBLIC_DEPS sensepath::core)
