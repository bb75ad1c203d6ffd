#pragma once
// Shared fixtures: seeded thesis scenarios and an independent re-fly check.

#include <vector>

#include "sensepath/core/plan_result.h"
#include "sensepath/core/scenario.h"

namespace sensepath::testing {

/// `count` scenarios of `targets` targets (or 1..8 cycling when targets == 0), thesis world.
std::vector<Scenario> ThesisScenarios(int targets, int count, uint64_t seed);

/// Independent of core/sense: flies the path in 1 ft sub-steps with exact poses (plus every
/// knot) and tests the footprint (a target's disk region: the distance) at each pose. Returns
/// "" when every target is inside the footprint at some pose, the stated length is the sum of
/// the segments and a closed tour ends at its start pose (to 1e-7 relative); else the problem.
std::string IndependentCheck(const Scenario& scenario, const PlanResult& plan);

}  // namespace sensepath::testing
