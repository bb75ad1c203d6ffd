#pragma once
// One planner for any (search method, parameterization) pair, so that a constrained-end
// planner is one registration line:
//   registry.Add<search::SearchPlanner<search::Bracket, dubins::Headings>>("dubins-bracket", ...);
// A method type M has a nested `struct Options` (Declare, IsValid) and
//   static SearchReport Run(const M::Options&, Evaluator&, uint64_t seed);
// and may have static void Check(const M::Options&, const SearchSize&, const std::string& planner)
// to refuse, before any work, what cannot finish (the grid). A parameterization type is
// described in parameterization.h. The planner's options are the method's, then `order`, then
// the parameterization's.

#include <cmath>
#include <string>

#include "sensepath/core/options.h"
#include "sensepath/core/planner.h"
#include "sensepath/search/order_loop.h"
#include "sensepath/search/orders.h"
#include "sensepath/search/parameterization.h"

namespace sensepath::search {

template <class Method, class Param>
struct SearchPlannerOptions : Method::Options, Param::Options {
  std::string order;  ///< "" = all n! orders

  void Declare(OptionSet& set) {
    Method::Options::Declare(set);
    set.Add("order", &order, "fixed target order, e.g. 2,0,1 (empty: all n! orders)");
    Param::Options::Declare(set);
  }
  bool IsValid(std::string* error) const {
    return Method::Options::IsValid(error) && OrderSyntaxOk(order, error) &&
           Param::Options::IsValid(error);
  }
};

template <class Method, class Param>
class SearchPlanner : public PlannerWithOptions<SearchPlannerOptions<Method, Param>> {
 public:
  using PlannerWithOptions<SearchPlannerOptions<Method, Param>>::PlannerWithOptions;

 private:
  using PlannerWithOptions<SearchPlannerOptions<Method, Param>>::options_;

  PlanResult DoPlan(const Scenario& scenario, const PlanOptions& options,
                    Budget& budget) const override {
    const std::unique_ptr<Parameterization> p = Param::Make(options_, scenario);
    OrderSequence orders(options_.order, p->targets());
    const typename Method::Options& method = options_;
    if constexpr (requires { Method::Check(method, SearchSize{}, std::string()); })
      Method::Check(method, {orders.size(), p->dim(), std::isfinite(options.time_limit_s)},
                    this->name());
    return SearchOrders(
        *p, std::move(orders),
        [&](Evaluator& eval) { return Method::Run(method, eval, options.seed); }, options, budget,
        Path(scenario.start, scenario.vehicle.turn_radius));
  }
};

}  // namespace sensepath::search
