#include "sensepath/discrete/lrta.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "huge_pages.h"
#include "sensepath/discrete/heuristic.h"
#include "sensepath/discrete/potential_single.h"
#include "sensepath/discrete/sensing_table.h"
#include "stops.h"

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
  set.Add("table_cell", &table_cell, "heuristic=table: raster cell, turn radii", 0.002, 0.1);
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

// Heuristics are whole units of R_t / 1700, the listing's unsigned whole feet at its turn
// radius of 1700 ft (so in feet at that radius the search is the listing's, at any scale the
// same). Lengths are truncated as the listing truncates; the 1e-6 unit of slack keeps a length
// that is a whole number of units in one scale from dropping a unit to rounding in another.
constexpr double kUnitsPerTurnRadius = 1700.0;
uint32_t ToUnits(double length_rt) {
  const double u = length_rt * kUnitsPerTurnRadius + 1e-6;
  return u >= static_cast<double>(kInf) ? kInf - 1 : static_cast<uint32_t>(u);
}
constexpr int32_t kNoNode = -1;

// The explored tree in two parallel arrays: the hot part a trial reads at every move (the
// children's heuristics and links, kept in the parent so that one small record decides a move)
// and the cold part read only when a node is expanded or a path is extracted. The children of
// a node are allocated together as one block of three slots (siblings share a cache line);
// blocks of deleted subtrees go to a free list, so there is no allocation per node.
struct HotNode {
  int32_t first_child = kNoNode;             ///< child k is node first_child + k
  uint32_t child_h[3] = {kInf, kInf, kInf};  ///< h of each child (LRTA*'s learned estimates)
  /// first_child of each child: only a prefetch hint (a stale value costs a wasted prefetch),
  /// so a trial has the records two levels down in flight while it reads the next one.
  int32_t grand[3] = {kNoNode, kNoNode, kNoNode};
  uint8_t child_count = 0;
  uint8_t child_done = 0;  ///< bit k: child k senses every target
};
struct ColdNode {
  TargetMask sensed = 0;  ///< the rest of a node's state (pose, look-back) is recomputed on the
                          ///< way down from the root, which is cheaper than a cache miss
};

class NodeArena {
 public:
  static constexpr int kBlock = 3;
  /// A block for `count` children of `parent` (kNoNode for the root); returns its first node.
  int32_t NewBlock(int32_t parent, int count) {
    live_ += count;
    peak_ = std::max(peak_, live_);
    created_ += count;
    int32_t b;
    if (!free_.empty()) {
      b = free_.back();
      free_.pop_back();
      for (int k = 0; k < kBlock; ++k) hot_[b * kBlock + k] = HotNode{};
    } else {
      b = static_cast<int32_t>(parent_.size());
      parent_.push_back(kNoNode);
      count_.push_back(0);
      for (int k = 0; k < kBlock; ++k) {
        hot_[hot_.Grow()] = HotNode{};
        cold_.Grow();
      }
    }
    parent_[b] = parent;
    count_[b] = static_cast<uint8_t>(count);
    return b * kBlock;
  }
  HotNode& hot(int32_t i) { return hot_[i]; }
  ColdNode& cold(int32_t i) { return cold_[i]; }
  int32_t parent(int32_t i) const { return parent_[i / kBlock]; }
  /// Deletes the children of `i` and everything below them.
  void DeleteChildren(int32_t i) {
    HotNode& n = hot_[i];
    if (n.first_child != kNoNode) stack_.push_back(n.first_child / kBlock);
    n = HotNode{};
    while (!stack_.empty()) {
      const int32_t b = stack_.back();
      stack_.pop_back();
      for (int k = 0; k < count_[b]; ++k) {
        const HotNode& d = hot_[b * kBlock + k];
        if (d.first_child != kNoNode) stack_.push_back(d.first_child / kBlock);
      }
      live_ -= count_[b];
      free_.push_back(b);
    }
  }
  /// Empties the arena but keeps its memory, unless that exceeds `keep_bytes`.
  void Clear(size_t keep_bytes) {
    if (hot_.capacity() * (sizeof(HotNode) + sizeof(ColdNode)) > keep_bytes) {
      hot_.Release();
      cold_.Release();
    }
    hot_.Clear();
    cold_.Clear();
    parent_.clear();
    count_.clear();
    free_.clear();
    live_ = peak_ = created_ = 0;
  }
  void Reserve(size_t nodes) {
    parent_.reserve(nodes / kBlock);
    count_.reserve(nodes / kBlock);
  }
  int64_t live() const { return live_; }
  int64_t peak() const { return peak_; }
  int64_t created() const { return created_; }
  /// Memory per live node: hot and cold records, and per block its parent, count and a
  /// free-list slot, shared by the (usually 2-3) nodes of the block.
  static constexpr int64_t kBytesPerNode =
      sizeof(HotNode) + sizeof(ColdNode) + (sizeof(int32_t) * 2 + 1) / 2;

 private:
  ChunkedArray<HotNode> hot_;
  ChunkedArray<ColdNode> cold_;
  std::vector<int32_t, HugePageAllocator<int32_t>> parent_;  ///< per block
  std::vector<uint8_t, HugePageAllocator<uint8_t>> count_;   ///< per block
  std::vector<int32_t> free_;
  std::vector<int32_t> stack_;
  int64_t live_ = 0, peak_ = 0, created_ = 0;
};

// splitmix64: a small, fast, fully specified generator for the tie-breaking draws.
class SplitMix {
 public:
  explicit SplitMix(uint64_t seed) : x_(seed) {}
  double Uniform() {
    uint64_t z = (x_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }

 private:
  uint64_t x_;
};

class LrtaSearch {
 public:
  LrtaSearch(const TreeModel& model, const LrtaOptions& o, uint64_t seed)
      : model_(model),
        kind_(InitialHeuristicFromString(o.heuristic)),
        prose_cull_(o.cull == "prose"),
        ds_(ToUnits(model.ds())),
        rng_(seed),
        initial_(kind_ == InitialHeuristic::kTable ? InitialHeuristic::kNear : kind_, model) {
    if (kind_ == InitialHeuristic::kTable) table_ = SensingTable::For(model, o.table_cell);
  }

  uint32_t InitialH(const NodeState& s) const {
    if (s.sensed == model_.all()) return 0;
    if (kind_ != InitialHeuristic::kTable)
      return ToUnits(initial_(s.frame, s.sensed));
    int per_target[64];
    return static_cast<uint32_t>(table_->TargetSteps(model_, s, per_target)) * ds_;
  }

  int32_t NewRoot() {
    const int32_t i = arena_.NewBlock(kNoNode, 1);
    const NodeState root = model_.Root();
    arena_.cold(i).sensed = root.sensed;
    root_h_ = InitialH(root);
    return i;
  }

  /// The allowed moves of a node in the order its children are made (L, R, S).
  int AllowedMoves(const NodeState& s, Move* out) const {
    int count = 0;
    for (Move m : {Move::kLeft, Move::kRight, Move::kStraight})
      if (model_.Allowed(s, m)) out[count++] = m;
    return count;
  }

  // The h of node i, held in its parent's slot (or root_h_ for the root).
  uint32_t& H(int32_t parent, int slot) { return parent == kNoNode ? root_h_ : arena_.hot(parent).child_h[slot]; }

  // Creates the children of node i, whose frame and look-back are in `at` (sensed set from
  // its cold record).
  void Expand(int32_t i, const NodeState& at) {
    NodeState s = at;
    s.sensed = arena_.cold(i).sensed;
    Move moves[3];
    const int count = AllowedMoves(s, moves);
    const int32_t first = arena_.NewBlock(i, count);
    HotNode& n = arena_.hot(i);
    n.first_child = first;
    n.child_count = static_cast<uint8_t>(count);
    for (int k = 0; k < count; ++k) {
      const NodeState c = model_.Step(s, moves[k]);
      arena_.cold(first + k).sensed = c.sensed;
      n.child_h[k] = InitialH(c);
      if (c.sensed == model_.all()) n.child_done |= static_cast<uint8_t>(1u << k);
    }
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
    const double value = rng_.Uniform();
    if (best == last && best == next) return value < 1.0 / 3.0 ? i3 : value > 2.0 / 3.0 ? i2 : i1;
    if (next == best) return value > 0.5 ? i2 : i1;
    return i1;
  }

  // One LRTA* move from node i (the `slot`-th child of `parent`) at depth `count` (Algorithm 3
  // lines 5-12 and the culling of §3.5.3). Returns the child moved to (and its slot), or
  // kNoNode; `delta_h` as the listing counts it (1 on every early return).
  int32_t Move1(int32_t parent, int slot, int32_t i, const NodeState& at, int count, int best,
                int* child_slot, uint32_t* delta_h) {
    *delta_h = 1;
    if (H(parent, slot) == kInf) return kNoNode;
    if (count >= best) {
      arena_.DeleteChildren(i);
      H(parent, slot) = kInf;
      return kNoNode;
    }
    if (arena_.hot(i).child_count == 0) {
      Expand(i, at);  // may add chunks: take references after it
      if (parent != kNoNode) arena_.hot(parent).grand[slot] = arena_.hot(i).first_child;
    }
    uint32_t& my_h = H(parent, slot);
    HotNode& n = arena_.hot(i);
    const double best_units = static_cast<double>(best) * ds_;
    // prose: child at depth count+1; listing: (h + count dS - dS) > best dS.
    const double depth_units = prose_cull_ ? static_cast<double>(count + 1) * ds_
                                           : static_cast<double>(count - 1) * ds_;
    bool all_inf = true;
    for (int k = 0; k < n.child_count; ++k) {
      if (n.child_h[k] != kInf && static_cast<double>(n.child_h[k]) + depth_units > best_units) {
        arena_.DeleteChildren(n.first_child + k);
        n.child_h[k] = kInf;
      }
      all_inf = all_inf && n.child_h[k] == kInf;
    }
    if (all_inf) {  // a dead end: terminate and let the parent see h = infinity
      arena_.DeleteChildren(i);
      my_h = kInf;
      return kNoNode;
    }
    const int dir = ChooseDir(n.child_h, n.child_count);
    if (n.grand[dir] != kNoNode) __builtin_prefetch(&arena_.hot(n.grand[dir]));
    const int64_t old_h = my_h;
    my_h = ds_ + n.child_h[dir];
    *delta_h = static_cast<uint32_t>(std::llabs(static_cast<int64_t>(my_h) - old_h));
    *child_slot = dir;
    return n.first_child + dir;
  }

  // §3.5.5, done as the prose says (the listing's version never terminates a node).
  void Clean(int32_t parent, int slot, int32_t i, int count, int best) {
    if (count > best) {
      arena_.DeleteChildren(i);
      if (arena_.cold(i).sensed != model_.all()) H(parent, slot) = kInf;
      return;
    }
    if (arena_.hot(i).child_count == 0) return;
    bool all_inf = true;
    const int n = arena_.hot(i).child_count;
    for (int k = 0; k < n; ++k) {
      if (arena_.hot(i).child_h[k] != kInf) Clean(i, k, arena_.hot(i).first_child + k, count + 1, best);
      all_inf = all_inf && arena_.hot(i).child_h[k] == kInf;
    }
    if (all_inf && n > 0) {
      arena_.DeleteChildren(i);
      H(parent, slot) = kInf;
    }
  }

  bool Sensed(int32_t i) { return arena_.cold(i).sensed == model_.all(); }

  NodeArena& arena() { return arena_; }
  uint32_t root_h() const { return root_h_; }

 private:
  const TreeModel& model_;
  InitialHeuristic kind_;
  bool prose_cull_;
  uint32_t ds_;
  SplitMix rng_;
  InitialHeuristicEvaluator initial_;
  std::shared_ptr<const SensingTable> table_;
  // One arena per thread, reused from plan to plan so that a batch does not pay the page
  // faults of fresh memory for every scenario (the listing's malloc reuses memory the same way);
  // emptied at the start of each plan and released when it grew beyond kKeepBytes.
  static constexpr size_t kKeepBytes = size_t{1} << 30;
  NodeArena& arena_ = ThreadArena();
  static NodeArena& ThreadArena() {
    static thread_local NodeArena arena;
    arena.Clear(kKeepBytes);
    return arena;
  }
  uint32_t root_h_ = 0;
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
  // Not under the budget: the seed path is what a tiny time limit returns.
  const WalkEnd seed_end = GreedyWalk(model, walker, options_.special_case, options_.max_depth,
                                      nullptr, &best_moves);
  const bool seed_ok = seed_end == WalkEnd::kDone;
  int best = seed_ok ? static_cast<int>(best_moves.size()) : options_.max_depth;
  const int seed_steps = static_cast<int>(best_moves.size());
  if (!seed_ok) best_moves.clear();
  bool have_best = seed_ok;
  budget.MarkBest();

  const int32_t root = search.NewRoot();
  const NodeState root_state = model.Root();
  std::vector<Move> trial_moves;
  trial_moves.reserve(static_cast<size_t>(best) + 1);
  const bool nilrta = options_.stop == "run_limit";
  int64_t trials = 0, since_best = 0;
  uint64_t total_dh = 1;
  bool converged = false, exhausted = false;
  while (true) {
    if (budget.TimeUp()) {
      StopForTime(options, have_best, &result);
      break;
    }
    if (budget.NodesExceeded(search.arena().live(), NodeArena::kBytesPerNode)) {
      StopForNodes(options, search.arena().live(), have_best, &result);
      break;
    }
    if (search.root_h() == kInf) {  // the whole tree is culled: nothing shorter exists
      exhausted = true;
      converged = true;
      break;
    }
    ++trials;
    ++since_best;
    int count = 0;
    int32_t cur = root, parent = kNoNode;
    int slot = 0;
    bool all_sensed = search.Sensed(root);
    NodeState at = root_state;  // frame and look-back of `cur` (its sensed set is not kept here)
    trial_moves.clear();
    total_dh = 0;
    while (!all_sensed && cur != kNoNode && count < best) {
      uint32_t dh = 0;
      int child_slot = 0;
      const int32_t next = search.Move1(parent, slot, cur, at, count, best, &child_slot, &dh);
      if (next != kNoNode) {
        Move moves[3];
        search.AllowedMoves(at, moves);
        const Move m = moves[child_slot];
        at.frame = model.geometry().Child(at.frame, m);
        at.before = at.last;
        at.last = m;
        trial_moves.push_back(m);
      }
      parent = cur;
      slot = child_slot;
      cur = next;
      total_dh += dh;
      if (cur != kNoNode) all_sensed = (search.arena().hot(parent).child_done >> slot) & 1u;
      ++count;
    }
    if (all_sensed && (count < best || !have_best)) {
      best = count;
      have_best = true;
      best_moves = trial_moves;
      since_best = 0;
      budget.MarkBest();
      if (options_.clean_tree) search.Clean(kNoNode, 0, root, 0, best);
    }
    if (total_dh == 0) {
      converged = true;
      break;
    }
    if (nilrta && since_best >= options_.run_limit) break;
  }

  if (!have_best && result.status == PlanStatus::kOk) {
    result.status = PlanStatus::kFailed;
    result.message = "no path within max_depth senses every target";
  }
  result.path = model.ToPath(best_moves);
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
