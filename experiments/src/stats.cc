#include "sensepath/experiments/stats.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "sensepath/core/error.h"

namespace sensepath::experiments {

double Mean(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  double s = 0.0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double StdDev(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = Mean(x);
  double s = 0.0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

ZPdf ZScorePdf(const std::vector<double>& x, int bins) {
  ZPdf pdf;
  if (x.empty() || bins < 1) return pdf;
  pdf.mean = Mean(x);
  pdf.stddev = StdDev(x);
  const double n = static_cast<double>(x.size());
  if (!(pdf.stddev > 0.0)) {  // constant data: all mass at z = 0
    pdf.dz = 1.0;
    pdf.z = {0.0};
    pdf.density = {1.0};
    return pdf;
  }
  // z transform (§4.1.2): z = (x - mu) / sigma.
  double lo = (x.front() - pdf.mean) / pdf.stddev, hi = lo;
  for (double v : x) {
    const double z = (v - pdf.mean) / pdf.stddev;
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  pdf.dz = (hi - lo) / bins;
  std::vector<int64_t> f(bins, 0);
  for (double v : x) {
    const double z = (v - pdf.mean) / pdf.stddev;
    int i = static_cast<int>((z - lo) / pdf.dz);
    f[std::clamp(i, 0, bins - 1)]++;
  }
  pdf.z.resize(bins);
  pdf.density.resize(bins);
  for (int i = 0; i < bins; ++i) {
    pdf.z[i] = lo + (i + 0.5) * pdf.dz;
    pdf.density[i] = static_cast<double>(f[i]) / (n * pdf.dz);  // P_i = f_i / (N dz_i)
  }
  return pdf;
}

double PdfQuantileZ(const ZPdf& pdf, double p) {
  if (pdf.z.empty()) return 0.0;
  double cum = 0.0;
  for (size_t i = 0; i < pdf.z.size(); ++i) {
    const double mass = pdf.density[i] * pdf.dz;
    if (cum + mass >= p && mass > 0.0) {
      const double left = pdf.z[i] - 0.5 * pdf.dz;
      return left + (p - cum) / mass * pdf.dz;
    }
    cum += mass;
  }
  return pdf.z.back() + 0.5 * pdf.dz;
}

double OneSidedBound(const std::vector<double>& x, double p, int bins) {
  if (x.empty()) return 0.0;
  const ZPdf pdf = ZScorePdf(x, bins);
  // The interval is [0, bound]: lengths and times are never negative (§4.1.2).
  return std::max(0.0, pdf.mean + PdfQuantileZ(pdf, p) * pdf.stddev);
}

double Quantile(std::vector<double> x, double p) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const double h = (static_cast<double>(x.size()) - 1.0) * std::clamp(p, 0.0, 1.0);
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (h - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

Summary Summarize(const std::vector<double>& x) {
  Summary s;
  s.n = static_cast<int64_t>(x.size());
  if (x.empty()) return s;
  s.mean = Mean(x);
  s.stddev = StdDev(x);
  s.min = *std::min_element(x.begin(), x.end());
  s.max = *std::max_element(x.begin(), x.end());
  s.bound = OneSidedBound(x);
  s.median = Quantile(x, 0.5);
  s.p95 = Quantile(x, 0.95);
  return s;
}

PairedSummary SummarizePaired(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw InputError("paired data: the two samples differ in size");
  std::vector<double> d(a.size());
  for (size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
  PairedSummary s;
  s.n = static_cast<int64_t>(d.size());
  s.mean = Mean(d);
  s.stddev = StdDev(d);
  s.mean_plus_3sd = s.mean + 3.0 * s.stddev;  // §4.2.1: differences are normal, 3 sigma
  if (!d.empty()) {
    const ZPdf pdf = ZScorePdf(d);
    s.bound = pdf.mean + PdfQuantileZ(pdf) * pdf.stddev;  // differences may be negative
  }
  return s;
}

namespace {
struct QuadraticResidual {
  QuadraticResidual(double x, double y) : x_(x), y_(y) {}
  template <typename T>
  bool operator()(const T* const a, const T* const b, T* residual) const {
    residual[0] = T(y_) - (a[0] * T(x_ * x_) + b[0]);
    return true;
  }
  double x_, y_;
};
}  // namespace

QuadraticFit FitZeroSlopeQuadratic(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw InputError("fit: x and y differ in size");
  std::set<double> distinct(x.begin(), x.end());
  if (distinct.size() < 2) throw InputError("fit: need mean lengths at two or more step sizes");
  QuadraticFit fit;
  // Start from the line through the first and last point in x^2.
  fit.a = 0.0;
  fit.b = Mean(y);
  ceres::Problem problem;
  for (size_t i = 0; i < x.size(); ++i)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<QuadraticResidual, 1, 1, 1>(new QuadraticResidual(x[i], y[i])),
        nullptr, &fit.a, &fit.b);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.function_tolerance = 1e-15;
  options.gradient_tolerance = 1e-15;
  options.parameter_tolerance = 1e-15;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  fit.converged = summary.IsSolutionUsable();
  double ss = 0.0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (fit.a * x[i] * x[i] + fit.b);
    ss += r * r;
  }
  fit.rms = std::sqrt(ss / static_cast<double>(x.size()));
  return fit;
}

}  // namespace sensepath::experiments
