#include "sensepath/discrete/potential_single.h"

#include <limits>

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

int NearestUnsensed(const Scenario& scenario, const TreeWalker& w) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < scenario.targets.size(); ++i) {
    if (w.sensed & (TargetMask{1} << i)) continue;
    const double d = (scenario.targets[i] - w.pose.position()).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

Move GreedyMove(const Scenario& scenario, const TreeGeometry& g, const TreeWalker& w,
                const Eigen::Vector2d& goal, bool special_case) {
  Move best = Move::kStraight;
  Pose best_pose;
  double best_d = std::numeric_limits<double>::infinity();
  for (Move m : {Move::kLeft, Move::kRight, Move::kStraight}) {
    if (!g.Allowed(m, w.last, w.before)) continue;
    const Pose child = g.Child(w.pose, m);
    const double d = (goal - child.position()).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = m;
      best_pose = child;
    }
  }
  if (!special_case || best == Move::kStraight) return best;
  // §3.1.4: circling about a centre c senses only the annulus swept by the footprint; the disc
  // of radius dist(c, footprint) is never sensed. If the goal lies in it, turn the other way
  // (or go straight when the look-back forbids the other turn) until the centre has moved off.
  const double sigma = best == Move::kLeft ? 1.0 : -1.0;
  const Eigen::Vector2d centre_body(0.0, sigma * g.turn_radius());
  const double blind = scenario.sensor.DistanceTo(centre_body);
  if ((goal - best_pose.ToWorld(centre_body)).norm() >= blind) return best;
  const Move other = best == Move::kLeft ? Move::kRight : Move::kLeft;
  return g.Allowed(other, w.last, w.before) ? other : Move::kStraight;
}

PlanResult PotentialSinglePlanner::DoPlan(const Scenario& scenario, const PlanOptions& options,
                                          Budget& budget) const {
  const TreeGeometry g(scenario.vehicle.turn_radius, options.step_rad,
                       TreeShapeFromString(options_.tree));
  const SensingRule rule = SensingRuleFromString(options_.sensing);
  const TargetMask all = AllTargets(scenario.targets.size());

  PlanResult result;
  result.path = Path(scenario.start, g.turn_radius());
  TreeWalker w;
  w.pose = scenario.start;
  w.sensed = SenseAt(scenario, w.pose, 0);
  int steps = 0;
  while (w.sensed != all) {
    if (steps >= options_.max_steps) {
      result.status = PlanStatus::kStepLimit;
      result.message = "step cap of " + std::to_string(options_.max_steps) + " reached";
      break;
    }
    if (budget.TimeUp()) {
      result.status = PlanStatus::kTimeLimit;
      result.message = "time limit reached before every target was sensed";
      break;
    }
    const int target = NearestUnsensed(scenario, w);
    const Move m = GreedyMove(scenario, g, w, scenario.targets[target], options_.special_case);
    const Pose next = g.Child(w.pose, m);
    w.sensed = rule == SensingRule::kAlong ? SenseAlong(scenario, g, w.pose, m, w.sensed)
                                           : SenseAt(scenario, next, w.sensed);
    w.pose = next;
    w.before = w.last;
    w.last = m;
    result.path.Append(ToSegmentKind(m), g.ds());
    ++steps;
  }
  budget.MarkBest();
  result.stats.iterations = steps;
  result.stats.nodes_expanded = steps;
  result.stats.peak_nodes = steps + 1;
  result.details = {{"steps", steps}, {"pruned_tree", g.pruned()}, {"sensing", options_.sensing}};
  return result;
}

}  // namespace sensepath::discrete
