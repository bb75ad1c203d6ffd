#pragma once
// Linkage strings (thesis §2.3): one linkage segment per target in a chosen order, each starting
// at the pose Ps where the previous one sensed its target. The free variables are the phi1 of
// every segment, so n targets give n variables in [0, 2 pi), searched by the same methods as the
// heading parameterization (dubins/search.h).

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "sensepath/core/footprint.h"
#include "sensepath/core/path.h"
#include "sensepath/core/scenario.h"
#include "sensepath/linkage/linkage_segment.h"

namespace sensepath::linkage {

/// The sensor points a segment may use: standoff `standoff` and offset chosen by `mode`:
/// "both" (plus or minus the largest offset the footprint allows at that standoff, the thesis's
/// default [6]), "plus", "minus", "zero", or a number (the offset itself). Throws InputError when
/// the point lies outside the footprint or the mode is malformed.
std::vector<SensorPoint> SensorPoints(const Footprint& footprint, double standoff,
                                      const std::string& mode);

BreakageFix BreakageFixFromString(const std::string& name);  // "lengthen" | "other_turn"

struct LinkageProblem {
  Pose start;
  std::vector<Eigen::Vector2d> targets;
  double turn_radius = 1.0;
  std::vector<SensorPoint> sensors{SensorPoint{}};
  BreakageFix fix = BreakageFix::kLengthen;

  int size() const { return static_cast<int>(targets.size()); }
};

struct LinkageString {
  std::vector<LinkageSegment> segments;
  double length = 0.0;
  Path ToPath(const Pose& start, double turn_radius) const;
};

/// Segments through targets[order[k]] with phi1 = phi[k] (phi.size() == order.size()).
LinkageString BuildLinkageString(const LinkageProblem& problem, const std::vector<int>& order,
                                 const std::vector<double>& phi);
double LinkageStringLength(const LinkageProblem& problem, const std::vector<int>& order,
                           const std::vector<double>& phi);

/// f(phi_1..phi_n) = string length for one order, for the search methods and landscapes.
std::function<double(const std::vector<double>&)> LinkageObjective(LinkageProblem problem,
                                                                   std::vector<int> order);

}  // namespace sensepath::linkage
