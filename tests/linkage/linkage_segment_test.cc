#include "sensepath/linkage/linkage_segment.h"

#include <gtest/gtest.h>

#include <random>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/core/sense.h"
#include "sensepath/linkage/linkage_string.h"

namespace sensepath::linkage {
namespace {

constexpr double kR = 1700.0;

// Flies the segment's pieces with core's kinematics and returns the end pose.
Pose Fly(const LinkageSegment& s) {
  Path p(s.start, kR);
  s.AppendTo(p);
  return p.end();
}

TEST(LinkageSegment, ClosesOnTheSensorPointForAnyPhi) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  int lengthened = 0;
  for (int i = 0; i < 4000; ++i) {
    const Pose start{4000 * u(rng), 4000 * u(rng), kTwoPi * u(rng)};
    const Eigen::Vector2d target(4000 * u(rng), 4000 * u(rng));
    const SensorPoint sensor{500 * u(rng), -1000 + 2000 * u(rng)};
    const double phi = kTwoPi * u(rng);
    for (int eps : {1, -1}) {
      const auto seg = SolveLinkage(start, target, phi, eps, sensor, kR, true);
      ASSERT_TRUE(seg);
      ASSERT_TRUE(std::isfinite(seg->length()));
      EXPECT_GE(seg->l2, 0);
      EXPECT_GE(seg->l4, 0);
      lengthened += seg->lengthened;
      // The pieces flown by core end exactly at Ps ...
      const Pose end = Fly(*seg);
      EXPECT_NEAR(end.x, seg->end.x, 1e-6);
      EXPECT_NEAR(end.y, seg->end.y, 1e-6);
      EXPECT_NEAR(std::remainder(end.heading - seg->end.heading, kTwoPi), 0, 1e-9);
      // ... where the target sits at the sensor point (s, d) of the body frame.
      const Eigen::Vector2d q = seg->end.ToBody(target);
      EXPECT_NEAR(q.x(), sensor.standoff, 1e-6);
      EXPECT_NEAR(q.y(), sensor.offset, 1e-6);
      // Without lengthening, a broken linkage is refused, a closed one is the same segment.
      const auto plain = SolveLinkage(start, target, phi, eps, sensor, kR, false);
      if (seg->lengthened) {
        EXPECT_FALSE(plain);
      } else {
        ASSERT_TRUE(plain);
        EXPECT_NEAR(plain->length(), seg->length(), 1e-9);
      }
    }
  }
  EXPECT_GT(lengthened, 100);  // the fixture exercises the breakage fix
}

TEST(LinkageSegment, FirstTurnLengthsOfTheThesis) {
  // l1 = 2 R phi1 for phi1 < pi (left), R (4 pi - 2 phi1) otherwise (right), §2.3.
  const Eigen::Vector2d far(40000, 3000);
  for (double phi : {0.0, 0.3, 1.5, 3.0, 3.2, 4.5, 6.0}) {
    const auto s = SolveLinkage({0, 0, 0}, far, phi, 1, {}, kR, true);
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->l1, phi < kPi ? 2 * kR * phi : kR * (4 * kPi - 2 * phi), 1e-9);
  }
}

TEST(LinkageSegment, ZeroStandoffAndOffsetIsTurnStraightTurnThroughTheTarget) {
  // With s = d = 0 the segment is: first turn, second turn about Pc, and the straight tangent
  // from that circle through the target. Check against an independent construction of the
  // tangent: |Pt - Pc|^2 = R^2 + l4^2 and the straight ends on the target.
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 2000; ++i) {
    const Pose start{0, 0, kTwoPi * u(rng)};
    const Eigen::Vector2d t(-6000 + 12000 * u(rng), -6000 + 12000 * u(rng));
    const double phi = kTwoPi * u(rng);
    const int eps = u(rng) < 0.5 ? 1 : -1;
    const auto s = SolveLinkage(start, t, phi, eps, {}, kR, false);
    // Independent: the first turn by core, then the centre of the second turn.
    Path first(start, kR);
    first.Append(phi < kPi ? SegmentKind::kLeft : SegmentKind::kRight,
                 phi < kPi ? 2 * kR * phi : kR * (4 * kPi - 2 * phi));
    const Pose p1 = first.end();
    const Eigen::Vector2d pc = p1.ToWorld({0.0, -eps * kR});
    const double dist = (t - pc).norm();
    if (dist < kR) {
      EXPECT_FALSE(s) << "inside the second turn circle the linkage is broken";
      continue;
    }
    ASSERT_TRUE(s);
    EXPECT_NEAR(s->l4, std::sqrt(dist * dist - kR * kR), 1e-6);
    EXPECT_NEAR((Fly(*s).position() - t).norm(), 0.0, 1e-6);
    EXPECT_EQ(s->l2, 0.0);
    // The straight is tangent to the second circle: perpendicular to the radius at P3.
    const Eigen::Vector2d p3 = s->end.position() - s->l4 * Eigen::Vector2d(std::cos(s->end.heading), std::sin(s->end.heading));
    EXPECT_NEAR((p3 - pc).norm(), kR, 1e-6);
    EXPECT_NEAR((p3 - pc).dot(t - p3), 0.0, 1e-3 * kR);
  }
}

TEST(LinkageSegment, BreakageFixKeepsLengthFiniteAndPathFlyableAcrossTheSwitch) {
  // A close target: sweeping phi1 crosses both the breakage and the turn-direction switch.
  const Pose start{0, 0, 0};
  const Eigen::Vector2d t(900, 1200);
  const auto sensors = SensorPoints(Footprint::Thesis(), 0.0, "both");
  for (BreakageFix fix : {BreakageFix::kLengthen, BreakageFix::kOtherTurn}) {
    int switches = 0, lengthened = 0;
    int last_turn = 0;
    for (int k = 0; k < 3600; ++k) {
      const double phi = kTwoPi * k / 3600;
      const LinkageSegment s = BestLinkage(start, t, phi, sensors, kR, fix);
      ASSERT_TRUE(std::isfinite(s.length())) << phi;
      ASSERT_LT(s.length(), 10 * kTwoPi * kR) << phi;
      lengthened += s.lengthened;
      if (last_turn && s.second_turn != last_turn) ++switches;
      last_turn = s.second_turn;
      Scenario sc;
      sc.start = start;
      sc.targets = {t};
      Path p = LinkageString{{s}, s.length()}.ToPath(start, kR);
      ASSERT_TRUE(Sense(sc, p)[0]) << "phi " << phi;  // the sensor passes over the target
    }
    EXPECT_GT(switches, 0);
    if (fix == BreakageFix::kLengthen) {
      EXPECT_GT(lengthened, 0);
    }
  }
}

TEST(SensorPoints, FromTheFootprint) {
  const auto both = SensorPoints(Footprint::Thesis(), 0.0, "both");
  ASSERT_EQ(both.size(), 2u);
  // The footprint's edge, kept kEdgeInset of the width (2000 ft) inside.
  EXPECT_NEAR(both[0].offset, 1000 - 2000 * kEdgeInset, 1e-9);
  EXPECT_NEAR(both[1].offset, -1000 + 2000 * kEdgeInset, 1e-9);
  EXPECT_LT(both[0].offset, 1000);
  EXPECT_NEAR(SensorPoints(Footprint::Thesis(), 100, "250")[0].offset, 250, 0);
  EXPECT_THROW(SensorPoints(Footprint::Thesis(), 500, "both"), InputError);
  EXPECT_THROW(SensorPoints(Footprint::Thesis(), 0, "1500"), InputError);
  EXPECT_THROW(SensorPoints(Footprint::Thesis(), 0, "sideways"), InputError);
  const Footprint tri = Footprint::Polygon({{0, 0}, {1000, -500}, {1000, 500}});
  const auto pts = SensorPoints(tri, 500, "both");
  EXPECT_NEAR(pts[0].offset, 250 - 500 * kEdgeInset, 1e-9);
  EXPECT_NEAR(pts[1].offset, -250 + 500 * kEdgeInset, 1e-9);
}

TEST(LinkageString, SegmentsChainAndEverySensorPointIsSensed) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 300; ++i) {
    Scenario sc;
    sc.start = {3995 * u(rng), 3995 * u(rng), kTwoPi * u(rng)};
    for (int k = 0; k < 4; ++k) sc.targets.emplace_back(3995 * u(rng), 3995 * u(rng));
    LinkageProblem p;
    p.start = sc.start;
    p.targets = sc.targets;
    p.turn_radius = kR;
    p.sensors = SensorPoints(sc.sensor, 0, "both");
    const std::vector<int> order = {2, 0, 3, 1};
    std::vector<double> phi;
    for (int k = 0; k < 4; ++k) phi.push_back(kTwoPi * u(rng));
    const LinkageString s = BuildLinkageString(p, order, phi);
    EXPECT_NEAR(s.length, LinkageStringLength(p, order, phi), 1e-9);
    for (size_t k = 1; k < s.segments.size(); ++k) {
      EXPECT_EQ(s.segments[k].start.x, s.segments[k - 1].end.x);
      EXPECT_EQ(s.segments[k].start.heading, s.segments[k - 1].end.heading);
    }
    const Path path = s.ToPath(sc.start, kR);
    EXPECT_NEAR(path.length(), s.length, 1e-6);
    for (const auto& first : Sense(sc, path)) EXPECT_TRUE(first);
  }
}

}  // namespace
}  // namespace sensepath::linkage
