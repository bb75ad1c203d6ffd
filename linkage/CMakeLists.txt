sensepath_add_library(linkage
  SOURCES src/linkage_segment.cc src/linkage_string.cc src/planners.cc src/register.cc
  PUBLIC_DEPS sensepath::core sensepath::dubins sensepath::search)
