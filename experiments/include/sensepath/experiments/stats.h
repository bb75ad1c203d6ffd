#pragma once
// The thesis's statistics (§4.1.2). Path lengths and running times are bimodal (Fig. 4.1), so
// beside mean and standard deviation the spread is given by a one-sided confidence bound read
// from the probability density: the data are z-transformed, z = (x - mu) / sigma, binned into a
// 5,000-bin histogram, normalised to P_i = f_i / (N dz_i) so that sum P_i dz_i = 1, and the bound
// is the a with sum_{z_i <= a} P_i dz_i = p (p = 0.997), mapped back to data units; the lower end
// of the interval is zero (no negative lengths or times). Paired differences between two
// planners are close to normal, and their spread is given as mean + 3 sigma (§4.2.1, Fig. 4.6b).
// §4.2.1 also estimates the zero-step mean length by fitting f(x) = a x^2 + b (Fig. 4.7).

#include <cstdint>
#include <vector>

namespace sensepath::experiments {

/// Thesis §4.1.2: "histograms with 5,000 bins", "a confidence interval of 99.7 %".
inline constexpr int kPdfBins = 5000;
inline constexpr double kConfidence = 0.997;

/// The normalised z-score histogram (§4.1.2): bin centres z_i, densities P_i, common width dz.
struct ZPdf {
  double mean = 0.0;
  double stddev = 0.0;
  double dz = 0.0;
  std::vector<double> z;        ///< bin centres
  std::vector<double> density;  ///< P_i = f_i / (N dz); sum P_i dz = 1
};

/// Sample mean and standard deviation (N - 1 denominator; 0 for fewer than two values).
double Mean(const std::vector<double>& x);
double StdDev(const std::vector<double>& x);

/// Bins z-scores over [min z, max z] into `bins` equal bins. Empty input: empty pdf. Constant
/// data (sigma = 0): one bin holding everything.
ZPdf ZScorePdf(const std::vector<double>& x, int bins = kPdfBins);

/// The a (in z units) with sum_{z_i <= a} P_i dz = p, interpolated linearly inside the bin
/// where the cumulative sum reaches p.
double PdfQuantileZ(const ZPdf& pdf, double p = kConfidence);

/// The upper end of the one-sided p interval [0, bound] in data units: mu + a sigma (§4.1.2).
double OneSidedBound(const std::vector<double>& x, double p = kConfidence, int bins = kPdfBins);

/// The p-quantile (0 <= p <= 1) by linear interpolation between order statistics (the sample
/// quantile of Hyndman and Fan's definition 7, numpy's default); 0 for no data.
double Quantile(std::vector<double> x, double p);

struct Summary {
  int64_t n = 0;
  double mean = 0.0, stddev = 0.0, min = 0.0, max = 0.0;
  double bound = 0.0;  ///< OneSidedBound at kConfidence
  double median = 0.0, p95 = 0.0;  ///< Quantile at 0.5 and 0.95
};
Summary Summarize(const std::vector<double>& x);

/// Paired differences d_i = a_i - b_i (same scenarios): mean, sigma and mean + 3 sigma.
struct PairedSummary {
  int64_t n = 0;
  double mean = 0.0, stddev = 0.0, mean_plus_3sd = 0.0;
  double bound = 0.0;  ///< the §4.1.2 pdf bound of the differences, for comparison
};
PairedSummary SummarizePaired(const std::vector<double>& a, const std::vector<double>& b);

/// Least-squares f(x) = a x^2 + b (§4.2.1, Fig. 4.7: zero slope at zero step), solved with Ceres.
struct QuadraticFit {
  double a = 0.0;
  double b = 0.0;    ///< the predicted mean at zero step
  double rms = 0.0;  ///< root-mean-square residual
  bool converged = false;
};
/// Throws InputError with fewer than two distinct x values.
QuadraticFit FitZeroSlopeQuadratic(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace sensepath::experiments
