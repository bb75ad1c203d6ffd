#pragma once
// Search methods over a generic objective f: R^d -> R with box bounds (thesis §2.2.2-2.2.4).
// They know nothing of Dubins paths, so the heading parameterization (§2.2) and the linkage
// parameterization (§2.3) share one implementation of each method. Every method evaluates
// through an Evaluator, which counts, keeps the best point seen, records the trace and stops
// the search at the evaluation budget or the time limit.

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sensepath/core/plan_result.h"
#include "sensepath/core/planner.h"
#include "sensepath/dubins/dubins_string.h"

namespace sensepath::dubins {

/// Box bounds. Periodic coordinates (headings) are wrapped into [lower, upper) before f sees
/// them, so a method may step past a bound.
struct SearchBounds {
  std::vector<double> lower, upper;
  bool periodic = true;
  int dim() const { return static_cast<int>(lower.size()); }
  /// d headings in [0, 2*pi).
  static SearchBounds Headings(int d);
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

/// The gradient of the evaluator's objective at x by central differences of step `step`
/// (2 d evaluations): for the gradient methods when the objective has no analytic gradient.
void CentralDifferenceGradient(Evaluator& eval, const std::vector<double>& x, double step,
                               double* grad);


/// Full grid of `points` per coordinate over the bounds (points^d evaluations), the best
/// becomes the evaluator's best. Throws InputError past eval.max_grid_points().
SearchReport GridSearch(Evaluator& eval, int points);

/// §2.2.2, Fig. 2.4: a coarse grid of step `initial_step`, then repeatedly a grid of step
/// step * step_factor over [best - step, best + step] per coordinate, until the step is below
/// `min_step` (or max_iterations refinements).
struct BracketOptions {
  double initial_step = 10.0 * 3.14159265358979323846 / 180.0;
  double step_factor = 0.2;
  double min_step = 1e-6;
  int max_iterations = 60;
};
SearchReport BracketSearch(Evaluator& eval, const BracketOptions& options);

/// §2.2.2, Fig. 2.5: the coarse grid, then the interval is halved and only its bounds are
/// evaluated (best +- h along each coordinate); the best of the centre and those becomes the
/// centre. Stops when h is below `min_step` or max_iterations halvings.
struct BoundaryOptions {
  double initial_step = 10.0 * 3.14159265358979323846 / 180.0;
  double min_step = 1e-6;
  int max_iterations = 60;
};
SearchReport BracketBoundarySearch(Evaluator& eval, const BoundaryOptions& options);

/// §2.2.2: the coarse grid, then along each coordinate in turn successive parabolic
/// interpolation: the parabola through three bracketing points, its vertex the next guess;
/// sweeps repeat until a sweep improves f by less than f_tol.
struct ParabolaOptions {
  double initial_step = 10.0 * 3.14159265358979323846 / 180.0;
  double x_tol = 1e-6;
  double f_tol = 1e-9;
  int max_iterations = 100;  ///< parabola steps per coordinate line search
  int max_sweeps = 20;
};
SearchReport ParabolaSearch(Evaluator& eval, const ParabolaOptions& options);

/// §2.2.4: any NLopt algorithm by name (NLopt's own names: GN_DIRECT_L, LN_BOBYQA, GN_CRS2_LM,
/// G_MLSL_LDS, ...), optionally followed by a local polish from the global result.
struct NloptOptions {
  std::string algorithm = "GN_DIRECT_L";
  std::string local_algorithm = "LN_BOBYQA";  ///< "none": no polish; also MLSL's local optimizer
  int64_t max_evaluations = 2000;             ///< global stage
  int64_t local_evaluations = 500;            ///< polish stage
  double x_tol = 1e-8;
  uint64_t seed = 1;
};
/// Throws InputError naming an unknown algorithm.
void CheckNloptAlgorithm(const std::string& name, const std::string& key);
SearchReport NloptSearch(Evaluator& eval, const NloptOptions& options);

/// §2.2.4: Ipopt (interior point, quasi-Newton Hessian) from `start`, gradients by central
/// finite differences of step fd_step. Discontinuities of f stall it; the return status and
/// the iteration count are reported in details.
struct IpoptOptions {
  double fd_step = 1e-6;
  int max_iterations = 100;
  double tol = 1e-8;
};
SearchReport IpoptSearch(Evaluator& eval, const IpoptOptions& options,
                         const std::vector<double>& start);

}  // namespace sensepath::dubins
