// The exact gradient of the linkage string length (LinkageStringLengthAndGradient) against
// central differences of LinkageStringLength, at random points away from configuration switches
// (second-turn direction, sensor point, lengthening), for fixed and free offsets, with and
// without a standoff, under both breakage fixes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sensepath/core/angle.h"
#include "sensepath/core/scenario.h"
#include "sensepath/linkage/linkage_string.h"
#include "support/derivative.h"

namespace sensepath::linkage {
namespace {

constexpr double kR = 1700.0;

TEST(LinkageGradient, MatchesCentralDifferencesAwayFromConfigurationSwitches) {
  std::mt19937_64 rng(2025);
  std::uniform_real_distribution<double> u(0, 1);
  struct Case {
    double standoff;
    const char* offset;  // "free": a variable per segment
    BreakageFix fix;
  };
  const Case cases[] = {{0.0, "both", BreakageFix::kLengthen},
                        {0.0, "zero", BreakageFix::kOtherTurn},
                        {300.0, "both", BreakageFix::kOtherTurn},
                        {300.0, "free", BreakageFix::kLengthen},
                        {0.0, "free", BreakageFix::kOtherTurn}};
  int checked = 0, points = 0, lengthened = 0;
  for (const Case& c : cases) {
    for (int trial = 0; trial < 150; ++trial) {
      Scenario sc;
      sc.start = {3995 * u(rng), 3995 * u(rng), kTwoPi * u(rng)};
      for (int k = 0; k < 3; ++k) sc.targets.emplace_back(3995 * u(rng), 3995 * u(rng));
      LinkageProblem p;
      p.start = sc.start;
      p.targets = sc.targets;
      p.turn_radius = kR;
      p.fix = c.fix;
      if (std::string(c.offset) == "free") {
        p.free_offset = OffsetRangeAt(sc.sensor, c.standoff);
        p.sensors = {SensorPoint{c.standoff, 0.0}};
      } else {
        p.sensors = SensorPoints(sc.sensor, c.standoff, c.offset);
      }
      const std::vector<int> order = {1, 2, 0};
      std::vector<double> x(p.dim());
      for (double& v : x) v = kTwoPi * u(rng);
      std::vector<double> grad(p.dim());
      const double len = LinkageStringLengthAndGradient(p, order, x, grad.data());
      EXPECT_EQ(len, LinkageStringLength(p, order, x));
      for (const auto& s : BuildLinkageString(p, order, x).segments) lengthened += s.lengthened;
      for (size_t i = 0; i < x.size(); ++i) {
        ++points;
        const auto fine = testing::SmoothDerivative(
            [&](const std::vector<double>& v) { return LinkageStringLength(p, order, v); }, x, i, kR);
        if (!fine) continue;  // a switch within the step
        ++checked;
        EXPECT_NEAR(grad[i], *fine, 1e-6 * std::max(std::abs(*fine), kR))
            << "standoff " << c.standoff << " offset " << c.offset << " trial " << trial
            << " variable " << i;
      }
    }
  }
  // Most random points are away from a switch; the test must not skip its way to passing,
  // and lengthened segments (l2 > 0) are among those checked.
  EXPECT_GT(checked, points * 8 / 10) << checked << " of " << points;
  EXPECT_GT(lengthened, 50);
}

}  // namespace
}  // namespace sensepath::linkage
