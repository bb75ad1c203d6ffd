#include "sensepath/linkage/register.h"

#include "sensepath/linkage/planners.h"
#include "sensepath/search/bracket.h"
#include "sensepath/search/grid.h"
#include "sensepath/search/ipopt.h"
#include "sensepath/search/nlopt.h"
#include "sensepath/search/planner.h"

namespace sensepath::linkage {

void RegisterLinkagePlanners(PlannerRegistry& registry) {
  using search::SearchPlanner;
  registry.Add<SearchPlanner<search::Grid, Linkage>>(
      "linkage-global", "linkage strings, every phi1 on a grid, all orders: n! p^n strings (§2.3)");
  registry.Add<SearchPlanner<search::Bracket, Linkage>>(
      "linkage-bracket", "linkage strings, bracketing search over the phi1 (§2.3, §2.2.2)");
  registry.Add<SearchPlanner<search::Nlopt, Linkage>>(
      "linkage-nlopt", "linkage strings, any NLopt algorithm, then a local polish (§2.3, §2.2.4)");
  registry.Add<SearchPlanner<search::Ipopt, Linkage>>(
      "linkage-ipopt", "linkage strings, Ipopt with exact gradients (§2.3, §2.2.4)");
}

void RegisterLinkageParameterizations(search::ParameterizationRegistry& registry) {
  registry.Add<Linkage>("linkage", "phi1 of every linkage segment (§2.3)");
}

}  // namespace sensepath::linkage
