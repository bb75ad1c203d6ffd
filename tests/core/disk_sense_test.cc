// Sensing of disks (a target's own region, or a disk sensor under the vehicle) in closed form,
// against dense sampling of exact poses and against hand-worked geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/core/sense.h"

namespace sensepath {
namespace {

TEST(DiskFootprint, ContainsDistanceAndReach) {
  const Footprint d = Footprint::Disk(2.0);
  EXPECT_TRUE(d.is_disk());
  EXPECT_FALSE(d.is_rectangle());
  EXPECT_TRUE(d.vertices().empty());
  EXPECT_TRUE(d.Contains({2.0, 0.0}));  // edge included
  EXPECT_TRUE(d.Contains({std::sqrt(2.0), std::sqrt(2.0) * 0.999999}));
  EXPECT_FALSE(d.Contains({1.5, 1.5}));
  EXPECT_TRUE(d.Contains({1.5, 1.5}, 0.2));
  EXPECT_EQ(d.reach(), 2.0);
  EXPECT_DOUBLE_EQ(d.DistanceTo({0.0, 5.0}), 3.0);
  EXPECT_EQ(d.DistanceTo({0.5, 0.5}), 0.0);
  EXPECT_THROW(Footprint::Disk(0.0), InputError);
  EXPECT_THROW(Footprint::Disk(-1.0), InputError);
  EXPECT_THROW(Footprint::Disk(INFINITY), InputError);
}

TEST(FirstWithin, StraightAndTurnByHand) {
  // Straight along +x towards a disk of radius 3 about (10, 4): |(s - 10, -4)| = 3 has no
  // root; about (10, 2): s = 10 - sqrt(5).
  const Pose p{0, 0, 0};
  EXPECT_FALSE(FirstWithin(p, SegmentKind::kStraight, 100, 1, {10, 4}, 3, 0.0));
  const auto s = FirstWithin(p, SegmentKind::kStraight, 100, 1, {10, 2}, 3, 0.0);
  ASSERT_TRUE(s);
  EXPECT_NEAR(*s, 10 - std::sqrt(5.0), 1e-12);
  EXPECT_FALSE(FirstWithin(p, SegmentKind::kStraight, 7.7, 1, {10, 2}, 3, 0.0));  // ends short
  EXPECT_FALSE(FirstWithin(p, SegmentKind::kStraight, 100, 1, {-10, 2}, 3, 0.0));  // behind
  EXPECT_EQ(*FirstWithin(p, SegmentKind::kStraight, 100, 1, {1, 1}, 3, 0.0), 0.0);  // inside
  // Left turn of radius 2 about (0, 2): the vehicle reaches (0, 4) after half a turn. A disk of
  // radius 1 about (0, 5) is first touched there, at s = 2 pi.
  const auto t = FirstWithin(p, SegmentKind::kLeft, 100, 2, {0, 5}, 1, 0.0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 2 * kPi, 1e-7);
  // Turning right, the circle about (0, -2) never comes within 1 of (0, 5).
  EXPECT_FALSE(FirstWithin(p, SegmentKind::kRight, 100, 2, {0, 5}, 1, 0.0));
  // A disk about the turn centre: the distance stays the turn radius.
  EXPECT_FALSE(FirstWithin(p, SegmentKind::kLeft, 100, 2, {0, 2}, 1.9, 0.0));
  EXPECT_EQ(*FirstWithin(p, SegmentKind::kLeft, 100, 2, {0, 2}, 2.0, 0.0), 0.0);
  // Slack widens the disk: a straight passing 3 + 1e-9 from the centre.
  EXPECT_FALSE(FirstWithin(p, SegmentKind::kStraight, 100, 1, {10, 3 + 1e-9}, 3, 0.0));
  EXPECT_TRUE(FirstWithin(p, SegmentKind::kStraight, 100, 1, {10, 3 + 1e-9}, 3, 1e-8));
}

// Brute force: the first sample, every `ds`, at which the vehicle is within r of the target.
std::optional<double> DenseFirstWithin(const Path& path, const Eigen::Vector2d& t, double r, double ds) {
  const double len = path.length();
  const int n = static_cast<int>(std::ceil(len / ds));
  for (int i = 0; i <= n; ++i) {
    const double s = std::min(len, i * ds);
    if ((path.PoseAt(s).position() - t).norm() <= r) return s;
  }
  return std::nullopt;
}

// Random paths of every segment kind, at scales from 1e-3 to 1e4 turn radii units.
TEST(FirstWithin, AgreesWithDenseSamplingOnRegionsAndDiskSensors) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(0, 1);
  int sensed = 0, missed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double rt = std::pow(10.0, -3.0 + 7.0 * u(rng));
    Path path({rt * (u(rng) - 0.5), rt * (u(rng) - 0.5), kTwoPi * u(rng)}, rt);
    for (int k = 0; k < 4; ++k) {
      const int kind = static_cast<int>(3 * u(rng));
      path.Append(kind == 0 ? SegmentKind::kLeft : kind == 1 ? SegmentKind::kRight : SegmentKind::kStraight,
                  rt * (0.1 + 4.0 * u(rng)));
    }
    const double ds = 1e-3 * rt;
    // Half the trials with targets' own regions, half with a disk sensor.
    Scenario sc;
    sc.vehicle.turn_radius = rt;
    const bool regions = trial % 2 == 0;
    const double sensor_radius = rt * (0.05 + 0.5 * u(rng));
    if (!regions) sc.sensor = Footprint::Disk(sensor_radius);
    for (int t = 0; t < 4; ++t) {
      const double r = regions ? rt * (0.05 + 1.0 * u(rng)) : sensor_radius;
      if (regions) sc.regions.push_back(r);
      if (t % 2 == 0) {
        sc.targets.emplace_back(rt * (-5 + 10 * u(rng)), rt * (-5 + 10 * u(rng)));
      } else {  // near the path, from well inside to just outside the disk's reach
        const double a = kTwoPi * u(rng);
        sc.targets.push_back(path.PoseAt(path.length() * u(rng)).position() +
                             r * (0.5 + 0.7 * u(rng)) * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
    }
    const auto first = Sense(sc, path, 0.0);
    for (size_t t = 0; t < sc.targets.size(); ++t) {
      const double r = regions ? sc.regions[t] : sensor_radius;
      const auto dense = DenseFirstWithin(path, sc.targets[t], r, ds);
      if (dense) {
        // Dense sampling can only be late, by less than one sample.
        ASSERT_TRUE(first[t]) << "trial " << trial << " target " << t;
        EXPECT_LE(*first[t], *dense + 1e-9 * rt);
        EXPECT_GE(*first[t], *dense - ds - 1e-9 * rt);
        ++sensed;
      } else {
        ++missed;
      }
      if (first[t]) {
        // The closed-form instant is on (or inside) the disk, and just before it the vehicle is
        // outside: it is the first entry.
        const double d = (path.PoseAt(*first[t]).position() - sc.targets[t]).norm();
        EXPECT_LE(d, r + 1e-9 * rt) << "trial " << trial;
        if (*first[t] > 1e-4 * rt)
          EXPECT_GT((path.PoseAt(*first[t] - 1e-4 * rt).position() - sc.targets[t]).norm(), r);
      }
    }
  }
  EXPECT_GT(sensed, 150);  // the fixture exercises both outcomes
  EXPECT_GT(missed, 150);
}

TEST(FirstWithin, ADiskSensorIsHeadingFree) {
  // The same positions with every heading: a disk sensor senses the same targets at the same
  // instants as the targets' own regions of its radius.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 100; ++trial) {
    Path path({0, 0, kTwoPi * u(rng)}, 1700);
    path.Append(SegmentKind::kLeft, 3000 * u(rng));
    path.Append(SegmentKind::kStraight, 3000 * u(rng));
    path.Append(SegmentKind::kRight, 3000 * u(rng));
    Scenario by_sensor, by_region;
    by_sensor.sensor = Footprint::Disk(600);
    for (int t = 0; t < 5; ++t) {
      const Eigen::Vector2d p(-5000 + 10000 * u(rng), -5000 + 10000 * u(rng));
      by_sensor.targets.push_back(p);
      by_region.targets.push_back(p);
      by_region.regions.push_back(600);
    }
    EXPECT_EQ(Sense(by_sensor, path), Sense(by_region, path));
  }
}

TEST(Sense, MixedRegionsAndFootprint) {
  // Flying straight along +x with the thesis footprint (410 ft ahead, 1000 ft to each side):
  // target 0 has its own region of 100 ft, so it is sensed only when the vehicle is 100 ft
  // from it, not when the footprint's front edge reaches it; target 1 is sensed by the footprint.
  Scenario sc;
  sc.targets = {{2000, 0}, {2000, 900}};
  sc.regions = {100, 0};
  Path path({0, 0, 0}, 1700);
  path.Append(SegmentKind::kStraight, 5000);
  const auto first = Sense(sc, path);
  ASSERT_TRUE(first[0]);
  EXPECT_NEAR(*first[0], 1900, 2e-6);  // the default slack, 1e-6, senses a hair early
  ASSERT_TRUE(first[1]);
  EXPECT_NEAR(*first[1], 1590, 2e-6);
  EXPECT_TRUE(SensedAt(sc, 0, {1950, 0, 2.0}));
  EXPECT_FALSE(SensedAt(sc, 0, {1590, 0, 0}));  // inside the footprint, outside its region
}

}  // namespace
}  // namespace sensepath
