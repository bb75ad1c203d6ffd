sensepath_add_library(linkage
  SOURCES src/linkage_segment.cc src/linkage_string.cc
  PUBLIC_DEPS sensepath::core)
