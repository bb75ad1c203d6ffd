#include "sensepath/discrete/register.h"

#include "sensepath/discrete/potential_single.h"

namespace sensepath::discrete {

void RegisterDiscretePlanners(PlannerRegistry& registry) {
  registry.Add<PotentialSinglePlanner>(
      "potential-single", "single-source potential field: greedy to the nearest target (§3.3.1)");
}

}  // namespace sensepath::discrete
