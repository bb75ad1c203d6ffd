# Google Benchmark executables; `make bench` runs them through experiments/bench/run-all.
find_package(benchmark REQUIRED)
