#pragma once
// What every planner returns (docs/design.md, "The planner interface"), and its JSON form, schema
// sensepath.plan/1.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sensepath/core/path.h"

namespace sensepath {

/// One status for every planner. Anything but kOk says why the result may be partial; a partial
/// result still carries the best feasible path found (anytime planners).
enum class PlanStatus {
  kOk,               ///< finished normally
  kTimeLimit,        ///< stopped by PlanOptions::time_limit_s
  kNodeLimit,        ///< stopped by PlanOptions::node_limit
  kMemoryLimit,      ///< stopped by PlanOptions::memory_limit_mb
  kStepLimit,        ///< a step-by-step planner hit its step cap (e.g. a degenerate field)
  kEvaluationLimit,  ///< an optimizer hit its evaluation budget before converging
  kInvalidInput,     ///< bad scenario or options; message names the field
  kFailed,           ///< no path that senses every target was found; message says why
};

const char* ToString(PlanStatus status);
/// Inverse of ToString; throws InputError on an unknown name.
PlanStatus PlanStatusFromString(const std::string& name);

/// A target's first sensing along the path (§1.8: order and time over target).
struct Visit {
  int target = 0;   ///< index into Scenario::targets
  double s = 0.0;   ///< arc length at first sensing
  double t = 0.0;   ///< s / vehicle speed
};

struct PlanStats {
  double wall_s = 0.0;           ///< whole Plan() call
  double time_to_best_s = 0.0;   ///< when the returned path was found
  int64_t evaluations = 0;       ///< objective (path length) evaluations, optimizers
  int64_t nodes_expanded = 0;    ///< tree nodes created, discrete planners
  int64_t peak_nodes = 0;        ///< largest number of tree nodes alive at once
  int64_t iterations = 0;        ///< trials, optimizer iterations, ...
};

struct PlanResult {
  std::string planner;
  PlanStatus status = PlanStatus::kOk;
  std::string message;  ///< empty when status is kOk
  Path path;
  double length = 0.0;  ///< == path.length()
  double turn_radius = 0.0;
  /// length in turning radii (0 while no turn radius is set).
  double length_rt() const { return turn_radius > 0 ? length / turn_radius : 0.0; }
  std::vector<int> order;     ///< targets in order of first sensing (re-flown, continuous)
  std::vector<Visit> visits;  ///< same order as `order`
  PlanStats stats;
  /// Points an optimizer evaluated, in order, when PlanOptions::record_trace is set.
  std::vector<std::vector<double>> trace;
  /// Backend specifics (NLopt/Ipopt return codes, heuristic used, ...); omitted when null.
  nlohmann::json details;

  /// True when the path senses every target (whatever the status).
  bool senses_all = false;
  /// False when the scenario is a closed tour and the path does not end at its start pose.
  bool closes = true;
  bool usable() const { return senses_all && closes && status != PlanStatus::kInvalidInput; }
};

/// A number for details and JSON output: null when it is not finite (JSON has no inf or NaN).
nlohmann::json NumberOrNull(double v);

/// JSON of schema sensepath.plan/1 (docs/formats.md).
nlohmann::json ToJson(const PlanResult& result);
/// Reads a plan JSON back (for `sensepath verify`); throws InputError naming a bad field.
PlanResult PlanResultFromJson(const nlohmann::json& j);

}  // namespace sensepath
