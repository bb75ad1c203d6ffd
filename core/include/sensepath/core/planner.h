#pragma once
// The Planner interface (DESIGN.md). Plan() is non-virtual: it validates the scenario, starts
// the clock, calls the private DoPlan(), then re-flies the returned path along its whole length
// to fill the sensing order and visits and to check the planner's own claim (as Drake's
// SolverBase::Solve wraps DoSolve). Planners never throw for bad input or options: the result
// says kInvalidInput with a message naming the field, so an experiment sweep never aborts.

#include <chrono>
#include <cstdint>
#include <limits>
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
  explicit Planner(std::string name) : name_(std::move(name)) {}
  virtual ~Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  const std::string& name() const { return name_; }

  /// Plans a path that senses every target of `scenario`. Never throws.
  PlanResult Plan(const Scenario& scenario, const PlanOptions& options = {}) const;

 private:
  /// "" when the planner's own options are valid, else the message naming the field.
  virtual std::string OptionsError() const { return ""; }
  /// Returns path, status, message, stats and details; Plan() fills the rest.
  virtual PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                            Budget& budget) const = 0;

  std::string name_;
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
/// (PlannerT(name, PlannerT::Options)); a method derives from it and implements DoPlan, reading
/// options_.
template <class OptionsT>
class PlannerWithOptions : public Planner {
 public:
  using Options = OptionsT;
  PlannerWithOptions(std::string name, Options options)
      : Planner(std::move(name)), options_(std::move(options)) {}

  const Options& options() const { return options_; }

 protected:
  Options options_;

 private:
  std::string OptionsError() const override { return sensepath::OptionsError(options_); }
};

/// Re-flies `path` on `scenario` (continuous sensing) and fills result.order, result.visits,
/// result.senses_all, result.length and result.turn_radius.
void FillFromPath(const Scenario& scenario, PlanResult& result);

}  // namespace sensepath
