#include "sensepath/touring/sample_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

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

}  // namespace

SampleGraph::SampleGraph(const Problem& problem, const std::vector<Sample>& samples)
    : problem_(&problem), clusters_(problem.size()) {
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
  std::vector<std::vector<double>> f(n);
  std::vector<std::vector<int>> parent(n);
  f[0] = enter;
  for (size_t k = 1; k < n; ++k) {
    const auto& from = k == 1 ? first : g.cluster(order[k - 1]);
    const auto& to = g.cluster(order[k]);
    f[k].assign(to.size(), kInf);
    parent[k].assign(to.size(), -1);
    for (size_t a = 0; a < from.size(); ++a) {
      const double fa = f[k - 1][a];
      if (!(fa < kInf)) continue;
      for (size_t b = 0; b < to.size(); ++b) {
        const double v = fa + g.cost(from[a], to[b]);
        if (v < f[k][b]) f[k][b] = v, parent[k][b] = static_cast<int>(a);
      }
    }
  }
  const auto& last = n == 1 ? first : g.cluster(order[n - 1]);
  Route best;
  int arg = -1;
  for (size_t b = 0; b < last.size(); ++b) {
    const int back = g.problem().ends() == Ends::kOpen     ? kNone
                     : g.problem().ends() == Ends::kClosed ? SampleGraph::kStart
                                                           : first.front();
    const double v = f[n - 1][b] + Step(g, last[b], back);
    if (v < best.length) best.length = v, arg = static_cast<int>(b);
  }
  if (arg < 0) return best;
  best.samples.assign(n, -1);
  for (size_t k = n; k-- > 0;) {
    best.samples[k] = (k == 0 ? first : g.cluster(order[k]))[arg];
    if (k > 0) arg = parent[k][arg];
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

Route Lns(const SampleGraph& g, Route seed, int max_remove, int64_t stall, double deviation,
          std::mt19937_64& rng, Budget& budget, LnsReport* report) {
  const int n = g.problem().size();
  const bool free = g.problem().ends() == Ends::kFreeStart;
  Route best = std::move(seed);
  if (n < 2) return best;
  Route current = best;
  for (int64_t quiet = 0; quiet < stall; ++report->iterations) {
    if (budget.TimeUp()) {
      report->time_up = true;
      break;
    }
    std::vector<int> seq = current.samples;
    const int k = std::uniform_int_distribution<int>(1, std::min(max_remove, n - 1))(rng);
    std::vector<int> removed;
    if (std::bernoulli_distribution(0.5)(rng)) {  // a run of consecutive visits
      const int at = std::uniform_int_distribution<int>(0, n - 1)(rng);
      for (int j = 0; j < k; ++j) removed.push_back(g.sample(seq[(at + j) % n]).target);
    } else {
      std::vector<int> all(n);
      for (int j = 0; j < n; ++j) all[j] = g.sample(seq[j]).target;
      std::shuffle(all.begin(), all.end(), rng);
      removed.assign(all.begin(), all.begin() + k);
    }
    std::erase_if(seq, [&](int s) {
      return std::find(removed.begin(), removed.end(), g.sample(s).target) != removed.end();
    });
    std::shuffle(removed.begin(), removed.end(), rng);
    for (int t : removed) {
      // Cheapest insertion with the neighbours' samples fixed.
      double least = kInf;
      size_t where = 0;
      int pick = -1;
      const size_t slots = free ? seq.size() : seq.size() + 1;
      for (size_t p = 0; p < slots; ++p) {
        const int prev = p == 0 ? (free ? seq.back() : SampleGraph::kStart) : seq[p - 1];
        const int next = p < seq.size() ? seq[p]
                         : g.problem().ends() == Ends::kClosed ? SampleGraph::kStart
                                                               : kNone;
        const double base = next == kNone ? 0.0 : g.cost(prev, next);
        for (int s : g.cluster(t)) {
          const double d = g.cost(prev, s) + Step(g, s, next) - base;
          if (d < least) least = d, where = p, pick = s;
        }
      }
      seq.insert(seq.begin() + static_cast<std::ptrdiff_t>(where), pick);
    }
    Route candidate;
    if (free) {
      // Re-pick every sample but that of one visit, taken in turn at random as the anchor.
      const size_t at = std::uniform_int_distribution<size_t>(0, seq.size() - 1)(rng);
      std::rotate(seq.begin(), seq.begin() + static_cast<std::ptrdiff_t>(at), seq.end());
      candidate = BestSamples(g, Order(g, Route{seq, 0.0}), seq.front());
    } else {
      candidate = BestSamples(g, Order(g, Route{seq, 0.0}));
    }
    // Record-to-record travel (Dueck 1993): a route up to `deviation` longer than the best is
    // still taken as the next one to perturb, so the search can leave a local optimum.
    if (candidate.length < best.length * (1.0 - 1e-12)) {
      best = candidate;
      budget.MarkBest();
      quiet = 0;
    } else {
      ++quiet;
    }
    if (candidate.length <= best.length * (1.0 + deviation)) current = std::move(candidate);
  }
  return best;
}

}  // namespace sensepath::touring
