// The edge lower bound between cells against the exact Dubins lengths of dubins/: never above
// the least length found by dense sampling of the two cells, equal to the point-to-point length
// for point cells, close to it for tiny cells, and no lower for a smaller cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <Eigen/Geometry>
#include <random>

#include "sensepath/bounds/edge_bound.h"
#include "sensepath/core/angle.h"
#include "sensepath/dubins/dubins_path.h"

namespace sensepath::bounds {
namespace {

using dubins::DubinsShortestLength;

Cell RandomCell(std::mt19937_64& rng, double rho, double max_radius, double max_width) {
  std::uniform_real_distribution<double> pos(-4.0 * rho, 4.0 * rho), unit(0.0, 1.0),
      ang(-kPi, kPi);
  Cell c;
  c.center = {pos(rng), pos(rng)};
  c.radius = max_radius * unit(rng) * unit(rng);
  c.heading_lo = ang(rng);
  c.heading_width = max_width * unit(rng);
  return c;
}

// Positions on a polar grid of the disk (centre, rings, boundary) and headings across the
// interval, both ends included.
std::vector<Pose> Samples(const Cell& c, int rings, int spokes, int headings) {
  std::vector<Eigen::Vector2d> points = {c.center};
  if (c.radius > 0.0) {
    for (int i = 1; i <= rings; ++i)
      for (int k = 0; k < spokes; ++k) {
        const double a = kTwoPi * (k + 0.5 * (i % 2)) / spokes;
        points.push_back(c.center + c.radius * i / rings * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
  }
  std::vector<Pose> out;
  const int nh = c.heading_width > 0.0 ? headings : 1;
  for (const auto& p : points)
    for (int h = 0; h < nh; ++h) {
      const double t = nh == 1 ? 0.0 : static_cast<double>(h) / (nh - 1);
      out.push_back({p.x(), p.y(), c.heading_lo + t * c.heading_width});
    }
  return out;
}

double DistanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double s = d.squaredNorm() > 0.0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + s * d - p).norm();
}

double SampledMinimum(const Cell& a, const Cell& b, double rho, int rings, int spokes,
                      int headings) {
  double best = std::numeric_limits<double>::infinity();
  const auto from = Samples(a, rings, spokes, headings);
  const auto to = Samples(b, rings, spokes, headings);
  for (const Pose& p : from)
    for (const Pose& q : to) best = std::min(best, DubinsShortestLength(p, q, rho));
  return best;
}

TEST(EdgeBound, PointCellsGiveThePointToPointDubinsLength) {
  std::mt19937_64 rng(11);
  for (const double rho : {1.0, 0.25, 1700.0}) {
    for (int i = 0; i < 3000; ++i) {
      Cell a = RandomCell(rng, rho, 0.0, 0.0), b = RandomCell(rng, rho, 0.0, 0.0);
      if (i % 10 == 0) b.center = a.center;                     // coincident positions
      if (i % 7 == 0) b.heading_lo = a.heading_lo;              // equal headings
      if (i % 13 == 0) b.center = a.center + 2.0 * rho * Eigen::Vector2d(std::cos(a.heading_lo), std::sin(a.heading_lo));
      const double exact = DubinsShortestLength(Pose{a.center.x(), a.center.y(), a.heading_lo},
                                                Pose{b.center.x(), b.center.y(), b.heading_lo}, rho);
      const double lb = IntervalLowerBound(a, b, rho);
      ASSERT_LE(lb, exact + 1e-9 * rho) << i;
      ASSERT_NEAR(lb, exact, 1e-6 * rho) << i;
      bool converged = false;
      ASSERT_NEAR(EdgeLowerBound(a, b, rho, {}, &converged), lb, 1e-6 * rho) << i;
      ASSERT_TRUE(converged) << i;  // the bound is the length there
    }
  }
}

TEST(EdgeBound, EndOnTheStartsTurningCircleIsOneArc) {
  // The end configuration on the start's own turning circle: the outer circles of LRL (RLR)
  // coincide, and the shortest path is the one arc, of length rho mod_2pi(+-(b - a)); a CCC
  // word there is a full loop more and may not pull the bound down.
  std::mt19937_64 rng(18);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  for (const double rho : {1.0, 1700.0}) {
    for (int i = 0; i < 400; ++i) {
      const double side = i % 2 ? 1.0 : -1.0;  // left, right
      const Pose from{rho * ang(rng), rho * ang(rng), ang(rng)};
      const double turn = 0.5 + (kTwoPi - 1.0) * (ang(rng) + kPi) / kTwoPi;  // away from 0, 2 pi
      const Eigen::Vector2d centre =
          from.position() + side * rho * Eigen::Vector2d(-std::sin(from.heading), std::cos(from.heading));
      const double to_heading = from.heading + side * turn + kTwoPi * (i % 3 - 1);
      const Eigen::Vector2d to =
          centre - side * rho * Eigen::Vector2d(-std::sin(to_heading), std::cos(to_heading));
      const Pose end{to.x(), to.y(), to_heading};
      const double exact = DubinsShortestLength(from, end, rho);
      ASSERT_NEAR(exact, rho * turn, 1e-6 * rho) << i;
      const Cell a{from.position(), 0.0, from.heading, 0.0}, b{to, 0.0, to_heading, 0.0};
      const double lb = IntervalLowerBound(a, b, rho);
      ASSERT_LE(lb, exact + 1e-9 * rho) << i;
      ASSERT_NEAR(lb, exact, 1e-5 * rho) << i;
    }
  }
}

TEST(EdgeBound, NeverAboveTheSampledMinimumOverTheCells) {
  std::mt19937_64 rng(12);
  const double rho = 1.0;
  int tight = 0;
  for (int i = 0; i < 300; ++i) {
    const double max_width = i % 4 == 0 ? 0.0 : (i % 4 == 1 ? 0.3 : kPi);
    const Cell a = RandomCell(rng, rho, i % 3 == 0 ? 0.0 : 0.8, max_width);
    const Cell b = RandomCell(rng, rho, 0.8, max_width);
    const double sampled = SampledMinimum(a, b, rho, 2, 8, 7);
    const double interval = IntervalLowerBound(a, b, rho);
    const double lb = EdgeLowerBound(a, b, rho);
    ASSERT_LE(interval, lb + 1e-12) << i;  // splitting never lowers the bound
    ASSERT_LE(lb, sampled + 1e-9) << i << " sampled " << sampled;
    if (lb >= sampled - 0.25 * rho) ++tight;
  }
  // Sampling is coarse and the default splits few, so the bound is often below the sampled
  // minimum; it is not a trivial bound.
  EXPECT_GT(tight, 150);
}

// The pose after `length` along a left turn (+1), straight (0) or right turn (-1).
Pose Advance(const Pose& p, int turn, double length, double rho) {
  if (turn == 0) return {p.x + length * std::cos(p.heading), p.y + length * std::sin(p.heading), p.heading};
  const double dh = turn * length / rho;
  return {p.x + turn * rho * (std::sin(p.heading + dh) - std::sin(p.heading)),
          p.y - turn * rho * (std::cos(p.heading + dh) - std::cos(p.heading)), p.heading + dh};
}

TEST(EdgeBound, NeverAboveTheSampledMinimumNearMixedWordsEdgeOfExistence) {
  // Cells around the end of an LSR or RSL path with a short straight, where the circles' centres
  // are near 2 rho apart and straight and turns change fast and in opposite directions.
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double rho = 1.0;
  for (int i = 0; i < 300; ++i) {
    const int first = i % 2 ? 1 : -1;
    Pose end = Advance({0.0, 0.0, 0.0}, first, rho * (0.2 + 2.5 * unit(rng)), rho);
    end = Advance(end, 0, 0.15 * rho * unit(rng), rho);
    end = Advance(end, -first, rho * (0.2 + 2.5 * unit(rng)), rho);
    Cell a{{0.0, 0.0}, 0.0, 0.0, 0.0};
    if (i % 3 == 0) a = {{0.0, 0.0}, 0.03 * rho, -0.05, 0.1};
    const double width = 0.2 * unit(rng);
    const Cell b{end.position(), 0.05 * rho * unit(rng), end.heading - 0.5 * width, width};
    ASSERT_LE(EdgeLowerBound(a, b, rho), SampledMinimum(a, b, rho, 3, 12, 9) + 1e-9) << i;
    ASSERT_LE(IntervalLowerBound(a, b, rho), SampledMinimum(a, b, rho, 3, 12, 9) + 1e-9) << i;
  }
}

TEST(EdgeBound, NeverAboveTheSampledMinimumForLargeCells) {
  // Whole heading circles and disks of a few turn radii, where every word's existence changes
  // inside the box.
  std::mt19937_64 rng(13);
  const double rho = 1.0;
  for (int i = 0; i < 60; ++i) {
    const Cell a = RandomCell(rng, rho, 3.0, kTwoPi);
    const Cell b = RandomCell(rng, rho, 3.0, kTwoPi);
    ASSERT_LE(EdgeLowerBound(a, b, rho), SampledMinimum(a, b, rho, 2, 10, 10) + 1e-9) << i;
  }
}

TEST(EdgeBound, TinyCellsApproachThePointToPointLength) {
  std::mt19937_64 rng(14);
  const double rho = 1.0;
  for (int i = 0; i < 2000; ++i) {
    Cell a = RandomCell(rng, rho, 0.0, 0.0), b = RandomCell(rng, rho, 0.0, 0.0);
    const double exact = DubinsShortestLength(Pose{a.center.x(), a.center.y(), a.heading_lo},
                                              Pose{b.center.x(), b.center.y(), b.heading_lo}, rho);
    a.radius = b.radius = 1e-7 * rho;
    a.heading_width = b.heading_width = 1e-7;
    const double lb = EdgeLowerBound(a, b, rho);
    ASSERT_LE(lb, exact + 1e-9);
    // A Dubins length can jump by a full turn at some configurations; random ones are not there.
    ASSERT_GE(lb, exact - 1e-4 * rho) << i;
  }
}

TEST(EdgeBound, ZeroWidthHeadingsAreTheIntervalPointCase) {
  // A heading interval of width 0 is the interval-point case: the bound lies between that of
  // any interval containing the heading and the sampled minimum with the heading fixed.
  std::mt19937_64 rng(15);
  const double rho = 1.0;
  for (int i = 0; i < 200; ++i) {
    Cell a = RandomCell(rng, rho, 0.5, 1.0), b = RandomCell(rng, rho, 0.5, 1.0);
    Cell a0 = a, b0 = b;
    a0.heading_lo += 0.5 * a.heading_width;
    a0.heading_width = 0.0;
    b0.heading_lo += 0.25 * b.heading_width;
    b0.heading_width = 0.0;
    const double point = EdgeLowerBound(a0, b0, rho);
    ASSERT_LE(point, SampledMinimum(a0, b0, rho, 4, 12, 1) + 1e-9) << i;
    ASSERT_GE(point, EdgeLowerBound(a, b, rho) - EdgeBoundOptions{}.tolerance_rt * rho) << i;
  }
}

TEST(EdgeBound, ShrinkingACellDoesNotLowerTheBound) {
  // Run to its tolerance, the bound of a sub-cell is at most that tolerance below the cell's.
  std::mt19937_64 rng(16);
  const double rho = 1.0;
  EdgeBoundOptions o;
  o.max_splits = 20000;
  o.tolerance_rt = 1e-2;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 20; ++i) {
    const Cell a = RandomCell(rng, rho, 0.2, 0.4), b = RandomCell(rng, rho, 0.2, 0.4);
    Cell sa = a, sb = b;
    sa.heading_lo += 0.5 * unit(rng) * a.heading_width;
    sa.heading_width *= 0.5;
    sb.radius *= 0.5;
    sb.center += 0.5 * b.radius * Eigen::Vector2d(std::cos(7.0 * i), std::sin(7.0 * i));
    ASSERT_GE(EdgeLowerBound(sa, sb, rho, o), EdgeLowerBound(a, b, rho, o) - o.tolerance_rt * rho)
        << i;
  }
}

// A random footprint cell: a target within 3 turn radii, a body segment within 1.2 turn radii of
// the vehicle (a thesis footprint's half-width is 0.6), a heading interval up to `max_width`.
struct FootprintPiece {
  Eigen::Vector2d target, b0, b1;
  double heading_lo, heading_width;
  Cell Geometry(double rho) const {
    return FootprintCell(target, b0, b1, heading_lo, heading_width, rho);
  }
  // Configurations on a grid of the segment and the heading interval, both ends included.
  std::vector<Pose> Samples(int along, int headings) const {
    std::vector<Pose> out;
    for (int i = 0; i < along; ++i)
      for (int h = 0; h < headings; ++h) {
        const Eigen::Vector2d b = b0 + (b1 - b0) * (along == 1 ? 0.5 : double(i) / (along - 1));
        const double psi = heading_lo + heading_width * (headings == 1 ? 0.5 : double(h) / (headings - 1));
        const Eigen::Vector2d p = target - Eigen::Rotation2Dd(psi).toRotationMatrix() * b;
        out.push_back({p.x(), p.y(), psi});
      }
    return out;
  }
};

FootprintPiece RandomFootprintPiece(std::mt19937_64& rng, double rho, double max_width) {
  std::uniform_real_distribution<double> pos(-3.0 * rho, 3.0 * rho), body(-1.2 * rho, 1.2 * rho),
      unit(0.0, 1.0), ang(-kPi, kPi);
  FootprintPiece f;
  f.target = {pos(rng), pos(rng)};
  f.b0 = {body(rng), body(rng)};
  f.b1 = f.b0 + 0.6 * rho * unit(rng) * Eigen::Vector2d(std::cos(ang(rng)), std::sin(ang(rng)));
  f.heading_lo = ang(rng);
  f.heading_width = max_width * unit(rng);
  return f;
}

TEST(EdgeBound, FootprintCellHoldsItsPositionsAndTurningCircleCentres) {
  // Oracle: the configurations themselves, against the disks FootprintCell claims hold them.
  std::mt19937_64 rng(21);
  for (const double rho : {1.0, 1700.0}) {
    for (int i = 0; i < 500; ++i) {
      const FootprintPiece f = RandomFootprintPiece(rng, rho, i % 5 == 0 ? 8.0 : 1.5);
      const Cell c = f.Geometry(rho);
      ASSERT_EQ(c.circles_rho, rho);
      for (const Pose& q : f.Samples(9, 17)) {
        const Eigen::Vector2d n(-std::sin(q.heading), std::cos(q.heading));
        const double slack = 1e-9 * rho;
        ASSERT_LE((q.position() - c.center).norm(), c.radius + slack) << i;
        ASSERT_LE((q.position() + rho * n - c.left_center).norm(), c.left_radius + slack) << i;
        ASSERT_LE((q.position() - rho * n - c.right_center).norm(), c.right_radius + slack) << i;
        ASSERT_LE(DistanceToSegment(q.position() + rho * n, c.left_a, c.left_b), c.left_thickness + slack) << i;
        ASSERT_LE(DistanceToSegment(q.position() - rho * n, c.right_a, c.right_b), c.right_thickness + slack)
            << i;
      }
    }
  }
}

TEST(EdgeBound, FootprintCapsulesAreThinnerThanTheCircleDisksForLongNarrowCells) {
  // A segment of 0.6 turn radii at headings 0.02 rad wide: the disks' radius is at least half
  // the segment, the capsules' thickness only the turn of the farthest body point.
  const double rho = 1700.0;
  const Cell c = FootprintCell({0.0, 0.0}, {400.0, -1000.0}, {400.0, 20.0}, 0.3, 0.02, rho);
  EXPECT_GT(c.left_radius, 500.0);
  EXPECT_LT(c.left_thickness, 0.02 * (std::hypot(400.0, 2700.0) + 1.0));
  EXPECT_NEAR((c.left_b - c.left_a).norm(), 1020.0, 1e-6);
}


// A random arc cell of a disk within 3 turn radii: the disk's radius from 0.25 to 2 turn radii,
// an arc of up to `max_width` radians, a beta interval of up to `max_width` inside [0, pi].
struct ArcPiece {
  Eigen::Vector2d t;
  double radius, phi_lo, phi_width, beta_lo, beta_width;
  Cell Geometry(double rho) const {
    return ArcCell(t, radius, phi_lo, phi_width, beta_lo, beta_width, rho);
  }
  // Configurations on a grid of the arc and the beta interval, both ends included.
  std::vector<Pose> Samples(int along, int headings) const {
    std::vector<Pose> out;
    for (int i = 0; i < along; ++i)
      for (int h = 0; h < headings; ++h) {
        const double phi = phi_lo + phi_width * (along == 1 ? 0.5 : double(i) / (along - 1));
        const double beta = beta_lo + beta_width * (headings == 1 ? 0.5 : double(h) / (headings - 1));
        const Eigen::Vector2d p = t + radius * Eigen::Vector2d(std::cos(phi), std::sin(phi));
        out.push_back({p.x(), p.y(), phi + 0.5 * kPi + beta});
      }
    return out;
  }
};

ArcPiece RandomArcPiece(std::mt19937_64& rng, double rho, double max_width) {
  std::uniform_real_distribution<double> pos(-3.0 * rho, 3.0 * rho), unit(0.0, 1.0),
      ang(-kPi, kPi);
  ArcPiece a;
  a.t = {pos(rng), pos(rng)};
  a.radius = rho * (0.25 + 1.75 * unit(rng));
  a.phi_lo = ang(rng);
  a.phi_width = max_width * unit(rng);
  a.beta_width = std::min(kPi, max_width * unit(rng));
  a.beta_lo = (kPi - a.beta_width) * unit(rng);
  return a;
}

TEST(EdgeBound, ArcCellHoldsItsPositionsHeadingsAndTurningCircleCentres) {
  // Oracle: the configurations themselves, against the disks and interval ArcCell claims.
  std::mt19937_64 rng(31);
  for (const double rho : {1.0, 1700.0}) {
    for (int i = 0; i < 500; ++i) {
      const ArcPiece a = RandomArcPiece(rng, rho, i % 5 == 0 ? 6.0 : 1.5);
      const Cell c = a.Geometry(rho);
      ASSERT_EQ(c.circles_rho, rho);
      for (const Pose& q : a.Samples(9, 17)) {
        const Eigen::Vector2d n(-std::sin(q.heading), std::cos(q.heading));
        const double slack = 1e-9 * rho;
        ASSERT_LE((q.position() - c.center).norm(), c.radius + slack) << i;
        ASSERT_LE((q.position() + rho * n - c.left_center).norm(), c.left_radius + slack) << i;
        ASSERT_LE((q.position() - rho * n - c.right_center).norm(), c.right_radius + slack) << i;
        if (c.heading_width >= kTwoPi) continue;  // any heading
        const double into = q.heading - c.heading_lo;
        ASSERT_GE(into, -1e-12) << i;
        ASSERT_LE(into, c.heading_width + 1e-12) << i;
      }
    }
  }
}

// Oracle for cells of one kind: the least exact Dubins length over a grid of the two cells' own
// configurations (the circle disks are tighter than the position disk and heading interval, and
// the branch and bound splits the cells in their own parameters, so the bound must be checked
// against configurations that really belong to the cells). Cells start from a point, a cell of
// a set close by (`near`: moves the first piece's target within that many turn radii of the
// second's), or of a set anywhere. `raised` counts the pairs whose circle disks raise the bound.
template <class Piece, class Random, class Near>
void CheckBelowSampledMinimum(uint64_t seed, Random random, Near near, int samples_a, int samples_b,
                              int* raised) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const double rho : {1.0, 1700.0}) {
    for (int i = 0; i < 250; ++i) {
      const double max_width = i % 3 == 0 ? 0.2 : (i % 3 == 1 ? 0.8 : 3.0);
      const Piece pb = random(rng, rho, max_width);
      Piece pa = random(rng, rho, max_width);
      if (i % 4 == 1) near(pa, pb, rho * Eigen::Vector2d(unit(rng), unit(rng)));
      std::vector<Pose> from = pa.Samples(samples_a, samples_b);
      Cell a = pa.Geometry(rho);
      if (i % 4 == 0) {  // a point start
        from = {from[unit(rng) < 0.5 ? 0 : from.size() / 2]};
        a = Cell{from[0].position(), 0.0, from[0].heading, 0.0};
      }
      const Cell b = pb.Geometry(rho);
      double sampled = std::numeric_limits<double>::infinity();
      for (const Pose& p : from)
        for (const Pose& q : pb.Samples(samples_a, samples_b))
          sampled = std::min(sampled, DubinsShortestLength(p, q, rho));
      const double interval = IntervalLowerBound(a, b, rho);
      const double lb = EdgeLowerBound(a, b, rho);
      ASSERT_LE(interval, sampled + 1e-9 * rho) << i << " rho " << rho;
      ASSERT_LE(lb, sampled + 1e-9 * rho) << i << " rho " << rho;
      // The circle disks only add knowledge: never below the bound of the same cells without.
      Cell plain_a = a, plain_b = b;
      plain_a.circles_rho = plain_b.circles_rho = 0.0;
      plain_a.arc = plain_b.arc = false;
      const double plain = IntervalLowerBound(plain_a, plain_b, rho);
      ASSERT_GE(interval, plain - 1e-12 * rho) << i;
      if (interval > plain + 1e-3 * rho) ++*raised;
    }
  }
}

TEST(EdgeBound, ArcCellsNeverAboveTheSampledMinimumOfTheirConfigurations) {
  // Close by: an arc cell of a disk 0.5 turn radii away (overlapping disks).
  int raised = 0;
  ASSERT_NO_FATAL_FAILURE(CheckBelowSampledMinimum<ArcPiece>(
      32, RandomArcPiece, [](ArcPiece& a, const ArcPiece& b, const Eigen::Vector2d& d) { a.t = b.t + 0.5 * d; }, 9,
      9, &raised));
  EXPECT_GT(raised, 20);  // the circle disks raise it often
}

TEST(EdgeBound, FootprintCellsNeverAboveTheSampledMinimumOfTheirConfigurations) {
  // Close by: another footprint cell of a target 0.3 turn radii away (both sensings nearby).
  int raised = 0;
  ASSERT_NO_FATAL_FAILURE(CheckBelowSampledMinimum<FootprintPiece>(
      22, RandomFootprintPiece,
      [](FootprintPiece& a, const FootprintPiece& b, const Eigen::Vector2d& d) { a.target = b.target + 0.3 * d; },
      7, 9, &raised));
  EXPECT_GT(raised, 50);  // and they do raise it, often
}

TEST(EdgeBound, InvariantUnderScaleTranslationAndRotation) {
  std::mt19937_64 rng(17);
  for (int i = 0; i < 200; ++i) {
    const Cell a = RandomCell(rng, 1.0, 0.7, 1.0), b = RandomCell(rng, 1.0, 0.7, 1.0);
    const double base = EdgeLowerBound(a, b, 1.0);
    const double scale = 1700.0, turn = 0.7;
    const Eigen::Vector2d shift(123.0, -456.0);
    const Eigen::Matrix2d rot = Eigen::Rotation2Dd(turn).toRotationMatrix();
    Cell ta = a, tb = b;
    for (Cell* c : {&ta, &tb}) {
      c->center = scale * (rot * c->center) + shift;
      c->radius *= scale;
      c->heading_lo += turn;
    }
    EXPECT_NEAR(EdgeLowerBound(ta, tb, scale) / scale, base, 2e-3) << i;
  }
}

}  // namespace
}  // namespace sensepath::bounds
