#include "sensepath/dubins/search.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"

namespace sensepath::dubins {

SearchBounds SearchBounds::Headings(int d) {
  return {std::vector<double>(d, 0.0), std::vector<double>(d, kTwoPi), true};
}

Evaluator::Evaluator(Objective f, SearchBounds bounds, int64_t max_evaluations, Budget* budget,
                     std::vector<std::vector<double>>* trace, double tag)
    : f_(std::move(f)), bounds_(std::move(bounds)), max_evaluations_(max_evaluations),
      budget_(budget), trace_(trace), tag_(tag) {}

std::vector<double> Evaluator::Normalize(std::vector<double> x) const {
  for (int i = 0; i < dim(); ++i) {
    const double lo = bounds_.lower[i], hi = bounds_.upper[i];
    if (bounds_.periodic) {
      const double w = hi - lo;
      double r = std::fmod(x[i] - lo, w);
      if (r < 0) r += w;
      x[i] = r >= w ? lo : lo + r;
    } else {
      x[i] = std::clamp(x[i], lo, hi);
    }
  }
  return x;
}

double Evaluator::operator()(const std::vector<double>& x_in) {
  if (stopped()) return std::numeric_limits<double>::infinity();
  if (max_evaluations_ > 0 && evaluations_ >= max_evaluations_) {
    status_ = PlanStatus::kEvaluationLimit;
    return std::numeric_limits<double>::infinity();
  }
  if (budget_ && evaluations_ > 0 && budget_->TimeUp()) {  // the first point is always evaluated
    status_ = PlanStatus::kTimeLimit;
    return std::numeric_limits<double>::infinity();
  }
  const std::vector<double> x = Normalize(x_in);
  const double v = f_(x);
  ++evaluations_;
  if (trace_) {
    std::vector<double> row{tag_};
    row.insert(row.end(), x.begin(), x.end());
    row.push_back(v);
    trace_->push_back(std::move(row));
  }
  if (v < best_f_) {
    best_f_ = v;
    best_x_ = x;
    if (budget_) budget_->MarkBest();
  }
  return v;
}

void CentralDifferenceGradient(Evaluator& eval, const std::vector<double>& x, double step,
                               double* grad) {
  std::vector<double> q = x;
  for (int i = 0; i < eval.dim(); ++i) {
    q[i] = x[i] + step;
    const double up = eval(q);
    q[i] = x[i] - step;
    const double down = eval(q);
    q[i] = x[i];
    grad[i] = (up - down) / (2.0 * step);
  }
}

namespace {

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

// Evaluates centre + k * step for k in [-half, half] on every coordinate (odometer order).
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

// The coarse grid every bracketing method starts from; returns the step actually used.
double CoarseGrid(Evaluator& eval, double step) {
  const SearchBounds& b = eval.bounds();
  double range = 0.0;
  for (int i = 0; i < eval.dim(); ++i) range = std::max(range, b.upper[i] - b.lower[i]);
  const int points = std::max(1, static_cast<int>(std::ceil(range / step - 1e-9)));
  GridSearch(eval, points);
  return range / points;
}

}  // namespace

SearchReport GridSearch(Evaluator& eval, int points) {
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
    eval(x);
    int i = 0;
    while (i < d && ++k[i] >= points) k[i++] = 0;
    if (i == d) break;
  }
  report.iterations = 1;
  return report;
}

SearchReport BracketSearch(Evaluator& eval, const BracketOptions& o) {
  SearchReport report;
  if (eval.dim() == 0) return GridSearch(eval, 1);
  double step = CoarseGrid(eval, o.initial_step);
  const int half = std::max(1, static_cast<int>(std::lround(1.0 / o.step_factor)));
  while (!eval.stopped() && step / half >= o.min_step) {
    if (report.iterations >= o.max_iterations) {
      report.status = PlanStatus::kEvaluationLimit;
      report.message = "max_iterations (" + std::to_string(o.max_iterations) +
                       " refinements) reached before the step fell below min_step";
      break;
    }
    const double next = step / half;
    GridAround(eval, eval.best_x(), half, next);  // the interval is the old step either side
    step = next;
    ++report.iterations;
  }
  report.details = {{"final_step", step}, {"refinements", report.iterations}};
  return report;
}

SearchReport BracketBoundarySearch(Evaluator& eval, const BoundaryOptions& o) {
  SearchReport report;
  if (eval.dim() == 0) return GridSearch(eval, 1);
  double h = CoarseGrid(eval, o.initial_step);
  std::vector<double> x;
  while (!eval.stopped() && h / 2 >= o.min_step) {
    if (report.iterations >= o.max_iterations) {
      report.status = PlanStatus::kEvaluationLimit;
      report.message = "max_iterations (" + std::to_string(o.max_iterations) +
                       " halvings) reached before the half interval fell below min_step";
      break;
    }
    h /= 2;
    const std::vector<double> centre = eval.best_x();
    for (int i = 0; i < eval.dim() && !eval.stopped(); ++i) {
      x = centre;
      x[i] = centre[i] - h;
      eval(x);
      x[i] = centre[i] + h;
      eval(x);
    }
    ++report.iterations;
  }
  report.details = {{"final_half_interval", h}, {"halvings", report.iterations}};
  return report;
}

namespace {

// Successive parabolic interpolation along coordinate i from the evaluator's best point, on
// the bracket [c - h, c + h]. Returns the parabola steps taken.
int ParabolaLine(Evaluator& eval, int i, double h, const ParabolaOptions& o) {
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
  while (!eval.stopped() && steps < o.max_iterations && c - a > o.x_tol) {
    const double p = (b - a) * (fb - fc), q = (b - c) * (fb - fa);
    const double den = 2.0 * (p - q);
    if (!(std::abs(den) > 0.0)) break;
    const double v = b - ((b - a) * p - (b - c) * q) / den;  // vertex of the parabola
    if (!(v > a && v < c) || std::abs(v - b) < 0.5 * o.x_tol) break;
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

SearchReport ParabolaSearch(Evaluator& eval, const ParabolaOptions& o) {
  SearchReport report;
  if (eval.dim() == 0) return GridSearch(eval, 1);
  double h = CoarseGrid(eval, o.initial_step);
  int sweeps = 0;
  bool converged = false;  // the method's own test: a sweep improved f by less than f_tol
  while (!eval.stopped() && sweeps < o.max_sweeps) {
    const double before = eval.best_f();
    for (int i = 0; i < eval.dim() && !eval.stopped(); ++i)
      report.iterations += ParabolaLine(eval, i, h, o);
    ++sweeps;
    if (before - eval.best_f() < o.f_tol) {
      converged = true;
      break;
    }
    h = std::max(0.1 * h, 10.0 * o.x_tol);
  }
  if (!eval.stopped() && !converged) {
    report.status = PlanStatus::kEvaluationLimit;
    report.message = "max_sweeps (" + std::to_string(o.max_sweeps) +
                     ") reached before a sweep improved the length by less than f_tol";
  }
  report.details = {{"sweeps", sweeps}, {"parabola_steps", report.iterations}};
  return report;
}

}  // namespace sensepath::dubins
