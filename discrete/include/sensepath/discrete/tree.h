#pragma once
// The discrete-step path tree (thesis §3.2.1, Figs. 3.8-3.9): from every node the vehicle may
// turn left, turn right (both at the turn radius) or fly straight, each step of arc length dS,
// heading change dpsi = dS / R_t. With small steps the tree is pruned (§3.5.2, Fig. 3.18): after
// a turn the opposite turn is forbidden for two steps (the two-step look-back).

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
  Eigen::Vector2d ToBody(const Eigen::Vector2d& w) const {
    const double dx = w.x() - x, dy = w.y() - y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
};

/// Fixed-step geometry, with the trigonometry of the step computed once.
class TreeGeometry {
 public:
  TreeGeometry(double turn_radius, double step_rad, TreeShape shape);

  double turn_radius() const { return turn_radius_; }
  double dpsi() const { return dpsi_; }
  double ds() const { return ds_; }
  bool pruned() const { return pruned_; }

  /// Child pose (§3.2.1): a turn moves along the chord sqrt(2 R^2 (1 - cos dpsi)) at the mean
  /// heading psi +- dpsi/2; straight moves dS along psi.
  Pose Child(const Pose& p, Move m) const;
  /// The same child on a Frame: no trigonometry, only the precomputed step rotation.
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

/// Targets inside the footprint at `pose` (the rule of §3.1.3), or'ed into `mask`.
TargetMask SenseAt(const Scenario& scenario, const Pose& pose, TargetMask mask);
/// Targets sensed anywhere along the step from `from` by move `m` (rule kAlong), or'ed in.
TargetMask SenseAlong(const Scenario& scenario, const TreeGeometry& geometry, const Pose& from,
                      Move m, TargetMask mask);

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
/// one class, so they all search exactly the same tree.
class TreeModel {
 public:
  TreeModel(const Scenario& scenario, double step_rad, TreeShape shape, SensingRule rule);

  const Scenario& scenario() const { return *scenario_; }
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

 private:
  const Scenario* scenario_;
  TreeGeometry geometry_;
  SensingRule rule_;
  TargetMask all_;
  std::vector<double> tx_, ty_;
  bool rectangle_;
  double half_along_, half_cross_;
};

/// Replays `moves` from the root and returns the path (merged segments).
Path MovesToPath(const TreeModel& model, const std::vector<Move>& moves);

}  // namespace sensepath::discrete
