#include "sensepath/experiments/runner.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <mutex>
#include <ostream>
#include <set>
#include <thread>

#include "sensepath/bounds/tour_bound.h"
#include "sensepath/core/error.h"

namespace sensepath::experiments {

namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string UtcNow() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string Duration(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%ld:%02ld", t / 60, t % 60);
  return buf;
}

// Runs work(i) for every i < n on up to `jobs` threads; work returns false to stop handing out
// more (an error).
template <class Work>
void ParallelFor(size_t n, int jobs, Work&& work) {
  std::atomic<size_t> next{0};
  std::atomic<bool> stop{false};
  auto worker = [&]() {
    for (size_t i; !stop && (i = next.fetch_add(1)) < n;)
      if (!work(i)) stop = true;
  };
  std::vector<std::thread> threads;
  const int t = std::max(1, std::min<int>(jobs, static_cast<int>(std::max<size_t>(1, n))));
  for (int j = 0; j < t; ++j) threads.emplace_back(worker);
  for (auto& th : threads) th.join();
}

}  // namespace

std::string BoundKey(const std::string& scenario_hash, const std::string& all_options,
                     double time_limit_s) {
  return HashHex("sensepath.bound/1|" + scenario_hash + "|" + all_options + "|" + Num(time_limit_s));
}

std::vector<BoundSpecRun> ExpandBounds(const ExperimentConfig& c, int k, int n) {
  std::vector<BoundSpecRun> out;
  if (!c.bound.enabled) return out;
  std::set<std::string> seen;
  size_t distinct = 0;
  for (size_t si = 0; si < c.scenarios.size(); ++si) {
    BoundSpecRun b;
    b.scenario = static_cast<int>(si);
    b.scenario_hash = ScenarioHash(c.scenarios[si]);
    b.key = BoundKey(b.scenario_hash, c.bound.all_options, c.bound.time_limit_s);
    if (!seen.insert(b.key).second) continue;
    if (static_cast<int>(distinct++ % n) == k - 1) out.push_back(std::move(b));
  }
  return out;
}

std::string RunKey(const std::string& scenario_hash, const std::string& planner,
                   const std::string& canonical_options, double step_rad, uint64_t seed,
                   double time_limit_s, int64_t node_limit, double memory_limit_mb) {
  return HashHex("sensepath.run/1|" + scenario_hash + "|" + planner + "|" + canonical_options +
                 "|" + Num(step_rad) + "|" + std::to_string(seed) + "|" + Num(time_limit_s) +
                 "|" + std::to_string(node_limit) + "|" + Num(memory_limit_mb));
}

double EffectiveMemoryLimitMb(const ExperimentConfig& c, int jobs) {
  if (c.memory_limit_mb > 0) return c.memory_limit_mb;
  return std::max(1.0, std::floor(DefaultMemoryLimitMb() / std::max(1, jobs)));
}

std::vector<RunSpec> ExpandRuns(const ExperimentConfig& c, int jobs) {
  const double memory_mb = EffectiveMemoryLimitMb(c, jobs);
  std::vector<RunSpec> runs;
  std::set<std::string> seen;
  std::vector<std::string> options;
  for (const PlannerSpec& p : c.planners) options.push_back(CanonicalOptions(p.all_options));
  for (size_t si = 0; si < c.scenarios.size(); ++si) {
    const std::string hash = ScenarioHash(c.scenarios[si]);
    for (size_t pi = 0; pi < c.planners.size(); ++pi)
      for (double step : c.steps_rad)
        for (uint64_t seed : c.seeds) {
          RunSpec r;
          r.scenario = static_cast<int>(si);
          r.planner = static_cast<int>(pi);
          r.step_rad = step;
          r.seed = seed;
          r.scenario_hash = hash;
          r.memory_limit_mb = memory_mb;
          r.key = RunKey(hash, c.planners[pi].name, options[pi], step, seed, c.time_limit_s,
                         c.node_limit, memory_mb);
          if (seen.insert(r.key).second) runs.push_back(std::move(r));
        }
  }
  return runs;
}

std::vector<RunSpec> Shard(const std::vector<RunSpec>& runs, int k, int n) {
  std::vector<RunSpec> out;
  for (size_t i = 0; i < runs.size(); ++i)
    if (static_cast<int>(i % n) == k - 1) out.push_back(runs[i]);
  return out;
}

void ParseShard(const std::string& text, int* k, int* n) {
  const size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    size_t used = 0;
    *k = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("");
    const std::string rest = text.substr(slash + 1);
    *n = std::stoi(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw InputError("--shard: expected K/N (for example 2/8), got '" + text + "'");
  }
  if (*n < 1 || *k < 1 || *k > *n)
    throw InputError("--shard: need 1 <= K <= N, got '" + text + "'");
}

namespace {

// The specs (runs or bounds) whose key is not stored yet; the others are counted as skipped.
template <class Spec>
std::vector<const Spec*> NotStored(const std::vector<Spec>& listed, const std::set<std::string>& stored,
                                   int64_t* skipped) {
  std::vector<const Spec*> todo;
  for (const Spec& spec : listed) {
    if (stored.count(spec.key)) ++*skipped;
    else todo.push_back(&spec);
  }
  return todo;
}

// The bounds of this shard's scenarios not stored yet, each against the shortest stored run on
// its scenario (so it can stop once the gap closes), each committed with its progress.
void RunBounds(const ExperimentConfig& c, ResultsDb& db, const RunnerOptions& o,
               RunnerSummary& summary, const std::string& version, const std::string& host,
               const std::string& cpu, std::ostream& log, std::string* error) {
  const std::vector<BoundSpecRun> listed = ExpandBounds(c, o.shard_k, o.shard_n);
  summary.bounds_listed = static_cast<int64_t>(listed.size());
  const std::vector<const BoundSpecRun*> todo = NotStored(listed, db.BoundKeys(), &summary.bounds_skipped);
  if (todo.empty()) return;
  log << "sensepath: experiment: lower bounds of " << todo.size() << " scenarios\n";
  const double limit =
      c.bound.time_limit_s > 0 ? c.bound.time_limit_s : std::numeric_limits<double>::infinity();
  std::mutex mutex;  // guards db, summary, log, error
  ParallelFor(todo.size(), o.jobs, [&](size_t i) -> bool {
    const BoundSpecRun& spec = *todo[i];
    const Scenario& s = c.scenarios[spec.scenario];
    BoundRow row;
    {
      std::lock_guard<std::mutex> lock(mutex);
      try {
        row.upper_bound = db.BestLength(spec.scenario_hash, &row.upper_run_key);
      } catch (const std::exception& e) {
        *error = e.what();
        return false;
      }
    }
    const auto t0 = std::chrono::steady_clock::now();
    const bounds::TourBound b = bounds::TourLowerBound(s, c.bound.tour, row.upper_bound, limit,
                                                       EffectiveMemoryLimitMb(c, o.jobs));
    row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    row.bound_key = spec.key;
    row.experiment = c.name;
    row.scenario_id = s.id;
    row.scenario_hash = spec.scenario_hash;
    row.options = c.bound.all_options;
    row.time_limit_s = c.bound.time_limit_s;
    row.status = ToString(b.status);
    row.message = b.message;
    row.lower_bound = b.lower_bound;
    row.lower_bound_rt = b.lower_bound / s.vehicle.turn_radius;
    row.rounds = b.rounds;
    row.cells = b.cells;
    row.code_version = version;
    row.hostname = host;
    row.cpu = cpu;
    row.finished_at = UtcNow();
    std::vector<ProgressRow> progress;
    for (const bounds::ProgressPoint& p : b.progress)
      progress.push_back({spec.key, spec.scenario_hash, p.time_s, p.lower_bound, p.upper_bound});
    std::lock_guard<std::mutex> lock(mutex);
    if (b.status == PlanStatus::kInvalidInput)  // stored (a bound of 0) so a resume does not retry
      log << "sensepath: experiment: note: no bound for scenario '" << s.id << "': " << b.message
          << "\n";
    try {
      db.InsertBound(row, progress);
    } catch (const std::exception& e) {
      *error = e.what();
      return false;
    }
    ++summary.bounds_ran;
    return true;
  });
}

}  // namespace

RunnerSummary RunExperiment(const ExperimentConfig& c, const PlannerRegistry& registry,
                            ResultsDb& db, const RunnerOptions& o, std::ostream& log) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  RunnerSummary summary;
  const std::vector<RunSpec> listed = Shard(ExpandRuns(c, o.jobs), o.shard_k, o.shard_n);
  summary.listed = static_cast<int64_t>(listed.size());
  const std::vector<const RunSpec*> todo = NotStored(listed, db.Keys(), &summary.skipped);

  const std::string version = CodeVersion(), host = HostName(), cpu = CpuModel();
  std::vector<std::string> options, all_options;
  for (const PlannerSpec& p : c.planners) {
    options.push_back(CanonicalOptions(p.options));
    all_options.push_back(CanonicalOptions(p.all_options));
  }

  std::mutex mutex;  // guards db, summary, log, error
  std::string error;
  auto last_draw = Clock::now() - std::chrono::seconds(1);
  const int total = static_cast<int>(todo.size());

  auto draw = [&](bool force) {  // caller holds mutex
    if (!o.progress_bar) return;
    const auto now = Clock::now();
    if (!force && now - last_draw < std::chrono::milliseconds(100)) return;
    last_draw = now;
    const double elapsed = std::chrono::duration<double>(now - t0).count();
    const double frac = total ? static_cast<double>(summary.ran) / total : 1.0;
    const int width = 30, fill = static_cast<int>(frac * width);
    const double eta = summary.ran ? elapsed / summary.ran * (total - summary.ran) : NAN;
    log << "\r[" << std::string(fill, '#') << std::string(width - fill, '.') << "] "
        << summary.ran << "/" << total << " " << static_cast<int>(frac * 100) << "% elapsed "
        << Duration(elapsed) << " ETA " << Duration(eta) << "   " << std::flush;
  };

  ParallelFor(todo.size(), o.jobs, [&](size_t i) -> bool {
    const RunSpec& r = *todo[i];
    const Scenario& s = c.scenarios[r.scenario];
    const PlannerSpec& p = c.planners[r.planner];
    PlanOptions po;
    po.seed = r.seed;
    po.step_rad = r.step_rad;
    po.time_limit_s = c.time_limit_s > 0 ? c.time_limit_s : std::numeric_limits<double>::infinity();
    po.node_limit = c.node_limit;
    po.memory_limit_mb = r.memory_limit_mb;  // runs in parallel share the machine
    PlanResult result;
    try {
      const auto planner = registry.Create(p.name, p.options);  // one planner object per run
      result = planner->Plan(s, po);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex);
      error = p.label + ": " + e.what();
      return false;
    }
    RunRow row;
    row.run_key = r.key;
    row.experiment = c.name;
    row.scenario_id = s.id;
    row.scenario_hash = r.scenario_hash;
    row.scenario_json = ScenarioToJson(s).dump();
    row.planner = p.name;
    row.label = p.label;
    row.options = options[r.planner];
    row.all_options = all_options[r.planner];
    row.step_rad = r.step_rad;
    row.targets = static_cast<int>(s.targets.size());
    row.seed = static_cast<int64_t>(r.seed);
    row.time_limit_s = c.time_limit_s;
    row.node_limit = c.node_limit;
    row.memory_limit_mb = r.memory_limit_mb;
    row.status = ToString(result.status);
    row.message = result.message;
    row.senses_all = result.senses_all;
    row.length = result.length;
    row.length_rt = result.length_rt();
    row.wall_s = result.stats.wall_s;
    row.time_to_best_s = result.stats.time_to_best_s;
    row.nodes_expanded = result.stats.nodes_expanded;
    row.peak_nodes = result.stats.peak_nodes;
    row.evaluations = result.stats.evaluations;
    row.iterations = result.stats.iterations;
    row.path_json = ToJson(result).dump();
    row.code_version = version;
    row.hostname = host;
    row.cpu = cpu;
    row.finished_at = UtcNow();
    std::lock_guard<std::mutex> lock(mutex);
    try {
      db.Insert(row);
    } catch (const std::exception& e) {
      error = e.what();
      return false;
    }
    ++summary.ran;
    if (result.status != PlanStatus::kOk) ++summary.not_ok;
    if (!result.senses_all) ++summary.unsensed;
    draw(false);
    return true;
  });
  if (o.progress_bar && total > 0) {
    draw(true);
    log << "\n";
  }
  if (error.empty()) RunBounds(c, db, o, summary, version, host, cpu, log, &error);
  summary.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!error.empty()) throw InputError("experiment: " + error);
  return summary;
}

}  // namespace sensepath::experiments
