// dubins-global (thesis §2.2.1): every combination of p grid headings at the first n - 1 targets,
// for every order: n! p^(n-1) strings. The thesis estimated ~13 minutes for 3 targets at 1 degree
// (777,600 strings at 1 ms each). Here every Dubins segment a string can use is computed once
// into a table (start -> (target, heading), (target, heading) -> (target, heading), and
// (target, heading) -> target with the attack heading), so a string costs n table reads and
// the inner loop over the last heading reads two contiguous rows. The tables are built block by
// block (one block per ordered pair of targets) as the orders reach them, and the orders are
// taken a batch at a time, so neither the n! orders nor all n^2 blocks are ever held unless
// the search gets to them: time and memory are checked between rows of a block and between
// rows of strings. Work is split over std::threads by (order, first heading); ties are broken
// by the lowest (order, headings) index, so the result does not depend on the number of
// threads.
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
#include "sensepath/dubins/dubins_string.h"
#include "sensepath/dubins/planners.h"
#include "sensepath/search/grid.h"
#include "sensepath/search/orders.h"

namespace sensepath::dubins {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Best {
  double length = kInf;
  int64_t item = std::numeric_limits<int64_t>::max();
  std::vector<int> k;      // heading indices at order[0..n-2]
  std::vector<int> order;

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
  search::OrderSequence orders(options_.order, n);
  const int p = options_.points();
  const double rho = problem.rho;
  int threads = options_.threads > 0 ? options_.threads
                                     : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, threads);

  double total_strings = orders.size();
  for (int i = 0; i < n - 1; ++i) total_strings *= p;
  if (!std::isfinite(options.time_limit_s)) search::CheckGridStrings(name(), total_strings, options_.max_strings);

  PlanResult result;
  result.path = Path(scenario.start, rho);
  std::vector<int> order;
  orders.Next(&order);
  if (n == 1) {
    result.path = StringPath(problem, order, {});
    result.stats.evaluations = 1;
    result.details = {{"order", order}, {"headings", nlohmann::json::array()}, {"points", p}};
    budget.MarkBest();
    return result;
  }
  // The string of the first order with every free heading at grid heading 0: what a search
  // stopped before its first table string returns (it is one of the grid's strings).
  Best fallback;
  fallback.order = order;
  fallback.k.assign(n - 1, 0);
  fallback.length = StringLength(problem, order, std::vector<double>(n - 1, 0.0));

  // Endpoints at every grid heading of every target (the trigonometry of the whole search).
  std::vector<double> heading(p);
  for (int k = 0; k < p; ++k) heading[k] = kTwoPi * k / p;
  std::vector<DubinsEndpoint> ends(static_cast<size_t>(n) * p);
  for (int a = 0; a < n; ++a)
    for (int k = 0; k < p; ++k)
      ends[a * p + k] = DubinsEndpoint(problem.targets[a].x(), problem.targets[a].y(), heading[k]);
  const DubinsEndpoint start(problem.start);
  const size_t pp = static_cast<size_t>(p) * p;
  auto endpoints_of = [&](int target) { return std::span(ends).subspan(static_cast<size_t>(target) * p, p); };

  // Segment tables: start -> (a, k) for every a; per ordered pair (a, b) the block
  // (a, k) -> (b, l) of p^2 lengths and (a, k) -> b with the attack heading, built when an
  // order first needs them.
  std::vector<double> first(static_cast<size_t>(n) * p);
  for (int a = 0; a < n; ++a)
    DubinsShortestLengths(start, endpoints_of(a), rho, std::span(first).subspan(static_cast<size_t>(a) * p, p));
  std::vector<std::vector<double>> pair(static_cast<size_t>(n) * n), last(static_cast<size_t>(n) * n);
  constexpr double kMb = 1024.0 * 1024.0;
  const double cap_mb = options.memory_limit_mb > 0 ? options.memory_limit_mb : DefaultMemoryLimitMb();
  double table_mb = (8.0 * first.size() + sizeof(DubinsEndpoint) * ends.size()) / kMb;
  int64_t blocks = 0;

  const double limit = options.time_limit_s;
  std::atomic<bool> timed_out{false};
  auto time_up = [&] {
    if (timed_out.load(std::memory_order_relaxed)) return true;
    if (std::isfinite(limit) && budget.elapsed_s() >= limit) timed_out = true;
    return timed_out.load(std::memory_order_relaxed);
  };
  // A thread stops only once it holds a string, so a stopped search returns a table string
  // whenever the tables of its first batch were built.
  auto stop = [&](const Best& b) { return !b.k.empty() && time_up(); };

  std::vector<Best> best(threads);
  std::vector<int64_t> strings(threads, 0), items_done(threads, 0);
  bool memory_out = false;
  // Orders a batch at a time: enough (order, first heading) items to keep every thread busy.
  const int64_t batch_orders = std::max<int64_t>(1, 4096 / p);
  std::vector<std::vector<int>> batch;
  int64_t batch_start = 0;  // index of batch[0] among all orders
  bool more = true;
  while (more && !timed_out) {
    batch.clear();
    if (batch_start == 0) batch.push_back(order);
    while (static_cast<int64_t>(batch.size()) < batch_orders && (more = orders.Next(&order)))
      batch.push_back(order);
    if (batch.empty()) break;

    // The blocks this batch needs that are not built yet.
    std::vector<std::pair<int, int>> missing;
    for (const auto& o : batch)
      for (int i = 0; i + 1 < n; ++i) {
        const size_t blk = static_cast<size_t>(o[i]) * n + o[i + 1];
        if (last[blk].empty() &&
            std::find(missing.begin(), missing.end(), std::pair{o[i], o[i + 1]}) == missing.end())
          missing.push_back({o[i], o[i + 1]});
      }
    const double need_mb = 8.0 * missing.size() * (pp + p) / kMb;
    if (table_mb + need_mb > cap_mb) {
      memory_out = true;
      break;
    }
    table_mb += need_mb;
    blocks += static_cast<int64_t>(missing.size());
    for (auto [a, b] : missing) {
      pair[static_cast<size_t>(a) * n + b].resize(pp);
      last[static_cast<size_t>(a) * n + b].resize(p);
    }
    // Each table row is one endpoint to the p endpoints of a target: one batch call.
    const int64_t rows = static_cast<int64_t>(missing.size()) * p;
    ParallelFor(rows, threads, [&](int64_t row, int) {
      if (time_up()) return;
      const auto [a, b] = missing[row / p];
      const int k = static_cast<int>(row % p);
      const size_t blk = static_cast<size_t>(a) * n + b;
      const DubinsEndpoint& from = ends[a * p + k];
      last[blk][k] = ShortestToPoint(from, problem.targets[b], rho).length();
      DubinsShortestLengths(from, endpoints_of(b), rho,
                            std::span(pair[blk]).subspan(static_cast<size_t>(k) * p, p));
    });
    if (timed_out) break;  // this batch's blocks are incomplete: no string of it is read

    // Strings: items are (order, first heading); inner levels enumerate the other headings.
    // The time limit is checked between rows of p strings (at every level of the recursion).
    const int64_t items = static_cast<int64_t>(batch.size()) * p;
    ParallelFor(items, threads, [&](int64_t local, int tid) {
      Best& b = best[tid];
      if (stop(b)) return;
      const std::vector<int>& ord = batch[local / p];
      const int64_t item = batch_start * p + local;
      const int k0 = static_cast<int>(local % p);
      std::vector<int> k(n - 1);
      k[0] = k0;
      const double base = first[ord[0] * p + k0];
      auto keep = [&](double len) {
        if (!b.Better(len, item)) return;
        b.length = len;
        b.item = item;
        b.k = k;
        b.order = ord;
      };
      // Depth-first over the headings at ord[1..n-2] with the prefix length carried down.
      auto rec = [&](auto&& self, int level, double prefix) -> void {
        const int from = ord[level - 1], to = ord[level];
        const double* row = &pair[static_cast<size_t>(from) * n + to][static_cast<size_t>(k[level - 1]) * p];
        if (level == n - 2) {
          const double* tail = last[static_cast<size_t>(to) * n + ord[level + 1]].data();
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
          k[level] = arg;
          keep(prefix + m);
          return;
        }
        for (int l = 0; l < p; ++l) {
          if (stop(b)) return;  // every level, so a stop unwinds the whole item at once
          k[level] = l;
          self(self, level + 1, prefix + row[l]);
        }
      };
      if (n == 2) {
        strings[tid] += 1;
        keep(base + last[static_cast<size_t>(ord[0]) * n + ord[1]][k0]);
      } else {
        rec(rec, 1, base);
      }
      ++items_done[tid];
    });
    batch_start += static_cast<int64_t>(batch.size());
  }

  Best overall;
  for (const Best& b : best)
    if (!b.k.empty() && overall.Better(b.length, b.item)) overall = b;
  for (int t = 0; t < threads; ++t) {
    result.stats.evaluations += strings[t];
    result.stats.iterations += items_done[t];
  }
  std::ostringstream msg;
  if (timed_out) {
    result.status = PlanStatus::kTimeLimit;
    msg << "time limit reached after " << result.stats.evaluations << " of " << total_strings
        << " strings";
  } else if (memory_out) {
    result.status = PlanStatus::kMemoryLimit;
    msg << "memory limit (" << static_cast<int64_t>(cap_mb) << " MB) reached: the segment tables "
        << "hold " << static_cast<int64_t>(table_mb) << " MB and the next orders need more, after "
        << result.stats.evaluations << " of " << total_strings
        << " strings; use a coarser resolution_deg";
  }
  result.message = msg.str();
  if (overall.k.empty()) {
    overall = fallback;
    result.stats.evaluations += 1;
  }
  budget.MarkBest();
  std::vector<double> psi(n - 1);
  for (int i = 0; i < n - 1; ++i) psi[i] = heading[overall.k[i]];
  result.path = StringPath(problem, overall.order, psi);
  result.details = {{"order", overall.order},
                    {"headings", psi},
                    {"string_length", overall.length},
                    {"points", p},
                    {"strings", result.stats.evaluations},
                    {"orders_searched", batch_start},
                    {"threads", threads},
                    {"cached_segments", static_cast<int64_t>(first.size()) + blocks * static_cast<int64_t>(pp + p)}};
  return result;
}

}  // namespace sensepath::dubins
