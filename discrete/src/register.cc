#include "sensepath/discrete/register.h"

#include "sensepath/discrete/lrta.h"
#include "sensepath/discrete/optimal.h"
#include "sensepath/discrete/potential_single.h"

namespace sensepath::discrete {

void RegisterDiscretePlanners(PlannerRegistry& registry) {
  registry.Add<PotentialSinglePlanner>(
      "potential-single", "single-source potential field: greedy to the nearest target (§3.3.1)");
  registry.Add<LrtaPlanner>("lrta", "LRTA* tree search until no heuristic changes (§3.5)");
  LrtaOptions nilrta;
  nilrta.stop = "run_limit";
  registry.Add<LrtaPlanner>(
      "nilrta", "LRTA* stopped after run_limit trials without improvement (§3.5.4)", nilrta);
  registry.Add<OptimalPlanner>(
      "optimal", "exact A* over the same tree with a tabulated one-target heuristic (proves it)");
}

}  // namespace sensepath::discrete
