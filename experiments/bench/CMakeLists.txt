# Google Benchmark executables; `make bench` runs them through experiments/bench/run-all.
find_package(benchmark REQUIRED)
find_package(ompl REQUIRED)
list(GET OMPL_LIBRARIES 0 SENSEPATH_BENCH_OMPL_LIBRARY)  # libompl only (see tests/CMakeLists.txt)

add_executable(dubins_benchmark dubins_benchmark.cc)
target_include_directories(dubins_benchmark PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(dubins_benchmark PRIVATE sensepath::dubins sensepath::experiments
                      ${SENSEPATH_BENCH_OMPL_LIBRARY} benchmark::benchmark)
set_target_properties(dubins_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)

# Discrete-step planners beside the thesis listing, which is built out of tree with its own
# Makefile into build/listing (its code is never part of the project). Its source directory is
# given at configure time (-DSENSEPATH_LISTING_DIR=... or the environment variable of that
# name); without it the benchmark runs ours only and says so.
set(SENSEPATH_LISTING_DIR "$ENV{SENSEPATH_LISTING_DIR}" CACHE PATH
    "Source directory of the restored thesis listing (peer of discrete_benchmark); empty: none")
add_executable(discrete_benchmark discrete_benchmark.cc)
target_link_libraries(discrete_benchmark PRIVATE sensepath::discrete sensepath::experiments)
set_target_properties(discrete_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
target_compile_definitions(discrete_benchmark PRIVATE
  SENSEPATH_LISTING_BATCH="${CMAKE_BINARY_DIR}/listing/batch")
if(SENSEPATH_LISTING_DIR AND EXISTS "${SENSEPATH_LISTING_DIR}/Makefile")
  file(GLOB listing_sources "${SENSEPATH_LISTING_DIR}/src/*")
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/listing/batch
    COMMAND make -s -f ${SENSEPATH_LISTING_DIR}/Makefile OUT=${CMAKE_BINARY_DIR}/listing
            ${CMAKE_BINARY_DIR}/listing/batch
    DEPENDS ${listing_sources} COMMENT "Building the thesis listing (peer) out of tree")
  add_custom_target(thesis_listing DEPENDS ${CMAKE_BINARY_DIR}/listing/batch)
  add_dependencies(discrete_benchmark thesis_listing)
endif()

# touring beside the exact tree search on thesis scenarios.
add_executable(touring_benchmark touring_benchmark.cc)
target_link_libraries(touring_benchmark PRIVATE sensepath::experiments)
set_target_properties(touring_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
