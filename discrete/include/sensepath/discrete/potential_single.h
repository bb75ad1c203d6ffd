#pragma once
// Single-source potential field (thesis §3.3.1, Algorithm 1): at every node of the path tree the
// vehicle picks the nearest unsensed target and moves to the child nearest it, turning the other
// way while the turn it wants would circle the target without ever sensing it (§3.1.4). Greedy
// and fast; the seed path of LRTA* (§3.5.3) and the local planner of random branching (§3.4).

#include <string>

#include "sensepath/core/options.h"
#include "sensepath/core/planner.h"
#include "sensepath/discrete/tree.h"

namespace sensepath::discrete {

struct GreedyOptions {
  std::string sensing = "nodes";  ///< nodes | along (SensingRule)
  std::string tree = "auto";      ///< auto | pruned | full (TreeShape)
  bool special_case = true;       ///< the turn-circle rule of §3.1.4
  int max_steps = 5000;           ///< step cap; reaching it is reported as kStepLimit

  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

/// The state of a walk through the tree: pose, the last two moves (for the look-back) and the
/// targets sensed so far.
struct TreeWalker {
  Pose pose;
  Move last = Move::kNone;
  Move before = Move::kNone;
  TargetMask sensed = 0;
};

/// One greedy step toward `goal` (Algorithm 1, lines 5-6, with the §3.1.4 rule): the allowed
/// child nearest the goal, or the other turn when that child's turn circle would never sense it.
Move GreedyMove(const Scenario& scenario, const TreeGeometry& geometry, const TreeWalker& walker,
                const Eigen::Vector2d& goal, bool special_case);

/// Index of the unsensed target nearest the walker, or -1 when all are sensed.
int NearestUnsensed(const Scenario& scenario, const TreeWalker& walker);

class PotentialSinglePlanner : public Planner {
 public:
  using Options = GreedyOptions;
  PotentialSinglePlanner(std::string name, Options options)
      : Planner(std::move(name)), options_(std::move(options)) {}

 private:
  PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                    Budget& budget) const override;
  Options options_;
};

}  // namespace sensepath::discrete
