#pragma once
// Objective values on a grid (thesis Fig. 2.6 in 1-D, Fig. 2.9 in 2-D), for any objective.

#include <vector>

#include "sensepath/search/evaluator.h"

namespace sensepath::search {

/// Coordinates `dim0` (and `dim1` when >= 0) sweep [lower, upper) in `n0` (`n1`) steps, the
/// others stay at `base`.
struct Landscape {
  int dim0 = 0, dim1 = -1;
  std::vector<double> axis0, axis1;  ///< axis1 empty in 1-D
  std::vector<double> values;        ///< values[j * axis0.size() + i] at (axis0[i], axis1[j])
  double value(size_t i, size_t j = 0) const { return values[j * axis0.size() + i]; }
};

/// Throws InputError for dimensions out of range, a repeated dimension or no points.
Landscape EvaluateLandscape(const Objective& f, const std::vector<double>& base, int dim0, int n0,
                            int dim1, int n1, double lower, double upper);

}  // namespace sensepath::search
