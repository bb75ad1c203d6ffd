sensepath_add_library(core
  SOURCES src/footprint.cc src/path.cc src/sense.cc src/scenario.cc src/plan_result.cc
          src/options.cc src/planner.cc src/registry.cc src/verify.cc src/error.cc src/unit_frame.cc
  PUBLIC_DEPS Eigen3::Eigen nlohmann_json::nlohmann_json)
