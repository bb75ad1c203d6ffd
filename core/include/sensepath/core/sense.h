#pragma once
// Sensing along a continuous path (§3.1.3): a target is sensed at the first arc length at which
// it lies inside the footprint, edges included, or, when it has its own disk region, at which
// the vehicle comes within the region's radius. On a segment the target's body-frame position
// moves on a line (straight) or a circle about the turn centre (turn), so the instants where it
// is inside a convex footprint or a disk are found in closed form, not by sampling.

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

/// First arc length on [0, length] of one segment flown from `pose` at which the vehicle's
/// position is within `radius` of `target` (a target's disk region, or a disk sensor centred
/// under the vehicle), or nullopt. Closed form: on a straight the squared distance is a
/// quadratic in s; on a turn the vehicle circles the turn centre c at radius R, and by the law
/// of cosines it is within r of the target (at distance d from c) while its bearing from c is
/// within acos((R^2 + d^2 - r^2) / (2 R d)) of the target's.
std::optional<double> FirstWithin(const Pose& pose, SegmentKind kind, double length,
                                  double turn_radius, const Eigen::Vector2d& target, double radius,
                                  double slack = kSenseSlack);

/// Whether target `target` of `scenario` is sensed at `pose`: within its own disk region when
/// it has one, else inside the scenario's sensor.
bool SensedAt(const Scenario& scenario, size_t target, const Pose& pose, double slack = kSenseSlack);

/// FirstSensing of target `target` of `scenario`: its own disk region when it has one, else the
/// scenario's sensor.
std::optional<double> FirstSensing(const Pose& pose, SegmentKind kind, double length,
                                   double turn_radius, const Scenario& scenario, size_t target,
                                   double slack = kSenseSlack);

/// For each target, the first arc length along the whole path at which it is sensed.
std::vector<std::optional<double>> Sense(const Scenario& scenario, const Path& path,
                                         double slack = kSenseSlack);

}  // namespace sensepath
