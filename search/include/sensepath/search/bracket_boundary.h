#pragma once
// Bracketing-boundary search (thesis §2.2.2, Fig. 2.5): the coarse grid, then the interval is
// halved and only its bounds are evaluated (best +- h along each coordinate); the best of the
// centre and those becomes the centre. Converged when h is below min_step_deg; at most
// max_iterations halvings.

#include <string>

#include "sensepath/core/options.h"
#include "sensepath/search/evaluator.h"

namespace sensepath::search {

struct BracketBoundary {
  struct Options {
    double initial_step_deg = 10.0;
    double min_step_deg = 1e-4;
    int max_iterations = 60;

    void Declare(OptionSet& set);
    bool IsValid(std::string* error) const { return true; }
  };
  static SearchReport Run(const Options& options, Evaluator& eval, uint64_t seed);
};

}  // namespace sensepath::search
