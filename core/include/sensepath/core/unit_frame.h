#pragma once
// A scenario in turning radii about its start: every length divided by the turn radius and
// every position taken from an origin (the start position; for a free start, the first target),
// then rounded to a grid of 2^-32 turning radii. Planners whose searches branch on comparisons of
// nearly equal lengths (grids, DIRECT, pattern searches) plan in this frame, so that the same
// problem given in feet or in metres, or moved, is the same problem to the last bit: without
// the rounding, scaling by 17 changes lengths in their last bits, and a search on a knife edge
// between two local optima may take the other one. 2^-32 turning radii (2.3e-10) is far below
// the Dubins kernel's resolution (1e-6, dubins_path.h), and two scalings of one input round to
// the same grid point unless they straddle a grid line (about 1 coordinate in 10^5).
// Headings are left as they are: a rotation is not undone.

#include <Eigen/Core>

#include "sensepath/core/path.h"
#include "sensepath/core/pose.h"
#include "sensepath/core/scenario.h"

namespace sensepath {

class UnitFrame {
 public:
  explicit UnitFrame(const Scenario& scenario);

  /// The scenario's length unit in turning radii: its turn radius.
  double unit() const { return unit_; }
  double ToUnit(double length) const;
  Eigen::Vector2d ToUnit(const Eigen::Vector2d& position) const;
  Pose ToUnit(const Pose& pose) const;
  /// The whole scenario (turn radius 1, speed in turning radii per second).
  Scenario ToUnit(const Scenario& scenario) const;

  Eigen::Vector2d FromUnit(const Eigen::Vector2d& position) const;
  Pose FromUnit(const Pose& pose) const;
  /// A path planned in the frame, as flown in the scenario: its start mapped back, every
  /// segment unit() times as long.
  Path FromUnit(const Path& path) const;

 private:
  Eigen::Vector2d origin_;
  double unit_;
};

}  // namespace sensepath
