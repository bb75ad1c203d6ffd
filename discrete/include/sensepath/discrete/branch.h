#pragma once
// Random branching from the potential-field path (thesis §3.4, Algorithm 2). The potential path
// (single-source for branch-single, multi-source for branch-multi) is flown from the root; at
// each of its nodes the search branches with probability branch_probability: it draws `points`
// random points, flies a local single-source path to each (until the point lies inside the
// footprint, Algorithm 2 line 10), and from the end of each local path starts again -- a new
// potential path, branching along it. A branch ends when every target is sensed or when it is no
// shorter than the best path. One such pass is bounded by max_branch_depth (nested
// branchings); passes are repeated from the root with fresh draws until max_local_paths local
// paths are flown in all (or as many passes were made), or `passes` passes when it is given.
// Every draw comes from the seeded generator.
//
// Random points are drawn uniformly from `region`: "local" (the default) = the disc of radius
// local_radius turn radii about the branching node; "targets" = the targets' bounding box grown
// by region_margin sensor widths (y_sensor of §3.5.1) on every side. A point within a turn
// radius or so of the node bends the next few steps of the path, which is what a potential
// path most often needs (a first turn the other way, one straight step before the last
// target); a point among the targets mostly leads where the field goes anyway. Both are drawn
// in the tree's search frame (tree.h), so the draws follow the scenario when it is moved,
// rotated, mirrored or scaled.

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
  std::string region = "local";     ///< local | targets
  double region_margin = 0.5;       ///< "targets": growth of the bounding box, sensor widths
  double local_radius = 1.5;        ///< "local": disc radius, turn radii
  int max_branch_depth = 3;         ///< nested branchings
  int max_local_paths = 20000;      ///< local paths in all passes
  int passes = 0;                   ///< passes from the root; 0 = until max_local_paths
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
