#include "sensepath/dubins/dubins_string.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "sensepath/core/error.h"
#include "sensepath/dubins/attack_heading.h"
#include "sensepath/dubins/dubins_path.h"

namespace sensepath::dubins {

StringProblem StringProblem::From(const Scenario& scenario) {
  return {scenario.start, scenario.targets, scenario.vehicle.turn_radius};
}

namespace {

void CheckSizes(const StringProblem& problem, const std::vector<int>& order, size_t headings) {
  if (order.size() != problem.targets.size() || order.empty())
    throw InputError("order must list every target once");
  if (headings + 1 != order.size())
    throw InputError("a string through n targets takes n - 1 headings");
}

}  // namespace

double StringLength(const StringProblem& problem, const std::vector<int>& order,
                    const std::vector<double>& psi) {
  CheckSizes(problem, order, psi.size());
  const size_t n = order.size();
  double total = 0.0;
  Pose at = problem.start;
  for (size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d& t = problem.targets[order[i]];
    const Pose next{t.x(), t.y(), psi[i]};
    total += DubinsShortestLength(at, next, problem.rho);
    at = next;
  }
  return total + ShortestToPoint(at, problem.targets[order[n - 1]], problem.rho).length();
}

Path StringPath(const StringProblem& problem, const std::vector<int>& order,
                const std::vector<double>& psi) {
  CheckSizes(problem, order, psi.size());
  const size_t n = order.size();
  Path path(problem.start, problem.rho);
  Pose at = problem.start;
  for (size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d& t = problem.targets[order[i]];
    const Pose next{t.x(), t.y(), psi[i]};
    path.Append(DubinsShortest(at, next, problem.rho).ToPath(at));
    at = next;  // exactly on the target: rounding does not accumulate along the string
  }
  path.Append(ShortestToPoint(at, problem.targets[order[n - 1]], problem.rho).ToPath(at));
  return path;
}

std::vector<double> ReducedHeadings(const StringProblem& problem, const std::vector<int>& order,
                                    double psi1) {
  CheckSizes(problem, order, order.size() - 1);
  std::vector<double> psi;
  if (order.size() < 2) return psi;
  psi.push_back(psi1);
  Pose at{problem.targets[order[0]].x(), problem.targets[order[0]].y(), psi1};
  for (size_t i = 1; i + 1 < order.size(); ++i) {
    const Eigen::Vector2d& t = problem.targets[order[i]];
    const double h = ShortestToPoint(at, t, problem.rho).heading;
    psi.push_back(h);
    at = {t.x(), t.y(), h};
  }
  return psi;
}

double ReducedStringLength(const StringProblem& problem, const std::vector<int>& order,
                           double psi1) {
  return StringLength(problem, order, ReducedHeadings(problem, order, psi1));
}

Path ReducedStringPath(const StringProblem& problem, const std::vector<int>& order, double psi1) {
  return StringPath(problem, order, ReducedHeadings(problem, order, psi1));
}

OrderSequence::OrderSequence(const std::string& fixed, int n) : fixed_(!fixed.empty()) {
  if (fixed_) {
    current_ = ParseOrder(fixed, n);
    return;
  }
  current_.resize(n);
  std::iota(current_.begin(), current_.end(), 0);
  for (int k = 2; k <= n; ++k) size_ *= k;
}

bool OrderSequence::Next(std::vector<int>* order) {
  if (done_) return false;
  if (started_ && (fixed_ || !std::next_permutation(current_.begin(), current_.end()))) {
    done_ = true;
    return false;
  }
  started_ = true;
  *order = current_;
  return true;
}

std::vector<int> ParseOrder(const std::string& text, int n) {
  std::vector<int> order;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t used = 0;
    int v = -1;
    try {
      v = std::stoi(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size())
      throw InputError("order: '" + item + "' is not a target index");
    order.push_back(v);
  }
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < static_cast<int>(sorted.size()); ++i)
    if (sorted[i] != i || static_cast<int>(sorted.size()) != n)
      throw InputError("order '" + text + "' must be a permutation of 0.." + std::to_string(n - 1));
  if (static_cast<int>(order.size()) != n)
    throw InputError("order '" + text + "' must list all " + std::to_string(n) + " targets");
  return order;
}

std::string OrderToString(const std::vector<int>& order) {
  std::string s;
  for (size_t i = 0; i < order.size(); ++i) {
    if (i) s += ',';
    s += std::to_string(order[i]);
  }
  return s;
}

Objective HeadingObjective(const StringProblem& problem, std::vector<int> order, bool reduced) {
  if (reduced) {
    return [problem, order](const std::vector<double>& x) {
      return ReducedStringLength(problem, order, x.at(0));
    };
  }
  return [problem, order](const std::vector<double>& x) { return StringLength(problem, order, x); };
}

Landscape EvaluateLandscape(const Objective& f, const std::vector<double>& base, int dim0, int n0,
                            int dim1, int n1, double lower, double upper) {
  if (dim0 < 0 || dim0 >= static_cast<int>(base.size()) || n0 < 1 ||
      dim1 >= static_cast<int>(base.size()) || (dim1 >= 0 && (n1 < 1 || dim1 == dim0)))
    throw InputError("landscape: bad dimensions or point counts");
  Landscape out;
  out.dim0 = dim0;
  out.dim1 = dim1;
  for (int i = 0; i < n0; ++i) out.axis0.push_back(lower + (upper - lower) * i / n0);
  if (dim1 >= 0)
    for (int j = 0; j < n1; ++j) out.axis1.push_back(lower + (upper - lower) * j / n1);
  const size_t rows = dim1 >= 0 ? out.axis1.size() : 1;
  std::vector<double> x = base;
  for (size_t j = 0; j < rows; ++j) {
    if (dim1 >= 0) x[dim1] = out.axis1[j];
    for (size_t i = 0; i < out.axis0.size(); ++i) {
      x[dim0] = out.axis0[i];
      out.values.push_back(f(x));
    }
  }
  return out;
}

}  // namespace sensepath::dubins
