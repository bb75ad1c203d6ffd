#include "sensepath/dubins/attack_heading.h"

#include <cmath>
#include <limits>
#include <string>

#include "sensepath/core/angle.h"

namespace sensepath::dubins {

namespace {

constexpr double kSnap = 1e-9;  // an arc within this of a full turn is a rounding of zero

double Mod2Pi(double a) {
  double r = a - kTwoPi * std::floor(a / kTwoPi);
  if (r >= kTwoPi - kSnap || r < 0.0) r = 0.0;
  return r;
}

double AngleOf(double x, double y) { return std::atan2(y, x); }

// Complex product helpers on (x, y) pairs.
struct V2 {
  double x, y;
};
V2 Mul(V2 a, V2 b) { return {a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x}; }

void Consider(RelaxedPath& best, double& best_len, SegmentKind k0, double t0, SegmentKind k1,
              double t1, double heading) {
  const double len = t0 + t1;
  if (len < best_len) {
    best_len = len;
    best.kinds = {k0, k1};
    best.t = {t0, t1};
    best.heading = WrapTwoPi(heading);
  }
}

}  // namespace

Path RelaxedPath::ToPath(const Pose& start) const {
  Path path(start, rho);
  path.Append(kinds[0], t[0] * rho);
  path.Append(kinds[1], t[1] * rho);
  return path;
}

std::string RelaxedPath::word() const {
  std::string w = "CC";
  w[0] = static_cast<char>(kinds[0]);
  w[1] = static_cast<char>(kinds[1]);
  return w;
}

RelaxedPath ShortestToPoint(const DubinsEndpoint& from, const Eigen::Vector2d& target,
                            double rho) {
  // Units of rho, start at the origin. Left centre (-s, c), right centre (s, -c).
  const double X = (target.x() - from.x) / rho, Y = (target.y() - from.y) / rho;
  const double c = from.c, s = from.s, h0 = from.heading;
  const V2 left{-s, c}, right{s, -c};
  RelaxedPath best;
  best.rho = rho;
  double best_len = std::numeric_limits<double>::infinity();

  // LS: T = C_L + e (p - i) for the straight's direction e, so e = (T - C_L)(p + i) / r^2.
  {
    const V2 d{X - left.x, Y - left.y};
    const double r2 = d.x * d.x + d.y * d.y;
    if (r2 >= 1.0 - 1e-12) {
      const double p = std::sqrt(std::max(0.0, r2 - 1.0));
      const V2 e = Mul(d, {p, 1.0});
      const double psi = AngleOf(e.x, e.y);
      Consider(best, best_len, SegmentKind::kLeft, Mod2Pi(psi - h0), SegmentKind::kStraight, p,
               psi);
    }
  }
  // RS: T = C_R + e (p + i), e = (T - C_R)(p - i) / r^2.
  {
    const V2 d{X - right.x, Y - right.y};
    const double r2 = d.x * d.x + d.y * d.y;
    if (r2 >= 1.0 - 1e-12) {
      const double p = std::sqrt(std::max(0.0, r2 - 1.0));
      const V2 e = Mul(d, {p, -1.0});
      const double psi = AngleOf(e.x, e.y);
      Consider(best, best_len, SegmentKind::kRight, Mod2Pi(h0 - psi), SegmentKind::kStraight, p,
               psi);
    }
  }
  // RL: after a right turn of a the left centre is C_R + 2 e(phi), phi = h0 - a + pi/2; it must
  // be 1 from T: phi = angle(T - C_R) +- gamma, cos gamma = (r^2 + 3) / (4 r), 1 <= r <= 3.
  // LR mirrors it: C_L + 2 e(phi), phi = h0 + a - pi/2.
  for (int side = 0; side < 2; ++side) {
    const bool rl = side == 0;
    const V2 first = rl ? right : left;
    const V2 d{X - first.x, Y - first.y};
    const double r = std::hypot(d.x, d.y);
    if (r < 1.0 - 1e-12 || r > 3.0 + 1e-12) continue;
    const double cg = std::clamp((r * r + 3.0) / (4.0 * r), -1.0, 1.0);
    const double gamma = std::acos(cg);
    const double base = AngleOf(d.x, d.y);
    for (double sign : {1.0, -1.0}) {
      const double phi = base + sign * gamma;
      const V2 centre{first.x + 2.0 * std::cos(phi), first.y + 2.0 * std::sin(phi)};
      // Junction J is the midpoint of the two centres: seen from the second centre it is at
      // angle phi + pi; the target is at angle(T - centre).
      const double at_target = AngleOf(X - centre.x, Y - centre.y);
      if (rl) {
        const double a = Mod2Pi(h0 + 0.5 * kPi - phi);
        const double b = Mod2Pi(at_target - (phi + kPi));  // counter-clockwise on the left circle
        Consider(best, best_len, SegmentKind::kRight, a, SegmentKind::kLeft, b,
                 at_target + 0.5 * kPi);
      } else {
        const double a = Mod2Pi(phi + 0.5 * kPi - h0);
        const double b = Mod2Pi((phi + kPi) - at_target);  // clockwise on the right circle
        Consider(best, best_len, SegmentKind::kLeft, a, SegmentKind::kRight, b,
                 at_target - 0.5 * kPi);
      }
    }
  }
  return best;
}

RelaxedPath ShortestToPoint(const Pose& from, const Eigen::Vector2d& target, double rho) {
  return ShortestToPoint(DubinsEndpoint(from), target, rho);
}

double OptimalAttackHeading(const Pose& from, const Eigen::Vector2d& target, double rho) {
  return ShortestToPoint(from, target, rho).heading;
}

}  // namespace sensepath::dubins
