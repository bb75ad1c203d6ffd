#pragma once
// The Planner interface (docs/design.md). Plan() is non-virtual: it validates the scenario, starts
// the clock, calls the private DoPlan(), then re-flies the returned path along its whole length
// to fill the sensing order and visits and to check the planner's own claim (as Drake's
// SolverBase::Solve wraps DoSolve). Planners never throw for bad input or options: the result
// says kInvalidInput with a message naming the field, so an experiment sweep never aborts.

#include <chrono>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "sensepath/core/options.h"
#include "sensepath/core/plan_result.h"
#include "sensepath/core/scenario.h"

namespace sensepath {

/// Thesis default step (§4.2.1): 400 ft at R_t = 1700 ft, dpsi = dS / R_t = 0.235 rad.
inline constexpr double kDefaultStepRad = 400.0 / 1700.0;

/// Request-level options shared by every planner; planner-specific ones are bound when the
/// planner is built (PlannerRegistry::Create).
struct PlanOptions {
  uint64_t seed = 1;            ///< every random choice flows from it
  double time_limit_s = std::numeric_limits<double>::infinity();
  int64_t node_limit = 0;       ///< tree nodes alive at once; 0 = none
  /// Tree node memory; 0 = DefaultMemoryLimitMb(), so a search that grows without bound stops
  /// with its best path (status memory_limit) instead of being killed by the kernel.
  double memory_limit_mb = 0;
  double step_rad = kDefaultStepRad;  ///< discrete-step size dpsi = dS / R_t (§3.1.2)
  bool record_trace = false;    ///< optimizers keep every evaluated point

  /// dS in scenario length units.
  double step_length(double turn_radius) const { return step_rad * turn_radius; }
  /// Throws InputError naming the field.
  void Validate() const;
};

/// What a planner serves beyond its options: the kinds of tour, start and sensing it can plan
/// for. Planner::Plan() refuses a scenario that needs anything else with kInvalidInput and one
/// line saying what ("lrta: closed tours are not supported"), so no planner silently plans the
/// wrong problem. The defaults are what every planner of the thesis serves: open paths from a
/// given start, targets sensed by a rectangle or polygon footprint. Declare only what a test
/// shows the planner serves (the registry's conformance test plans every declared capability).
struct Capabilities {
  bool open_paths = true;     ///< "tour": "open"
  bool closed_tours = false;  ///< "tour": "closed", with a given start pose
  bool free_start = false;    ///< a closed tour without a start pose (the planner picks it)
  bool footprints = true;     ///< targets sensed by a rectangle or polygon sensor
  bool disk_sensor = false;   ///< targets sensed by a disk sensor ({"type": "disk"})
  bool disk_regions = false;  ///< targets with their own disk region ([x, y, r])

  /// "" when these serve `scenario`, else the first thing missing ("closed tours are not
  /// supported").
  std::string Missing(const Scenario& scenario) const;
  /// {"open_paths": true, ...}, for `planners --json`.
  nlohmann::json ToJson() const;
  /// "open paths, footprints, disk sensor" (what is served), for listings.
  std::string ToString() const;
};

/// The memory limit of a plan that sets none: 60 % of the machine's physical memory (the rest
/// is for the process beyond its tree, other plans and the system). A caller that runs k plans
/// at once gives each a k-th of it.
double DefaultMemoryLimitMb();

/// Time and size limits as seen from inside a planner (cf. OMPL's PlannerTerminationCondition).
class Budget {
 public:
  using Clock = std::chrono::steady_clock;
  explicit Budget(const PlanOptions& options);

  double elapsed_s() const;
  /// Reads the clock only every 256th call so hot loops can ask freely.
  bool TimeUp();
  bool TimeUpNow() const;
  bool NodesExceeded(int64_t live_nodes, int64_t bytes_per_node) const;
  /// Marks "the best result so far was found now" (stats.time_to_best_s).
  void MarkBest() { best_at_s_ = elapsed_s(); }
  double best_at_s() const { return best_at_s_; }

 private:
  Clock::time_point start_;
  double limit_s_;
  int64_t node_limit_;
  double memory_limit_bytes_;
  unsigned calls_ = 0;
  bool time_up_ = false;
  double best_at_s_ = 0.0;
};

class Planner {
 public:
  explicit Planner(std::string name, Capabilities capabilities = {})
      : name_(std::move(name)), capabilities_(capabilities) {}
  virtual ~Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  const std::string& name() const { return name_; }
  const Capabilities& capabilities() const { return capabilities_; }

  /// Plans a path that senses every target of `scenario`. Never throws.
  PlanResult Plan(const Scenario& scenario, const PlanOptions& options = {}) const;

 private:
  /// "" when the planner's own options are valid, else the message naming the field.
  virtual std::string OptionsError() const { return ""; }
  /// Returns path, status, message, stats and details; Plan() fills the rest.
  virtual PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                            Budget& budget) const = 0;

  std::string name_;
  Capabilities capabilities_;
};

/// The one check of a planner's Options struct: every field bound by Declare within its declared
/// range (OptionSet::Check), then the struct's own IsValid for what ties fields together.
/// Returns "" or the message naming the field and its allowed range.
template <class OptionsT>
std::string OptionsError(const OptionsT& options) {
  OptionsT copy = options;  // Declare binds fields by address
  OptionSet set;
  copy.Declare(set);
  if (std::string error = set.Check(); !error.empty()) return error;
  std::string error;
  if (!copy.IsValid(&error)) return error.empty() ? "invalid options" : error;
  return "";
}

/// A planner bound to its Options struct, as PlannerRegistry::Add builds it
/// (PlannerT(name, PlannerT::Options, Capabilities)); a method derives from it and implements
/// DoPlan, reading options_.
template <class OptionsT>
class PlannerWithOptions : public Planner {
 public:
  using Options = OptionsT;
  PlannerWithOptions(std::string name, Options options, Capabilities capabilities = {})
      : Planner(std::move(name), capabilities), options_(std::move(options)) {}

  const Options& options() const { return options_; }

 protected:
  Options options_;

 private:
  std::string OptionsError() const override { return sensepath::OptionsError(options_); }
};

/// Re-flies `path` on `scenario` (continuous sensing) and fills result.order, result.visits,
/// result.senses_all, result.closes, result.length and result.turn_radius.
void FillFromPath(const Scenario& scenario, PlanResult& result);

/// Whether `path` ends at its start pose: position within 1e-9 `scale` and heading within
/// 1e-9 rad (the closing condition of a closed tour; scale is LengthScale of the scenario).
bool ReturnsToStart(const Path& path, double scale);

}  // namespace sensepath
