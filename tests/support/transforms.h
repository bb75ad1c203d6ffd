#pragma once
// Similarity transforms of a scenario: the same sensing problem in another unit or frame. Every
// planner must give the same length in turn radii and the same status on all of them (the
// oracle is the planner on the untransformed scenario).

#include "sensepath/core/scenario.h"

namespace sensepath::testing {

/// Every length (positions, turn radius, speed, footprint, disk regions) times k > 0.
Scenario Scaled(const Scenario& s, double k);
/// Rotated by `angle` about (cx, cy), then shifted by (dx, dy); headings turn with it.
Scenario Moved(const Scenario& s, double angle, double cx, double cy, double dx, double dy);
/// Mirrored in the x axis: y -> -y, headings negated, the footprint mirrored in the body frame.
Scenario Mirrored(const Scenario& s);

}  // namespace sensepath::testing
