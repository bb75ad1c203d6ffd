#include "sensepath/discrete/tree.h"

#include <gtest/gtest.h>

#include <random>

#include "sensepath/core/angle.h"

namespace sensepath::discrete {
namespace {

TEST(TreeGeometry, ChildrenLieOnTheExactArcs) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (double step_rad : {0.1765, 0.2353, 0.4706, 0.7}) {
    const TreeGeometry g(1700, step_rad, TreeShape::kAuto);
    EXPECT_NEAR(g.ds(), step_rad * 1700, 1e-9);
    for (int i = 0; i < 200; ++i) {
      const Pose p{5000 * u(rng), 5000 * u(rng), kPi * u(rng)};
      for (Move m : {Move::kLeft, Move::kRight}) {
        const double sg = m == Move::kLeft ? 1 : -1;
        // Centre of the turn, then rotate the vehicle about it by dpsi (independent geometry).
        const double cx = p.x - sg * 1700 * std::sin(p.heading);
        const double cy = p.y + sg * 1700 * std::cos(p.heading);
        const double h = p.heading + sg * step_rad;
        const Pose c = g.Child(Frame::FromPose(p), m).ToPose();
        EXPECT_NEAR(c.x, cx + sg * 1700 * std::sin(h), 1e-8);
        EXPECT_NEAR(c.y, cy - sg * 1700 * std::cos(h), 1e-8);
        EXPECT_NEAR(std::remainder(c.heading - h, kTwoPi), 0, 1e-12);
        // The chord of §3.2.1: |P_child - P| = sqrt(2 R^2 (1 - cos dpsi)).
        EXPECT_NEAR(std::hypot(c.x - p.x, c.y - p.y),
                    std::sqrt(2 * 1700.0 * 1700.0 * (1 - std::cos(step_rad))), 1e-8);
        // ...and equals flying that arc length on core's path.
        const Pose a = Advance(p, ToSegmentKind(m), g.ds(), 1700);
        EXPECT_NEAR(a.x, c.x, 1e-8);
        EXPECT_NEAR(a.y, c.y, 1e-8);
      }
      const Pose s = g.Child(Frame::FromPose(p), Move::kStraight).ToPose();
      EXPECT_NEAR(s.x, p.x + g.ds() * std::cos(p.heading), 1e-9);
      EXPECT_NEAR(s.y, p.y + g.ds() * std::sin(p.heading), 1e-9);
      EXPECT_NEAR(std::remainder(s.heading - p.heading, kTwoPi), 0, 1e-12);
    }
  }
}

TEST(TreeGeometry, LongChainsOfChildrenStayOnTheFlownPath) {
  // The planners step Frame to Frame for hundreds of steps without trigonometry; the chain must
  // stay where flying the same moves on core's path ends.
  std::mt19937_64 rng(12);
  for (double step_rad : {0.1765, 0.4706}) {
    const TreeGeometry g(1.0, step_rad, TreeShape::kFull);
    Frame f = Frame::FromPose({0.0, 0.0, 0.7});
    Path flown({0.0, 0.0, 0.7}, 1.0);
    for (int k = 0; k < 2000; ++k) {
      const Move m = static_cast<Move>(rng() % 3);
      f = g.Child(f, m);
      flown.Append(ToSegmentKind(m), g.ds());
    }
    const Pose end = flown.end(), got = f.ToPose();
    EXPECT_NEAR(got.x, end.x, 1e-9) << step_rad;
    EXPECT_NEAR(got.y, end.y, 1e-9) << step_rad;
    EXPECT_NEAR(std::remainder(got.heading - end.heading, kTwoPi), 0, 1e-10) << step_rad;
  }
}

TEST(TreeGeometry, PrunedBelowThresholdAndLookBack) {
  EXPECT_TRUE(TreeGeometry(1700, 300.0 / 1700, TreeShape::kAuto).pruned());
  EXPECT_FALSE(TreeGeometry(1700, 800.0 / 1700, TreeShape::kAuto).pruned());
  EXPECT_TRUE(TreeGeometry(1700, 1.0, TreeShape::kPruned).pruned());
  EXPECT_FALSE(TreeGeometry(1700, 0.1, TreeShape::kFull).pruned());
  const TreeGeometry g(1700, 0.2, TreeShape::kPruned);
  EXPECT_FALSE(g.Allowed(Move::kRight, Move::kLeft, Move::kNone));
  EXPECT_FALSE(g.Allowed(Move::kRight, Move::kStraight, Move::kLeft));
  EXPECT_TRUE(g.Allowed(Move::kRight, Move::kStraight, Move::kStraight));
  EXPECT_FALSE(g.Allowed(Move::kLeft, Move::kRight, Move::kStraight));
  EXPECT_TRUE(g.Allowed(Move::kLeft, Move::kLeft, Move::kLeft));
  EXPECT_TRUE(g.Allowed(Move::kStraight, Move::kLeft, Move::kRight));
  const TreeGeometry f(1700, 0.2, TreeShape::kFull);
  EXPECT_TRUE(f.Allowed(Move::kRight, Move::kLeft, Move::kLeft));
}

}  // namespace
}  // namespace sensepath::discrete
