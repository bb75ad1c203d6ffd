#pragma once
#include "sensepath/core/registry.h"
#include "sensepath/search/parameterization.h"

namespace sensepath::dubins {

/// Adds the constrained-end planners (thesis ch. 2: dubins-global, dubins-bracket,
/// dubins-bracket-boundary, dubins-parabola, dubins-reduced, dubins-nlopt, dubins-ipopt).
void RegisterDubinsPlanners(PlannerRegistry& registry);
/// Adds "dubins" (the headings of §2.2) and "dubins-reduced" (psi_1 alone, §2.2.3).
void RegisterDubinsParameterizations(search::ParameterizationRegistry& registry);

}  // namespace sensepath::dubins
