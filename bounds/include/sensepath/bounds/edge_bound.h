#pragma once
// A certified lower bound on the length of every Dubins path from any configuration of one cell
// to any configuration of another, where a cell is a disk of positions times an interval of
// headings: the generalized Dubins interval problem (GDIP; Vana and Faigl, RSS 2018, whose
// exact solution OptimalDTSPN uses as its edge cost). The bound here is computed differently,
// by interval analysis of Dubins' six words with a small branch and bound, and is proved below.
//
// Proof sketch (every step a superset or a relaxation, so the result is <= the true minimum):
//  1. Dubins paths are invariant under translation, so only the displacement d = p1 - p0 matters;
//     over p0 in disk(c0, r0) and p1 in disk(c1, r1) it ranges exactly over disk(c1 - c0, r0 + r1).
//  2. The shortest path between two configurations is the shortest feasible one of the six words
//     LSL, RSR, LSR, RSL, RLR, LRL (Dubins 1957), so a lower bound of each word's length over
//     the part of the box where it exists, minimised over words, bounds the minimum from below.
//  3. Each word is written through its turning circles' centres, p +- rho n(theta) with
//     n(theta) = (-sin theta, cos theta): the centre-to-centre vector w is d plus or minus
//     rho n(theta0) and rho n(theta1). Over the box, n(theta) of a heading interval of half-width
//     h <= pi/2 lies in the disk of centre cos(h) n(mid) and radius sin(h) (the arc's chord disk;
//     the unit disk beyond pi/2), so w lies in a disk whose centre and radius are the sums: hence
//     an interval for |w| and one for its direction (asin of radius over distance).
//       - CSC, same side: straight = |w|, the straight's heading psi = angle(w); turns
//         mod_2pi(+-(psi - theta0)) and mod_2pi(+-(theta1 - psi)); their sum is also at least
//         mod_2pi(+-(theta1 - theta0)), which covers w = 0 (the word is one arc).
//       - CSC, mixed sides: exists when |w| >= 2 rho; straight = sqrt(|w|^2 - 4 rho^2),
//         psi = angle(w) +- asin(2 rho / |w|). With s = asin(2 rho / |w|) the straight is
//         2 rho cot(s) and each turn mod(x + s) for an x independent of |w|; mod(x + s) rises
//         with slope 1 in s and jumps only down, and 2 cot(s) falls with slope <= -2, so their
//         sum is non-increasing in s: straight and turns are bounded together at the least |w|
//         (the largest s), where the straight shrinks as fast as the turns grow.
//       - CCC: exists when |w| <= 4 rho; the middle circle sits at 2 rho from both, at angle
//         angle(w) +- acos(|w| / 4 rho) from w, on either side (both are taken); the three arcs
//         follow from the tangent points' headings. The middle arc of a shortest CCC path turns
//         more than pi and less than 2 pi (Dubins 1957), so it is pi + 2 acos(|w| / 4 rho) itself,
//         never reduced mod 2 pi: at least pi, even where the outer circles coincide (|w| = 0,
//         where the CCC word would be a full loop plus one arc, which the one arc beats).
//     Every term is a monotone or interval-evaluated function of those intervals, each treated
//     as independent of the others (a superset of the true joint range), and the least value of
//     mod_2pi over an interval containing a multiple of 2 pi is 0. Intervals are widened by
//     1e-9 rad and 1e-12 rho before use, so rounding cannot push a bound above a true length.
//  4. Every path is also at least as long as the straight distance: min |d| = |c1 - c0| - r.
//  5. Branch and bound splits the pair into boxes, each a pair of sub-cells whose union covers
//     it: a heading interval in halves; a footprint cell's segment in halves (the sub-cells are
//     FootprintCell of the parts, so each box keeps the coupling of position and heading); an
//     arc cell's arc angles or its beta interval in halves (ArcCell of the parts); a
//     plain cell's disk into seven disks of half its radius, which cover it (for two plain
//     cells all position freedom is first moved to one end, a disk of radius r0 + r1, by step
//     1). It returns the least bound over the boxes left, never more than the best exact
//     length found at a configuration pair of a box (its cells' centres and middle headings).
//  6. A cell may also give disks holding its left and right turning circles' centres,
//     p + rho n(theta) and p - rho n(theta), over its configurations. Step 3's w is the
//     difference of one circle centre of each end, so it lies in the difference of those disks
//     (centre difference, radius sum) as well as in step 3's disk: its |w| is at least the
//     larger of the two lower limits and at most the smaller upper one, and its direction lies
//     in either direction interval (the narrower is taken). Every box of step 5 is a subset of
//     the cell pair, so the same disks hold for it. Where position and heading are coupled
//     (a footprint's cell: p = t - R(theta) b, so p +- rho n(theta) = t - R(theta) (b -+ rho e_y),
//     bounded like p itself with the body point moved sideways by rho; tour_bound.h) these
//     disks are much smaller than step 3's, which treats p and theta as independent. A disk's
//     arc cell (ArcCell: p = t + R u(phi), theta = phi + pi/2 + beta) is coupled the same way:
//     n(theta) = -u(phi + beta), so p +- rho n(theta) = t + R(phi) (R e_x -+ rho u(beta)), a
//     body point moved along a circle of radius rho by beta, turned by phi.
//  7. A footprint cell's circle centres t - R(psi) (b -+ rho e_y), b in [b0, b1], lie within
//     2 sin(min(w / 4, pi / 2)) max(|b0 -+ rho e_y|, |b1 -+ rho e_y|) of the segment traced at
//     the middle heading psi_m, t - R(psi_m) ([b0, b1] -+ rho e_y), since
//     |R(psi) x - R(psi_m) x| = 2 |sin((psi - psi_m) / 2)| |x| and |x| is convex along the
//     segment (largest at an end): a capsule, far thinner than step 6's disk when the segment
//     is long and the headings narrow. Between a footprint cell and another cell (whose capsule
//     is its step-6 disk, a segment of length 0), w lies in the difference of their capsules:
//     the parallelogram of the segments' endpoint differences thickened by the sum of their
//     thicknesses r. Its |w| is at least the parallelogram's distance to the origin (0 inside)
//     less r and at most its farthest vertex's norm plus r; when it misses the origin by more
//     than r, it lies in an open half-plane through the origin, where cross products order
//     directions, so its directions lie between those of its first and last vertex, each
//     widened by asin(r / distance). This takes the place of step 6's disks (step 3's disk
//     still meets it).
// As boxes shrink the interval bounds converge to the exact lengths: a cell of zero radius and
// zero heading widths gives the point-to-point Dubins length (dubins::DubinsShortestLength) up
// to the 1e-9 widening.

#include <Eigen/Core>

#include "sensepath/core/options.h"

namespace sensepath::bounds {

/// A set of configurations: positions in a disk, headings in [heading_lo, heading_lo + width].
struct Cell {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;         ///< >= 0, scenario length unit
  double heading_lo = 0.0;     ///< radians, any value
  double heading_width = 0.0;  ///< radians in [0, 2 pi]; 2 pi = any heading
  /// Optional (header, 6): for turn radius `circles_rho` > 0, disks holding the centres
  /// p + rho n(theta) (left) and p - rho n(theta) (right) of every configuration (p, theta) of
  /// the cell. Used only by edge bounds with that turn radius.
  double circles_rho = 0.0;
  Eigen::Vector2d left_center = Eigen::Vector2d::Zero();
  double left_radius = 0.0;
  Eigen::Vector2d right_center = Eigen::Vector2d::Zero();
  double right_radius = 0.0;
  /// Set by FootprintCell, whose arguments these are: the branch and bound then splits the
  /// cell's segment and headings (a sub-cell is FootprintCell of the parts) instead of its
  /// position disk, so that its boxes keep the coupling of position and heading.
  bool footprint = false;
  Eigen::Vector2d target = Eigen::Vector2d::Zero();
  Eigen::Vector2d b0 = Eigen::Vector2d::Zero(), b1 = Eigen::Vector2d::Zero();
  /// Also set by FootprintCell (header, 7): the left and right circle centres lie within
  /// `left_thickness` of the segment [left_a, left_b] (likewise right).
  Eigen::Vector2d left_a = Eigen::Vector2d::Zero(), left_b = Eigen::Vector2d::Zero();
  Eigen::Vector2d right_a = Eigen::Vector2d::Zero(), right_b = Eigen::Vector2d::Zero();
  double left_thickness = 0.0, right_thickness = 0.0;
  /// Set by ArcCell, whose arguments these are (with `target` the disk's centre): the branch
  /// and bound then splits the arc angles and the beta interval.
  bool arc = false;
  double disk_radius = 0.0;
  double phi_lo = 0.0, phi_width = 0.0, beta_lo = 0.0, beta_width = 0.0;
};

/// The configurations that put `target` at a body point of the segment [b0, b1] (body frame:
/// x forward, y to the left) with a heading in [heading_lo, heading_lo + heading_width]: a
/// footprint's cell. The vehicle is then at p = t - R(psi) b, and for the segment's midpoint
/// b_m, the middle heading psi_m and w = heading_width,
///   |R(psi) b - R(psi_m) b_m| <= |R(psi) (b - b_m)| + |(R(psi) - R(psi_m)) b_m|
///                             <= |b1 - b0| / 2 + 2 sin(min(w / 4, pi / 2)) |b_m|,
/// the position disk. Its turning circles' centres p +- rho n(psi) = t - R(psi) (b -+ rho e_y)
/// (n(psi) = R(psi) e_y) obey the same bound with every body point moved by -+ rho e_y: the
/// circle disks (header, 6) for turn radius `rho`, and the thinner capsules of step 7. Radii are
/// widened by 1e-12 relative.
Cell FootprintCell(const Eigen::Vector2d& target, const Eigen::Vector2d& b0,
                   const Eigen::Vector2d& b1, double heading_lo, double heading_width,
                   double rho);

/// The configurations on the circle of centre `t` and radius `radius` at angles phi in
/// [phi_lo, phi_lo + phi_width] (position t + radius u(phi), u(phi) = (cos phi, sin phi)) with
/// heading theta = phi + pi/2 + beta, beta in [beta_lo, beta_lo + beta_width] (beta in [0, pi]
/// points into the disk or along it): a disk's arc cell. The position disk is the arc's chord
/// disk (centre t + radius cos(h) u(phi_m), radius radius sin(h), h = phi_width / 2 <= pi/2; the
/// whole disk beyond), the heading interval [phi_lo + pi/2 + beta_lo, + phi_width + beta_width].
/// With n(theta) = -u(phi + beta) the turning circles' centres are
///   p +- rho n(theta) = t + R(phi) a,  a = radius e_x -+ rho u(beta),
/// and for the middle angles phi_m, beta_m (|beta - beta_m| <= beta_width / 2, likewise phi)
///   |R(phi) a(beta) - R(phi_m) a(beta_m)| <= |R(phi) (a(beta) - a(beta_m))|
///                                            + |(R(phi) - R(phi_m)) a(beta_m)|
///                                         <= 2 rho sin(min(beta_width / 4, pi / 2))
///                                            + 2 sin(min(phi_width / 4, pi / 2)) |a(beta_m)|,
/// the circle disks (header, 6) for turn radius `rho`. Radii are widened by 1e-12 relative.
Cell ArcCell(const Eigen::Vector2d& t, double radius, double phi_lo, double phi_width,
             double beta_lo, double beta_width, double rho);

struct EdgeBoundOptions {
  /// Branch and bound stops once the bound is within this of the best path found, in turning
  /// radii.
  double tolerance_rt = 1e-3;
  /// Boxes split at most this many times per edge (0: the bound of the whole cell pair only).
  int max_splits = 256;

  void Declare(OptionSet& set);
  bool IsValid(std::string* error) const;
};

/// Lower bound on the length of every Dubins path (turn radius `rho` > 0) from a configuration of
/// `from` to one of `to`; <= the true minimum (header). Never negative. `converged`, if given,
/// tells whether the branch and bound closed to its tolerance: the bound is then within
/// `tolerance_rt` turning radii of a real length between the cells (so of their least length).
double EdgeLowerBound(const Cell& from, const Cell& to, double rho,
                      const EdgeBoundOptions& options = {}, bool* converged = nullptr);

/// The interval bound of step 3-4 alone (no splitting), for tests and callers that split cells
/// themselves.
double IntervalLowerBound(const Cell& from, const Cell& to, double rho);

}  // namespace sensepath::bounds
