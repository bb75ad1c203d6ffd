#pragma once
// The discrete-step path tree (thesis §3.2.1, Figs. 3.8-3.9): from every node the vehicle may
// turn left, turn right (both at the turn radius) or fly straight, each step of arc length dS,
// heading change dpsi = dS / R_t. With small steps the tree is pruned (§3.5.2, Fig. 3.18): after
// a turn the opposite turn is forbidden for two steps (the two-step look-back).

#include <cstdint>
#include <string>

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

}  // namespace sensepath::discrete
