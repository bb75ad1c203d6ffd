#pragma once
// The full grid (thesis §2.2.1's brute force, over any parameterization): p = 360 /
// resolution_deg values per variable, p^d points per order.

#include <functional>
#include <string>
#include <vector>

#include "sensepath/core/options.h"
#include "sensepath/search/evaluator.h"

namespace sensepath::search {

/// `points` per coordinate over the bounds (points^d evaluations); the best becomes the
/// evaluator's best, and `visit` (when given) sees every point with its value. Throws
/// InputError past eval.max_grid_points(). The other methods start from such a grid.
SearchReport GridSearch(Evaluator& eval, int points,
                        const std::function<void(const std::vector<double>&, double)>& visit = {});
/// The grid of a step of `step_deg` (radians of the variable / (pi / 180)) over [0, 2 pi):
/// ceil(360 / step_deg) points per variable; returns the step used, in radians.
double CoarseGrid(Evaluator& eval, double step_deg);

struct Grid {
  struct Options {
    double resolution_deg = 10.0;  ///< p = 360 / resolution_deg values per variable
    double max_strings = 2e7;      ///< refuse grids larger than this (orders p^d strings)

    void Declare(OptionSet& set);
    bool IsValid(std::string* error) const;
    int points() const;
  };
  static SearchReport Run(const Options& options, Evaluator& eval, uint64_t seed);
  /// Without a time limit, refuses (InputError naming max_strings) a grid of more strings than
  /// max_strings over every order searched.
  static void Check(const Options& options, const SearchSize& size, const std::string& planner);
};

/// A brute-force grid planner without a time limit refuses, with an InputError naming
/// `max_strings`, a grid of more strings than that (n! p^k grows past any patience within a
/// target or two; with a time limit the run is bounded and returns its best string so far).
void CheckGridStrings(const std::string& planner, double strings, double max_strings);

}  // namespace sensepath::search
