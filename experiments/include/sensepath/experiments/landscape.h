#pragma once
// Path-length landscapes (thesis Figs. 2.6 and 2.9) of a scenario under either constrained-end
// parameterization, and a number for how rugged one is, so "far is smooth, close is rugged"
// (§2.3) can be shown with numbers.

#include <string>
#include <vector>

#include "sensepath/core/options.h"
#include "sensepath/core/scenario.h"
#include "sensepath/experiments/builtin.h"
#include "sensepath/search/landscape.h"
#include "sensepath/search/parameterization.h"

namespace sensepath::experiments {

struct LandscapeRequest {
  std::string param = "linkage";  ///< a registered parameterization: dubins (headings, §2.2),
                                  ///< dubins-reduced (§2.2.3), linkage (§2.3)
  std::vector<int> order;         ///< empty: 0, 1, ..., n-1
  int dim0 = 0, dim1 = -1;        ///< swept variables (dim1 < 0: 1-D)
  int points = 360;               ///< grid points per swept variable over [0, 2 pi)
  std::vector<double> base;       ///< the other variables (empty: all zero)
  KeyValues options;              ///< the parameterization's (linkage: standoff, offset, breakage)
};

/// The most grid points a landscape evaluates (2000 x 2000 in 2-D; seconds, and an 80 MB CSV).
inline constexpr double kMaxLandscapePoints = 4e6;

/// The grid of `request.param` from `registry` (the built-in parameterizations by default);
/// throws InputError naming a bad field (unknown param, dims out of range, ...) before any work.
search::Landscape ComputeLandscape(const Scenario& scenario, const LandscapeRequest& request,
                                   const search::ParameterizationRegistry& registry =
                                       BuiltinParameterizations());
/// The free variables of the built-in parameterization `param` for `scenario` (n - 1, 1, or n;
/// 2n for linkage with offset=free among `options`). Throws InputError on a bad param or option.
int LandscapeDimension(const Scenario& scenario, const std::string& param,
                       const KeyValues& options = {});

/// Ruggedness along every grid line (the rows and, in 2-D, the columns): a jump is a step of the
/// length between neighbouring grid points larger than `jump_rt_per_rad` turning radii per
/// radian of the swept variable, far above the slope a smooth length function of an angle can
/// have (a few R_t per radian); the total variation is the sum of |steps|, in R_t.
struct Roughness {
  int lines = 0;
  double jumps_per_line = 0.0;
  double total_variation_rt = 0.0;  ///< mean per line
  double largest_jump_rt = 0.0;
};
Roughness MeasureRoughness(const search::Landscape& landscape, double turn_radius,
                           double jump_rt_per_rad = 10.0);

/// CSV with a header: "x0,length" or "x0,x1,length" (radians, scenario units).
std::string LandscapeCsv(const search::Landscape& landscape);

}  // namespace sensepath::experiments
