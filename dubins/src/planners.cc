#include "sensepath/dubins/planners.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"

namespace sensepath::dubins {

namespace {

bool OrderSyntaxOk(const std::string& order, std::string* error) {
  for (char c : order)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == ',')) {
      *error = "order must be target indices separated by commas, e.g. order=2,0,1";
      return false;
    }
  return true;
}

bool Positive(double v, const char* key, std::string* error) {
  if (std::isfinite(v) && v > 0.0) return true;
  *error = std::string(key) + " must be positive";
  return false;
}

void AddOrder(OptionSet& set, std::string* order) {
  set.Add("order", order, "fixed target order, e.g. 2,0,1 (empty: all n! orders)");
}

}  // namespace

SearchReport RunMethod(const BracketPlannerOptions& o, Evaluator& eval, uint64_t) {
  return BracketSearch(eval, {Radians(o.initial_step_deg), o.step_factor, Radians(o.min_step_deg),
                              o.max_iterations});
}
SearchReport RunMethod(const BoundaryPlannerOptions& o, Evaluator& eval, uint64_t) {
  return BracketBoundarySearch(eval,
                               {Radians(o.initial_step_deg), Radians(o.min_step_deg), o.max_iterations});
}
SearchReport RunMethod(const ParabolaPlannerOptions& o, Evaluator& eval, uint64_t) {
  ParabolaOptions p;
  p.initial_step = Radians(o.initial_step_deg);
  p.x_tol = Radians(o.x_tol_deg);
  p.max_iterations = o.max_iterations;
  p.max_sweeps = o.max_sweeps;
  return ParabolaSearch(eval, p);
}
SearchReport RunMethod(const NloptPlannerOptions& o, Evaluator& eval, uint64_t seed) {
  return NloptSearch(eval, {o.algorithm, o.local_algorithm, o.max_evaluations,
                            o.local_evaluations, o.x_tol, seed});
}
SearchReport RunMethod(const IpoptPlannerOptions& o, Evaluator& eval, uint64_t) {
  GridSearch(eval, std::max(1, static_cast<int>(std::ceil(360.0 / o.start_step_deg - 1e-9))));
  const int64_t grid = eval.evaluations();
  if (eval.stopped()) return {};
  SearchReport r = IpoptSearch(eval, {o.fd_step, o.max_iterations, o.tol}, eval.best_x());
  r.details["start_grid_evaluations"] = grid;
  return r;
}

// ---- options ----

void GlobalOptions::Declare(OptionSet& set) {
  set.Add("resolution_deg", &resolution_deg, "heading grid step in degrees (p = 360 / step)",
          1e-3, 360.0);
  set.Add("max_strings", &max_strings, "refuse grids of more strings than this (n! p^(n-1))", 1.0);
  set.Add("threads", &threads, "worker threads (0 = all cores)", 0, 256);
  AddOrder(set, &order);
}
bool GlobalOptions::IsValid(std::string* error) const {
  if (!Positive(resolution_deg, "resolution_deg", error)) return false;
  if (threads < 0) {
    *error = "threads must be >= 0";
    return false;
  }
  return OrderSyntaxOk(order, error);
}
void CheckGridStrings(const std::string& planner, double strings, double max_strings) {
  if (!(strings > max_strings)) return;
  char count[32];
  std::snprintf(count, sizeof count, "%.3g", strings);
  throw InputError(planner + ": the grid would evaluate " + count +
                   " strings (more than max_strings); raise resolution_deg or fix the order");
}

int GlobalOptions::points() const {
  return std::max(1, static_cast<int>(std::lround(360.0 / resolution_deg)));
}

void BracketPlannerOptions::Declare(OptionSet& set) {
  set.Add("initial_step_deg", &initial_step_deg, "coarse grid step (degrees)", 1e-6, 360.0);
  set.Add("step_factor", &step_factor, "step shrink per refinement; interval = old step either side",
          1e-3, 0.5);
  set.Add("min_step_deg", &min_step_deg, "stop when the step is below this (degrees)", 1e-12, 360.0);
  set.Add("max_iterations", &max_iterations, "refinement cap", 0);
  AddOrder(set, &order);
}
bool BracketPlannerOptions::IsValid(std::string* error) const {
  if (!Positive(initial_step_deg, "initial_step_deg", error) ||
      !Positive(min_step_deg, "min_step_deg", error))
    return false;
  if (!(step_factor > 0.0 && step_factor <= 0.5)) {
    *error = "step_factor must be in (0, 0.5]";
    return false;
  }
  return OrderSyntaxOk(order, error);
}

void BoundaryPlannerOptions::Declare(OptionSet& set) {
  set.Add("initial_step_deg", &initial_step_deg, "coarse grid step (degrees)", 1e-6, 360.0);
  set.Add("min_step_deg", &min_step_deg, "stop when the half interval is below this (degrees)",
          1e-12, 360.0);
  set.Add("max_iterations", &max_iterations, "halving cap", 0);
  AddOrder(set, &order);
}
bool BoundaryPlannerOptions::IsValid(std::string* error) const {
  if (!Positive(initial_step_deg, "initial_step_deg", error) ||
      !Positive(min_step_deg, "min_step_deg", error))
    return false;
  return OrderSyntaxOk(order, error);
}

void ParabolaPlannerOptions::Declare(OptionSet& set) {
  set.Add("initial_step_deg", &initial_step_deg, "coarse grid step and first bracket (degrees)",
          1e-6, 360.0);
  set.Add("x_tol_deg", &x_tol_deg, "stop a line search when its bracket is below this (degrees)",
          1e-12, 360.0);
  set.Add("max_iterations", &max_iterations, "parabola steps per line search", 0);
  set.Add("max_sweeps", &max_sweeps, "sweeps over the coordinates", 1);
  AddOrder(set, &order);
}
bool ParabolaPlannerOptions::IsValid(std::string* error) const {
  if (!Positive(initial_step_deg, "initial_step_deg", error) ||
      !Positive(x_tol_deg, "x_tol_deg", error))
    return false;
  return OrderSyntaxOk(order, error);
}

void NloptPlannerOptions::Declare(OptionSet& set) {
  set.Add("algorithm", &algorithm, "NLopt algorithm name (GN_DIRECT_L, GN_CRS2_LM, G_MLSL_LDS, LN_BOBYQA, ...)");
  set.Add("local_algorithm", &local_algorithm, "local polish and MLSL's local optimizer, or none");
  set.Add("max_evaluations", &max_evaluations, "evaluation budget of the global stage, per order", 1);
  set.Add("local_evaluations", &local_evaluations, "evaluation budget of the polish, per order", 1);
  set.Add("x_tol", &x_tol, "absolute heading tolerance (rad)", 0.0);
  AddOrder(set, &order);
}
bool NloptPlannerOptions::IsValid(std::string* error) const {
  try {
    CheckNloptAlgorithm(algorithm, "algorithm");
    CheckNloptAlgorithm(local_algorithm, "local_algorithm");
  } catch (const InputError& e) {
    *error = e.what();
    return false;
  }
  if (max_evaluations < 1 || local_evaluations < 1) {
    *error = "max_evaluations and local_evaluations must be at least 1";
    return false;
  }
  return OrderSyntaxOk(order, error);
}

void IpoptPlannerOptions::Declare(OptionSet& set) {
  set.Add("fd_step", &fd_step, "finite-difference step for the gradient (rad)", 1e-12, 1.0);
  set.Add("max_iterations", &max_iterations, "Ipopt max_iter", 1);
  set.Add("tol", &tol, "Ipopt tol", 1e-14, 1.0);
  set.Add("start_step_deg", &start_step_deg, "coarse grid step giving the start point (degrees)",
          1e-3, 360.0);
  AddOrder(set, &order);
}
bool IpoptPlannerOptions::IsValid(std::string* error) const {
  if (!Positive(fd_step, "fd_step", error) || !Positive(tol, "tol", error) ||
      !Positive(start_step_deg, "start_step_deg", error))
    return false;
  return OrderSyntaxOk(order, error);
}

// ---- the generic-search planners ----

PlanResult SearchOrders(const Parameterization& p, OrderSequence orders,
                        const std::function<SearchReport(Evaluator&)>& method,
                        const PlanOptions& options, Budget& budget, const Pose& start, double rho) {
  PlanResult result;
  result.path = Path(start, rho);
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> order, best_order;
  std::vector<double> best_x;
  nlohmann::json best_method;
  int64_t searched = 0, limited = 0;
  std::string limit_message;
  char total[32];
  std::snprintf(total, sizeof total, "%.4g", orders.size());
  while (orders.Next(&order)) {
    if (searched > 0 && budget.TimeUpNow()) {  // an evaluator evaluates its first point anyway
      result.status = PlanStatus::kTimeLimit;
      break;
    }
    Evaluator eval(p.objective(order), SearchBounds::Headings(p.dim), 0, &budget,
                   options.record_trace ? &result.trace : nullptr, static_cast<double>(searched));
    // Without a time limit a grid that cannot finish is refused; with one, any grid runs
    // until the time is up.
    eval.set_max_grid_points(std::isfinite(options.time_limit_s)
                                 ? std::numeric_limits<double>::infinity()
                                 : kMaxGridPoints / orders.size());
    const SearchReport report = method(eval);
    ++searched;
    result.stats.evaluations += eval.evaluations();
    result.stats.iterations += report.iterations;
    if (eval.best_f() < best) {
      best = eval.best_f();
      best_order = order;
      best_x = eval.best_x();
      best_method = report.details;
      budget.MarkBest();
    }
    if (eval.status() == PlanStatus::kTimeLimit) {
      result.status = PlanStatus::kTimeLimit;
      break;
    }
    if (report.status != PlanStatus::kOk) {
      if (limited++ == 0) limit_message = report.message;
    }
  }
  if (result.status == PlanStatus::kTimeLimit) {
    result.message = "time limit reached after " + std::to_string(searched) + " of " + total + " orders";
  } else if (limited > 0) {
    result.status = PlanStatus::kEvaluationLimit;
    result.message = limit_message + " (in " + std::to_string(limited) + " of " + total + " orders)";
  }
  if (best_order.empty()) return result;
  result.path = p.path(best_order, best_x);
  result.details = {{"order", best_order},
                    {p.variables, best_x},
                    {"string_length", best},
                    {"orders_searched", searched},
                    {"free_variables", p.dim},
                    {"method", best_method}};
  if (p.describe) result.details.update(p.describe(best_order, best_x));
  if (options.record_trace)
    result.details["trace_columns"] = "order index, " + p.variables + "..., length";
  return result;
}

template <class OptionsT>
PlanResult SearchPlanner<OptionsT>::DoPlan(const Scenario& scenario, const PlanOptions& options,
                                           Budget& budget) const {
  const StringProblem problem = StringProblem::From(scenario);
  const int n = problem.size();
  const bool reduced = std::is_same_v<OptionsT, ReducedOptions> && n >= 2;
  Parameterization p;
  p.dim = reduced ? 1 : n - 1;
  p.variables = reduced ? "psi1" : "headings";
  p.objective = [&](const std::vector<int>& order) {
    return HeadingObjective(problem, order, reduced);
  };
  p.path = [&](const std::vector<int>& order, const std::vector<double>& x) {
    return reduced ? ReducedStringPath(problem, order, x[0]) : StringPath(problem, order, x);
  };
  if (reduced)
    p.describe = [&](const std::vector<int>& order, const std::vector<double>& x) {
      return nlohmann::json{{"headings", ReducedHeadings(problem, order, x[0])}};
    };
  return SearchOrders(
      p, OrderSequence(options_.order, n),
      [&](Evaluator& eval) { return RunMethod(options_, eval, options.seed); }, options, budget,
      scenario.start, problem.rho);
}

template class SearchPlanner<BracketPlannerOptions>;
template class SearchPlanner<BoundaryPlannerOptions>;
template class SearchPlanner<ParabolaPlannerOptions>;
template class SearchPlanner<NloptPlannerOptions>;
template class SearchPlanner<IpoptPlannerOptions>;
template class SearchPlanner<ReducedOptions>;

}  // namespace sensepath::dubins
