#include "sensepath/discrete/register.h"

#include "sensepath/discrete/branch.h"
#include "sensepath/discrete/lrta.h"
#include "sensepath/discrete/optimal.h"
#include "sensepath/discrete/potential_multi.h"
#include "sensepath/discrete/potential_single.h"

namespace sensepath::discrete {

void RegisterDiscretePlanners(PlannerRegistry& registry) {
  // The greedy walks and the branching sense through Footprint::Contains and core's
  // FirstSensing, which hold for a disk sensor too. The tree's sensing reads the one scenario
  // sensor for every target, so none of them serves targets with disk regions. LRTA* and
  // optimal may use the step table, whose cache key is the polygon's vertices: disks of any
  // radius would share one table.
  const Capabilities any_sensor{.disk_sensor = true};
  registry.Add<PotentialSinglePlanner>(
      "potential-single", "single-source potential field: greedy to the nearest target (§3.3.1)",
      any_sensor);
  registry.Add<PotentialMultiPlanner>(
      "potential-multi", "multi-source potential field F = sum (1 + cos g_i) d_i (§3.3.2)",
      any_sensor);
  registry.Add<BranchPlanner>(
      "branch-single", "random branching from the single-source path (§3.4, Algorithm 2)",
      any_sensor);
  BranchOptions multi;
  multi.field = "multi";
  registry.Add<BranchPlanner>(
      "branch-multi", "random branching from the multi-source path (§3.4)", multi, any_sensor);
  registry.Add<LrtaPlanner>("lrta", "LRTA* tree search until no heuristic changes (§3.5)");
  LrtaOptions nilrta;
  nilrta.stop = "run_limit";
  registry.Add<LrtaPlanner>(
      "nilrta", "LRTA* stopped after run_limit trials without improvement (§3.5.4)", nilrta);
  registry.Add<OptimalPlanner>(
      "optimal", "exact A* over the same tree with a tabulated one-target heuristic (proves it)");
}

}  // namespace sensepath::discrete
