#pragma once
// The constrained-end planners (thesis §2.2): Dubins strings through the targets, the free
// variables the headings into the first n - 1 targets (the last is the optimal attack heading).
// Every planner searches all n! orders one after another (made as they are reached, never all
// held at once), or the one given by `order=2,0,1`, and reports the
// string order and headings it chose in details ("order", "headings"), the evaluations of the
// heading objective in stats.evaluations, the method's iterations in stats.iterations.
//
//   dubins-global            §2.2.1  every heading on a grid of `resolution_deg`: n! p^(n-1)
//                                    strings, on std::threads, from segment tables built as
//                                    the orders reach them (p^2 doubles per pair of targets;
//                                    status memory_limit past PlanOptions::memory_limit_mb,
//                                    whose default is every planner's; no trace)
//   dubins-bracket           §2.2.2  Fig. 2.4: coarse grid, recentre, shrink interval and step
//   dubins-bracket-boundary  §2.2.2  Fig. 2.5: halve the interval, evaluate only its bounds
//   dubins-parabola          §2.2.2  parabola through three points, its vertex the next guess
//   dubins-reduced           §2.2.3  psi_1 free (bracketing), later headings by attack heading
//   dubins-nlopt             §2.2.4  any NLopt algorithm by name, then a local polish
//   dubins-ipopt             §2.2.4  Ipopt, finite-difference gradients, from a coarse grid

#include <functional>
#include <string>
#include <vector>

#include "sensepath/core/options.h"
#include "sensepath/core/planner.h"
#include "sensepath/dubins/dubins_string.h"
#include "sensepath/dubins/search.h"

namespace sensepath::dubins {

/// A brute-force grid planner without a time limit refuses, with an InputError naming
/// `max_strings`, a grid of more strings than that (n! p^k grows past any patience within a
/// target or two; with a time limit the run is bounded and returns its best string so far).
void CheckGridStrings(const std::string& planner, double strings, double max_strings);

struct GlobalOptions {
  double resolution_deg = 1.0;  ///< grid step per heading; p = round(360 / resolution_deg)
  double max_strings = 2e10;    ///< refuse grids larger than this (n! p^(n-1) strings; ~1 min)
  int threads = 0;              ///< 0 = std::thread::hardware_concurrency()
  std::string order;            ///< "" = all n! orders

  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
  int points() const;
};

class GlobalPlanner : public PlannerWithOptions<GlobalOptions> {
 public:
  using PlannerWithOptions::PlannerWithOptions;

 private:
  PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                    Budget& budget) const override;
};

/// Options common to the generic-search planners.
struct BracketPlannerOptions {
  double initial_step_deg = 10.0;
  double step_factor = 0.2;
  double min_step_deg = 1e-4;
  int max_iterations = 60;
  std::string order;
  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

struct BoundaryPlannerOptions {
  double initial_step_deg = 10.0;
  double min_step_deg = 1e-4;
  int max_iterations = 60;
  std::string order;
  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

struct ParabolaPlannerOptions {
  double initial_step_deg = 10.0;
  double x_tol_deg = 1e-4;
  int max_iterations = 100;
  int max_sweeps = 20;
  std::string order;
  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

struct NloptPlannerOptions {
  std::string algorithm = "GN_DIRECT_L";
  std::string local_algorithm = "LN_BOBYQA";
  int64_t max_evaluations = 2000;   ///< global stage, per order
  int64_t local_evaluations = 500;  ///< polish, per order
  double x_tol = 1e-8;
  std::string order;
  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

struct IpoptPlannerOptions {
  double fd_step = 1e-6;          ///< rad, central differences
  int max_iterations = 100;
  double tol = 1e-8;
  double start_step_deg = 30.0;   ///< coarse grid giving the start point
  std::string order;
  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

/// A parameterization of constrained-end strings: the headings of §2.2 or the linkage angles of
/// §2.3 (linkage/). For each target order it gives an objective over `dim` periodic variables
/// in [0, 2 pi) and the path at a point, so the search methods and the loop over orders below
/// serve both parameterizations.
struct Parameterization {
  int dim = 0;
  std::string variables = "x";  ///< the key of the winning point in details ("headings", "phi1")
  std::function<Objective(const std::vector<int>& order)> objective;
  std::function<Path(const std::vector<int>& order, const std::vector<double>& x)> path;
  /// Optional extra details for the winning point.
  std::function<nlohmann::json(const std::vector<int>& order, const std::vector<double>& x)> describe;
};

/// The search method a planner's options select, run on one order's evaluator.
SearchReport RunMethod(const BracketPlannerOptions& o, Evaluator& eval, uint64_t seed);
SearchReport RunMethod(const BoundaryPlannerOptions& o, Evaluator& eval, uint64_t seed);
SearchReport RunMethod(const ParabolaPlannerOptions& o, Evaluator& eval, uint64_t seed);
SearchReport RunMethod(const NloptPlannerOptions& o, Evaluator& eval, uint64_t seed);
SearchReport RunMethod(const IpoptPlannerOptions& o, Evaluator& eval, uint64_t seed);

/// Runs `method` on every order of `orders` and keeps the shortest string; fills the path (from
/// `start` at radius `rho`), evaluations, iterations, the trace and details ("order", the
/// winning point, "string_length", "orders_searched", "free_variables", "method"). The status
/// is time_limit when the time ran out (checked between orders too), else evaluation_limit when
/// the method's own budget ended its search of any order, else ok.
PlanResult SearchOrders(const Parameterization& p, OrderSequence orders,
                        const std::function<SearchReport(Evaluator&)>& method,
                        const PlanOptions& options, Budget& budget, const Pose& start, double rho);

/// One planner class per method over the heading objective (generic search in search.h).
template <class OptionsT>
class SearchPlanner : public PlannerWithOptions<OptionsT> {
 public:
  using PlannerWithOptions<OptionsT>::PlannerWithOptions;

 private:
  using PlannerWithOptions<OptionsT>::options_;
  PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                    Budget& budget) const override;
};

using BracketPlanner = SearchPlanner<BracketPlannerOptions>;
using BracketBoundaryPlanner = SearchPlanner<BoundaryPlannerOptions>;
using ParabolaPlanner = SearchPlanner<ParabolaPlannerOptions>;
using NloptPlanner = SearchPlanner<NloptPlannerOptions>;
using IpoptPlanner = SearchPlanner<IpoptPlannerOptions>;

/// §2.2.3: the same options as bracketing, one free heading.
struct ReducedOptions : BracketPlannerOptions {};
using ReducedPlanner = SearchPlanner<ReducedOptions>;

}  // namespace sensepath::dubins
