#include "sensepath/core/path.h"

#include <cmath>
#include <sstream>

#include "sensepath/core/angle.h"

namespace sensepath {

Pose Advance(const Pose& from, SegmentKind kind, double length, double turn_radius) {
  if (kind == SegmentKind::kStraight) {
    return {from.x + length * std::cos(from.heading), from.y + length * std::sin(from.heading),
            from.heading};
  }
  // A turn of angle theta moves the vehicle along the chord 2 R sin(theta/2), pointed at the
  // mean heading (§3.2.1, Fig. 3.9: |chord| = sqrt(2 R^2 (1 - cos dpsi)) at psi +- dpsi/2).
  // The chord form keeps full precision for short steps.
  const double sign = kind == SegmentKind::kLeft ? 1.0 : -1.0;
  const double theta = length / turn_radius;
  const double chord = 2.0 * turn_radius * std::sin(theta / 2.0);
  const double mid = from.heading + sign * theta / 2.0;
  return {from.x + chord * std::cos(mid), from.y + chord * std::sin(mid),
          WrapTwoPi(from.heading + sign * theta)};
}

void Path::Append(SegmentKind kind, double length) {
  if (!(length > 0.0)) return;
  if (!segments_.empty() && segments_.back().kind == kind) {
    segments_.back().length += length;
  } else {
    segments_.push_back({kind, length});
  }
}

void Path::Append(const Path& other) {
  for (const Segment& s : other.segments_) Append(s.kind, s.length);
}

double Path::length() const {
  double total = 0.0;
  for (const Segment& s : segments_) total += s.length;
  return total;
}

Pose Path::end() const { return PoseAt(length()); }

Pose Path::PoseAt(double s) const {
  Pose pose = start_;
  if (s <= 0.0) return pose;
  for (const Segment& seg : segments_) {
    if (s <= seg.length) return Advance(pose, seg.kind, s, turn_radius_);
    pose = Advance(pose, seg.kind, seg.length, turn_radius_);
    s -= seg.length;
  }
  return pose;
}

std::vector<Pose> Path::Sample(double ds, std::vector<double>* arc_lengths) const {
  std::vector<Pose> poses{start_};
  if (arc_lengths) *arc_lengths = {0.0};
  Pose pose = start_;
  double s0 = 0.0;
  for (const Segment& seg : segments_) {
    const int n = std::max(1, static_cast<int>(std::ceil(seg.length / ds)));
    for (int i = 1; i <= n; ++i) {
      poses.push_back(Advance(pose, seg.kind, seg.length * i / n, turn_radius_));
      if (arc_lengths) arc_lengths->push_back(s0 + seg.length * i / n);
    }
    pose = poses.back();
    s0 += seg.length;
  }
  return poses;
}

std::vector<Pose> Path::Knots() const {
  std::vector<Pose> knots{start_};
  for (const Segment& seg : segments_)
    knots.push_back(Advance(knots.back(), seg.kind, seg.length, turn_radius_));
  return knots;
}

std::string Path::ToString() const {
  std::ostringstream out;
  out.precision(1);
  out << std::fixed;
  for (size_t i = 0; i < segments_.size(); ++i)
    out << (i ? " " : "") << static_cast<char>(segments_[i].kind) << segments_[i].length;
  return out.str();
}

}  // namespace sensepath
