// The §4.1.2 statistics against distributions with known answers, and the §4.2.1 fit against
// an exact quadratic.
#include "sensepath/experiments/stats.h"

#include <gtest/gtest.h>

#include "sensepath/core/error.h"

#include <cmath>
#include <functional>

namespace sensepath::experiments {
namespace {

double NormalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Inverse of an increasing CDF by bisection: independent of the code under test.
double Invert(const std::function<double(double)>& cdf, double p, double lo, double hi) {
  for (int i = 0; i < 80; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// N points whose empirical distribution is the given one: x_i = F^-1((i + 1/2) / N).
std::vector<double> QuantileSample(const std::function<double(double)>& cdf, int n, double lo,
                                   double hi) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = Invert(cdf, (i + 0.5) / n, lo, hi);
  return x;
}

TEST(Stats, MeanAndSampleStdDev) {
  const std::vector<double> x = {2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(Mean(x), 5.0);
  EXPECT_NEAR(StdDev(x), std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_EQ(StdDev({3.0}), 0.0);
  EXPECT_EQ(Mean({}), 0.0);
}

TEST(Stats, PdfIsNormalisedOver5000Bins) {
  std::vector<double> x;
  for (int i = 0; i < 1000; ++i) x.push_back(std::sin(i * 0.37) * 3 + i % 7);
  const ZPdf pdf = ZScorePdf(x);
  ASSERT_EQ(pdf.z.size(), 5000u);
  double total = 0.0;
  for (double p : pdf.density) total += p * pdf.dz;
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_NEAR(pdf.z.front() - 0.5 * pdf.dz, (*std::min_element(x.begin(), x.end()) - pdf.mean) / pdf.stddev, 1e-12);
}

TEST(Stats, NormalOneSidedBoundIsMuPlus2point748Sigma) {
  // Phi^-1(0.997) = 2.7478; the thesis's 99.7 % one-sided bound of normal data.
  const double mu = 5.0, sigma = 1.5;
  const double z997 = Invert(NormalCdf, 0.997, -10, 10);
  ASSERT_NEAR(z997, 2.748, 1e-3);
  const auto x = QuantileSample([&](double v) { return NormalCdf((v - mu) / sigma); }, 100000,
                                mu - 10 * sigma, mu + 10 * sigma);
  const ZPdf pdf = ZScorePdf(x);
  EXPECT_NEAR(PdfQuantileZ(pdf), z997, 0.01);
  EXPECT_NEAR(OneSidedBound(x), mu + 2.748 * sigma, 0.02 * sigma);
  const Summary s = Summarize(x);
  EXPECT_NEAR(s.mean, mu, 1e-6);
  EXPECT_NEAR(s.stddev, sigma, 0.005 * sigma);
  EXPECT_NEAR(s.bound, mu + 2.748 * sigma, 0.02 * sigma);
}

TEST(Stats, BimodalMixtureBoundMatchesItsQuantile) {
  // Short and long paths (§4.1.2, Fig. 4.1): 0.6 N(4.2, 0.6^2) + 0.4 N(8.0, 0.9^2).
  auto cdf = [](double v) {
    return 0.6 * NormalCdf((v - 4.2) / 0.6) + 0.4 * NormalCdf((v - 8.0) / 0.9);
  };
  const double q997 = Invert(cdf, 0.997, -5, 20);
  const double q99 = Invert(cdf, 0.99, -5, 20);
  const auto x = QuantileSample(cdf, 50000, -5, 20);
  EXPECT_NEAR(OneSidedBound(x), q997, 0.01);
  EXPECT_NEAR(OneSidedBound(x, 0.99), q99, 0.01);
  // The normal rule would be wrong here: mean + 2.748 sigma is not the quantile.
  const double normal_rule = Mean(x) + 2.748 * StdDev(x);
  EXPECT_GT(std::fabs(normal_rule - q997), 0.1);
}

TEST(Stats, BoundIsNeverNegativeAndConstantDataIsItsValue) {
  EXPECT_DOUBLE_EQ(OneSidedBound({2.5, 2.5, 2.5}), 2.5);
  EXPECT_DOUBLE_EQ(OneSidedBound({}), 0.0);
  EXPECT_GE(OneSidedBound({0.0, 0.0, 0.0, 1e-9}), 0.0);
}

TEST(Stats, PairedDifferencesMeanPlusThreeSigma) {
  std::vector<double> a, b;
  for (int i = 0; i < 400; ++i) {
    b.push_back(4.0 + (i % 13) * 0.1);
    a.push_back(b.back() + 0.2 + ((i % 2) ? 0.05 : -0.05));
  }
  const PairedSummary s = SummarizePaired(a, b);
  EXPECT_EQ(s.n, 400);
  EXPECT_NEAR(s.mean, 0.2, 1e-12);
  EXPECT_NEAR(s.stddev, 0.05 * std::sqrt(400.0 / 399.0), 1e-9);
  EXPECT_NEAR(s.mean_plus_3sd, s.mean + 3 * s.stddev, 1e-12);
}

TEST(Stats, ZeroSlopeQuadraticRecoversAnExactQuadratic) {
  // Steps of §4.2.1: 0.177 to 0.412 rad in 0.059 rad increments.
  std::vector<double> x, y;
  for (double s = 0.177; s < 0.413; s += 0.0588) {
    x.push_back(s);
    y.push_back(2.75 * s * s + 4.45);
  }
  const QuadraticFit f = FitZeroSlopeQuadratic(x, y);
  EXPECT_TRUE(f.converged);
  EXPECT_NEAR(f.a, 2.75, 1e-8);
  EXPECT_NEAR(f.b, 4.45, 1e-8);
  EXPECT_NEAR(f.rms, 0.0, 1e-8);
}

TEST(Stats, ZeroSlopeQuadraticIsTheLeastSquaresSolution) {
  const std::vector<double> x = {0.177, 0.235, 0.294, 0.353, 0.412};
  const std::vector<double> y = {4.53, 4.61, 4.70, 4.79, 4.92};
  // Normal equations of y = a u + b with u = x^2, solved by hand.
  double su = 0, suu = 0, sy = 0, suy = 0;
  const double n = static_cast<double>(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const double u = x[i] * x[i];
    su += u, suu += u * u, sy += y[i], suy += u * y[i];
  }
  const double a = (n * suy - su * sy) / (n * suu - su * su);
  const double b = (sy - a * su) / n;
  const QuadraticFit f = FitZeroSlopeQuadratic(x, y);
  EXPECT_NEAR(f.a, a, 1e-8);
  EXPECT_NEAR(f.b, b, 1e-8);
}

TEST(Stats, FitNeedsTwoSteps) {
  // The library's own error, naming what is missing (not any exception, e.g. a division by
  // zero turned into one).
  try {
    FitZeroSlopeQuadratic({0.2, 0.2}, {1.0, 1.1});
    ADD_FAILURE() << "a fit over one step size must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two or more step sizes"), std::string::npos) << e.what();
  }
  EXPECT_THROW(FitZeroSlopeQuadratic({0.2, 0.3}, {1.0}), InputError);
}

TEST(Stats, QuantilesInterpolateBetweenOrderStatistics) {
  // numpy.percentile([4, 1, 3, 2], [0, 50, 95, 100]) = 1, 2.5, 3.85, 4.
  const std::vector<double> x = {4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(Quantile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile(x, 0.5), 2.5);
  EXPECT_NEAR(Quantile(x, 0.95), 3.85, 1e-12);
  EXPECT_DOUBLE_EQ(Quantile(x, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(Quantile({7}, 0.95), 7.0);
  EXPECT_EQ(Quantile({}, 0.5), 0.0);
  const Summary s = Summarize({5, 1, 3});
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.p95, 3.0 + 0.9 * 2.0);
}

}  // namespace
}  // namespace sensepath::experiments
