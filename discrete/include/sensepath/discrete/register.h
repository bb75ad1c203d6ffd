#pragma once
#include "sensepath/core/registry.h"

namespace sensepath::discrete {

/// Adds the discrete-step planners (thesis ch. 3) to `registry`.
void RegisterDiscretePlanners(PlannerRegistry& registry);

}  // namespace sensepath::discrete
