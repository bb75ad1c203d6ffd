#include "sensepath/dubins/dubins_string.h"

#include <algorithm>
#include <cmath>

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

namespace {

// The derivative of a shortest path's length in its end headings is the heading costate of
// Pontryagin's principle (Boissonnat, Cerezo & Leblond 1994 for Dubins paths): with
// H = 1 + lambda . u(psi) + lambda_psi kappa, lambda is constant and lambda_psi(p) =
// lambda x (p - q) for any point q where lambda_psi vanishes (on the straight, or at the
// switches of a CCC word), so dL/dpsi_end = -lambda_psi(end) and dL/dpsi_start =
// lambda_psi(start) (the signs of this lambda's orientation; checked against differences). Returns false where the word gives no such point (a single arc, two
// arcs): there the caller takes central differences.
struct Costate {
  Eigen::Vector2d lambda, q;
  double at(const Pose& p) const { return lambda.x() * (p.y - q.y()) - lambda.y() * (p.x - q.x()); }
};

bool HeadingCostate(const Path& path, Costate* c) {
  const auto& segs = path.segments();
  const std::vector<Pose> knots = path.Knots();
  for (size_t i = 0; i < segs.size(); ++i)
    if (segs[i].kind == SegmentKind::kStraight) {  // H = 0 on it: lambda = -u
      c->lambda = -Eigen::Vector2d(std::cos(knots[i].heading), std::sin(knots[i].heading));
      c->q = {knots[i].x, knots[i].y};
      return true;
    }
  if (segs.size() != 3) return false;
  // CCC: lambda_psi = 0 at both switches, so lambda is along P2 - P1, scaled so that H = 0 there.
  const Eigen::Vector2d p1(knots[1].x, knots[1].y), p2(knots[2].x, knots[2].y);
  const Eigen::Vector2d d = p2 - p1;
  const double norm = d.norm();
  if (!(norm > 1e-9 * path.turn_radius())) return false;
  const double along = d.dot(Eigen::Vector2d(std::cos(knots[1].heading), std::sin(knots[1].heading))) / norm;
  if (!(std::abs(along) > 1e-9)) return false;
  c->lambda = -d / (norm * along);
  c->q = p1;
  return true;
}

}  // namespace

double StringLengthAndGradient(const StringProblem& problem, const std::vector<int>& order,
                               const std::vector<double>& psi, double* grad) {
  CheckSizes(problem, order, psi.size());
  const size_t n = order.size();
  const double rho = problem.rho;
  std::fill(grad, grad + psi.size(), 0.0);
  double total = 0.0;
  Pose at = problem.start;
  // Leg i ends at order[i] with heading psi[i] (i < n - 1); the last leg is the attack path.
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& t = problem.targets[order[i]];
    const bool last = i + 1 == n;
    Path leg;
    Pose next{t.x(), t.y(), last ? 0.0 : psi[i]};
    if (last) {
      const RelaxedPath r = ShortestToPoint(at, t, rho);
      total += r.length();
      leg = r.ToPath(at);
    } else {
      const DubinsPath d = DubinsShortest(at, next, rho);
      total += d.length();
      leg = d.ToPath(at);
    }
    Costate c;
    if (HeadingCostate(leg, &c)) {
      if (i > 0) grad[i - 1] += c.at(at);
      if (!last) grad[i] -= c.at(next);
    } else {
      // No costate point: central differences of this leg in its end headings.
      const double h = 1e-7;
      auto length = [&](double a, double b) {
        const Pose from{at.x, at.y, a};
        return last ? ShortestToPoint(from, t, rho).length()
                    : DubinsShortestLength(from, {t.x(), t.y(), b}, rho);
      };
      if (i > 0) grad[i - 1] += (length(at.heading + h, next.heading) - length(at.heading - h, next.heading)) / (2 * h);
      if (!last) grad[i] += (length(at.heading, next.heading + h) - length(at.heading, next.heading - h)) / (2 * h);
    }
    at = next;
  }
  return total;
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

}  // namespace sensepath::dubins
