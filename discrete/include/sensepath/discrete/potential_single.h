#pragma once
// Single-source potential field (thesis §3.3.1, Algorithm 1): at every node of the path tree the
// vehicle picks the nearest unsensed target and moves to the child nearest it, turning the other
// way while the turn it wants would circle the target without ever sensing it (§3.1.4). Greedy
// and fast; the seed path of LRTA* (§3.5.3) and the local planner of random branching (§3.4).

#include <string>
#include <vector>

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

/// One greedy step toward `goal` (Algorithm 1, lines 5-6, with the §3.1.4 rule): the allowed
/// child nearest the goal, or the other turn when that child's turn circle would never sense it.
Move GreedyMove(const TreeModel& model, const NodeState& node, const Eigen::Vector2d& goal,
                bool special_case);

/// The §3.1.4 rule alone: `best` unless it is a turn whose circle (after the step) holds
/// `goal` in the disc the footprint never sweeps; then the other turn, or straight when the
/// look-back forbids it.
Move AvoidBlindTurn(const TreeModel& model, const NodeState& node, Move best,
                    const Eigen::Vector2d& goal);

/// Index of the unsensed target nearest the node, or -1 when all are sensed.
int NearestUnsensed(const TreeModel& model, const NodeState& node);

/// Why a walk stopped.
enum class WalkEnd { kDone, kStepLimit, kTimeLimit };

/// The one walk loop of the potential fields (§3.3) and the branching (§3.4): from `node`, the
/// move `next(node)` until every target is sensed, `next` returns kNone (its own goal reached),
/// `max_steps` steps were taken or the budget's time is up (budget may be null). Appends the
/// moves to `moves` and leaves `node` at the end of the walk.
template <class NextMove>
WalkEnd Walk(const TreeModel& model, NodeState& node, int max_steps, Budget* budget,
             std::vector<Move>* moves, NextMove next) {
  for (int steps = 0; node.sensed != model.all(); ++steps) {
    if (steps >= max_steps) return WalkEnd::kStepLimit;
    if (budget && budget->TimeUp()) return WalkEnd::kTimeLimit;
    const Move m = next(static_cast<const NodeState&>(node));
    if (m == Move::kNone) break;
    node = model.Step(node, m);
    moves->push_back(m);
  }
  return WalkEnd::kDone;
}

/// Algorithm 1 from `node`: greedy steps to the nearest unsensed target (Walk).
WalkEnd GreedyWalk(const TreeModel& model, NodeState& node, bool special_case, int max_steps,
                   Budget* budget, std::vector<Move>* moves);

/// The result of a potential-field walk (§3.3): the path of `moves`, the status `end` says
/// (`step_note` explains a step cap), and the step counts and tree facts in stats and details.
PlanResult WalkResult(const TreeModel& model, const std::vector<Move>& moves, WalkEnd end,
                      int max_steps, const std::string& step_note, const std::string& sensing,
                      const PlanOptions& options, Budget& budget);

/// The overloaded SingleSource(P, R) of Algorithm 2: greedy steps toward the point `goal` until
/// it lies inside the footprint, every target is sensed, or `max_steps` were taken (Walk).
void GreedyWalkToPoint(const TreeModel& model, NodeState& node, const Eigen::Vector2d& goal,
                       bool special_case, int max_steps, std::vector<Move>* moves);

class PotentialSinglePlanner : public PlannerWithOptions<GreedyOptions> {
 public:
  using PlannerWithOptions::PlannerWithOptions;

 private:
  PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                    Budget& budget) const override;
};

}  // namespace sensepath::discrete
