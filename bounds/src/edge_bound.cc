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

// What the interval bound knows of a cell pair: the displacement disk and the two heading
// intervals.
struct Box {
  Disk d;
  Interval a;  // start heading
  Interval b;  // end heading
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

// A segment [a, b] thickened by r.
struct Capsule {
  Eigen::Vector2d a, b;
  double r;
};

double Cross(const Eigen::Vector2d& x, const Eigen::Vector2d& y) { return x.x() * y.y() - x.y() * y.x(); }

// Squared distance from the origin to the segment [a, b].
double SegmentDistance2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp(-a.dot(d) / len2, 0.0, 1.0) : 0.0;
  return (a + s * d).squaredNorm();
}

// |w| and angle(w) over w = q1 - q0, q0 in capsule x, q1 in capsule y: w lies in the
// parallelogram of the endpoint differences thickened by x.r + y.r (header, 7).
Polar CapsuleDifference(const Capsule& x, const Capsule& y, double rho) {
  const Eigen::Vector2d v[4] = {y.a - x.a, y.b - x.a, y.b - x.b, y.a - x.b};
  double far2 = 0.0, near2 = kInf;
  bool pos = false, neg = false;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d& p = v[k];
    const Eigen::Vector2d& q = v[(k + 1) % 4];
    far2 = std::max(far2, p.squaredNorm());
    near2 = std::min(near2, SegmentDistance2(p, q));
    const double c = Cross(p, q);
    pos = pos || c > 0.0;
    neg = neg || c < 0.0;
  }
  const double far = std::sqrt(far2);
  // Zero when the origin is inside (a proper parallelogram: its edges all turn one way).
  const double near = !(pos && neg) && (pos || neg) ? 0.0 : std::sqrt(near2);
  const double r = x.r + y.r + kRelativeSlack * (far + rho);
  Polar p;
  p.norm_lo = std::max(0.0, near - r);
  p.norm_hi = far + r;
  p.full = near <= r;
  if (p.full) {
    p.angle = {0.0, kTwoPi};
    return p;
  }
  // A convex set that misses the origin lies in an open half-plane through it, where the sign
  // of a cross product orders two directions (they are less than pi apart): the parallelogram's
  // directions span those of its first and last vertex, and thickening by r turns a direction
  // by at most asin(r / distance).
  int first = 0, last = 0;
  for (int k = 1; k < 4; ++k) {
    if (Cross(v[first], v[k]) < 0.0) first = k;
    if (Cross(v[last], v[k]) > 0.0) last = k;
  }
  const double lo = std::atan2(v[first].y(), v[first].x());
  const double span = std::atan2(Cross(v[first], v[last]), v[first].dot(v[last]));
  const double spread = std::asin(std::min(1.0, r / near));
  p.angle = {lo - spread, lo + std::max(0.0, span) + spread};
  return p;
}

// The least of the six words' bounds and the straight distance, given where each pair of
// turning circles' centre vector w lies (LSL: left to left, and so on; header, 3).
double Words(const Polar& lsl, const Polar& rsr, const Polar& lsr, const Polar& rsl, const Box& box,
             double rho) {
  double words = SameSide(lsl, box, rho, true);
  words = std::min(words, SameSide(rsr, box, rho, false));
  words = std::min(words, Mixed(lsr, box, rho, true));
  words = std::min(words, Mixed(rsl, box, rho, false));
  words = std::min(words, ThreeTurns(rsr, box, rho, true));   // RLR: right circles as RSR
  words = std::min(words, ThreeTurns(lsl, box, rho, false));  // LRL: left circles as LSL
  const double euclid = std::max(0.0, box.d.c.norm() - box.d.r);
  return std::max(0.0, std::max(euclid, words) * (1.0 - 1e-12));
}

// Where w lies by the cells' own knowledge of their circle centres (header, 6 and 7), for the
// four pairs of sides.
struct CirclePolars {
  Polar lsl, rsr, lsr, rsl;
};

double BoxBound(const Box& box, double rho, const CirclePolars* circles) {
  const Disk n0 = NormalDisk(box.a.lo, box.a.hi - box.a.lo);
  const Disk n1 = NormalDisk(box.b.lo, box.b.hi - box.b.lo);
  Polar lsl = ToPolar(CentreVector(box, rho, -1.0, 1.0, n0, n1), rho);
  Polar rsr = ToPolar(CentreVector(box, rho, 1.0, -1.0, n0, n1), rho);
  Polar lsr = ToPolar(CentreVector(box, rho, -1.0, -1.0, n0, n1), rho);
  Polar rsl = ToPolar(CentreVector(box, rho, 1.0, 1.0, n0, n1), rho);
  if (circles) {
    lsl = Meet(lsl, circles->lsl);
    rsr = Meet(rsr, circles->rsr);
    lsr = Meet(lsr, circles->lsr);
    rsl = Meet(rsl, circles->rsl);
  }
  return Words(lsl, rsr, lsr, rsl, box, rho);
}

bool OwnCircles(const Cell& cell, double rho) {
  return cell.circles_rho > 0.0 && cell.circles_rho == rho;
}

// The disks of a cell's left and right circle centres: its own (header, 6) when given for
// this turn radius, else those of its position disk and heading interval.
std::pair<Disk, Disk> CircleDisks(const Cell& cell, double rho) {
  if (OwnCircles(cell, rho))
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

// A cell's left and right circle centres as capsules: a footprint cell's own (header, 7),
// other cells' their circle disks (segments of length 0).
std::pair<Capsule, Capsule> CapsulesOf(const Cell& c, double rho) {
  if (!c.footprint || !OwnCircles(c, rho)) {
    const auto [l, r] = CircleDisks(c, rho);
    return {{l.c, l.c, l.r}, {r.c, r.c, r.r}};
  }
  return {{c.left_a, c.left_b, c.left_thickness}, {c.right_a, c.right_b, c.right_thickness}};
}

Box WholeBox(const Cell& from, const Cell& to) {
  const double aw = std::min(from.heading_width, kTwoPi);
  const double bw = std::min(to.heading_width, kTwoPi);
  return {{to.center - from.center, from.radius + to.radius},
          {from.heading_lo, from.heading_lo + aw},
          {to.heading_lo, to.heading_lo + bw}};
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
  // Each body point b -+ rho e_y turns by 2 sin(|psi - psi_m| / 2) |b -+ rho e_y| about its place
  // at the middle heading, most at an end of the segment (|.| is convex).
  c.left_a = at(b0 - side);
  c.left_b = at(b1 - side);
  c.left_thickness = turn * std::max((b0 - side).norm(), (b1 - side).norm()) * widen;
  c.right_a = at(b0 + side);
  c.right_b = at(b1 + side);
  c.right_thickness = turn * std::max((b0 + side).norm(), (b1 + side).norm()) * widen;
  c.footprint = true;
  c.target = target;
  c.b0 = b0;
  c.b1 = b1;
  return c;
}

Cell ArcCell(const Eigen::Vector2d& t, double radius, double phi_lo, double phi_width,
             double beta_lo, double beta_width, double rho) {
  Cell c;
  const double h = 0.5 * phi_width, phi = phi_lo + h, beta = beta_lo + 0.5 * beta_width;
  const Eigen::Vector2d u(std::cos(phi), std::sin(phi));
  const double widen = 1.0 + 1e-12;
  if (h <= 0.5 * kPi) {
    c.center = t + radius * std::cos(h) * u;
    c.radius = radius * std::sin(h) * widen;
  } else {
    c.center = t;
    c.radius = radius * widen;
  }
  c.heading_lo = phi_lo + 0.5 * kPi + beta_lo;
  c.heading_width = std::min(phi_width + beta_width, kTwoPi);
  // t + R(phi_m) a(beta_m) and the header's radius, for a = radius e_x - side rho u(beta).
  const double turn = 2.0 * std::sin(std::min(0.25 * phi_width, 0.5 * kPi));
  const double swing = 2.0 * rho * std::sin(std::min(0.25 * beta_width, 0.5 * kPi));
  const auto circle = [&](double side, Eigen::Vector2d* centre, double* r) {
    const Eigen::Vector2d a(radius - side * rho * std::cos(beta), -side * rho * std::sin(beta));
    *centre = t + Eigen::Vector2d(u.x() * a.x() - u.y() * a.y(), u.y() * a.x() + u.x() * a.y());
    *r = (swing + turn * a.norm()) * widen;
  };
  c.circles_rho = rho;
  circle(1.0, &c.left_center, &c.left_radius);
  circle(-1.0, &c.right_center, &c.right_radius);
  c.arc = true;
  c.target = t;
  c.disk_radius = radius;
  c.phi_lo = phi_lo;
  c.phi_width = phi_width;
  c.beta_lo = beta_lo;
  c.beta_width = beta_width;
  return c;
}

double IntervalLowerBound(const Cell& from, const Cell& to, double rho) {
  // Without circle disks of their own, the cells' derived ones are step 3's: nothing to meet.
  if (!OwnCircles(from, rho) && !OwnCircles(to, rho)) return BoxBound(WholeBox(from, to), rho, nullptr);
  if (from.footprint || to.footprint) {
    // A footprint's capsules (header, 7) in place of its circle disks.
    const auto [l0, r0] = CapsulesOf(from, rho);
    const auto [l1, r1] = CapsulesOf(to, rho);
    const CirclePolars capsules{CapsuleDifference(l0, l1, rho), CapsuleDifference(r0, r1, rho),
                                CapsuleDifference(l0, r1, rho), CapsuleDifference(r0, l1, rho)};
    return BoxBound(WholeBox(from, to), rho, &capsules);
  }
  const CircleVectors c = CircleVectorsOf(from, to, rho);
  const CirclePolars circles{ToPolar(c.lsl, rho), ToPolar(c.rsr, rho), ToPolar(c.lsr, rho),
                             ToPolar(c.rsl, rho)};
  return BoxBound(WholeBox(from, to), rho, &circles);
}

namespace {

// A box of the branch and bound: one sub-cell of each end.
struct CellPair {
  Cell from, to;
  double lb = 0.0;
};

// How far splitting a cell's headings (`heading`) or its positions moves its configurations:
// a heading interval w moves a footprint cell's circle centres by up to |b_m -+ rho e_y| w / 2,
// a plain cell's by rho w / 2, an arc cell's beta interval w by rho w / 2; a footprint segment
// moves them by half its length, a disk by its radius, an arc of angle w by up to
// max(radius, |a(beta_m)|) w / 2 (ArcCell).
struct Extent {
  double heading, position;
};

Extent ExtentOf(const Cell& c, double rho) {
  if (c.arc) {
    const double beta = c.beta_lo + 0.5 * c.beta_width;
    const double reach = std::max(c.disk_radius, std::hypot(c.disk_radius + rho * std::abs(std::cos(beta)),
                                                            rho * std::sin(beta)));
    return {0.5 * rho * c.beta_width, 0.5 * c.phi_width * reach};
  }
  if (c.footprint) {
    const Eigen::Vector2d bm = 0.5 * (c.b0 + c.b1), side(0.0, rho);
    return {0.5 * c.heading_width * std::max((bm - side).norm(), (bm + side).norm()),
            0.5 * (c.b1 - c.b0).norm()};
  }
  return {0.5 * rho * c.heading_width, c.radius};
}

// The two halves of a cell's headings, or cells covering its positions (a footprint's segment
// halves; for a disk, seven disks of half its radius, one at its centre and six at sqrt(3)/2 of
// the radius, 60 degrees apart from direction `base`: the box's own displacement, which turns
// with the problem).
std::vector<Cell> SplitCell(const Cell& c, bool heading, double base, double rho) {
  if (c.arc) {
    const double pw = heading ? c.phi_width : 0.5 * c.phi_width;
    const double bw = heading ? 0.5 * c.beta_width : c.beta_width;
    return {ArcCell(c.target, c.disk_radius, c.phi_lo, pw, c.beta_lo, bw, rho),
            ArcCell(c.target, c.disk_radius, heading ? c.phi_lo : c.phi_lo + pw, pw,
                    heading ? c.beta_lo + bw : c.beta_lo, bw, rho)};
  }
  if (heading) {
    const double half = 0.5 * c.heading_width;
    if (c.footprint)
      return {FootprintCell(c.target, c.b0, c.b1, c.heading_lo, half, rho),
              FootprintCell(c.target, c.b0, c.b1, c.heading_lo + half, half, rho)};
    std::vector<Cell> out(2, c);
    out[0].heading_width = out[1].heading_width = half;
    out[1].heading_lo += half;
    return out;
  }
  if (c.footprint) {
    const Eigen::Vector2d bm = 0.5 * (c.b0 + c.b1);
    return {FootprintCell(c.target, c.b0, bm, c.heading_lo, c.heading_width, rho),
            FootprintCell(c.target, bm, c.b1, c.heading_lo, c.heading_width, rho)};
  }
  // A plain cell's circle disks (if given) still hold every sub-cell's circle centres.
  std::vector<Cell> out(7, c);
  const double r = 0.5 * c.radius * (1.0 + 1e-9);
  out[0].radius = r;
  for (int k = 0; k < 6; ++k) {
    const double ang = base + k * kPi / 3.0;
    out[1 + k].center = c.center + 0.5 * std::sqrt(3.0) * c.radius * Eigen::Vector2d(std::cos(ang), std::sin(ang));
    out[1 + k].radius = r;
  }
  return out;
}

// A configuration of the cell: its centre and middle heading (for a footprint cell, the one at
// the segment's midpoint and the middle heading; for an arc cell, the arc's middle point and
// middle beta), or none when a covering disk's centre lies outside the cell it was cut from.
bool CentreConfiguration(const Cell& c, const Cell& root, Pose* pose) {
  if (c.arc) {
    const double phi = c.phi_lo + 0.5 * c.phi_width;
    const Eigen::Vector2d p = c.target + c.disk_radius * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    *pose = {p.x(), p.y(), phi + 0.5 * kPi + c.beta_lo + 0.5 * c.beta_width};
    return true;
  }
  if (!c.footprint && (c.center - root.center).norm() > root.radius * (1.0 + 1e-12)) return false;
  *pose = {c.center.x(), c.center.y(), c.heading_lo + 0.5 * c.heading_width};
  return true;
}

}  // namespace

double EdgeLowerBound(const Cell& from, const Cell& to, double rho,
                      const EdgeBoundOptions& options, bool* converged) {
  // Lengths are invariant under translation: the search runs with `from`'s centre at the
  // origin, so that a translated problem is searched the same way.
  const auto moved = [origin = from.center](Cell c) {
    for (Eigen::Vector2d* p : {&c.center, &c.left_center, &c.right_center, &c.target, &c.left_a,
                               &c.left_b, &c.right_a, &c.right_b})
      *p -= origin;
    return c;
  };
  CellPair root{moved(from), moved(to)};
  root.lb = IntervalLowerBound(root.from, root.to, rho);
  if (converged) *converged = false;
  if (options.max_splits <= 0) return root.lb;
  // Plain cells: only the displacement matters (header, 1), so all position freedom goes to
  // one end, a disk of radius r0 + r1, and the search splits that one disk.
  const auto plain = [rho](const Cell& c) { return !c.footprint && !c.arc && !OwnCircles(c, rho); };
  if (plain(from) && plain(to)) {
    root.to.radius += root.from.radius;
    root.from.radius = 0.0;
  }
  const Cell& from_root = root.from;
  const Cell& to_root = root.to;
  const auto centre_length = [&](const CellPair& box) {
    Pose p, q;
    if (!CentreConfiguration(box.from, from_root, &p) || !CentreConfiguration(box.to, to_root, &q))
      return kInf;
    return dubins::DubinsShortestLength(p, q, rho);
  };
  double upper = centre_length(root);
  const double tol = options.tolerance_rt * rho;
  auto worse = [](const CellPair& x, const CellPair& y) { return x.lb > y.lb; };
  std::priority_queue<CellPair, std::vector<CellPair>, decltype(worse)> open(worse);
  open.push(root);
  for (int split = 0; split < options.max_splits && !open.empty(); ++split) {
    if (open.top().lb >= upper - tol) break;
    const CellPair box = open.top();
    open.pop();
    // Split the widest of the four parameters.
    const Extent ea = ExtentOf(box.from, rho), eb = ExtentOf(box.to, rho);
    const double widest = std::max({ea.heading, ea.position, eb.heading, eb.position});
    const bool at_from = ea.heading == widest || ea.position == widest;
    const bool heading = at_from ? ea.heading == widest : eb.heading == widest;
    const Cell& cut = at_from ? box.from : box.to;
    const Cell& cut_root = at_from ? from_root : to_root;
    const Eigen::Vector2d d = box.to.center - box.from.center;
    for (const Cell& part : SplitCell(cut, heading, std::atan2(d.y(), d.x()), rho)) {
      // A covering disk that misses the cell holds no configuration of it.
      if (!part.footprint && !part.arc && (part.center - cut_root.center).norm() - part.radius > cut_root.radius) continue;
      CellPair child = box;
      (at_from ? child.from : child.to) = part;
      // A subset's least length is no lower.
      child.lb = std::max(box.lb, IntervalLowerBound(child.from, child.to, rho));
      upper = std::min(upper, centre_length(child));
      if (child.lb < upper) open.push(child);
    }
  }
  const double lower = open.empty() ? upper : std::min(open.top().lb, upper);
  if (converged) *converged = lower >= upper - tol;
  return std::max(0.0, lower);
}

}  // namespace sensepath::bounds
