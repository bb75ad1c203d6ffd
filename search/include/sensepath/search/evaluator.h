#pragma once
// The objective a search method minimizes and the Evaluator every method evaluates it through
// (thesis §2.2.2-2.2.4). The methods know nothing of paths: the parameterizations (§2.2's
// headings, §2.3's linkage angles, parameterization.h) turn a target order into an Objective.
// The Evaluator counts, keeps the best point seen, records the trace and stops the search at
// its evaluation budget or the time limit.

#include <cstdint>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sensepath/core/plan_result.h"
#include "sensepath/core/planner.h"

namespace sensepath::search {

/// f: R^d -> R, and optionally its exact gradient.
struct Objective {
  std::function<double(const std::vector<double>& x)> value;
  /// f at x with df/dx into grad[0..d-1]; empty when the objective has no analytic gradient
  /// (the gradient methods then take central differences).
  std::function<double(const std::vector<double>& x, double* grad)> value_and_gradient;
};

/// Box bounds. Periodic coordinates (angles) are wrapped into [lower, upper) before f sees
/// them, so a method may step past a bound.
struct SearchBounds {
  std::vector<double> lower, upper;
  bool periodic = true;
  int dim() const { return static_cast<int>(lower.size()); }
  /// d angles in [origin, origin + 2*pi), periodic.
  static SearchBounds Angles(int d, double origin = 0.0);
};

/// The most points the grids of one search without a time limit may evaluate, over all the
/// orders it searches (each grid of a method is checked: the full grid, a bracketing method's
/// coarse grid and each of its refinement grids). Grids grow as points^d and the orders as n!;
/// past this a grid is refused with an InputError rather than run for hours. (With a time limit
/// the search is bounded anyway and stops with its best point.)
inline constexpr double kMaxGridPoints = 1e8;

class Evaluator {
 public:
  /// `max_evaluations` 0 = no budget; `budget` (time) and `trace` may be null. Trace rows are
  /// {tag, x..., f}.
  Evaluator(Objective f, SearchBounds bounds, int64_t max_evaluations = 0, Budget* budget = nullptr,
            std::vector<std::vector<double>>* trace = nullptr, double tag = 0.0);

  /// f at x (wrapped when periodic); +infinity once stopped. The first point is evaluated
  /// whatever the time, so a stopped search still has a best point.
  double operator()(const std::vector<double>& x);
  /// f at x and its gradient into grad: the objective's own gradient when it has one (one
  /// evaluation), else central differences of step `fd_step` (2 d + 1 evaluations).
  double ValueAndGradient(const std::vector<double>& x, double fd_step, double* grad);
  /// The gradient alone (for a caller that has just evaluated f at x): one evaluation with the
  /// objective's own gradient, else 2 d central differences. False once stopped.
  bool Gradient(const std::vector<double>& x, double fd_step, double* grad);
  bool has_gradient() const { return static_cast<bool>(f_.value_and_gradient); }

  bool stopped() const { return status_ != PlanStatus::kOk; }
  /// kOk, kEvaluationLimit or kTimeLimit.
  PlanStatus status() const { return status_; }
  int64_t evaluations() const { return evaluations_; }
  const std::vector<double>& best_x() const { return best_x_; }
  double best_f() const { return best_f_; }
  const SearchBounds& bounds() const { return bounds_; }
  int dim() const { return bounds_.dim(); }
  /// x wrapped into the bounds (periodic) or clamped.
  std::vector<double> Normalize(std::vector<double> x) const;
  /// The share of kMaxGridPoints this evaluator's search may spend on one grid (a search over
  /// k orders gives each order 1/k).
  double max_grid_points() const { return max_grid_points_; }
  void set_max_grid_points(double points) { max_grid_points_ = points; }

 private:
  bool MayEvaluate();
  void Record(const std::vector<double>& x, double v);

  Objective f_;
  SearchBounds bounds_;
  int64_t max_evaluations_;
  Budget* budget_;
  std::vector<std::vector<double>>* trace_;
  double tag_;
  int64_t evaluations_ = 0;
  PlanStatus status_ = PlanStatus::kOk;
  std::vector<double> best_x_;
  double best_f_ = std::numeric_limits<double>::infinity();
  double max_grid_points_ = kMaxGridPoints;
};

/// What a method reports besides the evaluator's best point. `status` is kEvaluationLimit when
/// one of the method's own budgets (evaluations, iterations, refinements, sweeps) ended it
/// before its convergence test did, with `message` naming that budget; kOk otherwise (the
/// evaluator's status says whether time or its evaluation budget stopped it).
struct SearchReport {
  int64_t iterations = 0;
  PlanStatus status = PlanStatus::kOk;
  std::string message;
  nlohmann::json details = nlohmann::json::object();
};

/// The problem a method is about to search, for the methods that refuse what cannot finish
/// before any work (the grid).
struct SearchSize {
  double orders = 1.0;  ///< how many orders the loop will search
  int dim = 0;          ///< free variables per order
  bool time_limited = false;
};

}  // namespace sensepath::search
