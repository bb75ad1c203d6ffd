#pragma once
// Initial heuristics of the LRTA* tree search (thesis §3.5.1): estimates of the distance still
// to fly from a node to sense its unsensed targets, in the tree's unit (turn radii, tree.h).
//
//  - kFar     (first prose variant):  h = max_i |d_i| - 0.5 y_sensor.
//  - kNear    (second prose variant): h = min_i |d_i| + max_j |t_j| - 1.5 y_sensor - 3 dS, the
//             two terms each clipped at zero (a = |d_N| - 0.5 y - dS, b = |t_F| - y - 2 dS).
//  - kListing (Appendix A, as the listing computes it): the first term is the distance to the
//             target F farthest from the nearest target N, not to N: h = |VF| + |NF| - ...;
//             it can overestimate (when sensing N first is best), so it is not admissible.
//
// With one unsensed target every variant is |d| - 0.5 y_sensor (as the listing does). Every
// estimate is compared with lengths that are whole numbers of steps, so an overestimate smaller
// than one step never hides a shorter path: kFar and kNear (reach of the thesis footprint
// 1082 ft vs 0.5 y = 1000 ft) are admissible in that sense; kListing is not.

#include <string>
#include <vector>

#include "sensepath/discrete/tree.h"

namespace sensepath::discrete {

enum class InitialHeuristic { kFar, kNear, kListing, kTable };

InitialHeuristic InitialHeuristicFromString(const std::string& name);  // far|near|listing|table

/// y_sensor of §3.5.1: the rectangle's cross-track width; for a polygon twice its reach
/// (which keeps the estimates below the truth).
double SensorWidth(const Footprint& sensor);

/// The estimates of `kind` (not kTable), with the target-to-target distances computed once
/// per scenario.
class InitialHeuristicEvaluator {
 public:
  InitialHeuristicEvaluator(InitialHeuristic kind, const TreeModel& model);
  /// The estimate at a node at `frame` with `sensed` targets.
  double operator()(const Frame& frame, TargetMask sensed) const;

 private:
  InitialHeuristic kind_;
  TargetMask all_;
  int n_;
  double half_width_, ds_;
  std::vector<double> tx_, ty_, pair_;
};

}  // namespace sensepath::discrete
