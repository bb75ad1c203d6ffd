#include "sensepath/linkage/planners.h"

#include <cmath>

#include "sensepath/core/error.h"
#include "sensepath/dubins/dubins_string.h"

namespace sensepath::linkage {

void GeometryOptions::Declare(OptionSet& set) {
  set.Add("standoff", &standoff, "sensor standoff s: target sensed this far ahead", 0.0);
  set.Add("offset", &offset,
          "sensor offset d: both, plus, minus, zero, a number (left positive), or free (a search "
          "variable per segment)");
  set.Add("breakage", &breakage, "fix of a broken linkage", {"lengthen", "other_turn"});
}

bool GeometryOptions::IsValid(std::string* error) const {
  if (offset == "both" || offset == "plus" || offset == "minus" || offset == "zero" ||
      offset == "free")
    return true;
  const std::optional<double> d = ParseNumber(offset);
  if (d && std::isfinite(*d)) return true;
  *error = "offset must be both, plus, minus, zero, free or a number, not '" + offset + "'";
  return false;
}

LinkageProblem GeometryOptions::Problem(const Scenario& scenario) const {
  LinkageProblem p;
  p.start = scenario.start;
  p.targets = scenario.targets;
  p.turn_radius = scenario.vehicle.turn_radius;
  if (offset == "free") {
    p.free_offset = OffsetRangeAt(scenario.sensor, standoff);
    p.sensors = {SensorPoint{standoff, 0.0}};
  } else {
    p.sensors = SensorPoints(scenario.sensor, standoff, offset);
  }
  p.fix = BreakageFixFromString(breakage);
  return p;
}

void GridOptions::Declare(OptionSet& set) {
  set.Add("resolution_deg", &resolution_deg, "grid step per variable in degrees (p = 360 / step)",
          1e-3, 360.0);
  set.Add("max_strings", &max_strings, "refuse grids of more strings than this (n! p^n)", 1.0);
  set.Add("order", &order, "fixed target order, e.g. 2,0,1 (empty: all n! orders)");
}

bool GridOptions::IsValid(std::string* error) const {
  if (!(resolution_deg > 0.0)) {
    *error = "resolution_deg must be positive";
    return false;
  }
  return true;
}

namespace {

dubins::SearchReport RunMethod(const GridOptions& o, dubins::Evaluator& eval, uint64_t) {
  dubins::GridSearch(eval, std::max(1, static_cast<int>(std::lround(360.0 / o.resolution_deg))));
  return {};
}
using dubins::RunMethod;

}  // namespace

template <class SearchOptionsT>
PlanResult LinkagePlanner<SearchOptionsT>::DoPlan(const Scenario& scenario,
                                                  const PlanOptions& options, Budget& budget) const {
  const LinkageProblem problem = options_.Problem(scenario);
  const int n = problem.size();
  const dubins::OrderSequence orders(options_.order, n);
  if constexpr (std::is_same_v<SearchOptionsT, GridOptions>) {
    const double p = std::max(1.0, std::round(360.0 / options_.resolution_deg));
    const double strings = orders.size() * std::pow(p, problem.dim());
    if (!std::isfinite(options.time_limit_s))
      dubins::CheckGridStrings(this->name(), strings, options_.max_strings);
  }
  dubins::Parameterization param;
  param.dim = problem.dim();
  param.variables = problem.free_offset ? "phi1_theta" : "phi1";
  param.objective = [&](const std::vector<int>& order) { return LinkageObjective(problem, order); };
  param.path = [&](const std::vector<int>& order, const std::vector<double>& phi) {
    return BuildLinkageString(problem, order, phi).ToPath(problem.start, problem.turn_radius);
  };
  param.describe = [&](const std::vector<int>& order, const std::vector<double>& phi) {
    const LinkageString s = BuildLinkageString(problem, order, phi);
    nlohmann::json segs = nlohmann::json::array();
    for (const auto& seg : s.segments)
      segs.push_back({{"second_turn", seg.second_turn > 0 ? "R" : "L"},
                      {"offset", seg.sensor.offset},
                      {"lengthened", seg.lengthened},
                      {"l", {seg.l1, seg.l2, seg.l3, seg.l4}}});
    return nlohmann::json{{"segments", segs}};
  };
  const SearchOptionsT& search = options_;
  return dubins::SearchOrders(
      param, orders, [&](dubins::Evaluator& eval) { return RunMethod(search, eval, options.seed); },
      options, budget, problem.start, problem.turn_radius);
}

template class LinkagePlanner<GridOptions>;
template class LinkagePlanner<dubins::BracketPlannerOptions>;
template class LinkagePlanner<dubins::NloptPlannerOptions>;
template class LinkagePlanner<dubins::IpoptPlannerOptions>;

}  // namespace sensepath::linkage
