#include "sensepath/search/landscape.h"

#include "sensepath/core/error.h"

namespace sensepath::search {

Landscape EvaluateLandscape(const Objective& f, const std::vector<double>& base, int dim0, int n0,
                            int dim1, int n1, double lower, double upper) {
  if (dim0 < 0 || dim0 >= static_cast<int>(base.size()) || n0 < 1 ||
      dim1 >= static_cast<int>(base.size()) || (dim1 >= 0 && (n1 < 1 || dim1 == dim0)))
    throw InputError("landscape: bad dimensions or point counts");
  Landscape out;
  out.dim0 = dim0;
  out.dim1 = dim1;
  for (int i = 0; i < n0; ++i) out.axis0.push_back(lower + (upper - lower) * i / n0);
  if (dim1 >= 0)
    for (int j = 0; j < n1; ++j) out.axis1.push_back(lower + (upper - lower) * j / n1);
  const size_t rows = dim1 >= 0 ? out.axis1.size() : 1;
  std::vector<double> x = base;
  for (size_t j = 0; j < rows; ++j) {
    if (dim1 >= 0) x[dim1] = out.axis1[j];
    for (size_t i = 0; i < out.axis0.size(); ++i) {
      x[dim0] = out.axis0[i];
      out.values.push_back(f.value(x));
    }
  }
  return out;
}

}  // namespace sensepath::search
