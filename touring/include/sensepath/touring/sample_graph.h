#pragma once
// The generalized TSP over sampled sensing configurations: every target's set S_i is
// represented by a cluster of samples, a route picks one sample of each cluster and an order,
// and its length is the sum of the shortest Dubins paths between consecutive samples (Obermeyer,
// Oberlin and Darbha's sampling-based approach to the Dubins TSP with neighbourhoods, 2012).
// Three searches over it: the exact dynamic programme over (visited set, last sample) of Held
// and Karp, a large-neighbourhood search (remove and reinsert visits, then re-pick every sample
// for the new order, after Smith and Imeson's GLNS, 2017) beyond it, and the
// shortest choice of samples for a fixed order (a layered shortest path). The search's routes
// may leave out a target that one of their legs senses in passing (where sets overlap, the
// shortest tours cross many of them), which a route of one sample per cluster can only
// approximate, a grid step off each leg.

#include <cstdint>
#include <limits>
#include <optional>
#include <random>
#include <utility>
#include <vector>

#include "sensepath/core/planner.h"
#include "sensepath/core/pose.h"
#include "sensepath/touring/problem.h"

namespace sensepath::touring {

/// One sampled configuration of a sensing set.
struct Sample {
  int target = 0;
  double heading = 0.0;
  double u = 0.0;          ///< boundary parameter (Problem::Configuration)
  bool at_start = false;   ///< the start pose itself, which already senses the target
  Pose pose;
  /// A point of the leg between the visits around it, where that leg senses the target in
  /// passing (Visits).
  bool passing = false;
};

/// An order with one sample per visit.
struct Route {
  std::vector<int> samples;  ///< indices into the graph, in visiting order
  double length = std::numeric_limits<double>::infinity();
};

class SampleGraph {
 public:
  /// Costs every ordered pair of samples (and the start pose) with the batch Dubins kernel.
  SampleGraph(const Problem& problem, const std::vector<Sample>& samples);
  /// Appends samples, costing only the pairs that involve them; returns the first new index.
  /// With a budget, costing stops when its time runs out: then the graph is left as it was and
  /// the result is -1 (costing a few thousand samples takes a good part of a second).
  int Extend(const std::vector<Sample>& samples, const Budget* budget = nullptr);

  const Problem& problem() const { return *problem_; }
  int size() const { return static_cast<int>(samples_.size()); }
  const Sample& sample(int k) const { return samples_[k]; }
  /// The samples of target i.
  const std::vector<int>& cluster(int i) const { return clusters_[i]; }
  /// The same samples as runs of consecutive indices (first, count), in order.
  const std::vector<std::pair<int, int>>& runs(int i) const { return runs_[i]; }
  /// Dubins length from sample a to sample b; kStart stands for the start pose.
  double cost(int a, int b) const { return cost_[Node(a) * stride_ + Node(b)]; }
  static constexpr int kStart = -1;
  /// The costs from sample a (or kStart) to every sample: row(a)[b] == cost(a, b).
  const double* row(int a) const { return cost_.data() + Node(a) * stride_ + 1; }

  /// The length of a route (open, closed back to the start, or a free-start loop).
  double Length(const std::vector<int>& samples) const;

  /// Bytes of the cost table for `samples` samples.
  static double TableBytes(int64_t samples) { return 8.0 * (samples + 1) * (samples + 1); }

 private:
  size_t Node(int k) const { return static_cast<size_t>(k + 1); }

  const Problem* problem_;
  std::vector<Sample> samples_;
  std::vector<std::vector<int>> clusters_;
  std::vector<std::vector<std::pair<int, int>>> runs_;
  size_t stride_ = 0;
  std::vector<double> cost_;
};

/// The samples of `order` of shortest route: a layered shortest path. For a free-start loop the
/// first visit's sample is `anchor` when given (>= 0), else every sample of it is tried.
Route BestSamples(const SampleGraph& g, const std::vector<int>& order, int anchor = -1);

/// Operations of the exact programme (for the choice between it and the search).
double ExactOperations(const SampleGraph& g);
/// Bytes of the exact programme's tables.
double ExactBytes(const SampleGraph& g);
/// The shortest route over all orders and samples (Held-Karp). Stops with an empty route when
/// the budget's time runs out.
Route SolveExact(const SampleGraph& g, Budget& budget);

struct LnsReport {
  int64_t iterations = 0;
  bool time_up = false;
  /// The shortest routes of distinct orders the search met (LnsOptions::elite), shortest first.
  std::vector<Route> elite;
};
struct LnsOptions {
  int remove = 8;  ///< most visits removed and reinserted per iteration
  /// A trial's cooling schedule lasts this many iterations per target; the trial ends after
  /// half of it without a new best of its own.
  int64_t iterations_per_target = 60;
  int trials = 1;  ///< trials, each from the best route so far
  /// The starting temperature relative to the route's length: a route this much longer is
  /// taken with probability 1/e at first.
  double temperature = 0.1;
  /// How many of the shortest routes of distinct orders (a loop's up to rotation) to keep.
  int elite = 0;
};
/// Large-neighbourhood search from `seed` (GLNS's scheme, Smith and Imeson 2017): remove
/// 1..remove visits (random ones, a run of consecutive ones, those nearest a random target, or
/// those whose removal saves most), reinsert one by one each target that no leg of the rest
/// senses in passing, where it adds least (in a random order, nearest first or farthest
/// first), re-pick every sample (BestSamples; the targets the moved legs no longer sense are
/// inserted in turn), and go on from the result by simulated-annealing acceptance. The routes
/// it returns may leave out targets their legs sense (Visits adds them back).
Route Lns(const SampleGraph& g, Route seed, const LnsOptions& options, std::mt19937_64& rng, Budget& budget,
          LnsReport* report);

/// A target counts as sensed in passing when a leg comes this far (turning radii) inside its
/// set, so that rounding cannot leave it unsensed when the leg is flown.
inline constexpr double kPassSlack = -1e-6;
/// Where the shortest Dubins path from `from` to `to` first senses target t in passing (arc
/// length from `from`), if it does; `length`, the path's length when known, rules out far
/// disks without flying it.
std::optional<double> LegSenses(const Problem& problem, const Pose& from, const Pose& to, int t,
                                double length = std::numeric_limits<double>::infinity());
/// The same for the leg from sample a (or kStart) to sample b.
std::optional<double> LegSenses(const SampleGraph& g, int a, int b, int t);
/// The visits `kept` (in order) with each target of `passed` added, flagged `passing`, where
/// the legs between them first sense it (the legs through it are no longer than the one they
/// split); nullopt when no leg senses one of them.
std::optional<std::vector<Sample>> WithPassed(const Problem& problem, const std::vector<Sample>& kept,
                                              const std::vector<int>& passed);
/// A route's visits with the targets it only senses in passing added (WithPassed).
std::vector<Sample> Visits(const SampleGraph& g, const Route& route);

/// Targets of a route, in order.
std::vector<int> Order(const SampleGraph& g, const Route& route);

}  // namespace sensepath::touring
