# sensepath::dubins: Dubins paths, optimal attack heading, Dubins strings and the
# constrained-end optimizers (thesis §1.2.2, ch. 2).
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

sensepath_add_library(dubins
  SOURCES src/dubins_path.cc src/attack_heading.cc src/dubins_string.cc src/search.cc
          src/nlopt_search.cc src/ipopt_search.cc src/planners.cc src/global.cc src/register.cc
  PUBLIC_DEPS sensepath::core
  PRIVATE_DEPS NLopt::nlopt PkgConfig::IPOPT Threads::Threads)
