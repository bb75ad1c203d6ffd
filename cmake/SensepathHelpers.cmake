# sensepath_add_library(NAME folder) : one static library per component folder, aliased
# as sensepath::NAME, public headers under <folder>/include.
function(sensepath_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(sensepath_${name} STATIC ${ARG_SOURCES})
  add_library(sensepath::${name} ALIAS sensepath_${name})
  target_include_directories(sensepath_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(sensepath_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# The environment of every test: the binary under test, and every cache (sensepath's step
# tables, matplotlib's and fontconfig's caches) inside the build tree, so that tests never write
# into the user's home.
set(SENSEPATH_TEST_ENVIRONMENT
    "SENSEPATH_BIN=${CMAKE_BINARY_DIR}/bin/sensepath"
    "SENSEPATH_CACHE_DIR=${CMAKE_BINARY_DIR}/test-home/sensepath-cache"
    "XDG_CACHE_HOME=${CMAKE_BINARY_DIR}/test-home/cache"
    "XDG_CONFIG_HOME=${CMAKE_BINARY_DIR}/test-home/config"
    "MPLCONFIGDIR=${CMAKE_BINARY_DIR}/test-home/matplotlib")

# sensepath_add_test(NAME SOURCES... LIBS ...) : one GoogleTest executable, every test
# registered with ctest individually (gtest_discover_tests).
function(sensepath_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  set_property(GLOBAL APPEND PROPERTY SENSEPATH_GTEST_TARGETS ${name})
endfunction()

# sensepath_set_test_environment() : after the last sensepath_add_test of the directory, gives
# every discovered test SENSEPATH_TEST_ENVIRONMENT. gtest_discover_tests cannot pass a list
# value (it splits ENVIRONMENT's entries into separate arguments), so a ctest include file,
# read after the discovered tests' own, sets it from their lists of names.
function(sensepath_set_test_environment)
  get_property(targets GLOBAL PROPERTY SENSEPATH_GTEST_TARGETS)
  set(file "${CMAKE_CURRENT_BINARY_DIR}/sensepath_test_environment.cmake")
  set(lists "")
  foreach(t IN LISTS targets)
    string(APPEND lists " ${t}_TESTS")
  endforeach()
  file(WRITE "${file}"
       "foreach(t IN LISTS${lists})\n"
       "  set_tests_properties(\"\${t}\" PROPERTIES ENVIRONMENT [==[${SENSEPATH_TEST_ENVIRONMENT}]==])\n"
       "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${file}")
endfunction()
