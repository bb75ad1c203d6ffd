#pragma once
// The linkage parameterization of constrained-end strings (thesis §2.3) for the search layer:
// the free variables are the first-turn angle phi1 of every segment (and, with offset=free,
// one more angle per segment placing the sensor offset). Every linkage planner is
// search::SearchPlanner<method, Linkage> (register.cc):
//
//   linkage-global   a grid of `resolution_deg` per variable, all orders: n! p^n strings
//                    (n! p^2n with offset=free)
//   linkage-bracket  bracketing search (§2.2.2, Fig. 2.4)
//   linkage-nlopt    any NLopt algorithm by name, then a local polish (§2.2.4)
//   linkage-ipopt    Ipopt with finite-difference gradients (§2.2.4)

#include <memory>
#include <string>

#include "sensepath/core/options.h"
#include "sensepath/core/scenario.h"
#include "sensepath/linkage/linkage_string.h"
#include "sensepath/search/parameterization.h"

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
  /// The problem for `scenario`; throws InputError when the sensor point is outside the
  /// footprint or the scenario's sensor is a disk (the sensor point lies on a polygon).
  LinkageProblem Problem(const Scenario& scenario) const;
};

/// The parameterization: phi1 (and theta) of every segment, over the linkage strings of §2.3.
struct Linkage {
  using Options = GeometryOptions;
  static std::unique_ptr<search::Parameterization> Make(const Options& options,
                                                        const Scenario& scenario);
};

}  // namespace sensepath::linkage
