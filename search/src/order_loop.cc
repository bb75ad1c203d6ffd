#include "sensepath/search/order_loop.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "sensepath/core/angle.h"

namespace sensepath::search {

PlanResult SearchOrders(const Parameterization& p, OrderSequence orders,
                        const std::function<SearchReport(Evaluator&)>& method,
                        const PlanOptions& options, Budget& budget, Path empty) {
  PlanResult result;
  result.path = std::move(empty);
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
    Evaluator eval(p.For(order), SearchBounds::Angles(p.dim(), p.origin()), 0, &budget,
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
    if (report.status != PlanStatus::kOk && limited++ == 0) limit_message = report.message;
  }
  if (result.status == PlanStatus::kTimeLimit) {
    result.message = "time limit reached after " + std::to_string(searched) + " of " + total + " orders";
  } else if (limited > 0) {
    result.status = PlanStatus::kEvaluationLimit;
    result.message = limit_message + " (in " + std::to_string(limited) + " of " + total + " orders)";
  }
  const double unit = p.length_unit();
  for (auto& row : result.trace) row.back() *= unit;
  if (best_order.empty()) return result;
  result.path = p.PathAt(best_order, best_x);
  for (double& x : best_x) x = WrapTwoPi(x);  // reported in [0, 2 pi), whatever the origin
  const std::string variables = p.variables();
  result.details = {{"order", best_order},
                    {variables, best_x},
                    {"string_length", best * unit},
                    {"orders_searched", searched},
                    {"free_variables", p.dim()},
                    {"method", best_method}};
  result.details.update(p.Describe(best_order, best_x));
  if (options.record_trace) result.details["trace_columns"] = "order index, " + variables + "..., length";
  return result;
}

}  // namespace sensepath::search
