#pragma once
#include "sensepath/core/registry.h"

namespace sensepath::dubins {

/// Adds the constrained-end planners (thesis ch. 2: dubins-global, dubins-bracket,
/// dubins-bracket-boundary, dubins-parabola, dubins-reduced, dubins-nlopt, dubins-ipopt).
void RegisterDubinsPlanners(PlannerRegistry& registry);

}  // namespace sensepath::dubins
