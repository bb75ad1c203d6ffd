#include "sensepath/dubins/planners.h"

#include <algorithm>
#include <cmath>

#include "sensepath/search/orders.h"

namespace sensepath::dubins {

void GlobalOptions::Declare(OptionSet& set) {
  set.Add("resolution_deg", &resolution_deg, "heading grid step in degrees (p = 360 / step)",
          1e-3, 360.0);
  set.Add("max_strings", &max_strings, "refuse grids of more strings than this (n! p^(n-1))", 1.0);
  set.Add("threads", &threads, "worker threads (0 = all cores)", 0, 256);
  set.Add("order", &order, "fixed target order, e.g. 2,0,1 (empty: all n! orders)");
}

bool GlobalOptions::IsValid(std::string* error) const { return search::OrderSyntaxOk(order, error); }

int GlobalOptions::points() const {
  return std::max(1, static_cast<int>(std::lround(360.0 / resolution_deg)));
}

}  // namespace sensepath::dubins
