#pragma once
// The constrained-end planners (thesis §2.2): Dubins strings through the targets, the free
// variables the headings into the first n - 1 targets (the last is the optimal attack heading).
// Every planner searches all n! orders one after another (made as they are reached, never all
// held at once), or the one given by `order=2,0,1`, and reports the string order and headings
// it chose in details ("order", "headings"), the evaluations of the heading objective in
// stats.evaluations, the method's iterations in stats.iterations.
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
//   dubins-ipopt             §2.2.4  Ipopt from a coarse grid, exact gradients
//
// All but dubins-global are search::SearchPlanner<method, Headings or FirstHeading>
// (register.cc, headings.h); dubins-global is its own planner because it reads every string
// from tables of segment lengths instead of evaluating strings one by one.

#include <string>

#include "sensepath/core/options.h"
#include "sensepath/core/planner.h"

namespace sensepath::dubins {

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

}  // namespace sensepath::dubins
