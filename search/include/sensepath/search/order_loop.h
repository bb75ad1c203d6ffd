#pragma once
// The loop over target orders every constrained-end search runs (thesis §2.2: the shortest
// string over all n! orders, or over a given order).

#include <functional>

#include "sensepath/core/planner.h"
#include "sensepath/search/evaluator.h"
#include "sensepath/search/orders.h"
#include "sensepath/search/parameterization.h"

namespace sensepath::search {

/// Runs `method` on every order of `orders` and keeps the shortest string; fills the path
/// (`empty` when nothing was evaluated), evaluations, iterations, the trace and details
/// ("order", the winning point under p.variables(), "string_length", "orders_searched",
/// "free_variables", "method", and p.Describe()). The status is time_limit when the time ran
/// out (checked between orders too), else evaluation_limit when the method's own budget ended
/// its search of any order (the message names the budget), else ok.
PlanResult SearchOrders(const Parameterization& p, OrderSequence orders,
                        const std::function<SearchReport(Evaluator&)>& method,
                        const PlanOptions& options, Budget& budget, Path empty);

}  // namespace sensepath::search
