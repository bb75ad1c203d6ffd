find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)

# Code version recorded with every experiment run: `git describe` at configure time.
execute_process(COMMAND git describe --always --dirty
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SENSEPATH_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE _sensepath_git_rc)
if(NOT _sensepath_git_rc EQUAL 0 OR SENSEPATH_GIT_DESCRIBE STREQUAL "")
  set(SENSEPATH_GIT_DESCRIBE "unknown")
endif()
configure_file(src/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/sensepath_version.h @ONLY)

sensepath_add_library(experiments
  SOURCES src/builtin.cc src/svg.cc src/generate.cc src/config.cc src/results_db.cc
          src/runner.cc src/stats.cc src/report.cc
  PUBLIC_DEPS sensepath::core sensepath::discrete sensepath::dubins sensepath::linkage
  PRIVATE_DEPS SQLite::SQLite3 Ceres::ceres yaml-cpp Threads::Threads)
target_include_directories(sensepath_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(sensepath
  src/cli/main.cc src/cli/plan_flags.cc src/cli/plan.cc src/cli/verify.cc src/cli/planners.cc
  src/cli/demo.cc src/cli/generate.cc src/cli/experiment.cc src/cli/merge.cc src/cli/report.cc)
target_link_libraries(sensepath PRIVATE sensepath::experiments CLI11::CLI11)

if(SENSEPATH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
