// `sensepath experiment CONFIG`: runs a sweep into an SQLite results database (runner.h).
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/builtin.h"
#include "sensepath/experiments/runner.h"

namespace sensepath::cli {

Command AddExperimentCommand(CLI::App& parent) {
  struct Args {
    std::string config, db, shard;
    int jobs = 0;
    int max_scenarios = 0;
    LimitFlags limits;
    bool dry_run = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* app = parent.add_subcommand(
      "experiment",
      "Run the sweep a YAML/JSON config describes (see experiments/configs/README.md) into an "
      "SQLite database; re-running skips finished runs");
  app->add_option("config", a->config, "Experiment config (YAML or JSON)")->required();
  app->add_option("--db", a->db, "Results database (default: <config name>.sqlite)");
  app->add_option("--jobs", a->jobs, "Parallel runs (default: hardware threads)");
  app->add_option("--shard", a->shard, "Run only slice K of N of the run list, K/N with 1<=K<=N");
  app->add_option("--max-scenarios", a->max_scenarios,
                  "Keep only the first N scenarios of each target count (smoke tests)");
  a->limits.AddTo(*app, "the config's time_limit_s, else 60");
  app->add_flag("--dry-run", a->dry_run,
                "Validate the config and print what it would run as one JSON line (no database)");
  return {app, [a]() -> int {
            const auto registry = experiments::BuiltinRegistry();
            experiments::ExperimentConfig config =
                experiments::ReadExperimentConfig(a->config, registry);
            if (a->max_scenarios < 0) throw InputError("--max-scenarios must be non-negative");
            if (a->max_scenarios > 0) {  // the first N of every target count
              std::map<size_t, int> kept;
              std::vector<Scenario> subset;
              for (Scenario& s : config.scenarios)
                if (++kept[s.targets.size()] <= a->max_scenarios) subset.push_back(std::move(s));
              config.scenarios = std::move(subset);
            }
            // The flags override the config, under the same rule (0 = none / the default).
            a->limits.Check();
            if (a->limits.time_flag->count() > 0) config.time_limit_s = a->limits.time_limit_s;
            if (a->limits.node_flag->count() > 0) config.node_limit = a->limits.node_limit;
            if (a->limits.memory_flag->count() > 0) config.memory_limit_mb = a->limits.memory_limit_mb;
            experiments::RunnerOptions o;
            if (!a->shard.empty()) experiments::ParseShard(a->shard, &o.shard_k, &o.shard_n);
            if (a->jobs < 0) throw InputError("--jobs must be positive");
            o.jobs = a->jobs > 0 ? a->jobs
                                 : std::max(1u, std::thread::hardware_concurrency());
            o.progress_bar = isatty(STDERR_FILENO) != 0;
            if (a->dry_run) {
              const auto runs = experiments::Shard(experiments::ExpandRuns(config, o.jobs),
                                                   o.shard_k, o.shard_n);
              nlohmann::json j = {{"name", config.name},
                                  {"scenarios", config.scenarios.size()},
                                  {"steps_rad", config.steps_rad},
                                  {"seeds", config.seeds},
                                  {"time_limit_s", config.time_limit_s},
                                  {"node_limit", config.node_limit},
                                  {"memory_limit_mb",
                                   experiments::EffectiveMemoryLimitMb(config, o.jobs)},
                                  {"runs", runs.size()}};
              if (config.bound.enabled)  // options as given, as the planners' below
                j["bound"] = {{"time_limit_s", config.bound.time_limit_s},
                              {"options", config.bound.options},
                              {"scenarios",
                               experiments::ExpandBounds(config, o.shard_k, o.shard_n).size()}};
              else
                j["bound"] = nullptr;
              nlohmann::json planners = nlohmann::json::array();
              for (const auto& p : config.planners)
                planners.push_back({{"name", p.name}, {"label", p.label}, {"options", p.options}});
              j["planners"] = planners;
              std::cout << j.dump() << "\n";
              return 0;
            }
            const std::string db_path = a->db.empty() ? config.name + ".sqlite" : a->db;
            experiments::ResultsDb db(db_path);
            const auto s = experiments::RunExperiment(config, registry, db, o, std::cerr);
            std::cerr << "sensepath: experiment " << config.name << ": " << s.ran << " runs done, "
                      << s.skipped << " already in " << db_path << ", " << s.not_ok
                      << " not ok (limits), " << s.unsensed << " not sensing every target, "
                      << s.listed << " listed";
            if (o.shard_n > 1) std::cerr << " in shard " << o.shard_k << "/" << o.shard_n;
            if (config.bound.enabled)
              std::cerr << "; " << s.bounds_ran << " lower bounds done, " << s.bounds_skipped
                        << " already in " << db_path;
            std::cerr << ", " << s.wall_s << " s\n";
            return 0;
          }};
}

}  // namespace sensepath::cli
