#include "sensepath/discrete/branch.h"

#include <cmath>
#include <limits>
#include <random>

#include "sensepath/core/angle.h"
#include "sensepath/discrete/heuristic.h"
#include "sensepath/discrete/potential_multi.h"
#include "sensepath/discrete/potential_single.h"
#include "stops.h"

namespace sensepath::discrete {

void BranchOptions::Declare(OptionSet& set) {
  set.Add("sensing", &sensing, "where targets are sensed", {"nodes", "along"});
  set.Add("tree", &tree, "tree shape; auto prunes below 0.4706 rad", {"auto", "pruned", "full"});
  set.Add("field", &field, "potential path branched from", {"single", "multi"});
  set.Add("branch_probability", &branch_probability, "chance of branching at each node", 0.0, 1.0);
  set.Add("points", &points, "random points per branching", 1, 1000);
  set.Add("region", &region, "where random points are drawn", {"local", "targets"});
  set.Add("region_margin", &region_margin, "targets region: growth of the bounding box, sensor widths",
          0.0, 1e3);
  set.Add("local_radius", &local_radius, "local region: disc radius, turn radii", 1e-6, 1e3);
  set.Add("max_branch_depth", &max_branch_depth, "nested branchings", 0, 100);
  set.Add("max_local_paths", &max_local_paths, "local paths in all passes", 0);
  set.Add("passes", &passes, "passes from the root; 0 = until max_local_paths are flown", 0);
  set.Add("local_max_steps", &local_max_steps, "steps of one local path", 1);
  set.Add("max_steps", &max_steps, "steps of one potential path", 1);
  set.Add("special_case", &special_case, "§3.1.4 turn-circle rule");
}

bool BranchOptions::IsValid(std::string* error) const {
  if (points < 1) {
    *error = "points must be at least 1";
    return false;
  }
  return true;
}

namespace {

class Brancher {
 public:
  Brancher(const TreeModel& model, const BranchOptions& o, uint64_t seed, Budget& budget)
      : model_(model), o_(o), rng_(seed), budget_(budget) {
    const auto& t = model.scenario().targets;
    lo_ = hi_ = t[0];
    for (const auto& p : t) {
      lo_ = lo_.cwiseMin(p);
      hi_ = hi_.cwiseMax(p);
    }
    const double margin = o.region_margin * SensorWidth(model.scenario().sensor);
    lo_.array() -= margin;
    hi_.array() += margin;
  }

  double U() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }

  Eigen::Vector2d RandomPoint(const NodeState& at) {
    if (o_.region == "local") {
      const double r = o_.local_radius * std::sqrt(U()), a = kTwoPi * U();
      return {at.frame.x + r * std::cos(a), at.frame.y + r * std::sin(a)};
    }
    return {lo_.x() + (hi_.x() - lo_.x()) * U(), lo_.y() + (hi_.y() - lo_.y()) * U()};
  }

  // Algorithm 2 from `start`, whose path from the root is `prefix`.
  void Branch(const NodeState& start, std::vector<Move>& prefix, int depth) {
    if (stopped_ || (stopped_ = budget_.TimeUp())) return;
    // Line 1: the potential path from here, cut when it is no shorter than the best.
    std::vector<Move> moves;
    std::vector<NodeState> nodes;  // nodes[k]: where move k starts; then the end
    NodeState n = start;
    const int cap = std::min(o_.max_steps, best_steps_ - 1 - static_cast<int>(prefix.size()));
    const bool multi = o_.field == "multi";
    Walk(model_, n, std::max(cap, 0), nullptr, &moves, [&](const NodeState& at) {
      nodes.push_back(at);
      bool vanished = false;
      return multi ? MultiSourceMove(model_, at, o_.special_case, &vanished)
                   : GreedyMove(model_, at, model_.scenario().targets[NearestUnsensed(model_, at)],
                                o_.special_case);
    });
    nodes.push_back(n);
    if (n.sensed == model_.all() &&
        static_cast<int>(prefix.size() + moves.size()) < best_steps_) {  // lines 2-4
      best_steps_ = static_cast<int>(prefix.size() + moves.size());
      best_ = prefix;
      best_.insert(best_.end(), moves.begin(), moves.end());
      budget_.MarkBest();
    }
    if (depth >= o_.max_branch_depth) return;
    // Lines 5-11: branch along the path.
    const size_t base = prefix.size();
    for (size_t k = 0; k + 1 < nodes.size(); ++k) {
      if (U() >= o_.branch_probability) continue;
      prefix.resize(base);
      prefix.insert(prefix.end(), moves.begin(), moves.begin() + k);
      const size_t here = prefix.size();
      for (int r = 0; r < o_.points; ++r) {
        if (local_paths_ >= o_.max_local_paths) return;
        if (budget_.TimeUp()) {
          stopped_ = true;
          return;
        }
        ++local_paths_;
        const Eigen::Vector2d goal = RandomPoint(nodes[k]);
        NodeState m = nodes[k];
        prefix.resize(here);
        const int room = std::min(o_.local_max_steps, best_steps_ - 1 - static_cast<int>(here));
        if (room <= 0) break;
        GreedyWalkToPoint(model_, m, goal, o_.special_case, room, &prefix);
        Branch(m, prefix, depth + 1);
      }
    }
    prefix.resize(base);
  }

  const TreeModel& model_;
  const BranchOptions& o_;
  std::mt19937_64 rng_;
  Budget& budget_;
  Eigen::Vector2d lo_, hi_;
  int best_steps_ = std::numeric_limits<int>::max();
  std::vector<Move> best_;
  int local_paths_ = 0;
  bool stopped_ = false;
};

}  // namespace

PlanResult BranchPlanner::DoPlan(const Scenario& scenario, const PlanOptions& options,
                                 Budget& budget) const {
  const TreeModel model(scenario, options.step_rad, TreeShapeFromString(options_.tree),
                        SensingRuleFromString(options_.sensing));
  PlanResult result;
  Brancher b(model, options_, options.seed, budget);
  // A feasible path first (the single-source path always converges, §3.3.1).
  {
    std::vector<Move> seed;
    NodeState n = model.Root();
    if (GreedyWalk(model, n, options_.special_case, options_.max_steps, nullptr, &seed) ==
        WalkEnd::kDone) {
      b.best_ = seed;
      b.best_steps_ = static_cast<int>(seed.size());
    }
  }
  // Algorithm 2 is one pass of random draws; it is repeated from the root, each pass drawing
  // afresh, until max_local_paths local paths are flown (or `passes` passes, when given). One
  // pass finds the turn that a scenario's best path needs near its start only when the start
  // is branched and a point there is drawn (a few in a hundred on the demo scenario); the
  // passes make that likely. A pass may fly no local path (short paths, few draws), so the
  // passes are capped by max_local_paths too; without branching every pass is the same
  // potential path, so there is one.
  const bool branches = options_.branch_probability > 0 && options_.max_branch_depth > 0;
  const int max_passes =
      !branches ? 1 : options_.passes > 0 ? options_.passes : options_.max_local_paths;
  int passes = 0;
  do {
    std::vector<Move> prefix;
    b.Branch(model.Root(), prefix, 0);
    ++passes;
  } while (passes < max_passes && !b.stopped_ && b.local_paths_ < options_.max_local_paths);
  const bool have_best = b.best_steps_ != std::numeric_limits<int>::max();
  if (b.stopped_) {
    StopForTime(options, have_best, &result);
  } else if (!have_best) {
    result.status = PlanStatus::kStepLimit;
    result.message = "no potential path sensed every target within max_steps";
  }
  result.path = model.ToPath(b.best_);
  result.stats.iterations = b.local_paths_;
  result.stats.nodes_expanded = static_cast<int64_t>(b.best_.size());
  result.details = {{"steps", static_cast<int>(b.best_.size())},
                    {"local_paths", b.local_paths_},
                    {"passes", passes},
                    {"field", options_.field},
                    {"pruned_tree", model.geometry().pruned()},
                    {"sensing", options_.sensing}};
  return result;
}

}  // namespace sensepath::discrete
