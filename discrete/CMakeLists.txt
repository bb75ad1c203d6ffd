sensepath_add_library(discrete
  SOURCES src/tree.cc src/potential_single.cc src/register.cc
  PUBLIC_DEPS sensepath::core)
