#include "sensepath/discrete/potential_single.h"

#include <limits>

#include "stops.h"

namespace sensepath::discrete {

void GreedyOptions::Declare(OptionSet& set) {
  set.Add("sensing", &sensing, "where targets are sensed", {"nodes", "along"});
  set.Add("tree", &tree, "tree shape; auto prunes below 0.4706 rad", {"auto", "pruned", "full"});
  set.Add("special_case", &special_case, "turn away when the wanted turn circle never senses (§3.1.4)");
  set.Add("max_steps", &max_steps, "step cap (status step_limit when reached)", 1);
}

bool GreedyOptions::IsValid(std::string* error) const {
  if (max_steps < 1) {
    *error = "max_steps must be at least 1";
    return false;
  }
  return true;
}

int NearestUnsensed(const TreeModel& model, const NodeState& node) {
  const Scenario& scenario = model.scenario();
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < scenario.targets.size(); ++i) {
    if (node.sensed & (TargetMask{1} << i)) continue;
    const double dx = scenario.targets[i].x() - node.frame.x;
    const double dy = scenario.targets[i].y() - node.frame.y;
    const double d = dx * dx + dy * dy;
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

Move GreedyMove(const TreeModel& model, const NodeState& node, const Eigen::Vector2d& goal,
                bool special_case) {
  const TreeGeometry& g = model.geometry();
  Move best = Move::kStraight;
  double best_d = std::numeric_limits<double>::infinity();
  for (Move m : {Move::kLeft, Move::kRight, Move::kStraight}) {
    if (!model.Allowed(node, m)) continue;
    const Frame child = g.Child(node.frame, m);
    const double dx = goal.x() - child.x, dy = goal.y() - child.y;
    const double d = dx * dx + dy * dy;
    if (d < best_d) {
      best_d = d;
      best = m;
    }
  }
  return special_case ? AvoidBlindTurn(model, node, best, goal) : best;
}

Move AvoidBlindTurn(const TreeModel& model, const NodeState& node, Move best,
                    const Eigen::Vector2d& goal) {
  if (best == Move::kStraight) return best;
  const TreeGeometry& g = model.geometry();
  const Frame best_frame = g.Child(node.frame, best);
  // §3.1.4: circling about a centre c senses only the annulus swept by the footprint; the disc
  // of radius dist(c, footprint) is never sensed. If the goal lies in it, turn the other way
  // (or go straight when the look-back forbids the other turn) until the centre has moved off.
  const double sigma = best == Move::kLeft ? 1.0 : -1.0;
  const double r = g.turn_radius();
  const double blind = model.scenario().sensor.DistanceTo({0.0, sigma * r});
  const double cx = best_frame.x - best_frame.s * sigma * r;
  const double cy = best_frame.y + best_frame.c * sigma * r;
  if (std::hypot(goal.x() - cx, goal.y() - cy) >= blind) return best;
  const Move other = best == Move::kLeft ? Move::kRight : Move::kLeft;
  return model.Allowed(node, other) ? other : Move::kStraight;
}

WalkEnd GreedyWalk(const TreeModel& model, NodeState& node, bool special_case, int max_steps,
                   Budget* budget, std::vector<Move>* moves) {
  return Walk(model, node, max_steps, budget, moves, [&](const NodeState& n) {
    return GreedyMove(model, n, model.scenario().targets[NearestUnsensed(model, n)], special_case);
  });
}

void GreedyWalkToPoint(const TreeModel& model, NodeState& node, const Eigen::Vector2d& goal,
                       bool special_case, int max_steps, std::vector<Move>* moves) {
  const Footprint& sensor = model.scenario().sensor;
  Walk(model, node, max_steps, nullptr, moves, [&](const NodeState& n) {
    return sensor.Contains(n.frame.ToBody(goal)) ? Move::kNone : GreedyMove(model, n, goal, special_case);
  });
}

PlanResult PotentialSinglePlanner::DoPlan(const Scenario& scenario, const PlanOptions& options,
                                          Budget& budget) const {
  const TreeModel model(scenario, options.step_rad, TreeShapeFromString(options_.tree),
                        SensingRuleFromString(options_.sensing));
  std::vector<Move> moves;
  NodeState node = model.Root();
  const WalkEnd end =
      GreedyWalk(model, node, options_.special_case, options_.max_steps, &budget, &moves);
  return WalkResult(model, moves, end, options_.max_steps, "", options_.sensing, options, budget);
}

PlanResult WalkResult(const TreeModel& model, const std::vector<Move>& moves, WalkEnd end,
                      int max_steps, const std::string& step_note, const std::string& sensing,
                      const PlanOptions& options, Budget& budget) {
  PlanResult result;
  if (end == WalkEnd::kStepLimit) {
    result.status = PlanStatus::kStepLimit;
    result.message = "step cap of " + std::to_string(max_steps) + " reached" + step_note;
  } else if (end == WalkEnd::kTimeLimit) {
    StopForTime(options, false, &result);
  }
  result.path = model.ToPath(moves);
  budget.MarkBest();
  const int steps = static_cast<int>(moves.size());
  result.stats.iterations = steps;
  result.stats.nodes_expanded = steps;
  result.stats.peak_nodes = steps + 1;
  result.details = {{"steps", steps},
                    {"pruned_tree", model.geometry().pruned()},
                    {"sensing", sensing}};
  return result;
}

}  // namespace sensepath::discrete
