#pragma once
// Central differences for gradient tests: the reference an analytic gradient is checked against.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace sensepath::testing {

/// d f / d x[i] by central differences of step 1e-5, when the objective is smooth there: that
/// is, when steps of 1e-4 and 1e-5 agree to 1e-6 of max(|derivative|, unit). Else nothing (a
/// switch of word or configuration lies within the step). `unit` is the derivative's scale.
template <class F>
std::optional<double> SmoothDerivative(const F& f, std::vector<double> x, size_t i, double unit) {
  const double at = x[i];
  auto central = [&](double h) {
    x[i] = at + h;
    const double up = f(x);
    x[i] = at - h;
    const double down = f(x);
    return (up - down) / (2.0 * h);
  };
  const double coarse = central(1e-4), fine = central(1e-5);
  if (std::abs(coarse - fine) > 1e-6 * std::max(std::abs(fine), unit)) return std::nullopt;
  return fine;
}

}  // namespace sensepath::testing
