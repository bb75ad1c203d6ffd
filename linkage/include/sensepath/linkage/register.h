#pragma once
#include "sensepath/core/registry.h"
#include "sensepath/search/parameterization.h"

namespace sensepath::linkage {

/// Adds the linkage planners (thesis §2.3) to `registry`.
void RegisterLinkagePlanners(PlannerRegistry& registry);
/// Adds "linkage" (the phi1 of §2.3, with the geometry options) to `registry`.
void RegisterLinkageParameterizations(search::ParameterizationRegistry& registry);

}  // namespace sensepath::linkage
