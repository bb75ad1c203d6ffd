#include "sensepath/dubins/register.h"

#include "sensepath/dubins/headings.h"
#include "sensepath/dubins/planners.h"
#include "sensepath/search/bracket.h"
#include "sensepath/search/bracket_boundary.h"
#include "sensepath/search/ipopt.h"
#include "sensepath/search/nlopt.h"
#include "sensepath/search/parabola.h"
#include "sensepath/search/planner.h"

namespace sensepath::dubins {

void RegisterDubinsPlanners(PlannerRegistry& registry) {
  using search::SearchPlanner;
  // A Dubins string passes exactly over every target (§2.1), so a disk sensor centred under
  // the vehicle, or a target's own disk region, senses it as the footprint does.
  const Capabilities over_targets{.disk_sensor = true, .disk_regions = true};
  registry.Add<GlobalPlanner>(
      "dubins-global", "Dubins strings, every heading on a grid, all orders: n! p^(n-1) strings (§2.2.1)",
      over_targets);
  registry.Add<SearchPlanner<search::Bracket, Headings>>(
      "dubins-bracket", "Dubins strings, bracketing search over the headings (§2.2.2, Fig. 2.4)",
      over_targets);
  registry.Add<SearchPlanner<search::BracketBoundary, Headings>>(
      "dubins-bracket-boundary",
      "Dubins strings, bracketing-boundary search: halve, evaluate the bounds (§2.2.2, Fig. 2.5)",
      over_targets);
  registry.Add<SearchPlanner<search::Parabola, Headings>>(
      "dubins-parabola", "Dubins strings, successive parabolic interpolation over the headings (§2.2.2)",
      over_targets);
  registry.Add<SearchPlanner<search::Bracket, FirstHeading>>(
      "dubins-reduced", "Dubins strings, first heading free, the rest by attack heading (§2.2.3)",
      over_targets);
  registry.Add<SearchPlanner<search::Nlopt, Headings>>(
      "dubins-nlopt", "Dubins strings, any NLopt algorithm, then a local polish (§2.2.4)",
      over_targets);
  registry.Add<SearchPlanner<search::Ipopt, Headings>>(
      "dubins-ipopt", "Dubins strings, Ipopt with exact gradients, from a coarse grid (§2.2.4)",
      over_targets);
}

void RegisterDubinsParameterizations(search::ParameterizationRegistry& registry) {
  registry.Add<Headings>("dubins", "the headings at the first n - 1 targets (§2.2)");
  registry.Add<FirstHeading>("dubins-reduced", "psi_1 alone, later headings by attack heading (§2.2.3)");
}

}  // namespace sensepath::dubins
