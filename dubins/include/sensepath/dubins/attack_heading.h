#pragma once
// The optimal attack heading (thesis §1.2.2, §2.2): the final heading into a target point that
// gives the shortest Dubins path from a pose to that point when the final heading is free.
// This is the relaxed Dubins problem; its shortest paths are of type CS or CC (X.-N. Bui,
// P. Souères, J.-D. Boissonnat, J.-P. Laumond, 1994). Each candidate is solved in closed form:
//   LS, RS: turn until the target is dead ahead, then fly straight at it; exists when the
//           target is outside (or on) that turning circle.
//   RL, LR: turn one way, then the other along a circle through the target; the second circle's
//           centre is 2 rho from the first circle's centre and rho from the target, so it
//           exists when the target is 1 to 3 rho from the first centre (two solutions each).
// The shortest candidate is exact, not a grid: its final heading is the attack heading.

#include <Eigen/Core>
#include <array>

#include "sensepath/core/path.h"
#include "sensepath/core/pose.h"
#include "sensepath/dubins/dubins_path.h"

namespace sensepath::dubins {

struct RelaxedPath {
  std::array<SegmentKind, 2> kinds{SegmentKind::kLeft, SegmentKind::kStraight};
  std::array<double, 2> t{};  ///< normalised segment lengths (turn angles in radians)
  double rho = 1.0;
  double heading = 0.0;       ///< final heading at the target, in [0, 2*pi)

  double length() const { return rho * (t[0] + t[1]); }
  Path ToPath(const Pose& start) const;
  /// "LS", "RS", "RL" or "LR".
  std::string word() const;
};

/// The shortest path from `from` to the point `target` with free final heading.
RelaxedPath ShortestToPoint(const DubinsEndpoint& from, const Eigen::Vector2d& target, double rho);
RelaxedPath ShortestToPoint(const Pose& from, const Eigen::Vector2d& target, double rho);

/// The final heading of ShortestToPoint: the optimal attack heading into `target`.
double OptimalAttackHeading(const Pose& from, const Eigen::Vector2d& target, double rho);

}  // namespace sensepath::dubins
