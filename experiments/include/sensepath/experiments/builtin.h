#pragma once
// What the command line and the experiment runner see: every registered planner, and the
// built-in demo scenario.

#include "sensepath/core/registry.h"
#include "sensepath/core/scenario.h"
#include "sensepath/search/parameterization.h"

namespace sensepath::experiments {

/// A registry holding every planner of every component.
PlannerRegistry BuiltinRegistry();
/// Every parameterization of the constrained-end searches by name (dubins, dubins-reduced,
/// linkage), for `sensepath landscape`.
search::ParameterizationRegistry BuiltinParameterizations();

/// The built-in three-target scenario of `sensepath demo`: thesis vehicle and footprint,
/// targets and start inside the 2.35 R_t square world of §4.1.1.
Scenario DemoScenario();

}  // namespace sensepath::experiments
