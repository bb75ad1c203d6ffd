#include "sensepath/search/evaluator.h"

#include <algorithm>
#include <cmath>

#include "sensepath/core/angle.h"

namespace sensepath::search {

SearchBounds SearchBounds::Angles(int d, double origin) {
  return {std::vector<double>(d, origin), std::vector<double>(d, origin + kTwoPi), true};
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

bool Evaluator::MayEvaluate() {
  if (stopped()) return false;
  if (max_evaluations_ > 0 && evaluations_ >= max_evaluations_) {
    status_ = PlanStatus::kEvaluationLimit;
    return false;
  }
  if (budget_ && evaluations_ > 0 && budget_->TimeUp()) {  // the first point is always evaluated
    status_ = PlanStatus::kTimeLimit;
    return false;
  }
  return true;
}

void Evaluator::Record(const std::vector<double>& x, double v) {
  ++evaluations_;
  if (trace_) {
    std::vector<double> row{tag_};
    // Periodic coordinates are angles: recorded in [0, 2 pi), the axes of a landscape.
    for (double xi : x) row.push_back(bounds_.periodic ? WrapTwoPi(xi) : xi);
    row.push_back(v);
    trace_->push_back(std::move(row));
  }
  if (v < best_f_) {
    best_f_ = v;
    best_x_ = x;
    if (budget_) budget_->MarkBest();
  }
}

double Evaluator::operator()(const std::vector<double>& x_in) {
  if (!MayEvaluate()) return std::numeric_limits<double>::infinity();
  const std::vector<double> x = Normalize(x_in);
  const double v = f_.value(x);
  Record(x, v);
  return v;
}

bool Evaluator::Gradient(const std::vector<double>& x, double fd_step, double* grad) {
  if (has_gradient()) {
    ValueAndGradient(x, fd_step, grad);
    return !stopped();
  }
  std::vector<double> q = x;
  for (int i = 0; i < dim(); ++i) {
    q[i] = x[i] + fd_step;
    const double up = (*this)(q);
    q[i] = x[i] - fd_step;
    const double down = (*this)(q);
    q[i] = x[i];
    grad[i] = (up - down) / (2.0 * fd_step);
  }
  return !stopped();
}

double Evaluator::ValueAndGradient(const std::vector<double>& x_in, double fd_step, double* grad) {
  if (!has_gradient()) {
    const double v = (*this)(x_in);
    Gradient(x_in, fd_step, grad);
    return v;
  }
  if (!MayEvaluate()) {
    std::fill(grad, grad + dim(), 0.0);
    return std::numeric_limits<double>::infinity();
  }
  const std::vector<double> x = Normalize(x_in);
  const double v = f_.value_and_gradient(x, grad);
  Record(x, v);
  return v;
}

}  // namespace sensepath::search
