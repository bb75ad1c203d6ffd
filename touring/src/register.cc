#include "sensepath/touring/register.h"

#include "sensepath/touring/planner.h"

namespace sensepath::touring {

void RegisterTouringPlanners(PlannerRegistry& registry) {
  registry.Add<TouringPlanner>(
      "touring",
      "sampled sensing sets, exact or large-neighbourhood search over orders and samples, then "
      "resampling around the best route: open paths and closed tours (the Dubins TSP with "
      "neighbourhoods)",
      Capabilities{.open_paths = true, .closed_tours = true, .free_start = true, .footprints = true,
                   .disk_sensor = true, .disk_regions = true});
}

}  // namespace sensepath::touring
