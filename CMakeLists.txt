cmake_minimum_required(VERSION 3.25)
project(sensepath VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the toolkit is benchmarked, and Debug builds are 10-50x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(BUILD_TESTING "Build the GoogleTest suites" ON)
option(SENSEPATH_BUILD_BENCHMARKS "Build the Google Benchmark executables (make bench)" ON)
option(SENSEPATH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SENSEPATH_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; make fuzz)" OFF)
option(SENSEPATH_BUILD_PYTHON "Build the Python module into build/python (import sensepath)" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
if(SENSEPATH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SENSEPATH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

if(SENSEPATH_BUILD_PYTHON)
  # The component libraries are also linked into the Python module, a shared object, so they are
  # position-independent. Without semantic interposition the compiler still inlines and calls
  # their functions directly, as in a position-independent executable.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

include(cmake/SensepathHelpers.cmake)

# Dependency arrows point one way: experiments -> {dubins, linkage, discrete, touring, bounds}
# -> core; {dubins, linkage} -> search -> core; {linkage, touring, bounds} -> dubins;
# touring -> {discrete, bounds}.
add_subdirectory(core)
add_subdirectory(search)
add_subdirectory(dubins)
add_subdirectory(bounds)
add_subdirectory(linkage)
add_subdirectory(discrete)
add_subdirectory(touring)
add_subdirectory(experiments)
if(SENSEPATH_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
elseif(SENSEPATH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
