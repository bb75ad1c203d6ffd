#pragma once
// Sensing along a continuous path (§3.1.3): a target is sensed at the first arc length at which
// it lies inside the footprint, edges included. On a segment the target's body-frame position
// moves on a line (straight) or a circle about the turn centre (turn), so the instants where it
// is inside a convex footprint are found in closed form, not by sampling.

#include <optional>
#include <vector>

#include "sensepath/core/path.h"
#include "sensepath/core/scenario.h"

namespace sensepath {

/// Tolerance on the footprint edges used when re-flying a path: the tree and the optimizers
/// place targets exactly on edges, and rounding must not turn "on the edge" into "missed".
inline constexpr double kSenseSlack = 1e-6;

/// First arc length on [s_begin, s_end] of one segment flown from `pose` at which `target`
/// (world) is inside `sensor`, or nullopt.
std::optional<double> FirstSensing(const Pose& pose, SegmentKind kind, double length,
                                   double turn_radius, const Footprint& sensor,
                                   const Eigen::Vector2d& target, double slack = kSenseSlack);

/// For each target, the first arc length along the whole path at which it is sensed.
std::vector<std::optional<double>> Sense(const Scenario& scenario, const Path& path,
                                         double slack = kSenseSlack);

}  // namespace sensepath
