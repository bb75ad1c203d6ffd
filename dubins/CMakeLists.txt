# sensepath::dubins: Dubins paths, optimal attack heading, Dubins strings and the
# heading parameterizations of the constrained-end searches with the global grid planner
# (thesis §1.2.2, ch. 2).
sensepath_add_library(dubins
  SOURCES src/dubins_path.cc src/attack_heading.cc src/dubins_string.cc src/headings.cc
          src/planners.cc src/global.cc src/register.cc
  PUBLIC_DEPS sensepath::core sensepath::search
  PRIVATE_DEPS Threads::Threads)

# The one-pair and the many-pairs kernels do the same IEEE operations in the same order, so that
# they give the same lengths to the last bit (tested): no fused multiply-add contraction.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(src/dubins_path.cc PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
# DubinsShortestLengths' four-pairs-per-vector kernel, for x86-64 CPUs with AVX2; the library
# picks it at run time (__builtin_cpu_supports), so the build still runs on any x86-64.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_sources(sensepath_dubins PRIVATE src/dubins_batch_avx2.cc)
  set_source_files_properties(src/dubins_batch_avx2.cc PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
  target_compile_definitions(sensepath_dubins PRIVATE SENSEPATH_DUBINS_AVX2=1)
endif()
