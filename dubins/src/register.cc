#include "sensepath/dubins/register.h"

#include "sensepath/dubins/planners.h"

namespace sensepath::dubins {

void RegisterDubinsPlanners(PlannerRegistry& registry) {
  // A Dubins string passes exactly over every target (§2.1), so a disk sensor centred under
  // the vehicle, or a target's own disk region, senses it as the footprint does.
  const Capabilities over_targets{.disk_sensor = true, .disk_regions = true};
  registry.Add<GlobalPlanner>(
      "dubins-global", "Dubins strings, every heading on a grid, all orders: n! p^(n-1) strings (§2.2.1)",
      over_targets);
  registry.Add<BracketPlanner>(
      "dubins-bracket", "Dubins strings, bracketing search over the headings (§2.2.2, Fig. 2.4)",
      over_targets);
  registry.Add<BracketBoundaryPlanner>(
      "dubins-bracket-boundary",
      "Dubins strings, bracketing-boundary search: halve, evaluate the bounds (§2.2.2, Fig. 2.5)",
      over_targets);
  registry.Add<ParabolaPlanner>(
      "dubins-parabola", "Dubins strings, successive parabolic interpolation over the headings (§2.2.2)",
      over_targets);
  registry.Add<ReducedPlanner>(
      "dubins-reduced", "Dubins strings, first heading free, the rest by attack heading (§2.2.3)",
      over_targets);
  registry.Add<NloptPlanner>(
      "dubins-nlopt", "Dubins strings, any NLopt algorithm, then a local polish (§2.2.4)",
      over_targets);
  registry.Add<IpoptPlanner>(
      "dubins-ipopt", "Dubins strings, Ipopt with finite-difference gradients (§2.2.4)",
      over_targets);
}

}  // namespace sensepath::dubins
