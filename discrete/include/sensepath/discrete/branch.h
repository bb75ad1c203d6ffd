#pragma once
// Random branching from the potential-field path (thesis §3.4, Algorithm 2). The potential path
// (single-source for branch-single, multi-source for branch-multi) is flown from the root; at
// each of its nodes the search branches with probability branch_probability: it draws `points`
// random points, flies a local single-source path to each (until the point lies inside the
// footprint, Algorithm 2 line 10), and from the end of each local path starts again -- a new
// potential path, branching along it. A branch ends when every target is sensed or when it is no
// shorter than the best path. Branching is bounded by max_branch_depth (nested branchings) and
// max_local_paths (local paths in all); every draw comes from the seeded generator.
//
// Random points are drawn uniformly from `region`: "targets" = the targets' bounding box grown
// by region_margin sensor widths (y_sensor of §3.5.1) on every side; "local" = the disc of
// radius local_radius turn radii about the branching node. Both are drawn in the tree's search
// frame (tree.h), so the draws follow the scenario when it is moved, rotated, mirrored or scaled.

#include <string>

#include "sensepath/core/options.h"
#include "sensepath/core/planner.h"
#include "sensepath/discrete/tree.h"

namespace sensepath::discrete {

struct BranchOptions {
  std::string sensing = "nodes";    ///< nodes | along
  std::string tree = "auto";        ///< auto | pruned | full
  std::string field = "single";     ///< single | multi: the potential path branched from
  double branch_probability = 0.3;  ///< chance of branching at each node of a path
  int points = 4;                   ///< random points per branching
  std::string region = "targets";   ///< targets | local
  double region_margin = 0.5;       ///< "targets": growth of the bounding box, sensor widths
  double local_radius = 3.0;        ///< "local": disc radius, turn radii
  int max_branch_depth = 3;         ///< nested branchings
  int max_local_paths = 2000;       ///< local paths in all
  int local_max_steps = 60;         ///< steps of one local path
  int max_steps = 2000;             ///< steps of one potential path
  bool special_case = true;         ///< §3.1.4 rule

  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

class BranchPlanner : public PlannerWithOptions<BranchOptions> {
 public:
  using PlannerWithOptions::PlannerWithOptions;

 private:
  PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                    Budget& budget) const override;
};

}  // namespace sensepath::discrete
