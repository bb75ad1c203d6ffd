# sensepath_add_library(NAME folder) : one static library per component folder, aliased
# as sensepath::NAME, public headers under <folder>/include.
function(sensepath_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(sensepath_${name} STATIC ${ARG_SOURCES})
  add_library(sensepath::${name} ALIAS sensepath_${name})
  target_include_directories(sensepath_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(sensepath_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# sensepath_add_test(NAME SOURCES... LIBS ...) : one GoogleTest executable, every test
# registered with ctest individually (gtest_discover_tests).
function(sensepath_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SENSEPATH_BIN=${CMAKE_BINARY_DIR}/bin/sensepath")
endfunction()
