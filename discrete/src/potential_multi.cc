#include "sensepath/discrete/potential_multi.h"

#include <cmath>

namespace sensepath::discrete {

Move MultiSourceMove(const TreeModel& model, const NodeState& node, bool special_case,
                     bool* degenerate) {
  const auto& targets = model.scenario().targets;
  const Frame& f = node.frame;
  double fx = 0, fy = 0, scale = 0;
  for (int i = 0; i < model.target_count(); ++i) {
    if (node.sensed & (TargetMask{1} << i)) continue;
    const double dx = targets[i].x() - f.x, dy = targets[i].y() - f.y;
    const double d = std::sqrt(dx * dx + dy * dy);
    if (d == 0) continue;
    const double w = 1.0 + (f.c * dx + f.s * dy) / d;  // 1 + cos(gamma_i)
    fx += w * dx;
    fy += w * dy;
    scale += d;
  }
  const int nearest = NearestUnsensed(model, node);
  const Eigen::Vector2d& near_target = targets[nearest];
  *degenerate = std::hypot(fx, fy) <= 1e-9 * std::max(scale, 1.0);
  if (*degenerate) return GreedyMove(model, node, near_target, special_case);
  const Move m = GreedyMove(model, node, {f.x + fx, f.y + fy}, false);
  return special_case ? AvoidBlindTurn(model, node, m, near_target) : m;
}

PlanResult PotentialMultiPlanner::DoPlan(const Scenario& scenario, const PlanOptions& options,
                                         Budget& budget) const {
  const TreeModel model(scenario, options.step_rad, TreeShapeFromString(options_.tree),
                        SensingRuleFromString(options_.sensing));
  std::vector<Move> moves;
  NodeState node = model.Root();
  int degenerate = 0;
  const WalkEnd end =
      Walk(model, node, options_.max_steps, &budget, &moves, [&](const NodeState& n) {
        bool vanished = false;
        const Move m = MultiSourceMove(model, n, options_.special_case, &vanished);
        degenerate += vanished;
        return m;
      });
  PlanResult result = WalkResult(model, moves, end, options_.max_steps,
                                 " (the multi-source field need not converge, §3.3.2)",
                                 options_.sensing, options, budget);
  result.details["degenerate_steps"] = degenerate;
  return result;
}

}  // namespace sensepath::discrete
