#pragma once
// Linkage strings (thesis §2.3): one linkage segment per target in a chosen order, each starting
// at the pose Ps where the previous one sensed its target. The free variables are the phi1 of
// every segment, so n targets give n variables in [0, 2 pi), searched by the same methods as the
// heading parameterization (search/, linkage/planners.h).

#include <Eigen/Core>
#include <functional>
#include <optional>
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
/// the point lies outside the footprint or the mode is malformed. ("free" is not a set of points:
/// see OffsetRange.)
std::vector<SensorPoint> SensorPoints(const Footprint& footprint, double standoff,
                                      const std::string& mode);

/// The offsets [lo, hi] the footprint allows at `standoff` (its extent along the line x =
/// standoff of the body frame), pulled kEdgeInset of its width inside: a string that puts the
/// target exactly on the footprint's edge senses it only up to rounding (and the planners' unit
/// frame moves positions by up to 2^-33 turning radii, core/unit_frame.h), so the edge is kept
/// 1e-8 of the width away. Throws InputError when the standoff lies outside the footprint.
struct OffsetRange {
  double lo = 0.0, hi = 0.0;
};
inline constexpr double kEdgeInset = 1e-8;
OffsetRange OffsetRangeAt(const Footprint& footprint, double standoff);

BreakageFix BreakageFixFromString(const std::string& name);  // "lengthen" | "other_turn"

struct LinkageProblem {
  Pose start;
  std::vector<Eigen::Vector2d> targets;
  double turn_radius = 1.0;
  std::vector<SensorPoint> sensors{SensorPoint{}};
  BreakageFix fix = BreakageFix::kLengthen;
  /// Set: the offset of segment k is a variable, d_k = mid + half sin(theta_k) over this range
  /// at the standoff sensors[0].standoff. theta is periodic like phi1, so the searches' [0, 2 pi)
  /// bounds hold unchanged and no search needs a new kind of bound; both ends of the range are
  /// reached (theta = pi/2 and 3 pi/2).
  std::optional<OffsetRange> free_offset;

  int size() const { return static_cast<int>(targets.size()); }
  /// Number of free variables: phi1_1..phi1_n, then theta_1..theta_n with a free offset.
  int dim() const { return size() * (free_offset ? 2 : 1); }
};

struct LinkageString {
  std::vector<LinkageSegment> segments;
  double length = 0.0;
  Path ToPath(const Pose& start, double turn_radius) const;
};

/// Segments through targets[order[k]] with phi1 = x[k] (and theta = x[n + k] with a free
/// offset); x.size() == problem.dim(), order.size() == problem.size().
LinkageString BuildLinkageString(const LinkageProblem& problem, const std::vector<int>& order,
                                 const std::vector<double>& x);
double LinkageStringLength(const LinkageProblem& problem, const std::vector<int>& order,
                           const std::vector<double>& x);
/// The length and its gradient in x into grad[0..dim-1], by the chain rule through the segments
/// (each one's DifferentiateLinkage): exact wherever every segment stays in one configuration.
double LinkageStringLengthAndGradient(const LinkageProblem& problem, const std::vector<int>& order,
                                      const std::vector<double>& x, double* grad);


}  // namespace sensepath::linkage
