#pragma once
// The discrete-step path tree (thesis §3.2.1, Figs. 3.8-3.9): from every node the vehicle may
// turn left, turn right (both at the turn radius) or fly straight, each step of arc length dS,
// heading change dpsi = dS / R_t. With small steps the tree is pruned (§3.5.2, Fig. 3.18): after
// a turn the opposite turn is forbidden for two steps (the two-step look-back).
//
// Every search runs in the start pose's frame with the turn radius as the unit of length: the
// start at the origin heading +x, R_t = 1, and mirrored (y -> -y, left and right swapped) when
// the first target off the heading line lies to the right. A scenario that is scaled, moved,
// rotated or mirrored therefore gives the same search, the same seeded draws and the same
// (mirrored) path; TreeModel::ToPath maps the moves back to the scenario's frame.

#include <cstdint>
#include <string>
#include <vector>

#include "sensepath/core/path.h"
#include "sensepath/core/scenario.h"

namespace sensepath::discrete {

/// Children in the order the thesis listing creates them (left, right, straight).
enum class Move : uint8_t { kLeft = 0, kRight = 1, kStraight = 2, kNone = 3 };

enum class TreeShape { kAuto, kPruned, kFull };
enum class SensingRule {
  kNodes,  ///< the thesis's rule: a target counts only when inside the footprint at a node
  kAlong,  ///< the remedy of §3.5.2: sensing along every step of the continuous path
};

/// Below this heading change the pruned tree is used (§4.1.1: the full tree from 0.47 rad up;
/// the listing's STEP_TRANS = 800 ft at R_t = 1700 ft).
inline constexpr double kPrunedBelowRad = 800.0 / 1700.0;
/// The largest heading change per step a tree is built with: a quarter turn. Beyond it a turn
/// step jumps most of a turn circle's diameter, the tree cannot follow a target it passes and
/// the greedy seed path of the searches circles without sensing (§3.1.4), so a search would
/// only exhaust its budget.
inline constexpr double kMaxStepRad = 1.5707963267948966;

TreeShape TreeShapeFromString(const std::string& name);        // "auto" | "pruned" | "full"
SensingRule SensingRuleFromString(const std::string& name);    // "nodes" | "along"
SegmentKind ToSegmentKind(Move m);

/// A node's pose with its heading held as cosine and sine, so that stepping to a child and
/// testing the footprint need no trigonometry (the step's rotation is computed once).
struct Frame {
  double x = 0.0, y = 0.0, c = 1.0, s = 0.0;

  static Frame FromPose(const Pose& p);
  Pose ToPose() const;
  /// World point -> body frame (§3.1.3: x along track, y to the left).
  Eigen::Vector2d ToBody(const Eigen::Vector2d& w) const { return RotateToBody(c, s, w.x() - x, w.y() - y); }
};

/// Fixed-step geometry, with the trigonometry of the step computed once.
class TreeGeometry {
 public:
  TreeGeometry(double turn_radius, double step_rad, TreeShape shape);

  double turn_radius() const { return turn_radius_; }
  double dpsi() const { return dpsi_; }
  double ds() const { return ds_; }
  bool pruned() const { return pruned_; }

  /// Child of the node at `f` (§3.2.1): a turn moves along the chord sqrt(2 R^2 (1 - cos dpsi))
  /// at the mean heading psi +- dpsi/2; straight moves dS along psi. No trigonometry, only the
  /// precomputed step rotation.
  Frame Child(const Frame& f, Move m) const;

  /// Whether `m` may follow a node reached by `last`, whose parent was reached by `before`
  /// (kNone at the root). In the pruned tree a right turn never follows a left within two
  /// steps, nor a left a right.
  bool Allowed(Move m, Move last, Move before) const {
    if (!pruned_) return true;
    if (m == Move::kRight) return last != Move::kLeft && before != Move::kLeft;
    if (m == Move::kLeft) return last != Move::kRight && before != Move::kRight;
    return true;
  }

 private:
  double turn_radius_, dpsi_, ds_, chord_;
  double cos_dpsi_, sin_dpsi_, cos_half_, sin_half_;
  bool pruned_;
};

/// Bit i set when target i is sensed. Scenarios hold at most 64 targets.
using TargetMask = uint64_t;

inline TargetMask AllTargets(size_t n) { return n >= 64 ? ~TargetMask{0} : (TargetMask{1} << n) - 1; }


/// The state a node of the tree carries: where it is, the two moves that led to it (for the
/// look-back) and which targets have been sensed on the way (§3.5.3).
struct NodeState {
  Frame frame;
  TargetMask sensed = 0;
  Move last = Move::kNone;
  Move before = Move::kNone;
  int depth = 0;
};

/// The path tree of one scenario: its geometry plus the sensing rule. Every discrete searcher
/// (greedy walks, random branching, LRTA*, the exact search) steps through the tree with this
/// one class, so they all search exactly the same tree. The tree lives in the search frame
/// (see the top of this file): scenario(), frames, distances and ds() are in turn radii there.
class TreeModel {
 public:
  /// Throws InputError when step_rad is not in (0, kMaxStepRad].
  TreeModel(const Scenario& scenario, double step_rad, TreeShape shape, SensingRule rule);

  /// The scenario in the search frame: start at the origin heading +x, turn radius 1.
  const Scenario& scenario() const { return local_; }
  /// Whether the search frame is the mirror image of the scenario's.
  bool mirrored() const { return mirrored_; }
  const TreeGeometry& geometry() const { return geometry_; }
  SensingRule rule() const { return rule_; }
  TargetMask all() const { return all_; }
  int target_count() const { return static_cast<int>(tx_.size()); }
  double ds() const { return geometry_.ds(); }

  /// The root: the start pose, sensing there included (the listing senses at the root too).
  NodeState Root() const;
  bool Allowed(const NodeState& n, Move m) const { return geometry_.Allowed(m, n.last, n.before); }
  /// Child of `n` by move `m` (the caller checks Allowed), with its sensed set.
  NodeState Step(const NodeState& n, Move m) const;
  /// Targets inside the footprint at `f`, or'ed into `mask` (the rule of §3.1.3).
  TargetMask SenseAtFrame(const Frame& f, TargetMask mask) const;
  /// Replays `moves` from the root and returns the path in the scenario's own frame and unit
  /// (merged segments).
  Path ToPath(const std::vector<Move>& moves) const;

 private:
  /// Targets sensed anywhere along the step from `from` by move `m` (rule kAlong), or'ed in.
  TargetMask SenseAlong(const Frame& from, Move m, TargetMask mask) const;

  Pose start_;            ///< the scenario's own start pose
  double turn_radius_;    ///< the scenario's own turn radius
  bool mirrored_;
  Scenario local_;
  TreeGeometry geometry_;
  SensingRule rule_;
  TargetMask all_;
  std::vector<double> tx_, ty_;
  bool rectangle_;
  double half_along_, half_cross_;
};

}  // namespace sensepath::discrete
