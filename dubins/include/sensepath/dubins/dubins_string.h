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
#include <cstdint>
#include <functional>
#include <string>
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

/// §2.2.3: psi_1 at the first target, every later heading the attack heading of its segment.
double ReducedStringLength(const StringProblem& problem, const std::vector<int>& order,
                           double psi1);
Path ReducedStringPath(const StringProblem& problem, const std::vector<int>& order, double psi1);
/// The headings the reduced string takes at order[0..n-2] (psi1 first).
std::vector<double> ReducedHeadings(const StringProblem& problem, const std::vector<int>& order,
                                    double psi1);

/// The target orders a search visits, one at a time: every permutation of 0..n-1 in
/// lexicographic order, or the one order `fixed` ("2,0,1"). Orders are made as they are asked
/// for, never stored, so a search over n! orders costs no memory and can stop after any order.
class OrderSequence {
 public:
  /// Throws InputError for a `fixed` that is not a permutation of 0..n-1.
  OrderSequence(const std::string& fixed, int n);
  /// How many orders (n! or 1), as a double: 21! does not fit in 64 bits.
  double size() const { return size_; }
  /// Puts the next order in `order`; false once every order has been given.
  bool Next(std::vector<int>* order);

 private:
  std::vector<int> current_;
  bool fixed_ = false, started_ = false, done_ = false;
  double size_ = 1.0;
};
/// Parses "2,0,1" (a permutation of 0..n-1); throws InputError naming the problem.
std::vector<int> ParseOrder(const std::string& text, int n);
std::string OrderToString(const std::vector<int>& order);

/// f(psi) for the optimizers: any objective over a point, with bounds per coordinate.
using Objective = std::function<double(const std::vector<double>&)>;

/// The heading objective of §2.2 for one order (reduced: one variable, §2.2.3).
Objective HeadingObjective(const StringProblem& problem, std::vector<int> order, bool reduced);

/// Objective values on a grid (thesis Fig. 2.6 in 1-D, Fig. 2.9 in 2-D): coordinates `dim0`
/// (and `dim1` when >= 0) sweep [lower, upper) in `n0` (`n1`) steps, the others stay at `base`.
struct Landscape {
  int dim0 = 0, dim1 = -1;
  std::vector<double> axis0, axis1;  ///< axis1 empty in 1-D
  std::vector<double> values;        ///< values[j * axis0.size() + i] at (axis0[i], axis1[j])
  double value(size_t i, size_t j = 0) const { return values[j * axis0.size() + i]; }
};
Landscape EvaluateLandscape(const Objective& f, const std::vector<double>& base, int dim0, int n0,
                            int dim1, int n1, double lower, double upper);

}  // namespace sensepath::dubins
