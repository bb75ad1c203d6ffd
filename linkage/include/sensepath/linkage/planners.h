#pragma once
// The linkage planners (thesis §2.3): linkage strings through the targets, the free variables
// the first-turn angle phi1 of every segment. They reuse dubins/'s search methods and order loop
// (dubins::SearchOrders) through the linkage parameterization, with the same options vocabulary
// as their dubins twins plus the linkage's own geometry options.
//
//   linkage-global   a grid of `resolution_deg` per variable, all orders: n! p^n strings
//                    (n! p^2n with offset=free)
//   linkage-bracket  bracketing search (§2.2.2, Fig. 2.4)
//   linkage-nlopt    any NLopt algorithm by name, then a local polish (§2.2.4)
//   linkage-ipopt    Ipopt with finite-difference gradients (§2.2.4)

#include <string>

#include "sensepath/core/options.h"
#include "sensepath/core/planner.h"
#include "sensepath/dubins/planners.h"
#include "sensepath/linkage/linkage_string.h"

namespace sensepath::linkage {

/// The linkage geometry every linkage planner takes (§2.3, Fig. 2.8).
struct GeometryOptions {
  double standoff = 0.0;          ///< s: how far ahead of the vehicle the target is sensed
  /// d: both (+- the largest), plus, minus, zero, a number, or free (one more variable per
  /// segment, LinkageProblem::free_offset: the thesis's "optionally d")
  std::string offset = "both";
  std::string breakage = "lengthen";  ///< lengthen | other_turn (§2.3's two fixes)

  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
  /// The problem for `scenario`; throws InputError when the sensor point is outside the footprint.
  LinkageProblem Problem(const Scenario& scenario) const;
};

/// The brute-force grid over every phi1 (the linkage twin of dubins-global, §2.2.1).
struct GridOptions {
  double resolution_deg = 10.0;  ///< p = 360 / resolution_deg values per variable
  double max_strings = 2e7;      ///< refuse grids larger than this (n! p^n strings)
  std::string order;             ///< "" = all n! orders

  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

template <class SearchOptionsT>
struct PlannerOptions : SearchOptionsT, GeometryOptions {
  void Declare(OptionSet& set) {
    SearchOptionsT::Declare(set);
    GeometryOptions::Declare(set);
  }
  bool IsValid(std::string* error) const {
    return SearchOptionsT::IsValid(error) && GeometryOptions::IsValid(error);
  }
};

template <class SearchOptionsT>
class LinkagePlanner : public PlannerWithOptions<PlannerOptions<SearchOptionsT>> {
 public:
  using PlannerWithOptions<PlannerOptions<SearchOptionsT>>::PlannerWithOptions;

 private:
  using PlannerWithOptions<PlannerOptions<SearchOptionsT>>::options_;
  PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                    Budget& budget) const override;
};

using LinkageGlobalPlanner = LinkagePlanner<GridOptions>;
using LinkageBracketPlanner = LinkagePlanner<dubins::BracketPlannerOptions>;
using LinkageNloptPlanner = LinkagePlanner<dubins::NloptPlannerOptions>;
using LinkageIpoptPlanner = LinkagePlanner<dubins::IpoptPlannerOptions>;

}  // namespace sensepath::linkage
