#include "sensepath/discrete/lrta.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "sensepath/discrete/heuristic.h"
#include "sensepath/discrete/potential_single.h"
#include "sensepath/discrete/sensing_table.h"

namespace sensepath::discrete {

void LrtaOptions::Declare(OptionSet& set) {
  set.Add("sensing", &sensing, "where targets are sensed", {"nodes", "along"});
  set.Add("tree", &tree, "tree shape; auto prunes below 0.4706 rad", {"auto", "pruned", "full"});
  set.Add("heuristic", &heuristic,
          "initial heuristic: far, near (§3.5.1 prose), listing (Appendix A, may overestimate), "
          "table (the optimal planner's one-target step table)",
          {"far", "near", "listing", "table"});
  set.Add("cull", &cull, "cull test: prose h+depth*dS > best*dS, or the listing's (h+(count-1)dS)",
          {"prose", "listing"});
  set.Add("stop", &stop, "converge: until a trial changes no h; run_limit: also after run_limit "
          "trials without improvement (NILRTA*)", {"converge", "run_limit"});
  set.Add("run_limit", &run_limit, "NILRTA*: trials without improvement before stopping", 1);
  set.Add("max_depth", &max_depth, "depth bound when the seed path fails", 1, 60000);
  set.Add("clean_tree", &clean_tree, "delete nodes deeper than the best path on improvement (§3.5.5)");
  set.Add("special_case", &special_case, "seed path: §3.1.4 turn-circle rule");
  set.Add("table_cell", &table_cell, "heuristic=table: raster cell size", 1.0, 200.0);
}

bool LrtaOptions::IsValid(std::string* error) const {
  if (run_limit < 1) {
    *error = "run_limit must be at least 1";
    return false;
  }
  return true;
}

namespace {

constexpr uint32_t kInf = std::numeric_limits<uint32_t>::max();
constexpr int32_t kNoNode = -1;

// One node of the explored tree (~72 bytes). Children are created together, in the order
// L, R, S of the allowed moves.
struct LNode {
  NodeState state;
  uint32_t h = 0;
  int32_t parent = kNoNode;
  int32_t child[3] = {kNoNode, kNoNode, kNoNode};
  uint8_t child_count = 0;
  bool expanded = false;
};

// Arena of nodes with a free list: deleting a subtree returns its slots for reuse.
class NodeArena {
 public:
  int32_t New() {
    ++live_;
    peak_ = std::max(peak_, live_);
    ++created_;
    if (!free_.empty()) {
      const int32_t i = free_.back();
      free_.pop_back();
      nodes_[i] = LNode{};
      return i;
    }
    nodes_.emplace_back();
    return static_cast<int32_t>(nodes_.size() - 1);
  }
  LNode& operator[](int32_t i) { return nodes_[i]; }
  /// Deletes the children of `i` and everything below them.
  void DeleteChildren(int32_t i) {
    LNode& n = nodes_[i];
    for (int k = 0; k < n.child_count; ++k) stack_.push_back(n.child[k]);
    n.child_count = 0;
    n.child[0] = n.child[1] = n.child[2] = kNoNode;
    n.expanded = false;
    while (!stack_.empty()) {
      const int32_t j = stack_.back();
      stack_.pop_back();
      const LNode& d = nodes_[j];
      for (int k = 0; k < d.child_count; ++k) stack_.push_back(d.child[k]);
      free_.push_back(j);
      --live_;
    }
  }
  void Reserve(size_t n) { nodes_.reserve(n); free_.reserve(n / 4); }
  int64_t live() const { return live_; }
  int64_t peak() const { return peak_; }
  int64_t created() const { return created_; }
  static constexpr int64_t kBytesPerNode = sizeof(LNode) + sizeof(int32_t);

 private:
  std::vector<LNode> nodes_;
  std::vector<int32_t> free_;
  std::vector<int32_t> stack_;
  int64_t live_ = 0, peak_ = 0, created_ = 0;
};

class LrtaSearch {
 public:
  LrtaSearch(const TreeModel& model, const LrtaOptions& o, uint64_t seed)
      : model_(model),
        options_(o),
        kind_(InitialHeuristicFromString(o.heuristic)),
        prose_cull_(o.cull == "prose"),
        ds_(static_cast<uint32_t>(model.ds())),
        rng_(seed) {
    if (kind_ == InitialHeuristic::kTable) table_ = SensingTable::For(model, o.table_cell);
  }

  uint32_t InitialH(const NodeState& s) const {
    if (s.sensed == model_.all()) return 0;
    if (kind_ != InitialHeuristic::kTable)
      return static_cast<uint32_t>(InitialHeuristicFeet(kind_, model_, s.frame, s.sensed));
    const int st = table_->StateIndex(s.last, s.before);
    int steps = 0;
    const auto& targets = model_.scenario().targets;
    for (int i = 0; i < model_.target_count(); ++i) {
      if (s.sensed & (TargetMask{1} << i)) continue;
      const Eigen::Vector2d q = s.frame.ToBody(targets[i]);
      steps = std::max(steps, table_->Steps(st, q.x(), q.y()));
    }
    return static_cast<uint32_t>(steps) * ds_;
  }

  int32_t NewNode(const NodeState& s, int32_t parent) {
    const int32_t i = arena_.New();
    LNode& n = arena_[i];
    n.state = s;
    n.parent = parent;
    n.h = InitialH(s);
    return i;
  }

  void Terminate(int32_t i) {
    arena_.DeleteChildren(i);
    arena_[i].h = kInf;
  }

  void Expand(int32_t i) {
    const NodeState s = arena_[i].state;
    int32_t kids[3];
    int k = 0;
    for (Move m : {Move::kLeft, Move::kRight, Move::kStraight})
      if (model_.Allowed(s, m)) kids[k++] = NewNode(model_.Step(s, m), i);
    LNode& n = arena_[i];  // NewNode may have moved the vector
    for (int j = 0; j < k; ++j) n.child[j] = kids[j];
    n.child_count = static_cast<uint8_t>(k);
    n.expanded = true;
  }

  // The listing's CKnot::m_ChooseDir: a chain of running minima over h[0..n-1] (a later equal
  // value takes the top slot), one uniform draw, ties among the top two or three broken by it.
  int ChooseDir(const uint32_t* h, int n) {
    uint32_t best = kInf, next = kInf, last = kInf;
    int i1 = 0, i2 = 0, i3 = 0;
    for (int i = 0; i < n; ++i)
      if (h[i] <= best) {
        last = next;
        i3 = i2;
        next = best;
        i2 = i1;
        best = h[i];
        i1 = i;
      }
    const double value = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    if (best == last && best == next) return value < 1.0 / 3.0 ? i3 : value > 2.0 / 3.0 ? i2 : i1;
    if (next == best) return value > 0.5 ? i2 : i1;
    return i1;
  }

  // One LRTA* move from node i at depth `count` (Algorithm 3 lines 5-12 and the culling of
  // §3.5.3). Returns the child moved to, or kNoNode; `delta_h` as the listing counts it.
  int32_t Move1(int32_t i, int count, int best, uint32_t* delta_h) {
    *delta_h = 1;
    if (arena_[i].h == kInf) return kNoNode;
    if (count >= best) {
      Terminate(i);
      return kNoNode;
    }
    if (!arena_[i].expanded) Expand(i);
    LNode& n = arena_[i];
    uint32_t h[3] = {kInf, kInf, kInf};
    const double best_ft = static_cast<double>(best) * ds_;
    // prose: child at depth count+1; listing: (h + count dS - dS) > best dS.
    const double depth_ft = prose_cull_ ? static_cast<double>(count + 1) * ds_
                                        : static_cast<double>(count) * ds_ - model_.ds();
    bool all_inf = true;
    for (int k = 0; k < n.child_count; ++k) {
      LNode& c = arena_[n.child[k]];
      if (c.h != kInf && static_cast<double>(c.h) + depth_ft > best_ft) Terminate(n.child[k]);
      h[k] = c.h;
      all_inf = all_inf && c.h == kInf;
    }
    if (all_inf) {  // a dead end: terminate and let the parent see h = infinity
      Terminate(i);
      return kNoNode;
    }
    const int dir = ChooseDir(h, n.child_count);
    const int64_t old_h = n.h;
    n.h = ds_ + h[dir];
    *delta_h = static_cast<uint32_t>(std::llabs(static_cast<int64_t>(n.h) - old_h));
    return n.child[dir];
  }

  // §3.5.5, done as the prose says (the listing's version never terminates a node).
  void Clean(int32_t i, int count, int best) {
    LNode& n = arena_[i];
    if (count > best) {
      arena_.DeleteChildren(i);
      if (arena_[i].state.sensed != model_.all()) arena_[i].h = kInf;
      return;
    }
    if (!n.expanded) return;
    bool all_inf = true;
    for (int k = 0; k < arena_[i].child_count; ++k) {
      const int32_t c = arena_[i].child[k];
      Clean(c, count + 1, best);
      all_inf = all_inf && arena_[c].h == kInf;
    }
    if (all_inf && arena_[i].child_count > 0) Terminate(i);
  }

  std::vector<Move> PathTo(int32_t i) {
    std::vector<Move> moves;
    for (; arena_[i].parent != kNoNode; i = arena_[i].parent) moves.push_back(arena_[i].state.last);
    std::reverse(moves.begin(), moves.end());
    return moves;
  }

  NodeArena& arena() { return arena_; }

 private:
  const TreeModel& model_;
  const LrtaOptions& options_;
  InitialHeuristic kind_;
  bool prose_cull_;
  uint32_t ds_;
  std::mt19937_64 rng_;
  std::shared_ptr<const SensingTable> table_;
  NodeArena arena_;
};

}  // namespace

PlanResult LrtaPlanner::DoPlan(const Scenario& scenario, const PlanOptions& options,
                               Budget& budget) const {
  const TreeModel model(scenario, options.step_rad, TreeShapeFromString(options_.tree),
                        SensingRuleFromString(options_.sensing));
  PlanResult result;
  LrtaSearch search(model, options_, options.seed);
  search.arena().Reserve(1 << 16);

  // The seed path (§3.5.3): potential-single, so a feasible path exists at any moment.
  std::vector<Move> best_moves;
  NodeState walker = model.Root();
  const WalkEnd seed_end = GreedyWalk(model, walker, options_.special_case, options_.max_depth,
                                      &budget, &best_moves);
  const bool seed_ok = seed_end == WalkEnd::kDone;
  int best = seed_ok ? static_cast<int>(best_moves.size()) : options_.max_depth;
  const int seed_steps = static_cast<int>(best_moves.size());
  if (!seed_ok) best_moves.clear();
  budget.MarkBest();

  const int32_t root = search.NewNode(model.Root(), kNoNode);
  const bool nilrta = options_.stop == "run_limit";
  int64_t trials = 0, since_best = 0;
  uint64_t total_dh = 1;
  bool converged = false, exhausted = false;
  while (true) {
    if (budget.TimeUp()) {
      result.status = PlanStatus::kTimeLimit;
      result.message = "time limit reached; best path so far";
      break;
    }
    if (budget.NodesExceeded(search.arena().live(), NodeArena::kBytesPerNode)) {
      result.status = options.node_limit > 0 && search.arena().live() >= options.node_limit
                          ? PlanStatus::kNodeLimit
                          : PlanStatus::kMemoryLimit;
      result.message = "tree node limit reached; best path so far";
      break;
    }
    if (search.arena()[root].h == kInf) {  // the whole tree is culled: nothing shorter exists
      exhausted = true;
      converged = true;
      break;
    }
    ++trials;
    ++since_best;
    int count = 0;
    int32_t cur = root;
    bool all_sensed = search.arena()[root].state.sensed == model.all();
    total_dh = 0;
    while (!all_sensed && cur != kNoNode && count < best) {
      uint32_t dh = 0;
      cur = search.Move1(cur, count, best, &dh);
      total_dh += dh;
      if (cur != kNoNode) all_sensed = search.arena()[cur].state.sensed == model.all();
      ++count;
    }
    if (all_sensed && (count < best || best_moves.empty())) {
      best = count;
      best_moves = search.PathTo(cur);
      since_best = 0;
      budget.MarkBest();
      if (options_.clean_tree) search.Clean(root, 0, best);
    }
    if (total_dh == 0) {
      converged = true;
      break;
    }
    if (nilrta && since_best >= options_.run_limit) break;
  }

  if (best_moves.empty() && result.status == PlanStatus::kOk) {
    result.status = PlanStatus::kFailed;
    result.message = "no path within max_depth senses every target";
  }
  result.path = MovesToPath(model, best_moves);
  result.stats.iterations = trials;
  result.stats.nodes_expanded = search.arena().created();
  result.stats.peak_nodes = search.arena().peak();
  result.details = {{"steps", static_cast<int>(best_moves.size())},
                    {"seed_steps", seed_steps},
                    {"seed_ok", seed_ok},
                    {"trials", trials},
                    {"heuristic", options_.heuristic},
                    {"cull", options_.cull},
                    {"stop", options_.stop},
                    {"pruned_tree", model.geometry().pruned()},
                    {"sensing", options_.sensing},
                    {"bytes_per_node", NodeArena::kBytesPerNode},
                    {"converged", converged},
                    {"tree_exhausted", exhausted},
                    {"last_delta_h", total_dh}};
  return result;
}

}  // namespace sensepath::discrete
