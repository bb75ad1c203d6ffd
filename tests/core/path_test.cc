#include "sensepath/core/path.h"

#include <gtest/gtest.h>

#include <random>

#include "sensepath/core/angle.h"

namespace sensepath {
namespace {

TEST(Path, QuarterTurnsClosedForm) {
  const double r = 100;
  const Pose left = Advance({0, 0, 0}, SegmentKind::kLeft, kPi / 2 * r, r);
  EXPECT_NEAR(left.x, 100, 1e-9);
  EXPECT_NEAR(left.y, 100, 1e-9);
  EXPECT_NEAR(left.heading, kPi / 2, 1e-12);
  const Pose right = Advance({0, 0, 0}, SegmentKind::kRight, kPi * r, r);
  EXPECT_NEAR(right.x, 0, 1e-9);
  EXPECT_NEAR(right.y, -200, 1e-9);
  EXPECT_NEAR(right.heading, kPi, 1e-12);
  const Pose full = Advance({5, 6, 1}, SegmentKind::kLeft, kTwoPi * r, r);
  EXPECT_NEAR(full.x, 5, 1e-9);
  EXPECT_NEAR(full.y, 6, 1e-9);
}

TEST(Path, PoseAtMatchesCentreOfTurnGeometry) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 1000; ++i) {
    const Pose p{1000 * u(rng), 1000 * u(rng), kPi * u(rng)};
    const double r = 50 + 2000 * std::abs(u(rng));
    const double s = 3 * r * std::abs(u(rng));
    for (SegmentKind k : {SegmentKind::kLeft, SegmentKind::kRight}) {
      const double sg = k == SegmentKind::kLeft ? 1 : -1;
      const double cx = p.x - sg * r * std::sin(p.heading), cy = p.y + sg * r * std::cos(p.heading);
      const double h = p.heading + sg * s / r;
      const Pose q = Advance(p, k, s, r);
      EXPECT_NEAR(q.x, cx + sg * r * std::sin(h), 1e-7);
      EXPECT_NEAR(q.y, cy - sg * r * std::cos(h), 1e-7);
      EXPECT_NEAR(std::remainder(q.heading - h, kTwoPi), 0, 1e-12);
      EXPECT_NEAR(std::hypot(q.x - cx, q.y - cy), r, 1e-7);  // stays on the turn circle
    }
  }
}

TEST(Path, AppendMergesAndDropsEmpty) {
  Path path({0, 0, 0}, 10);
  path.Append(SegmentKind::kLeft, 3);
  path.Append(SegmentKind::kLeft, 4);
  path.Append(SegmentKind::kStraight, 0);
  path.Append(SegmentKind::kRight, 2);
  ASSERT_EQ(path.segments().size(), 2u);
  EXPECT_DOUBLE_EQ(path.segments()[0].length, 7);
  EXPECT_DOUBLE_EQ(path.length(), 9);
  EXPECT_EQ(path.ToString(), "L7.0 R2.0");
}

TEST(Path, PoseAtIsContinuousAndSampleEndsAtEnd) {
  Path path({0, 0, 0.3}, 100);
  path.Append(SegmentKind::kLeft, 120);
  path.Append(SegmentKind::kStraight, 50);
  path.Append(SegmentKind::kRight, 200);
  const auto samples = path.Sample(1.0);
  for (size_t i = 1; i < samples.size(); ++i)
    EXPECT_LE(std::hypot(samples[i].x - samples[i - 1].x, samples[i].y - samples[i - 1].y), 1.0 + 1e-9);
  const Pose e = path.end();
  EXPECT_NEAR(samples.back().x, e.x, 1e-9);
  EXPECT_NEAR(samples.back().y, e.y, 1e-9);
  EXPECT_NEAR(path.PoseAt(120).x, path.Knots()[1].x, 1e-9);
  EXPECT_NEAR(path.PoseAt(1e9).x, e.x, 1e-12);
}

}  // namespace
}  // namespace sensepath
