# One libFuzzer harness per reader (fuzz.h). With SENSEPATH_FUZZ (the `fuzz` preset, clang):
# fuzz_<harness> executables for `make fuzz` (scripts/run-fuzz). Otherwise: replay executables
# and one ctest per harness that runs its whole corpus, so every input that ever crashed stays
# a regression test of `make test`.
set(SENSEPATH_FUZZ_HARNESSES scenario_json targets_txt dtspn plan_json config dubins_line results_db)

if(SENSEPATH_FUZZ)
  add_custom_target(fuzz_harnesses)  # what `make fuzz` builds (not the CLI)
  foreach(h IN LISTS SENSEPATH_FUZZ_HARNESSES)
    add_executable(fuzz_${h} ${h}.cc)
    target_link_libraries(fuzz_${h} PRIVATE sensepath::experiments)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${h} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    add_dependencies(fuzz_harnesses fuzz_${h})
  endforeach()
else()
  set(replay_dir ${CMAKE_BINARY_DIR}/fuzz-replay)
  file(MAKE_DIRECTORY ${replay_dir})
  foreach(h IN LISTS SENSEPATH_FUZZ_HARNESSES)
    add_executable(fuzz_replay_${h} ${h}.cc replay_main.cc)
    target_link_libraries(fuzz_replay_${h} PRIVATE sensepath::experiments)
    set_target_properties(fuzz_replay_${h} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    add_test(NAME Fuzz.Replay.${h}
             COMMAND fuzz_replay_${h} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h}
             WORKING_DIRECTORY ${replay_dir})
  endforeach()
endif()
