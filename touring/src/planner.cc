#include "sensepath/touring/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <random>

#include "sensepath/core/angle.h"
#include "sensepath/core/sense.h"
#include "sensepath/core/unit_frame.h"
#include "sensepath/discrete/optimal.h"
#include "sensepath/dubins/dubins_path.h"
#include "sensepath/touring/problem.h"
#include "sensepath/touring/sample_graph.h"

namespace sensepath::touring {

void TouringOptions::Declare(OptionSet& set) {
  set.Add("headings", &headings, "headings sampled per sensing set", 1, 3600);
  set.Add("positions", &positions, "boundary positions sampled per sensing set", 1, 3600);
  set.Add("max_samples", &max_samples, "most samples over all sets (headings and positions shrink beyond)",
          1, 100000);
  set.Add("exact_max_operations", &exact_max_operations,
          "the exact programme runs while it needs at most this many operations", 0.0, 1e12);
  set.Add("probes", &probes, "turns probed from the start and from every visit", 0, 3600);
  set.Add("probe_ahead", &probe_ahead, "targets after each visit that its probes look for", 0, 1000);
  set.Add("lns_remove", &lns_remove, "most visits removed and reinserted per search iteration", 1, 1000);
  set.Add("lns_iterations", &lns_iterations, "a search trial cools over this many iterations per target", 1,
          int64_t{1} << 30);
  set.Add("lns_trials", &lns_trials, "search trials in the first round (later rounds: one)", 1, 1000000);
  set.Add("lns_temperature", &lns_temperature,
          "starting temperature of a search trial, relative to the route length", 0.0, 1.0);
  set.Add("reorder_candidates", &reorder_candidates,
          "moves of the refined route's order refined around where they act per pass (0 = none)", 0, 1000000);
  set.Add("elite_routes", &elite_routes,
          "next shortest distinct orders of each search (at most one per target) also refined and reordered", 0, 10000);
  set.Add("restarts", &restarts,
          "further first-round searches from the first route, each refined and reordered (the shortest kept)", 0,
          10000);
  set.Add("wide_min_targets", &wide_min_targets,
          "elite_routes, restarts and kicks apply only with at least this many targets", 0, 1000000);
  set.Add("kick_patience", &kick_patience,
          "kicks of the refined route's iterated local search in a row without gain before it ends (0 = none)", 0,
          1000000);
  set.Add("kick_remove", &kick_remove, "most visits a kick takes out and puts back (at least 2)", 2, 1000);
  set.Add("kick_time_share", &kick_time_share,
          "kicks end once they have taken this share of the time the plan took before them", 0.0, 100.0);
  set.Add("min_step_rad", &min_step_rad, "refinement ends when its heading step is below this", 1e-12, 1.0);
  set.Add("tolerance", &tolerance, "a round improving the length by less (relative) ends the plan", 0.0, 1.0);
  set.Add("max_rounds", &max_rounds, "rounds of search and refinement", 1, 1000);
  set.Add("inset", &inset, "boundary samples lie this fraction of the set's size inside it", 0.0, 1e-3);
  set.Add("tree_seed", &tree_seed,
          "open paths: seed with where the exact tree search's path (optimal, at the run's step) senses each target");
  set.Add("tree_seed_time_s", &tree_seed_time_s, "most wall time of the seed's tree search (s; at most a quarter of the time limit)", 0.0, 3600.0);
  set.Add("bound", &bound,
          "after the path, a certified lower bound with the path's length as upper bound (details: lower_bound, gap)");
  set.Add("bound_time_s", &bound_time_s, "most wall time of the bound (s; never beyond the time limit)", 1e-3,
          3600.0);
  OptionSet bound_set;
  bound_options.Declare(bound_set);
  set.Nest("bound.", std::move(bound_set));
}

bool TouringOptions::IsValid(std::string* error) const { return bound_options.IsValid(error); }

namespace {

// The base samples: `headings` x about `positions` boundary configurations of every set, and
// the start pose for a set it already lies in.
std::vector<Sample> BaseSamples(const Problem& problem, int headings, int positions) {
  std::vector<Sample> samples;
  for (int i = 0; i < problem.size(); ++i) {
    if (problem.start_senses(i)) samples.push_back({i, problem.start().heading, 0.0, true, problem.start()});
    for (int h = 0; h < headings; ++h) {
      const double psi = problem.reference_heading() + kTwoPi * h / headings;
      for (double u : problem.BoundaryPositions(i, positions))
        samples.push_back({i, psi, u, false, problem.Configuration(i, psi, u)});
    }
  }
  return samples;
}

// Samples where probes from `from` first sense the `wanted` targets.
void AddProbes(const Problem& problem, const Pose& from, int count, const std::vector<int>& wanted,
               std::vector<Sample>* samples) {
  if (count == 0) return;
  for (const auto& [i, q] : problem.Probe(from, count, wanted)) {
    const double u = problem.BoundaryParameter(i, q);
    samples->push_back({i, q.heading, u, false, problem.Configuration(i, q.heading, u)});
  }
}

// Pass and Polish take a change only when it gains more than this (relative): lengths that
// differ in their last bits (the same problem mirrored, say) must not lead them apart.
constexpr double kTie = 1e-12;

// How deep inside its set a target sensed in passing must be while Pass and Polish search:
// nine tenths of the boundary samples' depth, so that a route through them is admissible; the
// path found gives its sensing configurations at eight tenths (VisitsOnPath). Below that the
// closed-form instants of core/sense.cc, admitted to 1e-7 in the planning unit, are not to be
// trusted, so what these refinements return is checked in the scenario's own unit too (Flies).
double SearchDepth(const Problem& problem) { return 0.9 * problem.depth(); }
double VisitDepth(const Problem& problem) { return 0.8 * problem.depth(); }

// The sensing configurations of a path, in the order it senses the targets: where it first
// holds each target `depth` inside its sensing set (a negative slack of sensing), so that
// rounding in the Dubins leg that ends there, and the scenario's own sensing slack in its own
// unit, cannot leave the target unsensed. Poses on the path itself keep the legs between them
// no longer than the path: moving them onto the set's boundary instead, sideways, makes a leg
// between two nearby poses a loop. Empty when the path misses a target or only grazes it.
std::vector<Sample> VisitsOnPath(const Problem& problem, const Path& path, double depth) {
  const std::vector<std::optional<double>> inside = Sense(problem.scenario(), path, -depth);
  std::vector<int> order;
  for (int i = 0; i < problem.size(); ++i) {
    if (!inside[i] && !problem.start_senses(i)) return {};
    order.push_back(i);
  }
  auto at = [&](int i) { return problem.start_senses(i) ? 0.0 : *inside[i]; };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return at(a) < at(b); });
  std::vector<Sample> samples;
  for (int i : order) {
    if (problem.start_senses(i)) {
      samples.push_back({i, problem.start().heading, 0.0, true, problem.start()});
      continue;
    }
    const Pose q = path.PoseAt(*inside[i]);
    samples.push_back({i, q.heading, problem.BoundaryParameter(i, q), false, q});
  }
  return samples;
}

// The seed of an open path: the sensing configurations (VisitsOnPath) of the exact tree
// search's path at the run's step, sensing at the nodes and then, in the time left, along the
// steps (shorter, but on a few scenarios several times slower); the route of the two whose
// chain of Dubins paths is shorter. Empty when neither search serves a path in its time.
std::vector<Sample> TreeSeed(const Problem& problem, const PlanOptions& options, double time_s) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<Sample> best;
  double best_length = std::numeric_limits<double>::infinity();
  for (const char* sensing : {"nodes", "along"}) {
    const double left = time_s - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!(left > 0.0)) break;
    // A step table 2x coarser than optimal's own (cells of 0.02 Rt) builds in under 0.1 s,
    // which a time limit cannot interrupt; its heuristic is weaker but still a lower bound, so
    // the search is as exact. Cells of 0.04 Rt build in 15 ms, but their weaker heuristic made
    // the search 1.5x slower on 100 thesis scenarios of 8 targets, and 2.2x on the slowest.
    discrete::OptimalOptions coarse;
    coarse.table_cell = 0.02;
    coarse.sensing = sensing;
    const discrete::OptimalPlanner tree("optimal", coarse);
    PlanOptions seed = options;
    seed.time_limit_s = left;
    seed.record_trace = false;
    const PlanResult r = tree.Plan(problem.scenario(), seed);
    if (!r.senses_all || r.status == PlanStatus::kInvalidInput || r.status == PlanStatus::kFailed) continue;
    std::vector<Sample> visits = VisitsOnPath(problem, r.path, 1e-6 * problem.rho());
    if (visits.empty()) continue;
    double length = 0.0;
    Pose at = problem.start();
    for (const Sample& v : visits) {
      length += dubins::DubinsShortestLength(at, v.pose, problem.rho());
      at = v.pose;
    }
    if (length < best_length) best = std::move(visits), best_length = length;
  }
  return best;
}

// Nearest-neighbour order over the target positions, from the start (or target 0).
std::vector<int> GreedyOrder(const Scenario& scenario) {
  const int n = static_cast<int>(scenario.targets.size());
  std::vector<int> order;
  std::vector<bool> used(n, false);
  Eigen::Vector2d at = scenario.free_start ? scenario.targets[0] : scenario.start.position();
  for (int k = 0; k < n; ++k) {
    int pick = -1;
    for (int i = 0; i < n; ++i)
      if (!used[i] && (pick < 0 || (scenario.targets[i] - at).norm() < (scenario.targets[pick] - at).norm()))
        pick = i;
    used[pick] = true;
    order.push_back(pick);
    at = scenario.targets[pick];
  }
  return order;
}

// The length of the route through `visits` (Dubins legs, closed as the problem's ends say).
double RouteLength(const Problem& problem, const std::vector<Sample>& visits) {
  const bool free = problem.ends() == Ends::kFreeStart;
  Pose at = free ? visits.front().pose : problem.start();
  double length = 0.0;
  for (const Sample& v : visits) {
    length += dubins::DubinsShortestLength(at, v.pose, problem.rho());
    at = v.pose;
  }
  if (problem.ends() != Ends::kOpen)
    length += dubins::DubinsShortestLength(at, free ? visits.front().pose : problem.start(), problem.rho());
  return length;
}

struct Refined {
  std::vector<Sample> visits;
  double length = 0.0;
  int64_t steps = 0;
  bool time_up = false;
};

// Pattern search on all visits at once, order fixed: a 3 x 3 grid of (heading, boundary
// parameter) around every visit, the best combination a layered shortest path over the grids.
// With `movable` (one flag per visit not sensed in passing, in order), only the flagged visits
// are resampled and the others keep their configurations: a local move's neighbourhood.
Refined Refine(const Problem& problem, std::vector<Sample> visits, double length, double step_psi,
               double step_u, double min_step, double keep, Budget& budget,
               const std::vector<bool>* movable = nullptr) {
  // A target sensed in passing is not resampled but stays on the leg of the visits around it,
  // which must still sense it after every step: resampling it on its own would pin that leg,
  // which can only move through it by moves of all three visits together.
  std::vector<Sample> kept;
  std::vector<int> order, passed;
  for (const Sample& v : visits) {
    if (v.passing) {
      passed.push_back(v.target);
    } else {
      kept.push_back(v);
      order.push_back(v.target);
    }
  }
  Refined out{std::move(visits), length};
  if (kept.empty()) return out;
  while (step_psi >= min_step) {
    if (budget.TimeUpNow()) {
      out.time_up = true;
      break;
    }
    ++out.steps;
    std::vector<Sample> grid;
    for (size_t k = 0; k < kept.size(); ++k) {
      const Sample& v = kept[k];
      grid.push_back(v);  // the incumbent first, so ties keep it
      if (v.at_start || (movable && !(*movable)[k])) continue;
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b) {
          if (a == 0 && b == 0) continue;
          const double psi = v.heading + a * step_psi, u = v.u + b * step_u;
          grid.push_back({v.target, psi, u, false, problem.Configuration(v.target, psi, u)});
        }
    }
    const SampleGraph local(problem, grid);
    const Route r = BestSamples(local, order);
    double gain = out.length - r.length;
    if (gain > 0.0) {
      std::vector<Sample> moved;
      for (int k : r.samples) moved.push_back(local.sample(k));
      double moved_length = r.length;
      std::optional<std::vector<Sample>> placed;
      // Where a moved leg no longer senses its target, the two visits around it go back to
      // where they were, which restores that leg, until every one is sensed again.
      while (!(placed = WithPassed(problem, moved, passed))) {
        int at = -1;  // kept visits before the one being looked at
        for (const Sample& v : out.visits) {
          if (!v.passing) {
            ++at;
            continue;
          }
          if (WithPassed(problem, moved, {v.target})) continue;
          // The leg from the visit before to the one after (a loop's wraps around).
          const int m = static_cast<int>(kept.size());
          const bool loop = problem.ends() == Ends::kFreeStart;
          for (int j : {at, at + 1})
            if (loop || (j >= 0 && j < m)) moved[(j + m) % m] = kept[(j + m) % m];
        }
        moved_length = RouteLength(problem, moved);
      }
      gain = out.length - moved_length;
      if (gain > 0.0) {
        kept = std::move(moved);
        out.visits = std::move(*placed);
        out.length = moved_length;
        budget.MarkBest();
      }
    }
    // A step that gains less than `keep` of the length is not worth repeating at this size
    // (else the search crawls along a slope in steps that shrink the length by rounding only).
    if (gain <= keep * out.length) {
      step_psi /= 2.0;
      step_u /= 2.0;
    }
  }
  return out;
}

// The search chooses its order on sampled costs, and refinement changes them: an order one
// region away from the refined route's may be shorter only once its visits are refined too.
// So the order is searched again on the refined route itself, by moves of one to three
// consecutive visits elsewhere (a single region at the best of its samples for its new place,
// a run of two or three as it is or reversed) and reversals of longer runs in place (2-opt;
// reversals only on disks): the `candidates` moves that the legs they change rate best
// are each refined around where they act (the moved visits, two neighbours on either side,
// and the two on either side of where they were: Refine with a mask, down to a coarse step),
// and the first shorter one is taken and refined in full (`full`); a visit whose neighbours'
// leg senses it anyway becomes a target sensed in passing. Repeats until no move gains.
Refined Reorder(const Problem& problem, const SampleGraph& graph, Refined out, int candidates, double step_psi,
                double step_u, double keep, const std::function<Refined(const std::vector<Sample>&, double)>& full,
                Budget& budget, int64_t* moves) {
  const bool free = problem.ends() == Ends::kFreeStart, closed = problem.ends() == Ends::kClosed;
  auto d = [&](const Pose& a, const Pose& b) { return dubins::DubinsShortestLength(a, b, problem.rho()); };
  // The refinement around a move stops 256 times finer than it starts: fine enough to rank a
  // move, far coarser than the full refinement that follows a move taken.
  const double screen_step = step_psi / 256.0;
  for (;;) {
    if (budget.TimeUpNow()) {
      out.time_up = true;
      return out;
    }
    std::vector<Sample> kept;
    std::vector<int> passed;
    for (const Sample& v : out.visits) (v.passing ? passed.push_back(v.target) : kept.push_back(v));
    const int m = static_cast<int>(kept.size());
    if (m < 2) return out;
    // A visit the leg between its neighbours senses anyway is dropped: that leg is no longer.
    bool dropped = false;
    for (int k = 0; k < m && !dropped; ++k) {
      if (kept[k].at_start) continue;
      std::vector<Sample> fewer = kept;
      fewer.erase(fewer.begin() + k);
      std::vector<int> more = passed;
      more.push_back(kept[k].target);
      const auto placed = WithPassed(problem, fewer, more);
      if (!placed) continue;
      const double length = RouteLength(problem, fewer);
      if (length < out.length * (1.0 - kTie)) {
        out = full(*placed, length);
        ++*moves;
        dropped = true;
      }
    }
    if (out.time_up) return out;
    if (dropped) continue;

    // A move: the run of `len` visits from kept[p] (cyclically for a loop) goes between rest[j]
    // and what follows it (rest: the others, from the one after the run on for a loop), at
    // graph sample `sample` for a single visit (-1: as it is), reversed when `reverse` (every
    // heading turned half a circle: only disks, whose sets do not depend on it, so the run's
    // own legs keep their lengths). A run put back where it was (reversed) is a 2-opt move.
    struct Move {
      double delta;
      int p, len, j, sample;
      bool reverse;
    };
    auto disks = [&](int p, int len) {
      for (int i = 0; i < len; ++i)
        if (!problem.is_disk(kept[(p + i) % m].target)) return false;
      return true;
    };
    auto flipped = [&](const Pose& q) { return Pose{q.x, q.y, WrapTwoPi(q.heading + kPi)}; };
    std::vector<Move> ranked;
    const int longest = free ? m / 2 : m;
    for (int len = 1; len <= std::min(longest, m - 1); ++len) {
      for (int p = 0; p < (free ? m : m - len + 1); ++p) {
        if (len > 3 && !disks(p, len)) continue;
        std::vector<int> run, rest;
        for (int i = 0; i < len; ++i) run.push_back((p + i) % m);
        if (std::any_of(run.begin(), run.end(), [&](int i) { return kept[i].at_start; })) continue;
        for (int i = 0; i < m - len; ++i) rest.push_back(free ? (p + len + i) % m : i < p ? i : i + len);
        const int r = static_cast<int>(rest.size());
        // The poses before and after the run where it was and in each slot (none after an open end).
        const Pose& first = kept[run.front()].pose;
        const Pose& last = kept[run.back()].pose;
        auto before = [&](int j) { return free ? kept[rest[j]].pose : j == 0 ? problem.start() : kept[rest[j - 1]].pose; };
        auto after = [&](int j) -> std::optional<Pose> {
          if (free) return kept[rest[(j + 1) % r]].pose;
          if (j < r) return kept[rest[j]].pose;
          return closed ? std::optional<Pose>(problem.start()) : std::nullopt;
        };
        // Slots: free, between rest[j] and rest[j + 1] (j = r - 1: where the run was);
        // otherwise before rest[j] (j = r: at the end; j = p: where the run was).
        const int here = free ? r - 1 : p;
        const std::optional<Pose> was_after = after(here);
        const Pose was_before = before(here);
        const double saved = d(was_before, first) + (was_after ? d(last, *was_after) - d(was_before, *was_after) : 0.0);
        const bool may_reverse = len >= 2 && disks(p, len);
        for (int j = 0; j < (free ? r : r + 1); ++j) {
          if (len > 3 && j != here) continue;  // long runs only reverse in place
          const Pose a = before(j);
          const std::optional<Pose> b = after(j);
          auto cost = [&](const Pose& f, const Pose& l) { return d(a, f) + (b ? d(l, *b) - d(a, *b) : 0.0); };
          if (j != here) {
            Move best{cost(first, last) - saved, p, len, j, -1, false};
            if (len == 1)
              for (int s : graph.cluster(kept[p].target)) {
                if (graph.sample(s).at_start) continue;
                const Pose& q = graph.sample(s).pose;
                const double delta = cost(q, q) - saved;
                if (delta < best.delta) best.delta = delta, best.sample = s;
              }
            ranked.push_back(best);
          }
          if (may_reverse) ranked.push_back({cost(flipped(last), flipped(first)) - saved, p, len, j, -1, true});
        }
      }
    }
    const size_t top = std::min(ranked.size(), static_cast<size_t>(candidates));
    std::partial_sort(ranked.begin(), ranked.begin() + top, ranked.end(),
                      [](const Move& x, const Move& y) { return x.delta < y.delta; });
    bool moved = false;
    for (size_t c = 0; c < top && !moved; ++c) {
      if (budget.TimeUpNow()) {
        out.time_up = true;
        return out;
      }
      const Move& mv = ranked[c];
      std::vector<int> run, rest;
      for (int i = 0; i < mv.len; ++i) run.push_back((mv.p + i) % m);
      if (mv.reverse) std::reverse(run.begin(), run.end());
      for (int i = 0; i < m - mv.len; ++i) rest.push_back(free ? (mv.p + mv.len + i) % m : i < mv.p ? i : i + mv.len);
      // The new order as indices into kept, and where the run begins in it.
      const int at = free ? mv.j + 1 : mv.j;
      std::vector<int> order(rest.begin(), rest.begin() + at);
      order.insert(order.end(), run.begin(), run.end());
      order.insert(order.end(), rest.begin() + at, rest.end());
      std::vector<Sample> next;
      for (int i : order) {
        Sample s = kept[i];
        if (std::find(run.begin(), run.end(), i) != run.end()) {
          if (mv.sample >= 0) s = graph.sample(mv.sample), s.passing = false;  // the single visit moved
          if (mv.reverse) s.heading += kPi, s.pose = flipped(s.pose);
        }
        next.push_back(s);
      }
      const auto placed = WithPassed(problem, next, passed);
      if (!placed) continue;
      // Movable: two visits on either side of the run's ends, and of where it was.
      auto near = [&](int a, int b) {
        const int gap = std::abs(a - b);
        return (free ? std::min(gap, m - gap) : gap) <= 2;
      };
      const int ends[] = {at, at + mv.len - 1};
      const int old_ends[] = {run.front(), run.back()};
      std::vector<bool> movable(m, false);
      for (int k = 0; k < m; ++k)
        for (int e = 0; e < 2; ++e)
          movable[k] = movable[k] || near(k, ends[e]) ||
                       (std::find(run.begin(), run.end(), order[k]) == run.end() && near(order[k], old_ends[e]));
      const Refined local = Refine(problem, *placed, RouteLength(problem, next), step_psi, step_u, screen_step, keep,
                                   budget, &movable);
      if (local.time_up) {
        out.time_up = true;
        return out;
      }
      if (local.length < out.length * (1.0 - keep)) {
        out = full(local.visits, local.length);
        ++*moves;
        moved = true;
      }
    }
    if (out.time_up || !moved) return out;
  }
}

// The visits a route flies to (not those sensed in passing), in order.
std::vector<Sample> Kept(const std::vector<Sample>& visits) {
  std::vector<Sample> kept;
  for (const Sample& v : visits)
    if (!v.passing) kept.push_back(v);
  return kept;
}

// A kick of the iterated local search on the refined route (destroy and repair): the `count`
// visits nearest a random one (by position) are taken out, and every target no leg of the rest
// senses in passing goes back, one at a time in a random order, into the slot and at the
// sample of its cluster (the graph's) where it adds least; a target sensed in passing whose leg
// the kick broke goes back the same way. Reorder moves one run at a time and keeps only what
// gains, so a better order that lies several moves away through longer ones is out of its
// reach; a kick jumps there, and Reorder then descends from it. At least two visits stay;
// nullopt when none can be taken out.
std::optional<std::vector<Sample>> Kick(const Problem& problem, const SampleGraph& graph,
                                        const std::vector<Sample>& visits, int count, std::mt19937_64& rng) {
  const bool free = problem.ends() == Ends::kFreeStart, closed = problem.ends() == Ends::kClosed;
  auto d = [&](const Pose& a, const Pose& b) { return dubins::DubinsShortestLength(a, b, problem.rho()); };
  std::vector<Sample> route = Kept(visits);
  std::vector<int> pending;
  for (const Sample& v : visits)
    if (v.passing) pending.push_back(v.target);
  std::vector<int> movable;
  for (int k = 0; k < static_cast<int>(route.size()); ++k)
    if (!route[k].at_start) movable.push_back(k);
  count = std::min({count, static_cast<int>(route.size()) - 2, static_cast<int>(movable.size())});
  if (count < 1) return std::nullopt;
  const Pose& centre = route[movable[std::uniform_int_distribution<size_t>(0, movable.size() - 1)(rng)]].pose;
  auto far = [&](int k) { return std::hypot(route[k].pose.x - centre.x, route[k].pose.y - centre.y); };
  std::partial_sort(movable.begin(), movable.begin() + count, movable.end(),
                    [&](int a, int b) { return far(a) < far(b); });
  std::vector<int> out(movable.begin(), movable.begin() + count);
  std::sort(out.rbegin(), out.rend());
  for (int k : out) {
    pending.push_back(route[k].target);
    route.erase(route.begin() + k);
  }
  std::shuffle(pending.begin(), pending.end(), rng);
  // Into the slot and at the sample where target t adds least: slots of a loop lie between
  // route[j] and route[j + 1]; otherwise before route[j] (j = size: at the end).
  auto insert = [&](int t) {
    const int r = static_cast<int>(route.size());
    double least = std::numeric_limits<double>::infinity();
    int slot = -1, pick = -1;
    for (int j = 0; j < (free ? r : r + 1); ++j) {
      const Pose a = free ? route[j].pose : j == 0 ? problem.start() : route[j - 1].pose;
      const std::optional<Pose> b = free    ? std::optional<Pose>(route[(j + 1) % r].pose)
                                    : j < r ? std::optional<Pose>(route[j].pose)
                                    : closed ? std::optional<Pose>(problem.start())
                                             : std::nullopt;
      const double direct = b ? d(a, *b) : 0.0;
      for (int s : graph.cluster(t)) {
        if (graph.sample(s).at_start) continue;
        const Pose& q = graph.sample(s).pose;
        const double added = d(a, q) + (b ? d(q, *b) : 0.0) - direct;
        if (added < least) least = added, slot = j, pick = s;
      }
    }
    if (pick < 0) return false;
    Sample v = graph.sample(pick);
    v.passing = false;
    route.insert(route.begin() + (free ? slot + 1 : slot), v);
    return true;
  };
  // Targets a leg of the route so far senses stay sensed in passing, while their leg lasts.
  std::vector<int> passed;
  for (int t : pending) {
    if (WithPassed(problem, route, {t})) passed.push_back(t);
    else if (!insert(t)) return std::nullopt;
  }
  for (;;) {
    std::optional<std::vector<Sample>> placed = WithPassed(problem, route, passed);
    if (placed) return placed;
    // An insertion broke the leg of one: it is inserted too (the first alone unsensed, else
    // the first, so that the loop ends).
    auto lost = std::find_if(passed.begin(), passed.end(), [&](int t) { return !WithPassed(problem, route, {t}); });
    if (lost == passed.end()) lost = passed.begin();
    const int t = *lost;
    passed.erase(lost);
    if (!insert(t)) return std::nullopt;
  }
}

// The route flown through its visits, each a leg of a shortest Dubins path, but for the
// visits sensed in passing: the leg from the visit before them to the one after them senses
// them (WithPassed), and flying to such a point would split that leg into pieces of which one
// may have a segment of nearly zero length, which a shortest path can round into a full turn.
Path FlyRoute(const Problem& problem, const std::vector<Sample>& visits) {
  const bool free = problem.ends() == Ends::kFreeStart;
  const Pose start = free ? visits.front().pose : problem.start();
  Path path(start, problem.rho());
  Pose at = start;
  auto leg = [&](const Pose& to) {
    path.Append(dubins::DubinsShortest(at, to, problem.rho()).ToPath(at));
    at = to;
  };
  std::vector<const Sample*> passing;
  auto fly_to = [&](const Pose& to) {
    const bool sensed = std::all_of(passing.begin(), passing.end(), [&](const Sample* v) {
      return LegSenses(problem, at, to, v->target).has_value();
    });
    if (!sensed)  // not a route of WithPassed: each visit is flown to
      for (const Sample* v : passing) leg(v->pose);
    passing.clear();
    leg(to);
  };
  for (size_t k = free ? 1 : 0; k < visits.size(); ++k) {
    if (visits[k].passing) passing.push_back(&visits[k]);
    else fly_to(visits[k].pose);
  }
  if (problem.ends() != Ends::kOpen) {
    fly_to(start);
  } else {
    for (const Sample* v : passing) leg(v->pose);
  }
  return path;
}


// The length of the Dubins leg from a to b, or infinity when it does not sense every target
// of `passing` on the way (SearchDepth deep).
double PassingLeg(const Problem& problem, const Pose& a, const Pose& b, const std::vector<int>& passing) {
  const dubins::DubinsPath d = dubins::DubinsShortest(a, b, problem.rho());
  if (passing.empty()) return d.length();
  const Path leg = d.ToPath(a);
  for (int i : passing) {
    Pose q = a;
    bool sensed = false;
    for (const Segment& seg : leg.segments()) {
      if (FirstSensing(q, seg.kind, seg.length, problem.rho(), problem.scenario(), i, -SearchDepth(problem))) {
        sensed = true;
        break;
      }
      q = Advance(q, seg.kind, seg.length, problem.rho());
    }
    if (!sensed) return std::numeric_limits<double>::infinity();
  }
  return d.length();
}

// Whether the route through `visits`, flown in the scenario's own unit, senses every target
// (and a closed tour returns to its start).
using Flies = std::function<bool(const std::vector<Sample>&)>;

// Takes a path's sensing configurations (VisitsOnPath, VisitDepth deep) as the route when the
// chain of Dubins paths through them is shorter than `out`'s and flies: it is no longer than
// the path, as each Dubins leg is no longer than the piece of the path it replaces.
void TakePath(const Problem& problem, const Path& path, const Flies& flies, Refined& out, Budget& budget) {
  const std::vector<Sample> on_path = VisitsOnPath(problem, path, VisitDepth(problem));
  if (on_path.empty()) return;
  const double length = FlyRoute(problem, on_path).length();
  if (length < out.length && flies(on_path)) {
    out.visits = on_path;
    out.length = length;
    budget.MarkBest();
  }
}

// Refinement of the targets sensed in passing (open paths and closed tours with a start). The
// shortest paths often sense a target on a leg between two others, and then the chain through
// its boundary configuration is a kink that Refine's grid cannot leave: moving that visit alone
// bends the legs on both sides. So a visit is dropped wherever the chain through the others
// still senses every target (no longer, by the triangle inequality of Dubins distances), and
// the remaining anchors are resampled as in Refine, a leg into an anchor (or the leg home)
// admissible only while it still senses the targets first sensed on it. The result is the
// sensing configurations of the path through the anchors (VisitsOnPath), a route of all n
// visits again, whose chain flies the same path.
Refined Pass(const Problem& problem, const std::vector<Sample>& visits, double length, double step_psi,
             double step_u, double min_step, double keep, const Flies& flies, Budget& budget) {
  Refined out{visits, length};
  std::vector<Sample> anchors;
  for (const Sample& v : visits)
    if (!v.at_start) anchors.push_back(v);
  // From the last visit down: dropping the end of an open path shortens it most.
  double current = FlyRoute(problem, anchors).length();
  bool dropped = false;
  for (size_t k = anchors.size(); k-- > 0;) {
    std::vector<Sample> fewer = anchors;
    fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(k));
    const Path path = FlyRoute(problem, fewer);
    if (path.length() <= current * (1.0 + kTie) && !VisitsOnPath(problem, path, 0.0).empty()) {
      anchors = std::move(fewer);
      current = path.length();
      dropped = true;
    }
  }
  if (!dropped) return out;
  // The targets each leg senses first: legs[k] ends at anchors[k], legs[m] is the way home.
  const int m = static_cast<int>(anchors.size());
  const bool closed = problem.ends() == Ends::kClosed;
  std::vector<bool> assigned(problem.size(), false);
  for (const Sample& a : anchors) assigned[a.target] = true;
  for (int i = 0; i < problem.size(); ++i) assigned[i] = assigned[i] || problem.start_senses(i);
  std::vector<std::vector<int>> legs(m + 1);
  auto from = [&](int k) { return k == 0 ? problem.start() : anchors[k - 1].pose; };
  for (int k = 0; k <= m; ++k) {
    if (k == m && !closed) break;
    const Pose to = k == m ? problem.start() : anchors[k].pose;
    for (int i = 0; i < problem.size(); ++i)
      if (!assigned[i] && std::isfinite(PassingLeg(problem, from(k), to, {i}))) {
        legs[k].push_back(i);
        assigned[i] = true;
      }
  }
  if (std::find(assigned.begin(), assigned.end(), false) != assigned.end()) return out;

  while (step_psi >= min_step && m > 0) {
    if (budget.TimeUpNow()) {
      out.time_up = true;
      break;
    }
    ++out.steps;
    // A layered shortest path over a 3 x 3 grid around every anchor, the incumbent first.
    std::vector<std::vector<Sample>> grid(m);
    for (int k = 0; k < m; ++k) {
      const Sample& v = anchors[k];
      grid[k].push_back(v);
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b) {
          if (a == 0 && b == 0) continue;
          const double psi = v.heading + a * step_psi, u = v.u + b * step_u;
          grid[k].push_back({v.target, psi, u, false, problem.Configuration(v.target, psi, u)});
        }
    }
    std::vector<std::vector<double>> cost(m);
    std::vector<std::vector<int>> parent(m);
    for (int k = 0; k < m; ++k) {
      cost[k].assign(grid[k].size(), std::numeric_limits<double>::infinity());
      parent[k].assign(grid[k].size(), -1);
      for (size_t c = 0; c < grid[k].size(); ++c) {
        if (k == 0) {
          cost[0][c] = PassingLeg(problem, problem.start(), grid[0][c].pose, legs[0]);
          continue;
        }
        for (size_t p = 0; p < grid[k - 1].size(); ++p) {
          if (!std::isfinite(cost[k - 1][p])) continue;
          const double total = cost[k - 1][p] + PassingLeg(problem, grid[k - 1][p].pose, grid[k][c].pose, legs[k]);
          if (total < cost[k][c]) cost[k][c] = total, parent[k][c] = static_cast<int>(p);
        }
      }
    }
    int last = -1;
    double total = std::numeric_limits<double>::infinity();
    for (size_t c = 0; c < grid[m - 1].size(); ++c) {
      const double home = closed ? PassingLeg(problem, grid[m - 1][c].pose, problem.start(), legs[m]) : 0.0;
      if (cost[m - 1][c] + home < total) total = cost[m - 1][c] + home, last = static_cast<int>(c);
    }
    const double gain = current - total;
    if (gain > kTie * current) {
      for (int k = m - 1, c = last; k >= 0; c = parent[k][c], --k) anchors[k] = grid[k][c];
      current = total;
    }
    if (gain <= keep * current) {
      step_psi /= 2.0;
      step_u /= 2.0;
    }
  }
  TakePath(problem, FlyRoute(problem, anchors), flies, out, budget);
  return out;
}

// Open paths: the path through the visits as turns and straights (same-kind neighbours merged),
// every length but the last searched by a pattern search, the path ending where it first senses
// every target (its last segment flown on as far as that takes: a full circle, or the
// scenario's reach). Moves: each length, and each length with its next or next but one, up or
// down by the step, so that the search follows a ridge where two targets' first sensing bind
// together or where a turn's length trades against a straight's. Unlike the visits' grids this
// changes the sensing order freely and keeps targets sensed in passing on any leg.
Refined Polish(const Problem& problem, const std::vector<Sample>& visits, double length, double min_step,
               double keep, const Flies& flies, Budget& budget) {
  Refined out{visits, length};
  std::vector<Segment> segments;
  const Path flown = FlyRoute(problem, visits);
  // Slivers (a Dubins word's middle segment of a few ulps, which the same problem mirrored may
  // not have) are left out, so that the same path gives the same lengths to search.
  for (const Segment& s : flown.segments()) {
    if (s.length < 1e-9 * problem.rho()) continue;
    if (!segments.empty() && segments.back().kind == s.kind) segments.back().length += s.length;
    else segments.push_back(s);
  }
  const int variables = static_cast<int>(segments.size()) - 1;
  if (variables < 1) return out;
  const double rho = problem.rho(), depth = SearchDepth(problem);
  const double reach = 4.0 * LengthScale(problem.scenario());
  // Flying the segments: the pose and arc length where each begins, the targets sensed so far
  // and when the last of them was. `states[k]` is the state before segment k of the incumbent,
  // so a move from segment i on flies only the rest; a trial stops once it is no shorter.
  struct State {
    Pose q;
    double s0 = 0.0, last = 0.0;
    int left = 0;
    std::vector<bool> sensed;
  };
  auto fly = [&](State& at, const Segment& segment, bool final) {
    const double len = !final ? segment.length : segment.kind == SegmentKind::kStraight ? reach : kTwoPi * rho;
    for (int i = 0; i < problem.size() && at.left > 0; ++i) {
      if (at.sensed[i]) continue;
      if (const auto s = FirstSensing(at.q, segment.kind, len, rho, problem.scenario(), i, -depth)) {
        at.sensed[i] = true;
        --at.left;
        at.last = std::max(at.last, at.s0 + *s);
      }
    }
    at.q = Advance(at.q, segment.kind, len, rho);
    at.s0 += len;
  };
  State start;
  start.q = problem.start();
  for (int i = 0; i < problem.size(); ++i) {
    start.sensed.push_back(problem.start_senses(i));
    start.left += !problem.start_senses(i);
  }
  std::vector<State> states;
  // Where the path of the incumbent's lengths first senses every target (infinity if never).
  auto incumbent = [&] {
    states.assign(1, start);
    State at = start;
    for (size_t k = 0; k < segments.size(); ++k) {
      if (at.left > 0) fly(at, segments[k], k + 1 == segments.size());
      states.push_back(at);
    }
    return at.left == 0 ? at.last : std::numeric_limits<double>::infinity();
  };
  double best = incumbent();
  if (!std::isfinite(best)) return out;
  std::vector<Segment> trial;
  for (double step = 0.1 * rho; step >= min_step * rho;) {
    if (budget.TimeUpNow()) {
      out.time_up = true;
      break;
    }
    ++out.steps;
    const double before = best;
    for (int i = 0; i < variables; ++i) {
      if (states[i].left == 0) break;  // sensed all before segment i: the rest does not count
      for (int j = i; j <= std::min(i + 2, variables - 1); ++j)
        for (int a : {-1, 1})
          for (int b : {-1, 1}) {
            if (j == i && b > 0) continue;
            trial = segments;
            trial[i].length += a * step;
            if (j != i) trial[j].length += b * step;
            if (trial[i].length < 0.0 || trial[j].length < 0.0) continue;
            State at = states[i];
            for (size_t k = i; k < trial.size() && at.left > 0 && at.last < best * (1.0 - kTie); ++k)
              fly(at, trial[k], k + 1 == trial.size());
            if (at.left == 0 && at.last < best * (1.0 - kTie)) {
              segments = trial;
              best = incumbent();
            }
          }
    }
    if (before - best <= keep * best) step /= 2.0;
  }
  Path path(problem.start(), rho);
  for (const Segment& s : segments) {
    const double left = best - path.length();
    if (left <= 0.0) break;
    path.Append(s.kind, std::min(s.length, left));
  }
  if (path.length() < best) path.Append(segments.back().kind, best - path.length());
  TakePath(problem, path, flies, out, budget);
  return out;
}

}  // namespace

// The bound of bounds/tour_bound.h beside the path in `result`: its length is the upper bound
// only when the path senses every target (`senses`), else none is given.
void TouringPlanner::AddBound(const Scenario& scenario, const PlanOptions& options, const Budget& budget,
                              bool senses, PlanResult& result) const {
  const double upper = senses ? result.path.length() : std::numeric_limits<double>::infinity();
  const double left = options.time_limit_s - budget.elapsed_s();
  nlohmann::json& d = result.details;
  d["upper_bound"] = NumberOrNull(upper);
  if (!(left > 0.0)) {
    d["lower_bound"] = nullptr;
    d["gap"] = nullptr;
    d["bound_status"] = ToString(PlanStatus::kTimeLimit);
    d["bound_rounds"] = 0;
    d["bound_message"] = "touring: no time left for the bound";
    return;
  }
  const bounds::TourBound b =
      bounds::TourLowerBound(scenario, options_.bound_options, upper, std::min(options_.bound_time_s, left),
                             options.memory_limit_mb);
  const bool has = b.status != PlanStatus::kInvalidInput;
  d["lower_bound"] = has ? NumberOrNull(b.lower_bound) : nlohmann::json(nullptr);
  d["gap"] = has ? NumberOrNull(bounds::RelativeGap(upper, b.lower_bound)) : nlohmann::json(nullptr);
  d["bound_status"] = ToString(b.status);
  d["bound_rounds"] = b.rounds;
  if (!b.message.empty()) d["bound_message"] = b.message;
}

PlanResult TouringPlanner::DoPlan(const Scenario& scenario, const PlanOptions& options,
                                  Budget& budget) const {
  // Planned in turning radii about the start (core/unit_frame.h): the same problem in any unit.
  const UnitFrame frame(scenario);
  const Problem problem = Problem::FromScenario(frame.ToUnit(scenario), options_.inset);
  // A closed tour must end on its start pose too: legs between configurations on one another's
  // paths are near-degenerate Dubins words, which may end a little off their goals.
  const Flies flies = [&](const std::vector<Sample>& visits) {
    const Path path = frame.FromUnit(FlyRoute(problem, visits));
    const std::vector<std::optional<double>> first = Sense(scenario, path, 0.0);
    return std::all_of(first.begin(), first.end(), [](const std::optional<double>& s) { return s.has_value(); }) &&
           (!scenario.closed() || ReturnsToStart(path, LengthScale(scenario)));
  };
  const int n = problem.size();
  PlanResult result;
  result.path = Path(scenario.start, scenario.vehicle.turn_radius);

  int headings = options_.headings, positions = options_.positions;
  const double base = static_cast<double>(n) * headings * positions;
  if (base > options_.max_samples) {
    const double f = std::sqrt(options_.max_samples / base);
    headings = std::max(std::min(4, headings), static_cast<int>(std::lround(headings * f)));
    positions = std::max(std::min(4, positions), static_cast<int>(std::lround(positions * f)));
  }
  const double memory_mb = options.memory_limit_mb > 0 ? options.memory_limit_mb : DefaultMemoryLimitMb();
  std::vector<Sample> samples = BaseSamples(problem, headings, positions);
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  if (problem.ends() != Ends::kFreeStart) AddProbes(problem, problem.start(), options_.probes, all, &samples);
  const double memory_bytes = memory_mb * 1e6;
  if (SampleGraph::TableBytes(static_cast<int64_t>(samples.size())) > memory_bytes) {
    result.status = PlanStatus::kMemoryLimit;
    result.message = "touring: the table of pair costs needs more than the memory limit (lower headings, "
                     "positions or max_samples)";
    return result;
  }
  // Later rounds add the refined visits and their probes, up to twice max_samples in all.
  const int64_t most = std::max<int64_t>(2 * options_.max_samples, static_cast<int64_t>(samples.size()));
  // A coarse share of the samples (every stride-th of each set) is costed first and gives a
  // route at once, so that a time limit falling while the rest is costed still has a path.
  const size_t stride = std::max<size_t>(1, samples.size() / (16 * static_cast<size_t>(n)));
  std::vector<Sample> coarse, rest;
  std::vector<size_t> seen(n, 0);
  for (Sample& s : samples) (seen[s.target]++ % stride == 0 ? coarse : rest).push_back(std::move(s));
  const std::vector<Sample> seed =
      problem.ends() == Ends::kOpen && options_.tree_seed ? TreeSeed(problem, options, std::min(options_.tree_seed_time_s, 0.25 * (options.time_limit_s - budget.elapsed_s())))
                                                          : std::vector<Sample>{};
  const int seed_first = static_cast<int>(coarse.size());
  coarse.insert(coarse.end(), seed.begin(), seed.end());
  SampleGraph graph(problem, coarse);
  Route best = BestSamples(graph, GreedyOrder(problem.scenario()));
  double seed_length = std::numeric_limits<double>::quiet_NaN();
  if (!seed.empty()) {
    Route route;
    for (int k = 0; k < static_cast<int>(seed.size()); ++k) route.samples.push_back(seed_first + k);
    route.length = seed_length = graph.Length(route.samples);
    if (route.length < best.length) best = route;
  }
  budget.MarkBest();
  bool time_up = graph.Extend(rest, &budget) < 0;
  // The exact programme while it fits; each round asks again, as the samples grow.
  auto fits = [&] {
    return ExactOperations(graph) <= options_.exact_max_operations && n <= 24 &&
           ExactBytes(graph) + SampleGraph::TableBytes(most) <= memory_bytes;
  };
  const bool exact = fits();

  std::mt19937_64 rng(options.seed);
  std::vector<Sample> visits = Visits(graph, best);
  double length = best.length;
  // The last route of a round known to fly in the scenario's own unit (Flies), in case a later
  // one through configurations that Pass or Polish left shallow does not.
  std::vector<Sample> flown = visits;

  LnsReport lns;
  int64_t refinement_steps = 0, reorder_moves = 0;
  // The local refinements of a route with its order given (Refine), of the targets it senses
  // in passing (Pass) and of an open path's turns and straights (Polish), over and over while
  // they gain: each starts where another stalls, at the grid spacing of the base samples.
  auto refine = [&](const std::vector<Sample>& from, double from_length) {
    Refined out{from, from_length};
    for (double before = from_length;; before = out.length) {
      Refined r = Refine(problem, out.visits, out.length, kTwoPi / headings / 2.0, 1.0 / positions / 2.0,
                         options_.min_step_rad, options_.tolerance, budget);
      if (problem.ends() != Ends::kFreeStart && !r.time_up) {
        Refined passed = Pass(problem, r.visits, r.length, kTwoPi / headings / 2.0, 1.0 / positions / 2.0,
                              options_.min_step_rad, options_.tolerance, flies, budget);
        passed.steps += r.steps;
        r = std::move(passed);
      }
      if (problem.ends() == Ends::kOpen && !r.time_up) {
        Refined polished = Polish(problem, r.visits, r.length, options_.min_step_rad, options_.tolerance, flies, budget);
        polished.steps += r.steps;
        r = std::move(polished);
      }
      refinement_steps += r.steps;
      out.visits = std::move(r.visits);
      out.length = r.length;
      out.time_up = r.time_up;
      // Only Pass and Polish leave Refine new room, so a free-start tour, which takes neither,
      // is refined once.
      if (out.time_up || problem.ends() == Ends::kFreeStart || before - out.length <= options_.tolerance * out.length)
        return out;
    }
  };
  // Refinement, then the search over orders on the refined route.
  auto improve = [&](const std::vector<Sample>& from, double from_length) {
    Refined r = refine(from, from_length);
    if (options_.reorder_candidates > 0 && !r.time_up)
      r = Reorder(problem, graph, std::move(r), options_.reorder_candidates, kTwoPi / headings / 2.0,
                  1.0 / positions / 2.0, options_.tolerance, refine, budget, &reorder_moves);
    return r;
  };
  // Another route refined beside `into` (whose time is not up): taken if shorter and it flies.
  auto take = [&](Refined other, Refined& into) {
    const bool up = other.time_up;
    if (other.length < into.length && flies(other.visits)) into = std::move(other);
    into.time_up = up;
  };
  const Route opening = best;
  const bool wide = n >= options_.wide_min_targets;
  const int elite_routes = wide ? std::min(options_.elite_routes, n) : 0;
  const int restarts = wide ? options_.restarts : 0;
  int rounds = 0;
  bool converged = false, memory_up = false;
  while (rounds < options_.max_rounds && !time_up && !converged) {
    ++rounds;
    const double before = length;
    const LnsOptions search{options_.lns_remove, options_.lns_iterations, rounds == 1 ? options_.lns_trials : 1,
                            options_.lns_temperature, elite_routes + 1};
    lns.elite.clear();
    Route found = fits() ? SolveExact(graph, budget) : Lns(graph, best, search, rng, budget, &lns);
    time_up = found.samples.empty() || lns.time_up;
    if (!found.samples.empty() && found.length < length) {
      best = found;
      length = found.length;
      visits = Visits(graph, best);
      budget.MarkBest();
    }
    if (time_up) break;
    Refined refined = improve(visits, length);
    // The first round refines the tree's route too: the refinement is a local search, and the
    // two often lie in different basins.
    if (rounds == 1 && !seed.empty() && !refined.time_up) {
      Refined other = improve(seed, seed_length);
      const bool other_time_up = other.time_up;
      if (other.length < refined.length) refined = std::move(other);
      refined.time_up = refined.time_up || other_time_up;
    }
    // So are the search's next best orders: on sampled costs they rank close to its best, and
    // refined they may be shorter; each is taken only if its route flies.
    for (const Route& e : lns.elite) {
      if (refined.time_up) break;
      if (e.samples == found.samples) continue;
      take(improve(Visits(graph, e), e.length), refined);
    }
    // The first round also searches again from where it began, as often as `restarts` says,
    // each search with its own draws: the search's basin is set early, on sampled costs.
    for (int k = 0; rounds == 1 && !exact && k < restarts && !refined.time_up; ++k) {
      lns.elite.clear();
      const Route again = Lns(graph, opening, search, rng, budget, &lns);
      if (lns.time_up) {
        refined.time_up = true;
        break;
      }
      take(improve(Visits(graph, again), again.length), refined);
    }
    time_up = refined.time_up;
    visits = refined.visits;
    length = refined.length;
    if (flies(visits)) flown = visits;
    converged = before - length <= options_.tolerance * length;
    if (time_up || converged) break;
    // The refined visits join the samples, so the next search sees the route exactly and may
    // reorder it, with what probes from each visit sense of the next three targets.
    // Not the points sensed in passing: the legs through them are the search's to find.
    std::vector<Sample> added = Kept(visits), probed;
    const int kept = static_cast<int>(added.size());
    for (int k = 0; k < n; ++k) {
      std::vector<int> next;
      for (int j = k + 1; j < std::min(n, k + 1 + options_.probe_ahead); ++j) next.push_back(visits[j].target);
      AddProbes(problem, visits[k].pose, options_.probes, next, &probed);
    }
    const int64_t grown = graph.size() + static_cast<int64_t>(added.size() + probed.size());
    if (grown <= most && SampleGraph::TableBytes(grown) <= memory_bytes)
      added.insert(added.end(), probed.begin(), probed.end());
    if (SampleGraph::TableBytes(graph.size() + n) > memory_bytes) {
      memory_up = true;
      break;
    }
    const int first = graph.Extend(added, &budget);
    if (first < 0) {
      time_up = true;
      break;
    }
    best.samples.clear();
    for (int k = 0; k < kept; ++k) best.samples.push_back(first + k);
    best.length = graph.Length(best.samples);
  }

  if (!flies(visits)) visits = flown, length = RouteLength(problem, Kept(flown));
  // The iterated local search on the refined route: kicks (Kick), each refined and reordered.
  int64_t kicks = 0, kick_gains = 0;
  if (wide && options_.kick_patience > 0 && !time_up && !memory_up) {
    const double began = budget.elapsed_s(), share = options_.kick_time_share * began;
    std::uniform_int_distribution<int> count(2, options_.kick_remove);
    for (int idle = 0; idle < options_.kick_patience && budget.elapsed_s() - began < share; ++idle) {
      if (budget.TimeUpNow()) {
        time_up = true;
        break;
      }
      const std::optional<std::vector<Sample>> kicked = Kick(problem, graph, visits, count(rng), rng);
      if (!kicked) break;
      ++kicks;
      Refined r = improve(*kicked, RouteLength(problem, Kept(*kicked)));
      time_up = r.time_up;
      if (r.length < length && flies(r.visits)) {
        if (length - r.length > options_.tolerance * length) idle = -1, ++kick_gains;
        visits = std::move(r.visits);
        length = r.length;
        budget.MarkBest();
      }
      if (time_up) break;
    }
  }
  result.path = frame.FromUnit(FlyRoute(problem, visits));
  result.status = time_up     ? PlanStatus::kTimeLimit
                  : memory_up ? PlanStatus::kMemoryLimit
                  : converged ? PlanStatus::kOk
                              : PlanStatus::kEvaluationLimit;
  if (time_up) result.message = "touring: time limit reached; the best route so far";
  else if (memory_up) result.message = "touring: memory limit reached; the best route so far";
  else if (!converged) result.message = "touring: max_rounds reached before a round improved by less than tolerance";
  result.stats.iterations = lns.iterations + refinement_steps;
  nlohmann::json configurations = nlohmann::json::array();
  std::vector<int> order;
  for (const Sample& v : visits) {
    const Pose q = frame.FromUnit(v.pose);
    configurations.push_back({q.x, q.y, q.heading});
    order.push_back(v.target);
  }
  result.details = {{"method", exact ? "exact" : "lns"},
                    {"headings", headings},
                    {"positions", positions},
                    {"samples", graph.size()},
                    {"rounds", rounds},
                    {"refinement_steps", refinement_steps},
                    {"lns_iterations", lns.iterations},
                    {"reorder_moves", reorder_moves},
                    {"kicks", kicks},
                    {"kick_gains", kick_gains},
                    {"tree_seed_length", NumberOrNull(seed_length * frame.unit())},
                    {"order", order},
                    {"configurations", configurations}};
  if (options_.bound) AddBound(scenario, options, budget, flies(visits), result);
  return result;
}

}  // namespace sensepath::touring
