#pragma once
// The experiment runner (`sensepath experiment`): expands a config into a deterministic run
// list (scenario x planner x step x seed, in config order), optionally keeps one shard of it,
// skips runs already in the database, and runs the rest on a thread pool, one planner object
// per run, storing each result in its own transaction (results_db.h). A config with `bound:`
// then computes the lower bound of every scenario whose bound is not stored yet, once per
// scenario (not per planner), against the shortest stored run on it.

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "sensepath/core/registry.h"
#include "sensepath/experiments/config.h"
#include "sensepath/experiments/results_db.h"

namespace sensepath::experiments {

struct RunSpec {
  int scenario = 0;  ///< index into ExperimentConfig::scenarios
  int planner = 0;   ///< index into ExperimentConfig::planners
  double step_rad = 0.0;
  uint64_t seed = 1;
  std::string scenario_hash;
  double memory_limit_mb = 0.0;  ///< EffectiveMemoryLimitMb()
  std::string key;   ///< RunKey()
};

/// The run key: hash of scenario content, planner, canonical options (every option, defaults
/// filled in: PlannerSpec::all_options), step, seed and limits (the memory limit the run really
/// gets, so runs from hosts of other memory sizes or with other --jobs never merge as one); the
/// same run listed by two configs has the same key.
std::string RunKey(const std::string& scenario_hash, const std::string& planner,
                   const std::string& canonical_options, double step_rad, uint64_t seed,
                   double time_limit_s, int64_t node_limit, double memory_limit_mb);

/// The tree-memory limit every run of a sweep gets, MiB: the config's memory_limit_mb, or with 0
/// the default (DefaultMemoryLimitMb(), 60 % of physical memory) shared among `jobs` parallel
/// runs, in whole MiB (so the key does not depend on rounding).
double EffectiveMemoryLimitMb(const ExperimentConfig& config, int jobs);

/// Every run of a config run with `jobs` parallel runs, in a deterministic order. Duplicate
/// keys are dropped.
std::vector<RunSpec> ExpandRuns(const ExperimentConfig& config, int jobs);

/// The bound key: hash of the scenario's content, every bound option and the bound's time limit.
std::string BoundKey(const std::string& scenario_hash, const std::string& all_options,
                     double time_limit_s);

struct BoundSpecRun {
  int scenario = 0;  ///< index into ExperimentConfig::scenarios
  std::string scenario_hash;
  std::string key;   ///< BoundKey()
};
/// The bounds shard `k` of `n` computes (none without `bound:`): of the distinct bound keys in
/// scenario order, the i-th with i % n == k - 1, so each bound is computed by one shard.
std::vector<BoundSpecRun> ExpandBounds(const ExperimentConfig& config, int k = 1, int n = 1);

/// Shard `k` of `n` (1 <= k <= n): runs i with i % n == k - 1.
std::vector<RunSpec> Shard(const std::vector<RunSpec>& runs, int k, int n);
/// Parses "K/N"; throws InputError naming --shard.
void ParseShard(const std::string& text, int* k, int* n);

struct RunnerOptions {
  int jobs = 1;  ///< parallel runs; also divides the default memory limit
  int shard_k = 1, shard_n = 1;
  bool progress_bar = false;  ///< redraw a bar with ETA (stderr is a terminal)
};

struct RunnerSummary {
  int64_t listed = 0;    ///< runs in this shard
  int64_t skipped = 0;   ///< already in the database
  int64_t ran = 0;
  int64_t not_ok = 0;    ///< status other than ok (limits, failures)
  int64_t unsensed = 0;  ///< result does not sense every target
  int64_t bounds_listed = 0;   ///< bounds of this shard's scenarios
  int64_t bounds_skipped = 0;  ///< already in the database
  int64_t bounds_ran = 0;
  double wall_s = 0.0;
};

/// Runs what is missing from `db`. Progress and notes go to `log`.
RunnerSummary RunExperiment(const ExperimentConfig& config, const PlannerRegistry& registry,
                            ResultsDb& db, const RunnerOptions& options, std::ostream& log);

}  // namespace sensepath::experiments
