// dubins-global (thesis §2.2.1): every combination of p grid headings at the first n - 1 targets,
// for every order: n! p^(n-1) strings. The thesis estimated ~13 minutes for 3 targets at 1 degree
// (777,600 strings at 1 ms each). Here every Dubins segment a string can use is computed once
// into a table (start -> (target, heading), (target, heading) -> (target, heading), and
// (target, heading) -> target with the attack heading), so a string costs n table reads and
// the inner loop over the last heading reads two contiguous rows. Work is split over
// std::threads by (order, first heading); ties are broken by the lowest (order, headings)
// index, so the result does not depend on the number of threads.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>
#include <span>
#include <thread>

#include "sensepath/core/angle.h"
#include "sensepath/dubins/attack_heading.h"
#include "sensepath/dubins/dubins_path.h"
#include "sensepath/dubins/planners.h"

namespace sensepath::dubins {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Best {
  double length = kInf;
  int64_t item = std::numeric_limits<int64_t>::max();
  std::vector<int> k;  // heading indices at order[0..n-2]

  bool Better(double len, int64_t it) const {
    return len < length || (len == length && it < item);
  }
};

// Runs `work(i)` for i in [0, count) on `threads` threads (the caller's included).
template <class Work>
void ParallelFor(int64_t count, int threads, Work&& work) {
  std::atomic<int64_t> next{0};
  auto loop = [&](int tid) {
    for (int64_t i; (i = next.fetch_add(1)) < count;) work(i, tid);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(loop, t);
  loop(0);
  for (auto& t : pool) t.join();
}

}  // namespace

PlanResult GlobalPlanner::DoPlan(const Scenario& scenario, const PlanOptions& options,
                                 Budget& budget) const {
  const StringProblem problem = StringProblem::From(scenario);
  const int n = problem.size();
  const auto orders = OrdersToSearch(options_.order, n);
  const int p = options_.points();
  const double rho = problem.rho;
  int threads = options_.threads > 0 ? options_.threads
                                     : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, threads);

  double total_strings = static_cast<double>(orders.size());
  for (int i = 0; i < n - 1; ++i) total_strings *= p;
  if (!std::isfinite(options.time_limit_s)) CheckGridStrings(name(), total_strings, options_.max_strings);

  PlanResult result;
  result.path = Path(scenario.start, rho);
  if (n == 1) {
    result.path = StringPath(problem, {0}, {});
    result.stats.evaluations = 1;
    result.details = {{"order", {0}}, {"headings", nlohmann::json::array()}, {"points", p}};
    budget.MarkBest();
    return result;
  }

  // The pair table holds n^2 p^2 doubles: refuse what cannot fit rather than thrash or abort.
  const double table_mb = 8.0 * n * n * static_cast<double>(p) * p / (1024.0 * 1024.0);
  const double cap_mb = options.memory_limit_mb > 0 ? options.memory_limit_mb : 2048.0;
  if (table_mb > cap_mb) {
    result.status = PlanStatus::kMemoryLimit;
    result.message = "segment tables would need " + std::to_string(static_cast<int64_t>(table_mb)) +
                     " MB (limit " + std::to_string(static_cast<int64_t>(cap_mb)) +
                     " MB); use a coarser resolution_deg";
    return result;
  }

  // Endpoints at every grid heading of every target (the trigonometry of the whole search).
  std::vector<double> heading(p);
  for (int k = 0; k < p; ++k) heading[k] = kTwoPi * k / p;
  std::vector<DubinsEndpoint> ends(static_cast<size_t>(n) * p);
  for (int a = 0; a < n; ++a)
    for (int k = 0; k < p; ++k)
      ends[a * p + k] = DubinsEndpoint(problem.targets[a].x(), problem.targets[a].y(), heading[k]);
  const DubinsEndpoint start(problem.start);
  const size_t pp = static_cast<size_t>(p) * p;

  // Segment tables.
  std::vector<double> first(static_cast<size_t>(n) * p);       // start -> (a, k)
  std::vector<double> pair(static_cast<size_t>(n) * n * pp);   // (a, k) -> (b, l)
  std::vector<double> last(static_cast<size_t>(n) * n * p);    // (b, l) -> c, attack heading
  // Each table row is one endpoint to the p endpoints of a target: one batch call.
  auto endpoints_of = [&](int target) { return std::span(ends).subspan(static_cast<size_t>(target) * p, p); };
  for (int a = 0; a < n; ++a)
    DubinsShortestLengths(start, endpoints_of(a), rho, std::span(first).subspan(static_cast<size_t>(a) * p, p));
  const int64_t rows = static_cast<int64_t>(n) * n * p;
  ParallelFor(rows, threads, [&](int64_t row, int) {
    const int a = static_cast<int>(row / (static_cast<int64_t>(n) * p));
    const int b = static_cast<int>(row / p % n);
    const int k = static_cast<int>(row % p);
    if (a == b) return;
    const DubinsEndpoint& from = ends[a * p + k];
    last[(static_cast<size_t>(a) * n + b) * p + k] =
        ShortestToPoint(from, problem.targets[b], rho).length();
    DubinsShortestLengths(from, endpoints_of(b), rho,
                          std::span(pair).subspan((static_cast<size_t>(a) * n + b) * pp +
                                                      static_cast<size_t>(k) * p, p));
  });

  // Strings: items are (order, first heading); inner levels enumerate the other headings. The
  // time limit is checked between rows of p strings, and only once a thread holds a string,
  // so a stopped search still returns the best complete string found.
  const int64_t items = static_cast<int64_t>(orders.size()) * p;
  std::vector<Best> best(threads);
  std::vector<int64_t> strings(threads, 0), items_done(threads, 0);
  std::atomic<bool> timed_out{false};
  const double limit = options.time_limit_s;
  auto stop = [&](const Best& b) {
    if (b.k.empty()) return false;
    if (timed_out.load(std::memory_order_relaxed)) return true;
    if (std::isfinite(limit) && budget.elapsed_s() >= limit) timed_out = true;
    return timed_out.load(std::memory_order_relaxed);
  };
  ParallelFor(items, threads, [&](int64_t item, int tid) {
    Best& b = best[tid];
    if (stop(b)) return;
    const std::vector<int>& order = orders[item / p];
    const int k0 = static_cast<int>(item % p);
    std::vector<int> k(n - 1);
    k[0] = k0;
    const double base = first[order[0] * p + k0];
    // Depth-first over the headings at order[1..n-2] with the prefix length carried down.
    auto rec = [&](auto&& self, int level, double prefix) -> void {
      const int from = order[level - 1], to = order[level];
      const double* row = &pair[(static_cast<size_t>(from) * n + to) * pp +
                                static_cast<size_t>(k[level - 1]) * p];
      if (level == n - 2) {
        const double* tail = &last[(static_cast<size_t>(to) * n + order[level + 1]) * p];
        int arg = -1;
        double m = kInf;
        for (int l = 0; l < p; ++l) {
          const double len = row[l] + tail[l];
          if (len < m) {
            m = len;
            arg = l;
          }
        }
        strings[tid] += p;
        if (b.Better(prefix + m, item)) {
          b.length = prefix + m;
          b.item = item;
          k[level] = arg;
          b.k = k;
        }
        return;
      }
      for (int l = 0; l < p; ++l) {
        if (level == n - 3 && stop(b)) return;
        k[level] = l;
        self(self, level + 1, prefix + row[l]);
      }
    };
    if (n == 2) {
      const double len = base + last[(static_cast<size_t>(order[0]) * n + order[1]) * p + k0];
      strings[tid] += 1;
      if (b.Better(len, item)) {
        b.length = len;
        b.item = item;
        b.k = k;
      }
    } else {
      rec(rec, 1, base);
    }
    ++items_done[tid];
  });

  Best overall;
  for (const Best& b : best)
    if (!b.k.empty() && overall.Better(b.length, b.item)) overall = b;
  for (int t = 0; t < threads; ++t) {
    result.stats.evaluations += strings[t];
    result.stats.iterations += items_done[t];
  }
  if (timed_out) {
    result.status = PlanStatus::kTimeLimit;
    std::ostringstream msg;
    msg << "time limit reached after " << result.stats.evaluations << " of " << total_strings
        << " strings";
    result.message = msg.str();
  }
  if (overall.k.empty()) return result;
  budget.MarkBest();
  const std::vector<int>& order = orders[overall.item / p];
  std::vector<double> psi(n - 1);
  for (int i = 0; i < n - 1; ++i) psi[i] = heading[overall.k[i]];
  result.path = StringPath(problem, order, psi);
  result.details = {{"order", order},
                    {"headings", psi},
                    {"string_length", overall.length},
                    {"points", p},
                    {"strings", result.stats.evaluations},
                    {"orders_searched", orders.size()},
                    {"threads", threads},
                    {"cached_segments", static_cast<int64_t>(n) * p +
                                            static_cast<int64_t>(n) * (n - 1) * (pp + p)}};
  return result;
}

}  // namespace sensepath::dubins
