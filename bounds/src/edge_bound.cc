#include "sensepath/bounds/edge_bound.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "sensepath/core/angle.h"
#include "sensepath/dubins/dubins_path.h"

namespace sensepath::bounds {

void EdgeBoundOptions::Declare(OptionSet& set) {
  set.Add("edge_tolerance_rt", &tolerance_rt,
          "an edge's branch and bound stops within this of its best path (turning radii)", 0.0,
          10.0);
  set.Add("edge_max_splits", &max_splits, "box splits per edge bound at most", 0, 1000000);
}

bool EdgeBoundOptions::IsValid(std::string* error) const {
  if (!(tolerance_rt >= 0.0)) {
    if (error) *error = "edge_tolerance_rt must be >= 0";
    return false;
  }
  return true;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Widening of every angle interval (radians) before a least value of mod 2 pi is taken, and of
// every disk (relative to rho and the distances), so rounding never lifts a bound (header, 3).
constexpr double kAngleSlack = 1e-9;
constexpr double kRelativeSlack = 1e-12;

Eigen::Vector2d Normal(double heading) { return {-std::sin(heading), std::cos(heading)}; }

struct Disk {
  Eigen::Vector2d c;
  double r;
};

// The disk holding n(theta) for theta in [lo, lo + width] (header, 3).
Disk NormalDisk(double lo, double width) {
  const double h = 0.5 * width;
  if (h > 0.5 * kPi) return {Eigen::Vector2d::Zero(), 1.0};
  return {std::cos(h) * Normal(lo + h), std::sin(h)};
}

// The least value of mod_2pi(x) over x in [lo, hi].
double ModLow(double lo, double hi) {
  lo -= kAngleSlack;
  hi += kAngleSlack;
  if (hi - lo >= kTwoPi) return 0.0;
  const double k = std::ceil(lo / kTwoPi) * kTwoPi;
  if (k <= hi) return 0.0;
  return lo - std::floor(lo / kTwoPi) * kTwoPi;
}

struct Interval {
  double lo, hi;
};

// A box of the search: displacement disk and the two heading intervals.
struct Box {
  Disk d;
  Interval a;  // start heading
  Interval b;  // end heading
  double lb = 0.0;
};

// |w| and angle(w) over w in `disk`; `full` when the direction is unconstrained.
struct Polar {
  double norm_lo, norm_hi;
  Interval angle;
  bool full;
};

Polar ToPolar(const Disk& disk, double rho) {
  const double n = disk.c.norm();
  const double r = disk.r + kRelativeSlack * (n + rho);
  Polar p;
  p.norm_lo = std::max(0.0, n - r);
  p.norm_hi = n + r;
  p.full = r >= n;
  if (!p.full) {
    const double ang = std::atan2(disk.c.y(), disk.c.x());
    const double spread = std::asin(r / n);
    p.angle = {ang - spread, ang + spread};
  } else {
    p.angle = {0.0, kTwoPi};
  }
  return p;
}

// The disk of w = d + s0 rho n(theta0) + s1 rho n(theta1).
Disk CentreVector(const Box& box, double rho, double s0, double s1, const Disk& n0,
                  const Disk& n1) {
  return {box.d.c + s0 * rho * n0.c + s1 * rho * n1.c, box.d.r + rho * (n0.r + n1.r)};
}

double SameSide(const Polar& w, const Box& box, double rho, bool left) {
  // Turns: left mod(psi - theta0) + mod(theta1 - psi); right the negatives; their sum is at least
  // mod(+-(theta1 - theta0)).
  const Interval& a = box.a;
  const Interval& b = box.b;
  const double total = left ? ModLow(b.lo - a.hi, b.hi - a.lo) : ModLow(a.lo - b.hi, a.hi - b.lo);
  double turns = 0.0;
  if (!w.full) {
    const Interval& p = w.angle;
    turns = left ? ModLow(p.lo - a.hi, p.hi - a.lo) + ModLow(b.lo - p.hi, b.hi - p.lo)
                 : ModLow(a.lo - p.hi, a.hi - p.lo) + ModLow(p.lo - b.hi, p.hi - b.lo);
  }
  return w.norm_lo + rho * std::max(turns, total);
}

double Mixed(const Polar& w, const Box& box, double rho, bool left_first) {
  if (w.norm_hi < 2.0 * rho) return kInf;
  const double dlo = std::max(w.norm_lo, 2.0 * rho);
  const double straight = std::sqrt(std::max(0.0, dlo * dlo - 4.0 * rho * rho));
  if (w.full) return straight;
  // s = asin(2 rho / |w|) <= s_hi; the straight is 2 rho cot(s), and each turn is mod(x + s)
  // with x = angle(w) - a, angle(w) - b (LSR: psi = angle(w) + s, turns mod(psi - a),
  // mod(psi - b)) or a - angle(w), b - angle(w) (RSL: psi = angle(w) - s, turns mod(a - psi),
  // mod(b - psi)). For fixed x, 2 cot(s) + mod(x1 + s) + mod(x2 + s) has slope at most
  // 2 - 2 / sin^2(s) <= 0 and jumps only down, so it is least at s = s_hi (|w| least): straight
  // and turns are bounded together there (near |w| = 2 rho the straight shrinks as fast as the
  // turns grow).
  const double s_hi = std::asin(std::min(1.0, 2.0 * rho / dlo));
  const auto turn = [s_hi](double xlo, double xhi) { return ModLow(xlo + s_hi, xhi + s_hi); };
  const Interval& a = box.a;
  const Interval& b = box.b;
  const Interval& p = w.angle;
  if (left_first)  // LSR
    return straight + rho * (turn(p.lo - a.hi, p.hi - a.lo) + turn(p.lo - b.hi, p.hi - b.lo));
  return straight + rho * (turn(a.lo - p.hi, a.hi - p.lo) + turn(b.lo - p.hi, b.hi - p.lo));  // RSL
}

double ThreeTurns(const Polar& w, const Box& box, double rho, bool right_outer) {
  if (w.norm_lo > 4.0 * rho) return kInf;
  const double dhi = std::min(w.norm_hi, 4.0 * rho);
  const Interval e{std::acos(std::min(1.0, dhi / (4.0 * rho))),
                   std::acos(std::min(1.0, w.norm_lo / (4.0 * rho)))};
  const Interval& a = box.a;
  const Interval& b = box.b;
  // The middle arc is RLR's mod(pi - 2 sigma eps), LRL's mod(pi + 2 sigma eps). A shortest path's
  // middle arc is longer than pi and shorter than 2 pi (Dubins 1957), so only the side that makes
  // it pi + 2 eps counts, and its length is pi + 2 eps itself, not reduced mod 2 pi (eps = pi/2,
  // coincident outer circles, is a full loop that one arc beats): the other paths are never
  // shorter than some path of the six words.
  const double sigma = right_outer ? -1.0 : 1.0;
  const double middle = std::max(0.0, kPi + 2.0 * e.lo - kAngleSlack);
  if (w.full) return rho * middle;
  // a12 = angle(w) + sigma eps, a23 = angle(w) - sigma eps.
  const Interval plus{w.angle.lo + e.lo, w.angle.hi + e.hi};
  const Interval minus{w.angle.lo - e.hi, w.angle.hi - e.lo};
  const Interval& a12 = sigma > 0 ? plus : minus;
  const Interval& a23 = sigma > 0 ? minus : plus;
  double ends;
  if (right_outer) {  // RLR: psi1 = a12 - pi/2, t = mod(a - psi1); psi3 = a23 + pi/2, q = mod(psi3 - b)
    const Interval p1{a12.lo - 0.5 * kPi, a12.hi - 0.5 * kPi};
    const Interval p3{a23.lo + 0.5 * kPi, a23.hi + 0.5 * kPi};
    ends = ModLow(a.lo - p1.hi, a.hi - p1.lo) + ModLow(p3.lo - b.hi, p3.hi - b.lo);
  } else {  // LRL: psi1 = a12 + pi/2, t = mod(psi1 - a); psi3 = a23 - pi/2, q = mod(b - psi3)
    const Interval p1{a12.lo + 0.5 * kPi, a12.hi + 0.5 * kPi};
    const Interval p3{a23.lo - 0.5 * kPi, a23.hi - 0.5 * kPi};
    ends = ModLow(p1.lo - a.hi, p1.hi - a.lo) + ModLow(b.lo - p3.hi, b.hi - p3.lo);
  }
  return rho * (middle + ends);
}

// Where w lies by the cells' own circle disks (header, 6), for the four pairs of sides.
struct CircleVectors {
  Disk lsl, rsr, lsr, rsl;
};

// w known to lie in both `x` and `y`: the tighter norm limits and the intersection of the
// direction intervals. Each interval is shorter than pi (a disk that misses the origin is seen
// within asin(r / n) < pi / 2 of its direction), so with y's moved by a multiple of 2 pi to
// within pi of x's, angle(w)'s value in x's interval is in y's too (any other representative
// would be 2 pi or more away, farther than pi / 2 + pi + pi / 2). Both being supersets, the
// intersection is never empty but for rounding, when x alone is kept.
Polar Meet(const Polar& x, const Polar& y) {
  if (y.full) return x;
  Polar p = x;
  p.norm_lo = std::max(x.norm_lo, y.norm_lo);
  p.norm_hi = std::min(x.norm_hi, y.norm_hi);
  if (p.norm_lo > p.norm_hi) return x;
  if (x.full) {
    p.full = false;
    p.angle = y.angle;
    return p;
  }
  const double shift =
      kTwoPi * std::round((0.5 * (x.angle.lo + x.angle.hi) - 0.5 * (y.angle.lo + y.angle.hi)) / kTwoPi);
  p.angle = {std::max(x.angle.lo, y.angle.lo + shift), std::min(x.angle.hi, y.angle.hi + shift)};
  if (p.angle.lo > p.angle.hi) return x;
  return p;
}

double BoxBound(const Box& box, double rho, const CircleVectors* circles) {
  const Disk n0 = NormalDisk(box.a.lo, box.a.hi - box.a.lo);
  const Disk n1 = NormalDisk(box.b.lo, box.b.hi - box.b.lo);
  Polar lsl = ToPolar(CentreVector(box, rho, -1.0, 1.0, n0, n1), rho);
  Polar rsr = ToPolar(CentreVector(box, rho, 1.0, -1.0, n0, n1), rho);
  Polar lsr = ToPolar(CentreVector(box, rho, -1.0, -1.0, n0, n1), rho);
  Polar rsl = ToPolar(CentreVector(box, rho, 1.0, 1.0, n0, n1), rho);
  if (circles) {
    lsl = Meet(lsl, ToPolar(circles->lsl, rho));
    rsr = Meet(rsr, ToPolar(circles->rsr, rho));
    lsr = Meet(lsr, ToPolar(circles->lsr, rho));
    rsl = Meet(rsl, ToPolar(circles->rsl, rho));
  }
  double words = SameSide(lsl, box, rho, true);
  words = std::min(words, SameSide(rsr, box, rho, false));
  words = std::min(words, Mixed(lsr, box, rho, true));
  words = std::min(words, Mixed(rsl, box, rho, false));
  words = std::min(words, ThreeTurns(rsr, box, rho, true));   // RLR: right circles as RSR
  words = std::min(words, ThreeTurns(lsl, box, rho, false));  // LRL: left circles as LSL
  const double euclid = std::max(0.0, box.d.c.norm() - box.d.r);
  return std::max(0.0, std::max(euclid, words) * (1.0 - 1e-12));
}

// The disks of a cell's left and right circle centres: its own (header, 6) when given for
// this turn radius, else those of its position disk and heading interval.
std::pair<Disk, Disk> CircleDisks(const Cell& cell, double rho) {
  if (cell.circles_rho == rho && cell.circles_rho > 0.0)
    return {{cell.left_center, cell.left_radius}, {cell.right_center, cell.right_radius}};
  const Disk n = NormalDisk(cell.heading_lo, std::min(cell.heading_width, kTwoPi));
  return {{cell.center + rho * n.c, cell.radius + rho * n.r},
          {cell.center - rho * n.c, cell.radius + rho * n.r}};
}

// w = (to's circle centre) - (from's): LSL left-left, RSR right-right, LSR from's left to
// to's right, RSL from's right to to's left (the signs of CentreVector).
CircleVectors CircleVectorsOf(const Cell& from, const Cell& to, double rho) {
  const auto [l0, r0] = CircleDisks(from, rho);
  const auto [l1, r1] = CircleDisks(to, rho);
  const auto diff = [](const Disk& x, const Disk& y) { return Disk{y.c - x.c, x.r + y.r}; };
  return {diff(l0, l1), diff(r0, r1), diff(l0, r1), diff(r0, l1)};
}

Box WholeBox(const Cell& from, const Cell& to) {
  const double aw = std::min(from.heading_width, kTwoPi);
  const double bw = std::min(to.heading_width, kTwoPi);
  return {{to.center - from.center, from.radius + to.radius},
          {from.heading_lo, from.heading_lo + aw},
          {to.heading_lo, to.heading_lo + bw}};
}

// The exact length at the box's centre, when that centre is a configuration of the cell pair.
double CentreLength(const Box& box, const Disk& whole, double rho) {
  if ((box.d.c - whole.c).norm() > whole.r * (1.0 + 1e-12)) return kInf;
  const Pose from{0.0, 0.0, 0.5 * (box.a.lo + box.a.hi)};
  const Pose to{box.d.c.x(), box.d.c.y(), 0.5 * (box.b.lo + box.b.hi)};
  return dubins::DubinsShortestLength(from, to, rho);
}

}  // namespace

Cell FootprintCell(const Eigen::Vector2d& target, const Eigen::Vector2d& b0,
                   const Eigen::Vector2d& b1, double heading_lo, double heading_width,
                   double rho) {
  Cell c;
  c.heading_lo = heading_lo;
  c.heading_width = std::min(heading_width, kTwoPi);
  const Eigen::Vector2d bm = 0.5 * (b0 + b1);
  const double half = 0.5 * (b1 - b0).norm();
  const double turn = 2.0 * std::sin(std::min(0.25 * c.heading_width, 0.5 * kPi));
  const double psi = heading_lo + 0.5 * c.heading_width;
  const double cs = std::cos(psi), sn = std::sin(psi);
  // t - R(psi_m) b for a body point b.
  const auto at = [&](const Eigen::Vector2d& b) {
    return Eigen::Vector2d(target.x() - (cs * b.x() - sn * b.y()),
                           target.y() - (sn * b.x() + cs * b.y()));
  };
  const double widen = 1.0 + 1e-12;
  const Eigen::Vector2d side(0.0, rho);
  c.center = at(bm);
  c.radius = (half + turn * bm.norm()) * widen;
  c.circles_rho = rho;
  c.left_center = at(bm - side);
  c.left_radius = (half + turn * (bm - side).norm()) * widen;
  c.right_center = at(bm + side);
  c.right_radius = (half + turn * (bm + side).norm()) * widen;
  return c;
}

double IntervalLowerBound(const Cell& from, const Cell& to, double rho) {
  const CircleVectors circles = CircleVectorsOf(from, to, rho);
  return BoxBound(WholeBox(from, to), rho, &circles);
}

double EdgeLowerBound(const Cell& from, const Cell& to, double rho,
                      const EdgeBoundOptions& options) {
  Box root = WholeBox(from, to);
  const CircleVectors circles = CircleVectorsOf(from, to, rho);
  root.lb = BoxBound(root, rho, &circles);
  if (options.max_splits <= 0) return root.lb;
  const Disk whole = root.d;
  double upper = CentreLength(root, whole, rho);
  const double tol = options.tolerance_rt * rho;
  auto worse = [](const Box& x, const Box& y) { return x.lb > y.lb; };
  std::priority_queue<Box, std::vector<Box>, decltype(worse)> open(worse);
  open.push(root);
  for (int split = 0; split < options.max_splits && !open.empty(); ++split) {
    if (open.top().lb >= upper - tol) break;
    const Box box = open.top();
    open.pop();
    // Split the widest dimension, measured as a length: heading widths in rho, the disk's
    // diameter.
    const double aw = rho * (box.a.hi - box.a.lo), bw = rho * (box.b.hi - box.b.lo);
    const double dw = 2.0 * box.d.r;
    std::vector<Box> children;
    if (aw >= bw && aw >= dw) {
      const double mid = 0.5 * (box.a.lo + box.a.hi);
      children = {box, box};
      children[0].a.hi = mid;
      children[1].a.lo = mid;
    } else if (bw >= dw) {
      const double mid = 0.5 * (box.b.lo + box.b.hi);
      children = {box, box};
      children[0].b.hi = mid;
      children[1].b.lo = mid;
    } else {
      // Seven disks of half the radius cover a disk: one at its centre, six at sqrt(3)/2 of the
      // radius, 60 degrees apart (from the disk's own direction, so that a rotated problem is
      // split the same way).
      const double r = 0.5 * box.d.r * (1.0 + 1e-9);
      const double base = std::atan2(box.d.c.y(), box.d.c.x());
      children.assign(7, box);
      children[0].d = {box.d.c, r};
      for (int k = 0; k < 6; ++k) {
        const double ang = base + k * kPi / 3.0;
        const Eigen::Vector2d offset(std::cos(ang), std::sin(ang));
        children[1 + k].d = {box.d.c + 0.5 * std::sqrt(3.0) * box.d.r * offset, r};
      }
    }
    for (Box& child : children) {
      // A child disk that misses the displacement disk holds no configuration pair.
      if ((child.d.c - whole.c).norm() - child.d.r > whole.r) continue;
      child.lb = std::max(box.lb, BoxBound(child, rho, &circles));  // a subset's least length is no lower
      upper = std::min(upper, CentreLength(child, whole, rho));
      if (child.lb < upper) open.push(child);
    }
  }
  const double lower = open.empty() ? upper : std::min(open.top().lb, upper);
  return std::max(0.0, lower);
}

}  // namespace sensepath::bounds
