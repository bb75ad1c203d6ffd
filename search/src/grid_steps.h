#pragma once
// The grid steps the bracketing methods share (search/ internal).

#include <vector>

#include "sensepath/core/angle.h"
#include "sensepath/search/evaluator.h"

namespace sensepath::search {

/// Throws InputError when a grid of `points` per coordinate is over eval.max_grid_points().
void CheckGridSize(const Evaluator& eval, int points);
/// Evaluates centre + k * step for k in [-half, half] on every coordinate (odometer order).
void GridAround(Evaluator& eval, const std::vector<double>& centre, int half, double step);

}  // namespace sensepath::search
