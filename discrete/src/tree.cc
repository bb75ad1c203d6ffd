#include "sensepath/discrete/tree.h"

#include <cmath>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/core/sense.h"

namespace sensepath::discrete {

TreeShape TreeShapeFromString(const std::string& name) {
  if (name == "auto") return TreeShape::kAuto;
  if (name == "pruned") return TreeShape::kPruned;
  if (name == "full") return TreeShape::kFull;
  throw InputError("tree must be auto, pruned or full, not '" + name + "'");
}

SensingRule SensingRuleFromString(const std::string& name) {
  if (name == "nodes") return SensingRule::kNodes;
  if (name == "along") return SensingRule::kAlong;
  throw InputError("sensing must be nodes or along, not '" + name + "'");
}

SegmentKind ToSegmentKind(Move m) {
  switch (m) {
    case Move::kLeft: return SegmentKind::kLeft;
    case Move::kRight: return SegmentKind::kRight;
    default: return SegmentKind::kStraight;
  }
}

TreeGeometry::TreeGeometry(double turn_radius, double step_rad, TreeShape shape)
    : turn_radius_(turn_radius),
      dpsi_(step_rad),
      ds_(step_rad * turn_radius),
      chord_(2.0 * turn_radius * std::sin(step_rad / 2.0)),
      pruned_(shape == TreeShape::kPruned ||
              (shape == TreeShape::kAuto && step_rad < kPrunedBelowRad)) {}

Pose TreeGeometry::Child(const Pose& p, Move m) const {
  switch (m) {
    case Move::kLeft: {
      const double mid = p.heading + dpsi_ / 2.0;
      return {p.x + chord_ * std::cos(mid), p.y + chord_ * std::sin(mid), WrapTwoPi(p.heading + dpsi_)};
    }
    case Move::kRight: {
      const double mid = p.heading - dpsi_ / 2.0;
      return {p.x + chord_ * std::cos(mid), p.y + chord_ * std::sin(mid), WrapTwoPi(p.heading - dpsi_)};
    }
    default:
      return {p.x + ds_ * std::cos(p.heading), p.y + ds_ * std::sin(p.heading), p.heading};
  }
}

TargetMask SenseAt(const Scenario& scenario, const Pose& pose, TargetMask mask) {
  for (size_t i = 0; i < scenario.targets.size(); ++i) {
    const TargetMask bit = TargetMask{1} << i;
    if (!(mask & bit) && scenario.sensor.Contains(pose.ToBody(scenario.targets[i]))) mask |= bit;
  }
  return mask;
}

TargetMask SenseAlong(const Scenario& scenario, const TreeGeometry& g, const Pose& from, Move m,
                      TargetMask mask) {
  for (size_t i = 0; i < scenario.targets.size(); ++i) {
    const TargetMask bit = TargetMask{1} << i;
    if (!(mask & bit) && FirstSensing(from, ToSegmentKind(m), g.ds(), g.turn_radius(),
                                      scenario.sensor, scenario.targets[i], 0.0))
      mask |= bit;
  }
  return mask;
}

}  // namespace sensepath::discrete
