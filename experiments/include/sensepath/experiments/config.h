#pragma once
// Experiment configs (`sensepath experiment CONFIG`): which scenarios, which planners with which
// options, which step sizes, seeds and limits. Written in YAML or JSON (examples and the full
// field list in experiments/configs/README.md); the thesis's settings (§4.1.1) are the defaults:
// 60 s per run, step 0.235 rad. Parsing validates everything and throws InputError naming the
// field ("planners[1].name: ..."), so a sweep never starts with a bad config.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sensepath/bounds/tour_bound.h"
#include "sensepath/core/options.h"
#include "sensepath/core/registry.h"
#include "sensepath/core/scenario.h"

namespace sensepath::experiments {

struct PlannerSpec {
  std::string name;     ///< registry name (`sensepath planners`)
  std::string label;    ///< how reports and plots name it; defaults to `name`
  KeyValues options;    ///< key=value options, as `sensepath plan --opt`
  /// Every option of the planner: its defaults overridden by `options`. The run key is built
  /// from these, so giving a default explicitly or leaving it out is the same run.
  KeyValues all_options;
};

/// The config's `bound:` section: a certified lower bound (bounds/tour_bound.h) computed once per
/// scenario after its runs, against the shortest of them, so every run gets a gap.
struct BoundSpec {
  bool enabled = false;
  double time_limit_s = 60.0;  ///< per scenario; 0 = none (the options' limits still stop it)
  KeyValues options;           ///< the TourBoundOptions keys the config gave
  bounds::TourBoundOptions tour;  ///< with `options` applied
  /// Every TourBoundOptions key with its value, canonical JSON (part of the bound key).
  std::string all_options;
};

struct ExperimentConfig {
  std::string name;                  ///< defaults to the config file's stem
  std::vector<Scenario> scenarios;   ///< every source concatenated, ids made unique
  std::vector<PlannerSpec> planners; ///< every one registered (checked when parsed)
  std::vector<double> steps_rad;     ///< step sizes dpsi = dS / R_t (§3.1.2)
  std::vector<uint64_t> seeds;
  double time_limit_s = 60.0;        ///< per run; thesis §4.1.1: one minute. 0 = none
  int64_t node_limit = 0;            ///< 0 = none
  double memory_limit_mb = 0.0;      ///< per run; 0 = DefaultMemoryLimitMb() / jobs
  BoundSpec bound;
};

/// Reads a YAML or JSON file into JSON (YAML maps/sequences/scalars become JSON; scalars that
/// look like numbers or booleans become those). Throws InputError if unreadable or malformed.
nlohmann::json ReadYamlOrJson(const std::string& path);
/// The same on the text of a config; `path` names it in errors.
nlohmann::json ParseYamlOrJson(const std::string& text, const std::string& path);

/// Validates and expands a config. Relative scenario file paths are resolved against
/// `base_dir`. Every planner is built once through `registry` so unknown planners and options
/// fail here, naming the field.
ExperimentConfig ParseExperimentConfig(const nlohmann::json& j, const std::string& base_dir,
                                       const PlannerRegistry& registry);
ExperimentConfig ReadExperimentConfig(const std::string& path, const PlannerRegistry& registry);

/// 64-bit FNV-1a as 16 hex digits: a portable content hash for scenarios and run keys.
std::string HashHex(const std::string& bytes);
/// Hash of a scenario's content (vehicle, sensor, start, targets; not its id).
std::string ScenarioHash(const Scenario& scenario);
/// Canonical JSON of key=value options (keys sorted), as recorded with every run.
std::string CanonicalOptions(const KeyValues& options);

}  // namespace sensepath::experiments
