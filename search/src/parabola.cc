#include "sensepath/search/parabola.h"

#include <algorithm>
#include <cmath>

#include "sensepath/core/angle.h"
#include "sensepath/search/grid.h"

namespace sensepath::search {

void Parabola::Options::Declare(OptionSet& set) {
  set.Add("initial_step_deg", &initial_step_deg, "coarse grid step and first bracket (degrees)",
          1e-6, 360.0);
  set.Add("x_tol_deg", &x_tol_deg, "stop a line search when its bracket is below this (degrees)",
          1e-12, 360.0);
  set.Add("max_iterations", &max_iterations, "parabola steps per line search", 0);
  set.Add("max_sweeps", &max_sweeps, "sweeps over the coordinates", 1);
}

namespace {

// Successive parabolic interpolation along coordinate i from the evaluator's best point, on
// the bracket [c - h, c + h]. Returns the parabola steps taken.
int ParabolaLine(Evaluator& eval, int i, double h, double x_tol, int max_steps) {
  std::vector<double> x = eval.best_x();
  const double f_at = eval.best_f();
  auto f = [&](double v) {
    x[i] = v;
    return eval(x);
  };
  double b = x[i], fb = f_at;
  double a = b - h, fa = f(a);
  double c = b + h, fc = f(c);
  int steps = 0;
  // Walk downhill until the middle point is the lowest of the three (a bracket).
  for (int k = 0; k < 20 && !eval.stopped() && (fa < fb || fc < fb); ++k) {
    if (fa < fc) {
      c = b, fc = fb, b = a, fb = fa, a = b - h, fa = f(a);
    } else {
      a = b, fa = fb, b = c, fb = fc, c = b + h, fc = f(c);
    }
  }
  while (!eval.stopped() && steps < max_steps && c - a > x_tol) {
    const double p = (b - a) * (fb - fc), q = (b - c) * (fb - fa);
    const double den = 2.0 * (p - q);
    if (!(std::abs(den) > 0.0)) break;
    const double v = b - ((b - a) * p - (b - c) * q) / den;  // vertex of the parabola
    if (!(v > a && v < c) || std::abs(v - b) < 0.5 * x_tol) break;
    const double fv = f(v);
    ++steps;
    if (fv < fb) {
      if (v < b) {
        c = b, fc = fb;
      } else {
        a = b, fa = fb;
      }
      b = v, fb = fv;
    } else if (v < b) {
      a = v, fa = fv;
    } else {
      c = v, fc = fv;
    }
  }
  return steps;
}

}  // namespace

SearchReport Parabola::Run(const Options& o, Evaluator& eval, uint64_t) {
  SearchReport report;
  if (eval.dim() == 0) return GridSearch(eval, 1);
  double h = CoarseGrid(eval, o.initial_step_deg);
  const double x_tol = Radians(o.x_tol_deg);
  int sweeps = 0;
  bool converged = false;  // the method's own test: a sweep improved f by less than kFTol of f
  while (!eval.stopped() && sweeps < o.max_sweeps) {
    const double before = eval.best_f();
    for (int i = 0; i < eval.dim() && !eval.stopped(); ++i)
      report.iterations += ParabolaLine(eval, i, h, x_tol, o.max_iterations);
    ++sweeps;
    if (before - eval.best_f() < kFTol * std::abs(eval.best_f())) {
      converged = true;
      break;
    }
    h = std::max(0.1 * h, 10.0 * x_tol);
  }
  if (!eval.stopped() && !converged) {
    report.status = PlanStatus::kEvaluationLimit;
    report.message = "max_sweeps (" + std::to_string(o.max_sweeps) +
                     ") reached before a sweep improved the length by less than 1e-9 of it";
  }
  report.details = {{"sweeps", sweeps}, {"parabola_steps", report.iterations}};
  return report;
}

}  // namespace sensepath::search
