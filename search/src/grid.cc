#include "sensepath/search/grid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sensepath/core/error.h"
#include "grid_steps.h"

namespace sensepath::search {

void CheckGridSize(const Evaluator& eval, int points) {
  const double total = std::pow(static_cast<double>(points), eval.dim());
  if (!(total > eval.max_grid_points())) return;
  char text[256];
  std::snprintf(text, sizeof text,
                "a grid of %d points in each of %d variables (%.3g evaluations) is over the "
                "limit of %.3g per order searched; use a coarser step, fewer variables or a "
                "fixed order", points, eval.dim(), total, eval.max_grid_points());
  throw InputError(text);
}

void GridAround(Evaluator& eval, const std::vector<double>& centre, int half, double step) {
  const int d = eval.dim();
  CheckGridSize(eval, 2 * half + 1);
  std::vector<int> k(d, -half);
  std::vector<double> x(d);
  while (!eval.stopped()) {
    for (int i = 0; i < d; ++i) x[i] = centre[i] + k[i] * step;
    eval(x);
    int i = 0;
    while (i < d && ++k[i] > half) k[i++] = -half;
    if (i == d) break;
  }
}

double CoarseGrid(Evaluator& eval, double step_deg) {
  const SearchBounds& b = eval.bounds();
  const double step = step_deg * kPi / 180.0;
  double range = 0.0;
  for (int i = 0; i < eval.dim(); ++i) range = std::max(range, b.upper[i] - b.lower[i]);
  const int points = std::max(1, static_cast<int>(std::ceil(range / step - 1e-9)));
  GridSearch(eval, points);
  return range / points;
}

SearchReport GridSearch(Evaluator& eval, int points,
                        const std::function<void(const std::vector<double>&, double)>& visit) {
  SearchReport report;
  const int d = eval.dim();
  if (d == 0) {
    eval({});
    return report;
  }
  CheckGridSize(eval, points);
  const SearchBounds& b = eval.bounds();
  std::vector<int> k(d, 0);
  std::vector<double> x(d);
  const int last = b.periodic ? points : std::max(1, points - 1);  // periodic: upper == lower
  while (!eval.stopped()) {
    for (int i = 0; i < d; ++i)
      x[i] = points == 1 ? b.lower[i] : b.lower[i] + (b.upper[i] - b.lower[i]) * k[i] / last;
    const double f = eval(x);
    if (visit && !eval.stopped()) visit(x, f);
    int i = 0;
    while (i < d && ++k[i] >= points) k[i++] = 0;
    if (i == d) break;
  }
  report.iterations = 1;
  return report;
}

void Grid::Options::Declare(OptionSet& set) {
  set.Add("resolution_deg", &resolution_deg, "grid step per variable in degrees (p = 360 / step)",
          1e-3, 360.0);
  set.Add("max_strings", &max_strings, "refuse grids of more strings than this (n! p^n)", 1.0);
}

bool Grid::Options::IsValid(std::string* error) const {
  if (!(resolution_deg > 0.0)) {
    *error = "resolution_deg must be positive";
    return false;
  }
  return true;
}

int Grid::Options::points() const {
  return std::max(1, static_cast<int>(std::lround(360.0 / resolution_deg)));
}

SearchReport Grid::Run(const Options& o, Evaluator& eval, uint64_t) {
  GridSearch(eval, o.points());
  return {};
}

void Grid::Check(const Options& o, const SearchSize& size, const std::string& planner) {
  if (size.time_limited) return;
  CheckGridStrings(planner, size.orders * std::pow(static_cast<double>(o.points()), size.dim),
                   o.max_strings);
}

void CheckGridStrings(const std::string& planner, double strings, double max_strings) {
  if (!(strings > max_strings)) return;
  char count[32];
  std::snprintf(count, sizeof count, "%.3g", strings);
  throw InputError(planner + ": the grid would evaluate " + count +
                   " strings (more than max_strings); raise resolution_deg or fix the order");
}

}  // namespace sensepath::search
