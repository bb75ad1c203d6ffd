#pragma once
#include "sensepath/core/registry.h"

namespace sensepath::touring {

/// Adds `touring` (open paths, closed tours with a given or a free start; footprints, disk
/// sensors and disk regions).
void RegisterTouringPlanners(PlannerRegistry& registry);

}  // namespace sensepath::touring
