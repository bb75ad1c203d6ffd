#include "sensepath/linkage/linkage_segment.h"

#include <cmath>
#include <limits>
#include <unsupported/Eigen/AutoDiff>

#include "sensepath/core/angle.h"

namespace sensepath::linkage {

namespace {

// The geometry of one linkage in any scalar type: double, or a forward-mode dual number for the
// derivatives (DifferentiateLinkage). Branches follow the values, so both take the same ones.
template <class T>
struct Geometry {
  T l1, l2, l3, l4;
  T x, y, heading;  // Ps
  bool lengthened = false;
};

// A value and its derivatives in (start x, start y, start heading, phi1, offset).
using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 5, 1>>;

double Value(double v) { return v; }
double Value(const Dual& v) { return v.value(); }
// Wrapping shifts by whole turns: the derivative is that of the unwrapped angle.
double Wrap(double a) { return WrapTwoPi(a); }
Dual Wrap(const Dual& a) { return Dual(WrapTwoPi(a.value()), a.derivatives()); }
template <class T>
T Max0(const T& v) { return Value(v) > 0.0 ? v : T(0.0); }
// v as a constant: its value, no derivatives.
double Constant(double v) { return v; }
Dual Constant(const Dual& v) { return Dual(v.value()); }

template <class T>
std::optional<Geometry<T>> Solve(const T& x0, const T& y0, const T& h0, const T& phi1_in,
                                 int eps, double standoff, const T& offset, double r,
                                 const Eigen::Vector2d& target, bool lengthen) {
  using std::abs, std::atan2, std::cos, std::sin, std::sqrt;
  Geometry<T> g;
  const T phi1 = Wrap(phi1_in);
  // Link one: the first turn. Its chord, 2 R |sin phi1| long, points at psi0 + phi1.
  const T turn1 = Value(phi1) < kPi ? T(2.0 * phi1) : T(4.0 * kPi - 2.0 * phi1);
  g.l1 = r * turn1;
  const T psi1 = h0 + 2.0 * phi1;
  const T chord = 2.0 * r * abs(sin(phi1));
  const T chord_angle = h0 + phi1;
  const T p1x = x0 + chord * cos(chord_angle), p1y = y0 + chord * sin(chord_angle);
  const T u1x = cos(psi1), u1y = sin(psi1);

  // Link two: the second turn's centre, R to the side of the heading at P1 (plus l2).
  const T b = eps * r + offset;  // lateral arm of link three
  const T d_min2 = standoff * standoff + b * b;
  T pcx = p1x - eps * r * -sin(psi1), pcy = p1y - eps * r * cos(psi1);
  const T wx = pcx - target.x(), wy = pcy - target.y();
  const T w2 = wx * wx + wy * wy;
  g.l2 = T(0.0);
  const bool broken = Value(w2) < Value(d_min2);
  if (broken) {
    if (!lengthen) return std::nullopt;
    // Smallest l2 >= 0 with |w + l2 u1| = d_min: the positive root of a quadratic whose
    // constant term |w|^2 - d_min^2 is negative, so it exists and is unique.
    const T uw = u1x * wx + u1y * wy;
    g.l2 = -uw + sqrt(Max0(T(uw * uw - w2 + d_min2)));
    g.lengthened = Value(g.l2) > 0.0;
    pcx += g.l2 * u1x;
    pcy += g.l2 * u1y;
  }

  // Link three: Pt - Pc = a u(psi3) + b n(psi3), a = l4 + s.
  const T vx = target.x() - pcx, vy = target.y() - pcy;
  T a = sqrt(Max0(T(vx * vx + vy * vy - b * b)));
  // Lengthened, |Pt - Pc| = d_min whatever the variables, so a = s up to rounding, which the
  // square root's derivative would magnify without bound at s = 0.
  if (broken) a = Constant(a);
  const T psi3 = atan2(vy, vx) - atan2(b, a);
  g.l4 = Max0(T(a - standoff));
  // The second turn runs from psi1 to psi3, clockwise for a right turn.
  T turn3 = Wrap(T(eps * (psi1 - psi3)));
  if (Value(turn3) > kTwoPi - 1e-12) turn3 = T(0.0);
  g.l3 = r * turn3;
  const T c3 = cos(psi3), s3 = sin(psi3);
  g.x = target.x() - standoff * c3 - offset * -s3;
  g.y = target.y() - standoff * s3 - offset * c3;
  g.heading = Wrap(psi3);
  return g;
}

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
  const std::optional<Geometry<double>> g =
      Solve<double>(start.x, start.y, start.heading, seg.phi1, seg.second_turn, sensor.standoff,
                    sensor.offset, r, target, lengthen);
  if (!g) return std::nullopt;
  seg.l1 = g->l1;
  seg.l2 = g->l2;
  seg.l3 = g->l3;
  seg.l4 = g->l4;
  seg.lengthened = g->lengthened;
  seg.end = {g->x, g->y, g->heading};
  return seg;
}

LinkageDerivatives DifferentiateLinkage(const LinkageSegment& seg, const Eigen::Vector2d& target,
                                        double r) {
  auto var = [](double v, int i) { return Dual(v, Eigen::Matrix<double, 5, 1>::Unit(i)); };
  // Lengthening allowed: the segment's own values take the branch they took when it was built.
  const std::optional<Geometry<Dual>> g =
      Solve<Dual>(var(seg.start.x, 0), var(seg.start.y, 1), var(seg.start.heading, 2),
                  var(seg.phi1, 3), seg.second_turn, seg.sensor.standoff, var(seg.sensor.offset, 4),
                  r, target, true);
  LinkageDerivatives d;
  const Eigen::Matrix<double, 5, 1> length =
      g->l1.derivatives() + g->l2.derivatives() + g->l3.derivatives() + g->l4.derivatives();
  for (int i = 0; i < 5; ++i) {
    d.length[i] = length[i];
    d.x[i] = g->x.derivatives()[i];
    d.y[i] = g->y.derivatives()[i];
    d.heading[i] = g->heading.derivatives()[i];
  }
  return d;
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
