#include "sensepath/core/sense.h"

#include <gtest/gtest.h>

#include <random>

#include "sensepath/core/angle.h"

namespace sensepath {
namespace {

// Brute force: the first sample, every `ds`, at which the target is inside.
std::optional<double> DenseFirst(const Path& path, const Footprint& f, const Eigen::Vector2d& t,
                                 double ds) {
  const double len = path.length();
  const int n = static_cast<int>(std::ceil(len / ds));
  for (int i = 0; i <= n; ++i) {
    const double s = std::min(len, i * ds);
    if (f.Contains(path.PoseAt(s).ToBody(t), 1e-9)) return s;
  }
  return std::nullopt;
}

TEST(Sense, StraightClosedForm) {
  Scenario sc;
  sc.targets = {{1000, 0}, {1000, 999}, {1000, 1001}, {-100, 0}};
  Path path({0, 0, 0}, 1700);
  path.Append(SegmentKind::kStraight, 3000);
  const auto first = Sense(sc, path);
  ASSERT_TRUE(first[0]);
  EXPECT_NEAR(*first[0], 590, 1e-6);  // enters at the front edge, 410 ft ahead
  ASSERT_TRUE(first[1]);
  EXPECT_NEAR(*first[1], 590, 1e-6);
  EXPECT_FALSE(first[2]);             // 1 ft outside the cross-track edge
  ASSERT_TRUE(first[3]);
  EXPECT_EQ(*first[3], 0.0);           // behind the vehicle but inside at the start
}

TEST(Sense, CirclingNeverSensesTheBlindDisc) {
  // §3.1.4: circling left at R = 1700 ft about (0, 1700), the footprint's nearest point to the
  // centre is 700 ft away, so a target 600 ft from the centre is never sensed and one at 800 is.
  Scenario sc;
  sc.targets = {{0, 1700 + 600}, {0, 1700 + 800}};
  Path path({0, 0, 0}, 1700);
  path.Append(SegmentKind::kLeft, kTwoPi * 1700);
  const auto first = Sense(sc, path);
  EXPECT_FALSE(first[0]);
  ASSERT_TRUE(first[1]);
}

TEST(Sense, AgreesWithDenseSampling) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const Footprint shapes[] = {Footprint::Thesis(),
                              Footprint::Polygon({{200, -300}, {900, -600}, {900, 600}, {200, 300}})};
  int sensed = 0, checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Footprint& f = shapes[trial % 2];
    Path path({0, 0, kTwoPi * u(rng)}, 1700);
    for (int k = 0; k < 4; ++k) {
      const int kind = static_cast<int>(3 * u(rng));
      path.Append(kind == 0 ? SegmentKind::kLeft : kind == 1 ? SegmentKind::kRight : SegmentKind::kStraight,
                  200 + 3000 * u(rng));
    }
    Scenario sc;
    sc.sensor = f;
    for (int t = 0; t < 5; ++t) sc.targets.emplace_back(-6000 + 12000 * u(rng), -6000 + 12000 * u(rng));
    const auto first = Sense(sc, path);
    for (size_t t = 0; t < sc.targets.size(); ++t) {
      const auto dense = DenseFirst(path, f, sc.targets[t], 0.25);
      ++checked;
      if (dense) {
        // Dense sampling can only be late, by less than one sample.
        ASSERT_TRUE(first[t]) << "trial " << trial << " target " << t;
        EXPECT_LE(*first[t], *dense + 1e-6);
        EXPECT_GE(*first[t], *dense - 0.25 - 1e-6);
        ++sensed;
      }
      if (first[t]) {
        // The analytic instant is inside the footprint (to 0.01 ft) ...
        EXPECT_TRUE(f.Contains(path.PoseAt(*first[t]).ToBody(sc.targets[t]), 1e-3));
        // ... and not before: 0.01 ft earlier the target is not yet inside.
        if (*first[t] > 0.01) {
          EXPECT_FALSE(f.Contains(path.PoseAt(*first[t] - 0.01).ToBody(sc.targets[t]), -1e-3));
        }
      }
    }
  }
  EXPECT_GT(sensed, checked / 20);  // the fixture exercises both outcomes
  EXPECT_LT(sensed, checked);
}

}  // namespace
}  // namespace sensepath
