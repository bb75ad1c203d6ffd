#include "sensepath/experiments/landscape.h"

#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/builtin.h"

namespace sensepath::experiments {

int LandscapeDimension(const Scenario& scenario, const std::string& param, const KeyValues& options) {
  // Every parameterization is of open strings.
  if (scenario.closed()) throw InputError("landscape: closed tours are not supported");
  return BuiltinParameterizations().Create(param, scenario, options)->dim();
}

search::Landscape ComputeLandscape(const Scenario& scenario, const LandscapeRequest& r,
                                   const search::ParameterizationRegistry& registry) {
  if (scenario.closed()) throw InputError("landscape: closed tours are not supported");
  const std::unique_ptr<search::Parameterization> p = registry.Create(r.param, scenario, r.options);
  const int n = p->targets(), dim = p->dim();
  if (dim == 0) throw InputError("the " + r.param + " parameterization has no free variable here");
  std::vector<int> order = r.order;
  if (order.empty()) {
    order.resize(n);
    std::iota(order.begin(), order.end(), 0);
  }
  if (static_cast<int>(order.size()) != n) throw InputError("--order must list every target once");
  if (r.dim0 < 0 || r.dim0 >= dim) throw InputError("--dims: variable out of range 0.." + std::to_string(dim - 1));
  if (r.dim1 >= dim || r.dim1 == r.dim0) throw InputError("--dims: second variable out of range or repeated");
  if (r.points < 2 || r.points > 100000) throw InputError("--points must be in 2..100000");
  // A 2-D grid grows as points^2 (and its CSV with it): refuse one that cannot finish.
  const double total = r.dim1 >= 0 ? static_cast<double>(r.points) * r.points : r.points;
  if (total > kMaxLandscapePoints) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "--points %d over two variables is %.3g grid points, over the limit of %.3g; "
                  "use --points %d or fewer", r.points, total, kMaxLandscapePoints,
                  static_cast<int>(std::sqrt(kMaxLandscapePoints)));
    throw InputError(text);
  }
  std::vector<double> base = r.base.empty() ? std::vector<double>(dim, 0.0) : r.base;
  if (static_cast<int>(base.size()) != dim)
    throw InputError("--base needs " + std::to_string(dim) + " values");
  search::Landscape l = search::EvaluateLandscape(p->For(order), base, r.dim0, r.points, r.dim1,
                                                  r.dim1 >= 0 ? r.points : 0, 0.0, kTwoPi);
  for (double& v : l.values) v *= p->length_unit();  // in the scenario's unit
  return l;
}

Roughness MeasureRoughness(const search::Landscape& l, double turn_radius, double jump_rt_per_rad) {
  Roughness out;
  int jumps = 0;
  double tv = 0.0;
  auto line = [&](const std::vector<double>& axis, auto value) {
    if (axis.size() < 2) return;
    const double dx = axis[1] - axis[0];
    double line_tv = 0.0;
    for (size_t i = 0; i + 1 < axis.size(); ++i) {
      const double step = std::abs(value(i + 1) - value(i)) / turn_radius;
      line_tv += step;
      if (step > jump_rt_per_rad * dx) {
        ++jumps;
        out.largest_jump_rt = std::max(out.largest_jump_rt, step);
      }
    }
    tv += line_tv;
    ++out.lines;
  };
  const size_t n1 = std::max<size_t>(1, l.axis1.size());
  for (size_t j = 0; j < n1; ++j) line(l.axis0, [&](size_t i) { return l.value(i, j); });
  if (!l.axis1.empty())
    for (size_t i = 0; i < l.axis0.size(); ++i) line(l.axis1, [&](size_t j) { return l.value(i, j); });
  if (out.lines > 0) {
    out.jumps_per_line = static_cast<double>(jumps) / out.lines;
    out.total_variation_rt = tv / out.lines;
  }
  return out;
}

std::string LandscapeCsv(const search::Landscape& l) {
  std::ostringstream o;
  o.precision(10);
  if (l.axis1.empty()) {
    o << "x0,length\n";
    for (size_t i = 0; i < l.axis0.size(); ++i) o << l.axis0[i] << "," << l.value(i) << "\n";
  } else {
    o << "x0,x1,length\n";
    for (size_t j = 0; j < l.axis1.size(); ++j)
      for (size_t i = 0; i < l.axis0.size(); ++i)
        o << l.axis0[i] << "," << l.axis1[j] << "," << l.value(i, j) << "\n";
  }
  return o.str();
}

}  // namespace sensepath::experiments
