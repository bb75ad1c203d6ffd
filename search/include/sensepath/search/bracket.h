#pragma once
// Bracketing search (thesis §2.2.2, Fig. 2.4): a coarse grid of step initial_step_deg, then
// repeatedly a grid of step step * step_factor over [best - step, best + step] per
// coordinate, until the step is below min_step_deg (converged) or max_iterations refinements.

#include <string>

#include "sensepath/core/options.h"
#include "sensepath/search/evaluator.h"

namespace sensepath::search {

struct Bracket {
  struct Options {
    double initial_step_deg = 10.0;
    double step_factor = 0.2;
    double min_step_deg = 1e-4;
    int max_iterations = 60;

    void Declare(OptionSet& set);
    bool IsValid(std::string* error) const;
  };
  static SearchReport Run(const Options& options, Evaluator& eval, uint64_t seed);
};

}  // namespace sensepath::search
