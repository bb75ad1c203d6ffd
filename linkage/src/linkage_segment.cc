#include "sensepath/linkage/linkage_segment.h"

#include <cmath>
#include <limits>

#include "sensepath/core/angle.h"

namespace sensepath::linkage {

namespace {
Eigen::Vector2d Unit(double a) { return {std::cos(a), std::sin(a)}; }
Eigen::Vector2d LeftNormal(double a) { return {-std::sin(a), std::cos(a)}; }
}  // namespace

void LinkageSegment::AppendTo(Path& path) const {
  path.Append(phi1 < kPi ? SegmentKind::kLeft : SegmentKind::kRight, l1);
  path.Append(SegmentKind::kStraight, l2);
  path.Append(second_turn > 0 ? SegmentKind::kRight : SegmentKind::kLeft, l3);
  path.Append(SegmentKind::kStraight, l4);
}

std::optional<LinkageSegment> SolveLinkage(const Pose& start, const Eigen::Vector2d& target,
                                           double phi1, int second_turn, SensorPoint sensor,
                                           double r, bool lengthen) {
  LinkageSegment seg;
  seg.start = start;
  seg.phi1 = WrapTwoPi(phi1);
  seg.second_turn = second_turn >= 0 ? 1 : -1;
  seg.sensor = sensor;
  const double eps = seg.second_turn;

  // Link one: the first turn. Its chord, 2 R |sin phi1| long, points at psi0 + phi1.
  const double turn1 = seg.phi1 < kPi ? 2.0 * seg.phi1 : 4.0 * kPi - 2.0 * seg.phi1;
  seg.l1 = r * turn1;
  const double psi1 = start.heading + 2.0 * seg.phi1;
  const Eigen::Vector2d p1 =
      start.position() + 2.0 * r * std::abs(std::sin(seg.phi1)) * Unit(start.heading + seg.phi1);
  const Eigen::Vector2d u1 = Unit(psi1);

  // Link two: the second turn's centre, R to the side of the heading at P1 (plus l2).
  const double b = eps * r + sensor.offset;  // lateral arm of link three
  const double d_min2 = sensor.standoff * sensor.standoff + b * b;
  Eigen::Vector2d pc = p1 - eps * r * LeftNormal(psi1);
  const Eigen::Vector2d w = pc - target;
  if (w.squaredNorm() < d_min2) {
    if (!lengthen) return std::nullopt;
    // Smallest l2 >= 0 with |w + l2 u1| = d_min: the positive root of a quadratic whose
    // constant term |w|^2 - d_min^2 is negative, so it exists and is unique.
    const double uw = u1.dot(w);
    seg.l2 = -uw + std::sqrt(std::max(0.0, uw * uw - w.squaredNorm() + d_min2));
    seg.lengthened = seg.l2 > 0.0;
    pc += seg.l2 * u1;
  }

  // Link three: Pt - Pc = a u(psi3) + b n(psi3), a = l4 + s.
  const Eigen::Vector2d v = target - pc;
  const double a = std::sqrt(std::max(0.0, v.squaredNorm() - b * b));
  const double psi3 = std::atan2(v.y(), v.x()) - std::atan2(b, a);
  seg.l4 = std::max(0.0, a - sensor.standoff);
  // The second turn runs from psi1 to psi3, clockwise for a right turn.
  double turn3 = WrapTwoPi(eps * (psi1 - psi3));
  if (turn3 > kTwoPi - 1e-12) turn3 = 0.0;
  seg.l3 = r * turn3;
  const Eigen::Vector2d ps = target - sensor.standoff * Unit(psi3) - sensor.offset * LeftNormal(psi3);
  seg.end = {ps.x(), ps.y(), WrapTwoPi(psi3)};
  return seg;
}

LinkageSegment BestLinkage(const Pose& start, const Eigen::Vector2d& target, double phi1,
                           const std::vector<SensorPoint>& sensors, double r, BreakageFix fix) {
  std::optional<LinkageSegment> best;
  auto consider = [&](const std::optional<LinkageSegment>& s) {
    if (s && (!best || s->length() < best->length())) best = s;
  };
  for (const SensorPoint& sensor : sensors) {
    switch (fix) {
      case BreakageFix::kLengthen:
        for (int eps : {1, -1}) consider(SolveLinkage(start, target, phi1, eps, sensor, r, true));
        break;
      case BreakageFix::kOtherTurn: {
        std::optional<LinkageSegment> closed;
        for (int eps : {1, -1}) {
          auto s = SolveLinkage(start, target, phi1, eps, sensor, r, false);
          if (s && (!closed || s->length() < closed->length())) closed = s;
        }
        if (closed) {
          consider(closed);
        } else {
          for (int eps : {1, -1}) consider(SolveLinkage(start, target, phi1, eps, sensor, r, true));
        }
        break;
      }
    }
  }
  return *best;
}

}  // namespace sensepath::linkage
