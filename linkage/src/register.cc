#include "sensepath/linkage/register.h"

#include "sensepath/linkage/planners.h"

namespace sensepath::linkage {

void RegisterLinkagePlanners(PlannerRegistry& registry) {
  registry.Add<LinkageGlobalPlanner>(
      "linkage-global", "linkage strings, every phi1 on a grid, all orders: n! p^n strings (§2.3)");
  registry.Add<LinkageBracketPlanner>(
      "linkage-bracket", "linkage strings, bracketing search over the phi1 (§2.3, §2.2.2)");
  registry.Add<LinkageNloptPlanner>(
      "linkage-nlopt", "linkage strings, any NLopt algorithm, then a local polish (§2.3, §2.2.4)");
  registry.Add<LinkageIpoptPlanner>(
      "linkage-ipopt", "linkage strings, Ipopt with finite-difference gradients (§2.3, §2.2.4)");
}

}  // namespace sensepath::linkage
