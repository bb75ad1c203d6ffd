#pragma once
// Ipopt behind the search interface (thesis §2.2.4, the fmincon of its day): from the best
// point of a coarse grid, an interior-point search with a quasi-Newton (L-BFGS) Hessian and
// the objective's own gradient where it has one, else central differences of step fd_step.
// The string length is discontinuous where the Dubins word changes (§2.2.3), so Ipopt may stop
// at a local minimum or on a discontinuity; its return status is reported in details.

#include <string>

#include "sensepath/core/options.h"
#include "sensepath/search/evaluator.h"

namespace sensepath::search {

struct Ipopt {
  struct Options {
    double fd_step = 1e-6;         ///< rad, central differences (objectives without a gradient)
    int max_iterations = 100;
    double tol = 1e-8;
    double start_step_deg = 30.0;  ///< coarse grid giving the start point

    void Declare(OptionSet& set);
    bool IsValid(std::string* error) const { return true; }
  };
  static SearchReport Run(const Options& options, Evaluator& eval, uint64_t seed);
};

/// Ipopt alone from `start` (Ipopt::Run's second stage).
SearchReport IpoptFrom(const Ipopt::Options& options, Evaluator& eval,
                       const std::vector<double>& start);

}  // namespace sensepath::search
