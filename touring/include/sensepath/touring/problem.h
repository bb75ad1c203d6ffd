#pragma once
// The sensing problem in configuration space. Target i is sensed at q = (x, y, psi) when q lies
// in its sensing set S_i: with the sensor footprint F (body frame), S_i = {q : R(psi)^T (t_i - p)
// in F}; with a disk (the target's own region or a disk sensor) of radius r, S_i = {q : |p - t_i|
// <= r}, whatever the heading. A shortest sensing path is a chain of Dubins paths through one
// configuration of each S_i in some order, and the first entry into S_i lies on its boundary
// (or the start already senses it). So each visit has two continuous variables: the heading psi
// and the boundary parameter u in [0, 1) (the fraction of the footprint's perimeter at which
// the target sits, or of the disk's circle at which the vehicle is, from reference_heading()).

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "sensepath/core/pose.h"
#include "sensepath/core/scenario.h"

namespace sensepath::touring {

enum class Ends {
  kOpen,       ///< from the start pose, ending anywhere
  kClosed,     ///< from the start pose back to it
  kFreeStart,  ///< a closed loop through the visits, starting at the first of them
};

class Problem {
 public:
  /// `inset` pulls every boundary configuration inside its set by that fraction of the set's
  /// size (disk radius, footprint reach), so that rounding in the flown Dubins path, which may
  /// end a little off its goal near tangent circles, never leaves a target unsensed.
  static Problem FromScenario(const Scenario& scenario, double inset);

  int size() const { return static_cast<int>(targets_.size()); }
  Ends ends() const { return ends_; }
  const Pose& start() const { return start_; }
  double rho() const { return rho_; }
  /// The heading the samples and a disk's boundary parameter are measured from: the start
  /// heading, or for a free start the direction from the first target to the second. Sampling
  /// relative to it makes the samples, and so the plan, turn with the scenario.
  double reference_heading() const { return reference_; }
  /// True when target i's set does not depend on the heading (a disk).
  bool is_disk(int i) const { return radius_[i] > 0.0; }
  /// The radius of target i's disk (0 for the footprint).
  double disk_radius(int i) const { return radius_[i]; }
  /// How deep inside its set every boundary configuration lies at least: the inset times the
  /// least disk radius or distance of a footprint edge from the footprint's centroid.
  double depth() const { return depth_; }
  /// True when the start pose already senses target i (open paths and closed tours with a start).
  bool start_senses(int i) const { return start_senses_[i]; }

  /// The configuration of S_i's boundary at heading psi and boundary parameter u (periodic, 1).
  Pose Configuration(int i, double heading, double u) const;
  /// The boundary parameter u of a configuration q = (p, psi) at (or near) S_i's boundary: the
  /// angle of p about the disk's centre, or where the target's body-frame position lies on the
  /// footprint's perimeter (its nearest point).
  double BoundaryParameter(int i, const Pose& q) const;
  /// The configurations (target, pose) at which the vehicle first senses each `wanted` target
  /// flying from `from`: a full left or right circle, or a turn of
  /// k / count of a circle followed by a straight (k = 0 .. count-1, both sides). The
  /// shortest paths often sense a target on a turn or a straight that leaves a visit, where a
  /// configuration a little off it is a full circle away; sampling misses those, probing finds
  /// them.
  std::vector<std::pair<int, Pose>> Probe(const Pose& from, int count,
                                          const std::vector<int>& wanted) const;
  const Scenario& scenario() const { return scenario_; }
  /// About `count` boundary parameters spread evenly over S_i's boundary; on a footprint each
  /// edge gets its share by length, its first vertex included (corners are where a turning
  /// path often first catches a target).
  std::vector<double> BoundaryPositions(int i, int count) const;

 private:
  Scenario scenario_;
  Ends ends_ = Ends::kOpen;
  Pose start_;
  double rho_ = 1.0;
  double inset_ = 0.0;
  double depth_ = 0.0;
  double reference_ = 0.0;
  std::vector<Eigen::Vector2d> targets_;
  std::vector<double> radius_;                  // disk radius, 0 for the footprint
  std::vector<Eigen::Vector2d> polygon_;        // footprint vertices, counter-clockwise
  std::vector<double> cumulative_;              // perimeter fraction at each vertex, then 1
  Eigen::Vector2d centroid_ = Eigen::Vector2d::Zero();
  std::vector<bool> start_senses_;
};

}  // namespace sensepath::touring
