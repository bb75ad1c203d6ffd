find_package(CLI11 REQUIRED)

sensepath_add_library(experiments
  SOURCES src/builtin.cc src/svg.cc src/generate.cc src/landscape.cc
  PUBLIC_DEPS sensepath::core sensepath::discrete sensepath::dubins sensepath::linkage)

add_executable(sensepath
  src/cli/main.cc src/cli/plan_flags.cc src/cli/plan.cc src/cli/verify.cc src/cli/planners.cc
  src/cli/demo.cc src/cli/dubins.cc src/cli/landscape.cc)
target_link_libraries(sensepath PRIVATE sensepath::experiments CLI11::CLI11)

if(SENSEPATH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
