// The exact gradient of the Dubins string length in the headings (StringLengthAndGradient)
// against central differences of StringLength, at random points away from word switches, in
// the thesis world and scaled to unit turn radius.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sensepath/core/angle.h"
#include "sensepath/dubins/dubins_string.h"
#include "support/derivative.h"
#include "support/scenarios.h"

namespace sensepath::dubins {
namespace {

TEST(StringGradient, MatchesCentralDifferencesAwayFromWordSwitches) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> heading(0.0, kTwoPi);
  int checked = 0, points = 0;
  for (double scale : {1.0, 1.0 / 1700.0}) {
    for (int n : {2, 3, 5}) {
      for (Scenario s : testing::ThesisScenarios(n, 15, 300 + n)) {
        s.start.x *= scale;
        s.start.y *= scale;
        for (auto& t : s.targets) t *= scale;
        s.vehicle.turn_radius *= scale;
        const StringProblem p = StringProblem::From(s);
        std::vector<int> order(n);
        for (int k = 0; k < n; ++k) order[k] = (k + 1) % n;
        for (int trial = 0; trial < 4; ++trial) {
          std::vector<double> psi(n - 1);
          for (double& h : psi) h = heading(rng);
          std::vector<double> grad(n - 1);
          const double len = StringLengthAndGradient(p, order, psi, grad.data());
          EXPECT_NEAR(len, StringLength(p, order, psi), 1e-12 * len);
          for (size_t i = 0; i < psi.size(); ++i) {
            ++points;
            const double unit = p.rho;  // d length / d heading is a length
            const auto fine = testing::SmoothDerivative(
                [&](const std::vector<double>& v) { return StringLength(p, order, v); }, psi, i, unit);
            if (!fine) continue;  // a word switch within the step
            ++checked;
            EXPECT_NEAR(grad[i], *fine, 1e-6 * std::max(std::abs(*fine), unit))
                << s.id << " n " << n << " heading " << i << " scale " << scale;
          }
        }
      }
    }
  }
  // Most random points are away from a switch; the test must not skip its way to passing.
  EXPECT_GT(checked, points * 8 / 10) << checked << " of " << points;
}

}  // namespace
}  // namespace sensepath::dubins
