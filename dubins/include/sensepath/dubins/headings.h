#pragma once
// The heading parameterizations of Dubins strings (thesis §2.2) for the search layer: every
// planner over them is search::SearchPlanner<method, Headings or FirstHeading>.

#include <memory>

#include "sensepath/core/scenario.h"
#include "sensepath/search/parameterization.h"

namespace sensepath::dubins {

/// §2.2: the headings psi_1..psi_{n-1} at the first n - 1 targets of the order (the last is the
/// attack heading). Inside one Dubins word of every leg the length is smooth in them, and the
/// objective carries its exact gradient (StringLengthAndGradient).
struct Headings {
  using Options = search::NoOptions;
  static std::unique_ptr<search::Parameterization> Make(const Options&, const Scenario& scenario);
};

/// §2.2.3: psi_1 alone, every later heading the attack heading of its segment.
struct FirstHeading {
  using Options = search::NoOptions;
  static std::unique_ptr<search::Parameterization> Make(const Options&, const Scenario& scenario);
};

}  // namespace sensepath::dubins
