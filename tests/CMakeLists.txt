find_package(GTest REQUIRED)
include(GoogleTest)

add_library(sensepath_test_support STATIC support/scenarios.cc support/independent.cc support/cli.cc
            support/dtspn.cc support/transforms.cc)
target_include_directories(sensepath_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sensepath_test_support PUBLIC sensepath::experiments GTest::gtest)
# The end-to-end fixture (support/cli.h) finds configs and scripts in the source tree.
target_compile_definitions(sensepath_test_support PRIVATE SENSEPATH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(sensepath_test_support PUBLIC sensepath::dubins)

sensepath_add_test(core_test
  SOURCES core/angle_test.cc core/footprint_test.cc core/path_test.cc core/sense_test.cc
          core/scenario_test.cc core/options_test.cc core/plan_result_test.cc
          core/formats_test.cc core/disk_sense_test.cc core/verify_test.cc core/unit_frame_test.cc
  LIBS sensepath::core sensepath_test_support)
# The format tests read files of the source tree (tests/data, a committed scenario set).
target_compile_definitions(core_test PRIVATE SENSEPATH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

sensepath_add_test(discrete_test
  SOURCES discrete/tree_test.cc discrete/potential_single_test.cc discrete/search_test.cc
          discrete/invariance_test.cc discrete/budget_test.cc
  LIBS sensepath::discrete sensepath_test_support)

sensepath_add_test(experiments_test
  SOURCES experiments/registry_test.cc experiments/svg_test.cc experiments/landscape_test.cc
          experiments/stats_test.cc experiments/runner_test.cc experiments/capabilities_test.cc
          experiments/gaps_test.cc
  LIBS sensepath::experiments sensepath_test_support)

# OMPL is the Dubins oracle. Only libompl itself is linked (OMPL_LIBRARIES also lists Boost
# development libraries that libompl already depends on at run time).
find_package(ompl REQUIRED)
list(GET OMPL_LIBRARIES 0 SENSEPATH_OMPL_LIBRARY)
sensepath_add_test(dubins_test
  SOURCES dubins/dubins_path_test.cc dubins/dubins_boundary_test.cc dubins/attack_heading_test.cc
          dubins/planners_test.cc dubins/dtspn_tours_test.cc
          dubins/gradient_test.cc
  LIBS sensepath::dubins sensepath_test_support ${SENSEPATH_OMPL_LIBRARY})
target_include_directories(dubins_test PRIVATE ${OMPL_INCLUDE_DIRS})
target_compile_definitions(dubins_test PRIVATE SENSEPATH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# The kernels' tests once more on the portable build of the length kernel (the one CPUs without
# AVX2 run), on any CPU.
add_test(NAME DubinsKernels.PortableBuild
  COMMAND dubins_test --gtest_filter=DubinsPath.*:DubinsBoundary.*)
set_tests_properties(DubinsKernels.PortableBuild PROPERTIES ENVIRONMENT
                     "${SENSEPATH_TEST_ENVIRONMENT};SENSEPATH_DUBINS_PORTABLE=1")

# End-to-end tests of the command line: they run build/bin/sensepath.
sensepath_add_test(cli_test
  SOURCES cli/cli_test.cc cli/dubins_cli_test.cc cli/formats_cli_test.cc cli/new_user_test.cc
          cli/dtspn_bench_cli_test.cc
  LIBS sensepath::experiments sensepath_test_support)
add_dependencies(cli_test sensepath)

sensepath_add_test(bounds_test
  SOURCES bounds/edge_bound_test.cc bounds/tour_bound_test.cc bounds/bound_cli_test.cc
  LIBS sensepath::bounds sensepath::dubins sensepath_test_support)
add_dependencies(bounds_test sensepath)

sensepath_add_test(search_test
  SOURCES search/search_test.cc
  LIBS sensepath::search)

sensepath_add_test(linkage_test
  SOURCES linkage/linkage_segment_test.cc linkage/gradient_test.cc linkage/planners_test.cc
          linkage/limits_test.cc
  LIBS sensepath::linkage sensepath_test_support)

# End-to-end tests of the experiment verbs and the quick figure pipeline.
sensepath_add_test(experiments_cli_test
  SOURCES experiments/experiment_cli_test.cc experiments/faults_test.cc
  LIBS sensepath::experiments sensepath_test_support)
add_dependencies(experiments_cli_test sensepath)

# The paper's inputs are all generated and current after a quick figure run (no TeX needed).
add_test(NAME PaperInputs.PresentAndCurrentAfterQuickFigures
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paper/paper_inputs_test.sh ${CMAKE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/bin/sensepath)
set_tests_properties(PaperInputs.PresentAndCurrentAfterQuickFigures PROPERTIES TIMEOUT 300
                     ENVIRONMENT "${SENSEPATH_TEST_ENVIRONMENT}")

# Every sensepath command of the README runs as written on experiments/examples/.
add_test(NAME Readme.EveryCommandRunsAsWritten
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readme/readme_commands_test.sh ${CMAKE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/bin/sensepath ${CMAKE_BINARY_DIR}/readme-test)
set_tests_properties(Readme.EveryCommandRunsAsWritten PROPERTIES TIMEOUT 600
                     ENVIRONMENT "${SENSEPATH_TEST_ENVIRONMENT}")

# The README's Slurm recipe under a single-node Slurm the test starts itself (skipped, one
# line, where Slurm cannot start; scripts/install-deps --slurm installs it).
add_test(NAME Slurm.RecipeArrayPreemptResubmitMerge
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/recipe_test.sh ${CMAKE_SOURCE_DIR}
          ${CMAKE_BINARY_DIR}/bin/sensepath ${CMAKE_BINARY_DIR}/slurm-test)
set_tests_properties(Slurm.RecipeArrayPreemptResubmitMerge PROPERTIES TIMEOUT 400 SKIP_RETURN_CODE 77
                     ENVIRONMENT "${SENSEPATH_TEST_ENVIRONMENT}")

# The fuzz harnesses' corpora replayed (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

sensepath_add_test(touring_test
  SOURCES touring/touring_test.cc
  LIBS sensepath::touring sensepath::discrete sensepath_test_support)

# The Python module's tests (pytest), run with the interpreter the module is built for, one ctest
# test per file. Bytecode, pytest's temporary folders and matplotlib's cache stay in the build tree.
if(TARGET sensepath_python)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/python/pytest)
  foreach(suite scenario plan studies examples)
    add_test(NAME Python.${suite}
      COMMAND ${SENSEPATH_PYTHON} -m pytest -q -p no:cacheprovider
              --basetemp=${CMAKE_BINARY_DIR}/python/pytest/${suite}
              ${CMAKE_CURRENT_SOURCE_DIR}/python/test_${suite}.py)
    set_tests_properties(Python.${suite} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${SENSEPATH_PYTHON_DIR};SENSEPATH_BIN=${CMAKE_BINARY_DIR}/bin/sensepath;SENSEPATH_SOURCE=${CMAKE_SOURCE_DIR};SENSEPATH_CACHE_DIR=${CMAKE_BINARY_DIR}/python/cache;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;MPLCONFIGDIR=${CMAKE_BINARY_DIR}/python/matplotlib")
  endforeach()
endif()

# Properties of every registered planner (tests/properties): a small share in `make test`; the
# `property` label runs 500 scenarios per planner (over 10,000 in all) and is left out of
# `make test` (run it with `make property`).
sensepath_add_test(properties_test
  SOURCES properties/planner_properties_test.cc
  LIBS sensepath::experiments sensepath_test_support)
add_test(NAME Property.EveryPlannerOnThousandsOfScenarios COMMAND properties_test)
set_tests_properties(Property.EveryPlannerOnThousandsOfScenarios PROPERTIES LABELS property
  TIMEOUT 14400 ENVIRONMENT "${SENSEPATH_TEST_ENVIRONMENT};SENSEPATH_PROPERTY_SCENARIOS=500;SENSEPATH_PROPERTY_INVARIANCE=10")

# Every GoogleTest test of this file with the environment of SENSEPATH_TEST_ENVIRONMENT (caches
# in the build tree); after the last sensepath_add_test.
sensepath_set_test_environment()
