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

namespace {

// The scenario in the search frame (see tree.h): the start at the origin heading +x, lengths
// in turn radii, mirrored when the first target off the heading line lies to the right (within
// 1e-9 R_t, far above the rounding of the transform). The sensor is mirrored with the world,
// so the two problems are the same problem; symmetric sensors (the thesis's) are unchanged.
Scenario SearchFrame(const Scenario& s, bool* mirrored) {
  const double inv = 1.0 / s.vehicle.turn_radius;
  const double c = std::cos(s.start.heading), sn = std::sin(s.start.heading);
  std::vector<Eigen::Vector2d> body;
  for (const Eigen::Vector2d& t : s.targets)
    body.push_back(RotateToBody(c, sn, t.x() - s.start.x, t.y() - s.start.y) * inv);
  *mirrored = false;
  for (const Eigen::Vector2d& b : body)
    if (std::abs(b.y()) > 1e-9) {
      *mirrored = b.y() < 0;
      break;
    }
  const double flip = *mirrored ? -1.0 : 1.0;
  Scenario local = s;
  local.start = Pose{};
  local.vehicle.turn_radius = 1.0;
  local.vehicle.speed = s.vehicle.speed * inv;
  local.targets.clear();
  for (const Eigen::Vector2d& b : body) local.targets.push_back({b.x(), flip * b.y()});
  for (double& r : local.regions) r *= inv;
  const Footprint& f = s.sensor;
  if (f.is_disk()) {
    local.sensor = Footprint::Disk(f.radius() * inv);
  } else if (f.is_rectangle()) {
    local.sensor = Footprint::Rectangle(f.along_track() * inv, f.cross_track() * inv);
  } else {
    std::vector<Eigen::Vector2d> v;
    for (const Eigen::Vector2d& p : f.vertices()) v.push_back({p.x() * inv, flip * p.y() * inv});
    local.sensor = Footprint::Polygon(std::move(v));
  }
  return local;
}

Move Mirror(Move m) {
  return m == Move::kLeft ? Move::kRight : m == Move::kRight ? Move::kLeft : m;
}

}  // namespace

TargetMask TreeModel::SenseAlong(const Frame& from, Move m, TargetMask mask) const {
  const Pose pose = from.ToPose();
  for (size_t i = 0; i < local_.targets.size(); ++i) {
    const TargetMask bit = TargetMask{1} << i;
    if (!(mask & bit) && FirstSensing(pose, ToSegmentKind(m), geometry_.ds(), 1.0, local_.sensor,
                                      local_.targets[i], 0.0))
      mask |= bit;
  }
  return mask;
}

TreeModel::TreeModel(const Scenario& scenario, double step_rad, TreeShape shape, SensingRule rule)
    : start_(scenario.start),
      turn_radius_(scenario.vehicle.turn_radius),
      local_(SearchFrame(scenario, &mirrored_)),
      geometry_(1.0, step_rad, shape),
      rule_(rule),
      all_(AllTargets(scenario.targets.size())),
      rectangle_(local_.sensor.is_rectangle()),
      half_along_(local_.sensor.is_rectangle() ? local_.sensor.along_track() / 2.0 : 0.0),
      half_cross_(local_.sensor.is_rectangle() ? local_.sensor.cross_track() / 2.0 : 0.0) {
  if (!(step_rad > 0.0 && step_rad <= kMaxStepRad))
    throw InputError("step must be in (0, " + std::to_string(kMaxStepRad) +
                     "] rad (at most a quarter turn) for the discrete-step tree, not " +
                     std::to_string(step_rad));
  for (const Eigen::Vector2d& t : local_.targets) {
    tx_.push_back(t.x());
    ty_.push_back(t.y());
  }
}

TargetMask TreeModel::SenseAtFrame(const Frame& f, TargetMask mask) const {
  const size_t n = tx_.size();
  for (size_t i = 0; i < n; ++i) {
    const TargetMask bit = TargetMask{1} << i;
    if (mask & bit) continue;
    const Eigen::Vector2d b = RotateToBody(f.c, f.s, tx_[i] - f.x, ty_[i] - f.y);
    const bool inside = rectangle_ ? std::abs(b.x()) <= half_along_ && std::abs(b.y()) <= half_cross_
                                   : local_.sensor.Contains(b);
    if (inside) mask |= bit;
  }
  return mask;
}

NodeState TreeModel::Root() const {
  NodeState n;
  n.frame = Frame{};
  n.sensed = SenseAtFrame(n.frame, 0);
  return n;
}

NodeState TreeModel::Step(const NodeState& n, Move m) const {
  NodeState c;
  c.frame = geometry_.Child(n.frame, m);
  c.sensed = rule_ == SensingRule::kAlong
                 ? SenseAlong(n.frame, m, n.sensed)
                 : SenseAtFrame(c.frame, n.sensed);
  c.last = m;
  c.before = n.last;
  c.depth = n.depth + 1;
  return c;
}

Path TreeModel::ToPath(const std::vector<Move>& moves) const {
  Path path(start_, turn_radius_);
  const double ds = geometry_.ds() * turn_radius_;
  for (Move m : moves) path.Append(ToSegmentKind(mirrored_ ? Mirror(m) : m), ds);
  return path;
}

}  // namespace sensepath::discrete
