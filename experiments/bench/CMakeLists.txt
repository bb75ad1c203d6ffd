# Google Benchmark executables; `make bench` runs them through experiments/bench/run-all.
find_package(benchmark REQUIRED)
find_package(ompl REQUIRED)
list(GET OMPL_LIBRARIES 0 SENSEPATH_BENCH_OMPL_LIBRARY)  # libompl only (see tests/CMakeLists.txt)

add_executable(dubins_benchmark dubins_benchmark.cc)
target_include_directories(dubins_benchmark PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(dubins_benchmark PRIVATE sensepath::dubins sensepath::experiments
                      ${SENSEPATH_BENCH_OMPL_LIBRARY} benchmark::benchmark)
set_target_properties(dubins_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
