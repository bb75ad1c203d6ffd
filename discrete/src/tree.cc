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
      cos_dpsi_(std::cos(step_rad)),
      sin_dpsi_(std::sin(step_rad)),
      cos_half_(std::cos(step_rad / 2.0)),
      sin_half_(std::sin(step_rad / 2.0)),
      pruned_(shape == TreeShape::kPruned ||
              (shape == TreeShape::kAuto && step_rad < kPrunedBelowRad)) {}

Frame Frame::FromPose(const Pose& p) { return {p.x, p.y, std::cos(p.heading), std::sin(p.heading)}; }

Pose Frame::ToPose() const { return {x, y, WrapTwoPi(std::atan2(s, c))}; }

Frame TreeGeometry::Child(const Frame& f, Move m) const {
  switch (m) {
    case Move::kLeft: {
      // Chord at the mean heading psi + dpsi/2, then the heading turns by dpsi (§3.2.1).
      const double mc = f.c * cos_half_ - f.s * sin_half_, ms = f.s * cos_half_ + f.c * sin_half_;
      return {f.x + chord_ * mc, f.y + chord_ * ms, f.c * cos_dpsi_ - f.s * sin_dpsi_,
              f.s * cos_dpsi_ + f.c * sin_dpsi_};
    }
    case Move::kRight: {
      const double mc = f.c * cos_half_ + f.s * sin_half_, ms = f.s * cos_half_ - f.c * sin_half_;
      return {f.x + chord_ * mc, f.y + chord_ * ms, f.c * cos_dpsi_ + f.s * sin_dpsi_,
              f.s * cos_dpsi_ - f.c * sin_dpsi_};
    }
    default:
      return {f.x + ds_ * f.c, f.y + ds_ * f.s, f.c, f.s};
  }
}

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

TreeModel::TreeModel(const Scenario& scenario, double step_rad, TreeShape shape, SensingRule rule)
    : scenario_(&scenario),
      geometry_(scenario.vehicle.turn_radius, step_rad, shape),
      rule_(rule),
      all_(AllTargets(scenario.targets.size())),
      rectangle_(scenario.sensor.is_rectangle()),
      half_along_(scenario.sensor.is_rectangle() ? scenario.sensor.along_track() / 2.0 : 0.0),
      half_cross_(scenario.sensor.is_rectangle() ? scenario.sensor.cross_track() / 2.0 : 0.0) {
  for (const Eigen::Vector2d& t : scenario.targets) {
    tx_.push_back(t.x());
    ty_.push_back(t.y());
  }
}

TargetMask TreeModel::SenseAtFrame(const Frame& f, TargetMask mask) const {
  const size_t n = tx_.size();
  for (size_t i = 0; i < n; ++i) {
    const TargetMask bit = TargetMask{1} << i;
    if (mask & bit) continue;
    const double dx = tx_[i] - f.x, dy = ty_[i] - f.y;
    const double bx = f.c * dx + f.s * dy, by = -f.s * dx + f.c * dy;
    const bool inside = rectangle_ ? std::abs(bx) <= half_along_ && std::abs(by) <= half_cross_
                                   : scenario_->sensor.Contains({bx, by});
    if (inside) mask |= bit;
  }
  return mask;
}

NodeState TreeModel::Root() const {
  NodeState n;
  n.frame = Frame::FromPose(scenario_->start);
  n.sensed = SenseAtFrame(n.frame, 0);
  return n;
}

NodeState TreeModel::Step(const NodeState& n, Move m) const {
  NodeState c;
  c.frame = geometry_.Child(n.frame, m);
  c.sensed = rule_ == SensingRule::kAlong
                 ? SenseAlong(*scenario_, geometry_, n.frame.ToPose(), m, n.sensed)
                 : SenseAtFrame(c.frame, n.sensed);
  c.last = m;
  c.before = n.last;
  c.depth = n.depth + 1;
  return c;
}

Path MovesToPath(const TreeModel& model, const std::vector<Move>& moves) {
  Path path(model.scenario().start, model.geometry().turn_radius());
  for (Move m : moves) path.Append(ToSegmentKind(m), model.ds());
  return path;
}

}  // namespace sensepath::discrete
