# Google Benchmark executables; `make bench` runs them through experiments/bench/run-all.
find_package(benchmark REQUIRED)

# Discrete-step planners beside the thesis listing (build it first, see README.md).
add_executable(discrete_benchmark discrete_benchmark.cc)
target_link_libraries(discrete_benchmark PRIVATE sensepath::discrete sensepath::experiments)
set_target_properties(discrete_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
