#include "sensepath/discrete/optimal.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "huge_pages.h"
#include "sensepath/discrete/potential_single.h"
#include "sensepath/discrete/sensing_table.h"
#include "stops.h"

namespace sensepath::discrete {

void OptimalOptions::Declare(OptionSet& set) {
  set.Add("sensing", &sensing, "where targets are sensed", {"nodes", "along"});
  set.Add("tree", &tree, "tree shape; auto prunes below 0.4706 rad", {"auto", "pruned", "full"});
  set.Add("table_cell", &table_cell, "one-target step table: raster cell, turn radii", 5e-4, 0.1);
  set.Add("table_extent", &table_extent, "one-target step table: half-width of the raster, turn radii",
          0.25, 30.0);
  set.Add("order_bound", &order_bound, "add the Held-Karp target-order term to the heuristic");
  set.Add("special_case", &special_case, "seed path: §3.1.4 turn-circle rule");
  set.Add("max_depth", &max_depth, "depth bound when the seed path fails", 1, 60000);
}

bool OptimalOptions::IsValid(std::string* error) const {
  if (table_extent < 4 * table_cell) {
    *error = "table_extent must be at least 4 table cells";
    return false;
  }
  if (2.0 * table_extent / table_cell > SensingTable::kMaxCellsPerSide) {
    *error = "table_extent / table_cell must be at most " +
             std::to_string(SensingTable::kMaxCellsPerSide / 2) + " (a raster of at most " +
             std::to_string(SensingTable::kMaxCellsPerSide) + " cells a side)";
    return false;
  }
  return true;
}

namespace {

constexpr int kMaxOrderTargets = 12;

struct ONode {
  NodeState state;
  int32_t parent = -1;
};

class Heuristic {
 public:
  Heuristic(const TreeModel& model, std::shared_ptr<const SensingTable> table, bool order_bound)
      : model_(model), table_(std::move(table)), n_(model.target_count()) {
    const auto& t = model.scenario().targets;
    order_ = order_bound && n_ >= 2 && n_ <= kMaxOrderTargets;
    if (!order_) return;
    const double reach = model.scenario().sensor.reach();
    const int along = model.rule() == SensingRule::kAlong ? 1 : 0;
    std::vector<int> d(n_ * n_, 0);
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j) {
        const double gap = (t[i] - t[j]).norm() - 2.0 * reach;
        d[i * n_ + j] = gap <= 0 ? 0 : std::max(0, static_cast<int>(std::ceil(gap / model.ds() - 1e-9)) - along);
      }
    // Held-Karp: p_[S * n + f] = shortest D-path from f through every target of S (f in S).
    const size_t masks = size_t{1} << n_;
    p_.assign(masks * n_, std::numeric_limits<int>::max() / 2);
    for (size_t s = 1; s < masks; ++s)
      for (int f = 0; f < n_; ++f) {
        if (!(s & (size_t{1} << f))) continue;
        const size_t rest = s & ~(size_t{1} << f);
        if (rest == 0) {
          p_[s * n_ + f] = 0;
          continue;
        }
        int best = std::numeric_limits<int>::max() / 2;
        for (int g = 0; g < n_; ++g)
          if (rest & (size_t{1} << g)) best = std::min(best, d[f * n_ + g] + p_[rest * n_ + g]);
        p_[s * n_ + f] = best;
      }
  }

  int operator()(const NodeState& s) const {
    if (s.sensed == model_.all()) return 0;
    int v[64];
    const int hmax = table_->TargetSteps(model_, s, v);
    if (!order_) return hmax;
    const size_t unsensed = static_cast<size_t>(model_.all() & ~s.sensed);
    int horder = std::numeric_limits<int>::max();
    for (int f = 0; f < n_; ++f)
      if (unsensed & (size_t{1} << f)) horder = std::min(horder, v[f] + p_[unsensed * n_ + f]);
    return std::max(hmax, horder);
  }

 private:
  const TreeModel& model_;
  std::shared_ptr<const SensingTable> table_;
  int n_;
  bool order_ = false;
  std::vector<int> p_;
};

}  // namespace

PlanResult OptimalPlanner::DoPlan(const Scenario& scenario, const PlanOptions& options,
                                  Budget& budget) const {
  const TreeModel model(scenario, options.step_rad, TreeShapeFromString(options_.tree),
                        SensingRuleFromString(options_.sensing));
  PlanResult result;
  const auto table = SensingTable::For(model, options_.table_cell, options_.table_extent);
  const Heuristic h(model, table, options_.order_bound);

  // Upper bound from the seed path (potential-single).
  std::vector<Move> seed_moves;
  NodeState walker = model.Root();
  const bool seed_ok = GreedyWalk(model, walker, options_.special_case, options_.max_depth,
                                  nullptr, &seed_moves) == WalkEnd::kDone;
  int upper = seed_ok ? static_cast<int>(seed_moves.size()) : options_.max_depth + 1;
  budget.MarkBest();

  // Chunked: growing never copies the nodes, so a search stopped by its time limit does not
  // overrun it by copying a doubling array of hundreds of megabytes. Small chunks (4096 nodes,
  // 240 KB from malloc), so that the many tiny searches of one-plan processes do not pay for
  // zeroing a 2 MB huge page they barely use.
  ChunkedArray<ONode, 12> arena;
  const auto push = [&arena](const NodeState& state, int32_t parent) {
    arena[arena.Grow()] = ONode{state, parent};
  };
  std::vector<std::vector<int32_t>> buckets(static_cast<size_t>(upper) + 1);
  push(model.Root(), -1);
  int32_t goal = -1;
  const int root_h = h(arena[0].state);
  int f_min = root_h;
  if (arena[0].state.sensed == model.all()) {
    upper = 0;
    goal = 0;
  } else if (root_h < upper) {
    buckets[root_h].push_back(0);
  }
  constexpr int64_t kBytesPerNode = sizeof(ONode) + sizeof(int32_t);
  int64_t expanded = 0;
  bool proved = false;
  while (true) {
    // The budget first: a plan that ran out of it before the proof says so.
    if (budget.TimeUp()) {
      StopForTime(options, goal >= 0 || seed_ok, &result);
      break;
    }
    if (budget.NodesExceeded(static_cast<int64_t>(arena.size()), kBytesPerNode)) {
      StopForNodes(options, static_cast<int64_t>(arena.size()), goal >= 0 || seed_ok, &result);
      break;
    }
    while (f_min < upper && buckets[f_min].empty()) ++f_min;
    if (f_min >= upper) {
      proved = true;
      break;
    }
    const int32_t i = buckets[f_min].back();
    buckets[f_min].pop_back();
    ++expanded;
    const NodeState s = arena[i].state;
    for (Move m : {Move::kLeft, Move::kRight, Move::kStraight}) {
      if (!model.Allowed(s, m)) continue;
      const NodeState c = model.Step(s, m);
      if (c.sensed == model.all()) {
        if (c.depth < upper) {
          upper = c.depth;
          goal = static_cast<int32_t>(arena.size());
          push(c, i);
          budget.MarkBest();
        }
        continue;
      }
      const int f = c.depth + h(c);
      if (f >= upper) continue;
      buckets[f].push_back(static_cast<int32_t>(arena.size()));
      push(c, i);
      f_min = std::min(f_min, f);
    }
  }

  std::vector<Move> moves;
  if (goal >= 0) {
    for (int32_t k = goal; arena[k].parent >= 0; k = arena[k].parent) moves.push_back(arena[k].state.last);
    std::reverse(moves.begin(), moves.end());
  } else if (seed_ok) {
    moves = seed_moves;
  } else if (result.status == PlanStatus::kOk) {
    result.status = PlanStatus::kFailed;
    result.message = "no path within max_depth senses every target";
  }
  result.path = model.ToPath(moves);
  result.stats.iterations = expanded;
  result.stats.nodes_expanded = static_cast<int64_t>(arena.size());
  result.stats.peak_nodes = static_cast<int64_t>(arena.size());
  result.details = {{"steps", static_cast<int>(moves.size())},
                    {"proved_optimal", proved},
                    {"seed_steps", static_cast<int>(seed_moves.size())},
                    {"seed_ok", seed_ok},
                    {"root_h", root_h},
                    {"pruned_tree", model.geometry().pruned()},
                    {"sensing", options_.sensing},
                    {"bytes_per_node", kBytesPerNode},
                    {"table_build_s", table->build_seconds()},
                    {"table_from_disk", table->loaded_from_disk()},
                    {"table_bytes", table->bytes()}};
  return result;
}

}  // namespace sensepath::discrete
