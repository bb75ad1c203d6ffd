// The optimal attack heading (relaxed Dubins problem) against a 0.01-degree grid of final
// headings, each solved as a full Dubins path.
#include "sensepath/dubins/attack_heading.h"

#include <gtest/gtest.h>

#include <random>

#include "sensepath/core/angle.h"

namespace sensepath::dubins {
namespace {

constexpr double kRho = 1700.0;

TEST(AttackHeading, MatchesADenseGridOfFinalHeadings) {
  std::mt19937_64 rng(11);
  // Half the targets near the start (inside or near the turning circles), half farther away.
  std::uniform_real_distribution<double> near(-2.5 * kRho, 2.5 * kRho), far(-8 * kRho, 8 * kRho),
      ang(-kPi, kPi);
  int inside = 0;
  for (int k = 0; k < 60; ++k) {
    const Pose from{0, 0, ang(rng)};
    const Eigen::Vector2d target = k % 2 ? Eigen::Vector2d(near(rng), near(rng))
                                         : Eigen::Vector2d(far(rng), far(rng));
    const RelaxedPath exact = ShortestToPoint(from, target, kRho);
    // The path reaches the target with the stated heading.
    const Pose end = exact.ToPath(from).end();
    ASSERT_NEAR(end.x, target.x(), 1e-6) << k;
    ASSERT_NEAR(end.y, target.y(), 1e-6) << k;
    ASSERT_NEAR(WrapPi(end.heading - exact.heading), 0.0, 1e-9) << k;
    // The full Dubins path into the attack heading has the relaxed length.
    const Pose at{target.x(), target.y(), exact.heading};
    ASSERT_NEAR(DubinsShortestLength(from, at, kRho), exact.length(), 1e-6) << k;
    // No heading of a 0.01-degree grid does better; the best grid heading is within one cell.
    double grid_best = 1e300;
    for (int i = 0; i < 36000; ++i) {
      const double h = Radians(i * 0.01);
      grid_best = std::min(grid_best, DubinsShortestLength(from, Pose{target.x(), target.y(), h}, kRho));
    }
    ASSERT_LE(exact.length(), grid_best + 1e-7) << k << " " << exact.word();
    ASSERT_GE(exact.length(), grid_best - kRho * Radians(0.01)) << k;
    const Eigen::Vector2d cl(-std::sin(from.heading) * kRho, std::cos(from.heading) * kRho);
    const Eigen::Vector2d cr = -cl;
    if ((target - cl).norm() < kRho || (target - cr).norm() < kRho) ++inside;
  }
  EXPECT_GT(inside, 3);  // the CC cases were exercised
}

TEST(AttackHeading, ClosedForms) {
  // Target dead ahead: no turn, the heading is the start heading.
  const RelaxedPath ahead = ShortestToPoint(Pose{0, 0, 0.7}, {1e4 * std::cos(0.7), 1e4 * std::sin(0.7)}, kRho);
  EXPECT_NEAR(ahead.length(), 1e4, 1e-8);
  EXPECT_NEAR(ahead.heading, 0.7, 1e-12);
  // Target on the left circle: a pure left arc.
  const double a = 2.0;
  const RelaxedPath arc = ShortestToPoint(Pose{}, {kRho * std::sin(a), kRho * (1 - std::cos(a))}, kRho);
  EXPECT_NEAR(arc.length(), a * kRho, 1e-6);
  EXPECT_NEAR(arc.heading, a, 1e-9);
  // Target at the start: length zero.
  EXPECT_NEAR(ShortestToPoint(Pose{3, 4, 1}, {3, 4}, kRho).length(), 0.0, 1e-9);
  // Target abeam to the left at 2 rho: a left half circle... no: a quarter turn and a straight
  // of sqrt(3) rho is shorter? Check against the formula t + p with r = |T - C_L| = rho.
  const RelaxedPath abeam = ShortestToPoint(Pose{}, {0, 2 * kRho}, kRho);
  EXPECT_NEAR(abeam.length(), kPi * kRho, 1e-6);  // on the left circle, half a turn
}

}  // namespace
}  // namespace sensepath::dubins
