#include "sensepath/touring/sample_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <unordered_map>

#include "sensepath/core/sense.h"
#include "sensepath/dubins/dubins_path.h"

namespace sensepath::touring {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kNone = -2;  // no node after the last visit of an open path

// The node a route returns to after its last visit.
int Closing(const SampleGraph& g, const std::vector<int>& samples) {
  switch (g.problem().ends()) {
    case Ends::kOpen: return kNone;
    case Ends::kClosed: return SampleGraph::kStart;
    case Ends::kFreeStart: return samples.front();
  }
  return kNone;
}

double Step(const SampleGraph& g, int a, int b) { return b == kNone ? 0.0 : g.cost(a, b); }

const Pose& PoseOf(const SampleGraph& g, int a) {
  return a == SampleGraph::kStart ? g.problem().start() : g.sample(a).pose;
}

// The legs of a route, as (from, to) nodes: from the start (unless the loop has a free start),
// between consecutive visits, and back to the start or the first visit.
std::vector<std::pair<int, int>> Legs(const SampleGraph& g, const std::vector<int>& samples) {
  std::vector<std::pair<int, int>> legs;
  if (samples.empty()) return legs;
  if (g.problem().ends() != Ends::kFreeStart) legs.emplace_back(SampleGraph::kStart, samples.front());
  for (size_t k = 0; k + 1 < samples.size(); ++k) legs.emplace_back(samples[k], samples[k + 1]);
  if (const int back = Closing(g, samples); back != kNone) legs.emplace_back(samples.back(), back);
  return legs;
}

}  // namespace

namespace {

// Every point of a leg lies in the ellipse of foci `from` and `to` whose string is its length,
// so a disk farther out is not reached.
bool MayReach(const Problem& problem, const Pose& from, const Pose& to, int t, double length) {
  if (!problem.is_disk(t) || !(length < kInf)) return true;
  const Eigen::Vector2d c = problem.scenario().targets[t];
  const double reach = (c - from.position()).norm() + (c - to.position()).norm() - 2.0 * problem.disk_radius(t);
  return reach <= length * (1.0 + 1e-9) + 1e-9;
}

std::optional<double> FirstSensed(const Problem& problem, const Pose& from, const dubins::DubinsPath& leg, int t) {
  const auto kinds = dubins::Kinds(leg.word);
  Pose at = from;
  double s = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double piece = leg.t[k] * problem.rho();
    if (piece <= 0.0) continue;
    if (const auto hit = FirstSensing(at, kinds[k], piece, problem.rho(), problem.scenario(), t,
                                      kPassSlack * problem.rho()))
      return s + *hit;
    at = Advance(at, kinds[k], piece, problem.rho());
    s += piece;
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> LegSenses(const Problem& problem, const Pose& from, const Pose& to, int t,
                                double length) {
  if (!MayReach(problem, from, to, t, length)) return std::nullopt;
  return FirstSensed(problem, from, dubins::DubinsShortest(from, to, problem.rho()), t);
}

std::optional<double> LegSenses(const SampleGraph& g, int a, int b, int t) {
  return LegSenses(g.problem(), PoseOf(g, a), PoseOf(g, b), t, g.cost(a, b));
}

std::optional<std::vector<Sample>> WithPassed(const Problem& problem, const std::vector<Sample>& kept,
                                              const std::vector<int>& passed) {
  if (kept.empty()) return passed.empty() ? std::optional<std::vector<Sample>>(kept) : std::nullopt;
  const bool free = problem.ends() == Ends::kFreeStart;
  std::vector<Pose> stops;  // the legs run from each stop to the next
  if (!free) stops.push_back(problem.start());
  for (const Sample& v : kept) stops.push_back(v.pose);
  if (problem.ends() != Ends::kOpen) stops.push_back(free ? kept.front().pose : problem.start());
  std::vector<dubins::DubinsPath> legs;
  for (size_t k = 0; k + 1 < stops.size(); ++k) legs.push_back(dubins::DubinsShortest(stops[k], stops[k + 1], problem.rho()));
  // What each leg senses in passing, by arc length along it.
  std::vector<std::vector<std::pair<double, int>>> on(legs.size());
  for (int t : passed) {
    bool found = false;
    for (size_t k = 0; k < legs.size() && !found; ++k)
      if (MayReach(problem, stops[k], stops[k + 1], t, legs[k].length()))
        if (const auto s = FirstSensed(problem, stops[k], legs[k], t)) on[k].emplace_back(*s, t), found = true;
    if (!found) return std::nullopt;
  }
  std::vector<Sample> visits;
  if (free) visits.push_back(kept.front());
  for (size_t k = 0; k < legs.size(); ++k) {
    std::sort(on[k].begin(), on[k].end());
    const Path leg = legs[k].ToPath(stops[k]);
    for (const auto& [s, t] : on[k]) {
      const Pose q = leg.PoseAt(s);
      visits.push_back({t, q.heading, problem.BoundaryParameter(t, q), false, q, true});
    }
    // The kept visit this leg ends at (free: the last leg closes on the first).
    const size_t at = free ? k + 1 : k;
    if (at < kept.size()) visits.push_back(kept[at]);
  }
  return visits;
}

std::vector<Sample> Visits(const SampleGraph& g, const Route& route) {
  std::vector<Sample> kept;
  std::vector<bool> visited(g.problem().size(), false);
  for (int s : route.samples) kept.push_back(g.sample(s)), visited[g.sample(s).target] = true;
  std::vector<int> passed;
  for (int t = 0; t < g.problem().size(); ++t)
    if (!visited[t]) passed.push_back(t);
  auto visits = WithPassed(g.problem(), kept, passed);
  // The search kept only routes whose legs sense every target they do not visit.
  if (!visits) throw std::logic_error("touring: a route misses a target it counted as sensed in passing");
  return *visits;
}

SampleGraph::SampleGraph(const Problem& problem, const std::vector<Sample>& samples)
    : problem_(&problem), clusters_(problem.size()), runs_(problem.size()) {
  Extend(samples);
}

int SampleGraph::Extend(const std::vector<Sample>& samples, const Budget* budget) {
  const size_t old_stride = stride_, stride = old_stride + samples.size() + (old_stride == 0 ? 1 : 0);
  std::vector<dubins::DubinsEndpoint> ends;
  ends.emplace_back(problem_->start());
  for (const Sample& s : samples_) ends.emplace_back(s.pose);
  for (const Sample& s : samples) ends.emplace_back(s.pose);
  // The new table is filled beside the old one, so a costing the budget stops leaves no trace.
  std::vector<double> cost(stride * stride, 0.0);
  for (size_t a = 0; a < old_stride; ++a)
    std::copy(cost_.begin() + a * old_stride, cost_.begin() + (a + 1) * old_stride, cost.begin() + a * stride);
  const size_t fresh = std::max<size_t>(old_stride, 1);
  const std::span<const dubins::DubinsEndpoint> all(ends), added = all.subspan(fresh);
  for (size_t a = 0; a < stride; ++a) {
    if (budget && a % 64 == 0 && budget->TimeUpNow()) return -1;
    double* row = cost.data() + a * stride;
    if (a >= fresh)
      dubins::DubinsShortestLengths(ends[a], all, problem_->rho(), std::span<double>(row, stride));
    else
      dubins::DubinsShortestLengths(ends[a], added, problem_->rho(),
                                    std::span<double>(row + fresh, stride - fresh));
  }
  const int first_new = size();
  for (const Sample& s : samples) {
    auto& runs = runs_[s.target];
    if (!runs.empty() && runs.back().first + runs.back().second == size()) ++runs.back().second;
    else runs.emplace_back(size(), 1);
    clusters_[s.target].push_back(size());
    samples_.push_back(s);
  }
  stride_ = stride;
  cost_ = std::move(cost);
  return first_new;
}

double SampleGraph::Length(const std::vector<int>& samples) const {
  if (samples.empty()) return 0.0;
  double length = problem_->ends() == Ends::kFreeStart ? 0.0 : cost(kStart, samples.front());
  for (size_t k = 0; k + 1 < samples.size(); ++k) length += cost(samples[k], samples[k + 1]);
  return length + Step(*this, samples.back(), Closing(*this, samples));
}

std::vector<int> Order(const SampleGraph& g, const Route& route) {
  std::vector<int> order;
  for (int s : route.samples) order.push_back(g.sample(s).target);
  return order;
}

namespace {

// Layered shortest path through the clusters of `order` whose first visit is one of `first`
// (each at its entry cost `enter`), closed as the problem's ends say.
Route Layered(const SampleGraph& g, const std::vector<int>& order, const std::vector<int>& first,
              const std::vector<double>& enter) {
  const size_t n = order.size();
  auto layer = [&](size_t k) -> const std::vector<int>& { return k == 0 ? first : g.cluster(order[k]); };
  std::vector<std::vector<double>> f(n);
  f[0] = enter;
  // Branch-free minima first (most of a search's time is spent here); the parents are found
  // again on the way back, as the predecessor whose sum equals the minimum exactly.
  for (size_t k = 1; k < n; ++k) {
    const auto &from = layer(k - 1), &to = layer(k);
    f[k].assign(to.size(), kInf);
    double* fk = f[k].data();
    for (size_t a = 0; a < from.size(); ++a) {
      const double fa = f[k - 1][a];
      if (!(fa < kInf)) continue;
      const double* row = g.row(from[a]);
      size_t b = 0;
      for (const auto& [begin, count] : g.runs(order[k])) {
        const double* r = row + begin;
        double* out = fk + b;
        for (int j = 0; j < count; ++j) out[j] = std::min(out[j], fa + r[j]);
        b += static_cast<size_t>(count);
      }
    }
  }
  const auto& last = layer(n - 1);
  const int back = g.problem().ends() == Ends::kOpen     ? kNone
                   : g.problem().ends() == Ends::kClosed ? SampleGraph::kStart
                                                         : first.front();
  Route best;
  int arg = -1;
  for (size_t b = 0; b < last.size(); ++b) {
    const double v = f[n - 1][b] + Step(g, last[b], back);
    if (v < best.length) best.length = v, arg = static_cast<int>(b);
  }
  if (arg < 0) return best;
  best.samples.assign(n, -1);
  for (size_t k = n; k-- > 0;) {
    best.samples[k] = layer(k)[arg];
    if (k == 0) break;
    const auto& from = layer(k - 1);
    const double target = f[k][arg];
    int parent = -1;
    for (size_t a = 0; a < from.size() && parent < 0; ++a)
      if (f[k - 1][a] + g.row(from[a])[best.samples[k]] == target) parent = static_cast<int>(a);
    arg = parent;
  }
  return best;
}

}  // namespace

Route BestSamples(const SampleGraph& g, const std::vector<int>& order, int anchor) {
  if (g.problem().ends() != Ends::kFreeStart) {
    const auto& first = g.cluster(order.front());
    std::vector<double> enter;
    for (int s : first) enter.push_back(g.cost(SampleGraph::kStart, s));
    return Layered(g, order, first, enter);
  }
  if (anchor >= 0) return Layered(g, order, {anchor}, {0.0});
  Route best;
  for (int s : g.cluster(order.front())) {
    Route r = Layered(g, order, {s}, {0.0});
    if (r.length < best.length) best = std::move(r);
  }
  return best;
}

double ExactOperations(const SampleGraph& g) {
  const double n = g.problem().size(), samples = g.size();
  const double runs = g.problem().ends() == Ends::kFreeStart ? g.cluster(0).size() : 1.0;
  return runs * std::ldexp(1.0, static_cast<int>(n)) * samples * samples / 4.0;
}

double ExactBytes(const SampleGraph& g) {
  return std::ldexp(1.0, g.problem().size()) * g.size() * (sizeof(double) + sizeof(int));
}

Route SolveExact(const SampleGraph& g, Budget& budget) {
  const int n = g.problem().size(), samples = g.size();
  const size_t states = (size_t{1} << n) * samples;
  const uint32_t full = (uint32_t{1} << n) - 1;
  const bool free = g.problem().ends() == Ends::kFreeStart;
  std::vector<double> f(states);
  std::vector<int> parent(states);
  Route best;
  // A free-start loop is anchored at each sample of target 0 in turn; the others start at the
  // start pose.
  const std::vector<int> anchors = free ? g.cluster(0) : std::vector<int>{SampleGraph::kStart};
  for (int anchor : anchors) {
    std::fill(f.begin(), f.end(), kInf);
    if (free) {
      f[(size_t{1} << 0) * samples + anchor] = 0.0;
      parent[(size_t{1} << 0) * samples + anchor] = -1;
    } else {
      for (int j = 0; j < samples; ++j) {
        const size_t state = (size_t{1} << g.sample(j).target) * samples + j;
        f[state] = g.cost(SampleGraph::kStart, j);
        parent[state] = -1;
      }
    }
    for (uint32_t mask = 1; mask < full; ++mask) {
      if (budget.TimeUpNow()) return Route{};
      const double* fm = f.data() + size_t{mask} * samples;
      for (int j = 0; j < samples; ++j) {
        const double fj = fm[j];
        if (!(fj < kInf)) continue;
        for (int t = 0; t < n; ++t) {
          if (mask >> t & 1) continue;
          const size_t next = size_t{mask | (uint32_t{1} << t)} * samples;
          for (int k : g.cluster(t)) {
            const double v = fj + g.cost(j, k);
            if (v < f[next + k]) f[next + k] = v, parent[next + k] = j;
          }
        }
      }
    }
    const double* ff = f.data() + size_t{full} * samples;
    int arg = -1;
    double length = best.length;
    for (int j = 0; j < samples; ++j) {
      if (!(ff[j] < kInf)) continue;
      const double v = ff[j] + (free ? g.cost(j, anchor) : g.problem().ends() == Ends::kClosed
                                                               ? g.cost(j, SampleGraph::kStart)
                                                               : 0.0);
      if (v < length) length = v, arg = j;
    }
    if (arg < 0) continue;
    best.length = length;
    best.samples.clear();
    for (uint32_t mask = full; arg >= 0;) {
      best.samples.push_back(arg);
      const int p = parent[size_t{mask} * samples + arg];
      mask &= ~(uint32_t{1} << g.sample(arg).target);
      arg = p;
    }
    std::reverse(best.samples.begin(), best.samples.end());
  }
  return best;
}

namespace {

// Where target t adds least to the route `seq` (the neighbours' samples fixed): the slot before
// seq[where] (or after the last visit) and the sample.
struct Insertion {
  double added = kInf;
  size_t where = 0;
  int pick = -1;
};

Insertion Cheapest(const SampleGraph& g, const std::vector<int>& seq, int t) {
  const bool free = g.problem().ends() == Ends::kFreeStart;
  Insertion best;
  const size_t slots = free ? seq.size() : seq.size() + 1;
  for (size_t p = 0; p < slots; ++p) {
    const int prev = p == 0 ? (free ? seq.back() : SampleGraph::kStart) : seq[p - 1];
    const int next = p < seq.size() ? seq[p]
                     : g.problem().ends() == Ends::kClosed ? SampleGraph::kStart
                                                           : kNone;
    const double base = next == kNone ? 0.0 : g.cost(prev, next);
    for (int s : g.cluster(t)) {
      const double d = g.cost(prev, s) + Step(g, s, next) - base;
      if (d < best.added) best = {d, p, s};
    }
  }
  return best;
}

// A random index into a list sorted best first, biased towards its front (Ropke and Pisinger's
// randomized choice, 2006): the cube of a uniform draw.
size_t Biased(size_t size, std::mt19937_64& rng) {
  const double y = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  return std::min(size - 1, static_cast<size_t>(y * y * y * static_cast<double>(size)));
}

// The k targets a search iteration removes, by one of four rules drawn at random (GLNS's
// removals, Smith and Imeson 2017): random visits, a run of consecutive visits, the targets
// nearest a random one (Shaw's relatedness), or the visits whose removal saves most.
std::vector<int> Removal(const SampleGraph& g, const std::vector<int>& seq, int k, std::mt19937_64& rng) {
  const bool free = g.problem().ends() == Ends::kFreeStart;
  const int n = static_cast<int>(seq.size());
  std::vector<int> targets(n), removed;
  for (int j = 0; j < n; ++j) targets[j] = g.sample(seq[j]).target;
  // Draws k of `ranked` (sorted best first) with the biased choice.
  auto draw = [&](std::vector<int> ranked) {
    while (static_cast<int>(removed.size()) < k) {
      const size_t at = Biased(ranked.size(), rng);
      removed.push_back(ranked[at]);
      ranked.erase(ranked.begin() + static_cast<std::ptrdiff_t>(at));
    }
  };
  switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
    case 0:
      std::shuffle(targets.begin(), targets.end(), rng);
      removed.assign(targets.begin(), targets.begin() + k);
      break;
    case 1: {
      const int at = std::uniform_int_distribution<int>(0, n - 1)(rng);
      for (int j = 0; j < k; ++j) removed.push_back(targets[(at + j) % n]);
      break;
    }
    case 2: {
      const auto& where = g.problem().scenario().targets;
      const Eigen::Vector2d centre = where[targets[std::uniform_int_distribution<int>(0, n - 1)(rng)]];
      std::sort(targets.begin(), targets.end(),
                [&](int a, int b) { return (where[a] - centre).norm() < (where[b] - centre).norm(); });
      removed.push_back(targets.front());
      draw(std::vector<int>(targets.begin() + 1, targets.end()));
      break;
    }
    default: {
      const int closing = Closing(g, seq);
      std::vector<double> saving(g.problem().size(), 0.0);
      for (int j = 0; j < n; ++j) {
        const int prev = j > 0 ? seq[j - 1] : free ? seq.back() : SampleGraph::kStart;
        const int next = j + 1 < n ? seq[j + 1] : closing;
        saving[targets[j]] = g.cost(prev, seq[j]) + Step(g, seq[j], next) - Step(g, prev, next);
      }
      std::sort(targets.begin(), targets.end(), [&](int a, int b) { return saving[a] > saving[b]; });
      draw(targets);
      break;
    }
  }
  return removed;
}

// What the legs between samples sense in passing, each leg flown once: a search meets the
// same legs over and over.
class PassCache {
 public:
  explicit PassCache(const SampleGraph& g) : g_(g), words_((g.problem().size() + 63) / 64) {}

  // The targets some leg of the route senses in passing, as bits.
  std::vector<uint64_t> Route(const std::vector<int>& seq) {
    std::vector<uint64_t> bits(words_, 0);
    for (const auto& [a, b] : Legs(g_, seq)) {
      const std::vector<uint64_t>& leg = Leg(a, b);
      for (size_t w = 0; w < words_; ++w) bits[w] |= leg[w];
    }
    return bits;
  }

 private:
  const std::vector<uint64_t>& Leg(int a, int b) {
    const uint64_t key = static_cast<uint64_t>(a + 1) * static_cast<uint64_t>(g_.size() + 1) + static_cast<uint64_t>(b + 1);
    if (const auto it = legs_.find(key); it != legs_.end()) return it->second;
    if (legs_.size() > (size_t{1} << 20)) legs_.clear();  // a bound on memory, not on correctness
    std::vector<uint64_t> bits(words_, 0);
    const Problem& problem = g_.problem();
    const Pose &from = PoseOf(g_, a), &to = PoseOf(g_, b);
    std::optional<dubins::DubinsPath> leg;
    for (int t = 0; t < problem.size(); ++t) {
      if (!MayReach(problem, from, to, t, g_.cost(a, b))) continue;
      if (!leg) leg = dubins::DubinsShortest(from, to, problem.rho());
      if (FirstSensed(problem, from, *leg, t)) bits[t / 64] |= uint64_t{1} << (t % 64);
    }
    return legs_.emplace(key, std::move(bits)).first->second;
  }

  const SampleGraph& g_;
  size_t words_;
  std::unordered_map<uint64_t, std::vector<uint64_t>> legs_;
};

bool Has(const std::vector<uint64_t>& bits, int t) { return bits[t / 64] >> (t % 64) & 1; }

// Completes a partial route: each target neither visited nor sensed in passing by a leg is
// inserted where it adds least (in a random order, nearest first or farthest first: GLNS's
// insertion rules), every sample is re-picked for the order (BestSamples), and, as that moves
// the legs, the targets they no longer sense are inserted in turn.
Route Repair(const SampleGraph& g, std::vector<int> seq, int rule, PassCache& passes, std::mt19937_64& rng) {
  const int n = g.problem().size();
  const bool free = g.problem().ends() == Ends::kFreeStart;
  for (;;) {
    std::vector<bool> visited(n, false);
    for (int s : seq) visited[g.sample(s).target] = true;
    std::vector<int> missing;
    for (int t = 0; t < n; ++t)
      if (!visited[t]) missing.push_back(t);
    if (rule == 0) std::shuffle(missing.begin(), missing.end(), rng);
    while (!missing.empty()) {
      const std::vector<uint64_t> passed = passes.Route(seq);
      std::erase_if(missing, [&](int t) { return Has(passed, t); });
      if (missing.empty()) break;
      size_t which = 0;
      Insertion ins = Cheapest(g, seq, missing[0]);
      for (size_t r = 1; rule != 0 && r < missing.size(); ++r) {
        const Insertion other = Cheapest(g, seq, missing[r]);
        if (rule == 1 ? other.added < ins.added : other.added > ins.added) ins = other, which = r;
      }
      seq.insert(seq.begin() + static_cast<std::ptrdiff_t>(ins.where), ins.pick);
      missing.erase(missing.begin() + static_cast<std::ptrdiff_t>(which));
      visited[g.sample(ins.pick).target] = true;
    }
    Route route;
    if (free) {
      // Re-pick every sample but that of one visit, taken in turn at random as the anchor.
      const size_t at = std::uniform_int_distribution<size_t>(0, seq.size() - 1)(rng);
      std::rotate(seq.begin(), seq.begin() + static_cast<std::ptrdiff_t>(at), seq.end());
      route = BestSamples(g, Order(g, Route{seq, 0.0}), seq.front());
    } else {
      route = BestSamples(g, Order(g, Route{seq, 0.0}));
    }
    const std::vector<uint64_t> passed = passes.Route(route.samples);
    bool all = true;
    for (int t = 0; t < n && all; ++t) all = visited[t] || Has(passed, t);
    if (all) return route;
    seq = route.samples;
  }
}

// Keeps `route` among the `size` shortest routes of distinct orders in `elite` (shortest first).
void Offer(const SampleGraph& g, const Route& route, int size, std::vector<Route>& elite) {
  if (size <= 0 || (static_cast<int>(elite.size()) == size && !(route.length < elite.back().length))) return;
  auto canonical = [&](const Route& r) {
    std::vector<int> order = Order(g, r);
    if (g.problem().ends() == Ends::kFreeStart)
      std::rotate(order.begin(), std::min_element(order.begin(), order.end()), order.end());
    return order;
  };
  const std::vector<int> order = canonical(route);
  for (auto it = elite.begin(); it != elite.end(); ++it) {
    if (canonical(*it) != order) continue;
    if (!(route.length < it->length)) return;
    elite.erase(it);  // the same order at shorter samples takes its place
    break;
  }
  elite.insert(std::upper_bound(elite.begin(), elite.end(), route,
                                [](const Route& a, const Route& b) { return a.length < b.length; }),
               route);
  if (static_cast<int>(elite.size()) > size) elite.pop_back();
}

}  // namespace

Route Lns(const SampleGraph& g, Route seed, const LnsOptions& options, std::mt19937_64& rng, Budget& budget,
          LnsReport* report) {
  const int n = g.problem().size();
  Route best = std::move(seed);
  if (n < 2) return best;
  const int64_t schedule = std::max<int64_t>(1, options.iterations_per_target * n);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PassCache passes(g);
  for (int trial = 0; trial < options.trials; ++trial) {
    Route current = best, trial_best = best;
    // Simulated annealing (Kirkpatrick et al. 1983) as in GLNS: a route `temperature` (relative)
    // longer is taken with probability 1/e at first, and the temperature falls geometrically to
    // a thousandth of that over the schedule, so each trial wanders off the best route and
    // settles in the basin it finds.
    double temperature = options.temperature * best.length;
    const double cooling = std::pow(1e-3, 1.0 / static_cast<double>(schedule));
    // A trial ends after half its schedule without a new best of its own.
    for (int64_t quiet = 0; quiet < schedule / 2; ++report->iterations, temperature *= cooling) {
      // The clock is read every iteration: one re-picks every sample of the route (about a
      // millisecond on 12 targets), so Budget::TimeUp's every-256th-call read overran by 0.2 s.
      if (budget.TimeUpNow()) {
        report->time_up = true;
        return best;
      }
      std::vector<int> seq = current.samples;
      const int k = std::min(options.remove, static_cast<int>(seq.size()) - 1);
      if (k >= 1) {
        const std::vector<int> removed =
            Removal(g, seq, std::uniform_int_distribution<int>(1, k)(rng), rng);
        std::erase_if(seq, [&](int s) {
          return std::find(removed.begin(), removed.end(), g.sample(s).target) != removed.end();
        });
      }
      const int rule = std::uniform_int_distribution<int>(0, 2)(rng);
      Route candidate = Repair(g, std::move(seq), rule, passes, rng);
      Offer(g, candidate, options.elite, report->elite);
      if (candidate.length < trial_best.length * (1.0 - 1e-12)) {
        trial_best = candidate;
        quiet = 0;
        if (candidate.length < best.length * (1.0 - 1e-12)) {
          best = candidate;
          budget.MarkBest();
        }
      } else {
        ++quiet;
      }
      const double worse = candidate.length - current.length;
      if (worse <= 0.0 || (temperature > 0.0 && unit(rng) < std::exp(-worse / temperature)))
        current = std::move(candidate);
    }
  }
  return best;
}

}  // namespace sensepath::touring
