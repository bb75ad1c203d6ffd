find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)

# Code version recorded with every experiment run: `git describe` at build time.
set(SENSEPATH_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/sensepath_version.h)
add_custom_target(sensepath_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_SOURCE_DIR} -DOUT=${SENSEPATH_VERSION_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${SENSEPATH_VERSION_HEADER}
  COMMENT "sensepath code version")

sensepath_add_library(experiments
  SOURCES src/builtin.cc src/svg.cc src/generate.cc src/config.cc src/results_db.cc
          src/runner.cc src/stats.cc src/report.cc src/landscape.cc src/text_io.cc src/dubins_csv.cc
  PUBLIC_DEPS sensepath::core sensepath::discrete sensepath::dubins sensepath::linkage
              sensepath::touring sensepath::bounds
  PRIVATE_DEPS SQLite::SQLite3 Ceres::ceres yaml-cpp Threads::Threads)
target_include_directories(sensepath_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_dependencies(sensepath_experiments sensepath_version)

add_executable(sensepath
  src/cli/main.cc src/cli/plan_flags.cc src/cli/plan.cc src/cli/verify.cc src/cli/planners.cc
  src/cli/demo.cc src/cli/dubins.cc src/cli/landscape.cc src/cli/generate.cc
  src/cli/experiment.cc src/cli/merge.cc src/cli/report.cc src/cli/dtspn_bench.cc
  src/cli/bound.cc)
target_link_libraries(sensepath PRIVATE sensepath::experiments sensepath::bounds CLI11::CLI11)

if(SENSEPATH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
