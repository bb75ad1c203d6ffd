#pragma once
// Dubins strings (thesis §2.1): Dubins paths strung through the targets in a chosen order, each
// ending exactly on its target with a chosen heading psi_i; the last heading is the optimal
// attack heading (§2.2), so n targets leave n - 1 free headings. The heading objective
// f(psi_1..psi_{n-1}) is the string's length (§2.2); the reduced variant (§2.2.3) frees psi_1
// only and takes every later heading as the attack heading of its own segment.
//
// The vehicle passes over every target, and the footprint is centred under it, so a string
// senses every target whatever the footprint (re-flown by Planner::Plan like any path).

#include <Eigen/Core>
#include <vector>

#include "sensepath/core/path.h"
#include "sensepath/core/scenario.h"

namespace sensepath::dubins {

struct StringProblem {
  Pose start;
  std::vector<Eigen::Vector2d> targets;
  double rho = 1.0;

  static StringProblem From(const Scenario& scenario);
  int size() const { return static_cast<int>(targets.size()); }
};

/// Length of the string through targets[order[0]], targets[order[1]], ... with heading psi[i]
/// at order[i] for i < n - 1 (psi has n - 1 entries) and the attack heading at the last.
double StringLength(const StringProblem& problem, const std::vector<int>& order,
                    const std::vector<double>& psi);
Path StringPath(const StringProblem& problem, const std::vector<int>& order,
                const std::vector<double>& psi);
/// StringLength with its exact gradient in psi into grad[0..n-2]: within the Dubins word of
/// every leg the length is smooth in the leg's end headings, and its derivatives are the
/// heading costates at the ends (where a leg's word has no straight and is not CCC, that leg's
/// derivatives are central differences). At a change of word the length has a kink and this
/// is the gradient of the word taken.
double StringLengthAndGradient(const StringProblem& problem, const std::vector<int>& order,
                               const std::vector<double>& psi, double* grad);

/// §2.2.3: psi_1 at the first target, every later heading the attack heading of its segment.
double ReducedStringLength(const StringProblem& problem, const std::vector<int>& order,
                           double psi1);
Path ReducedStringPath(const StringProblem& problem, const std::vector<int>& order, double psi1);
/// The headings the reduced string takes at order[0..n-2] (psi1 first).
std::vector<double> ReducedHeadings(const StringProblem& problem, const std::vector<int>& order,
                                    double psi1);

}  // namespace sensepath::dubins
