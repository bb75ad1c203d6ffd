#pragma once
// Successive parabolic interpolation (thesis §2.2.2): the coarse grid, then along each
// coordinate in turn the parabola through three bracketing points, its vertex the next guess;
// sweeps over the coordinates repeat until one improves f by less than f_tol (converged), at
// most max_sweeps.

#include <string>

#include "sensepath/core/options.h"
#include "sensepath/search/evaluator.h"

namespace sensepath::search {

struct Parabola {
  struct Options {
    double initial_step_deg = 10.0;  ///< coarse grid step and first bracket
    double x_tol_deg = 1e-4;         ///< a line search stops when its bracket is below this
    int max_iterations = 100;        ///< parabola steps per line search
    int max_sweeps = 20;

    void Declare(OptionSet& set);
    bool IsValid(std::string* error) const { return true; }
  };
  /// A sweep that improves f by less than this fraction of f has converged (relative, so that
  /// the test is the same in any length unit).
  static constexpr double kFTol = 1e-9;
  static SearchReport Run(const Options& options, Evaluator& eval, uint64_t seed);
};

}  // namespace sensepath::search
