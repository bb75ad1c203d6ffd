# sensepath::search: the constrained-end search layer (thesis §2.2-2.3) between core and the
# parameterizations (dubins/, linkage/): the evaluator, the search methods, the order loop,
# the planner template and landscapes.
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

sensepath_add_library(search
  SOURCES src/evaluator.cc src/grid.cc src/bracket.cc src/bracket_boundary.cc src/parabola.cc
          src/nlopt.cc src/ipopt.cc src/orders.cc src/parameterization.cc src/order_loop.cc
          src/landscape.cc
  PUBLIC_DEPS sensepath::core
  PRIVATE_DEPS NLopt::nlopt PkgConfig::IPOPT)
