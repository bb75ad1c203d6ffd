#pragma once
#include "sensepath/core/registry.h"

namespace sensepath::linkage {

/// Adds the linkage planners (thesis §2.3) to `registry`.
void RegisterLinkagePlanners(PlannerRegistry& registry);

}  // namespace sensepath::linkage
