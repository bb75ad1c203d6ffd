// `sensepath bound`: a certified lower bound for one scenario beside the best path a planner
// finds, and the gap between them (docs/formats.md, "Bound, schema sensepath.bound/1").
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.h"
#include "sensepath/bounds/tour_bound.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/builtin.h"

namespace sensepath::cli {

namespace {

// Planners tried for the upper bound when none is named: the first that serves the scenario.
const char* const kUpperPlanners[] = {"touring", "optimal", "dubins-global", "nilrta"};

}  // namespace

Command AddBoundCommand(CLI::App& parent) {
  struct Args {
    ScenarioFlags scenario;
    std::string planner;
    std::vector<std::string> opts;
    LimitFlags limits;
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* app = parent.add_subcommand(
      "bound",
      "Certified lower bound on every path that senses all targets, the best path of a planner "
      "as upper bound, and the gap upper / lower - 1");
  a->scenario.AddTo(*app);
  app->add_option("--planner", a->planner,
                  "Planner for the upper bound (default: the first of touring, optimal, "
                  "dubins-global, nilrta that serves the scenario)");
  app->add_option("--opt", a->opts, "Bound option key=value (repeatable; arc_pieces, ...)");
  a->limits.AddTo(*app);  // the time limit is shared: half for the planner, the rest for the bound
  app->add_flag("--json", a->json, "Print one JSON object");
  return {app, [a]() -> int {
            const Scenario scenario = a->scenario.Read();
            bounds::TourBoundOptions options;
            {
              OptionSet set;
              options.Declare(set);
              set.Apply(ParseKeyValues(a->opts), "bound");
              if (const std::string error = OptionsError(options); !error.empty())
                throw InputError("bound: " + error);
            }
            PlanOptions po;
            a->limits.ApplyTo(po);
            const double limit = po.time_limit_s;
            const auto registry = experiments::BuiltinRegistry();
            std::string name = a->planner;
            if (name.empty()) {
              for (const char* n : kUpperPlanners)
                if (const auto* e = registry.Find(n); e && e->capabilities.Missing(scenario).empty()) {
                  name = n;
                  break;
                }
            }
            PlanResult plan;
            double upper = std::numeric_limits<double>::infinity();
            if (!name.empty()) {
              po.time_limit_s = 0.5 * limit;
              plan = registry.Create(name)->Plan(scenario, po);
              if (plan.status == PlanStatus::kInvalidInput) throw InputError(plan.message);
              if (plan.usable()) upper = plan.length;
            }
            const double remaining =
                std::isfinite(limit) ? std::max(1e-3, limit - plan.stats.wall_s) : limit;
            const bounds::TourBound b = bounds::TourLowerBound(scenario, options, upper, remaining, po.memory_limit_mb);
            if (b.status == PlanStatus::kInvalidInput) throw InputError(b.message);
            const double rt = scenario.vehicle.turn_radius;
            // The bound's own path may be shorter than the planner's (TourBound::upper_path).
            const double planner_gap = bounds::RelativeGap(upper, b.lower_bound);
            const bool own = !b.upper_path.empty();
            if (own) {
              upper = b.upper_bound;
              name = "bound";
            }
            const double gap = bounds::RelativeGap(upper, b.lower_bound);
            if (a->json) {
              nlohmann::json j = {{"schema", "sensepath.bound/1"},
                                  {"status", ToString(b.status)},
                                  {"lower_bound", b.lower_bound},
                                  {"lower_bound_rt", b.lower_bound / rt},
                                  {"upper_bound", NumberOrNull(upper)},
                                  {"gap", NumberOrNull(gap)},
                                  {"planner_gap", NumberOrNull(planner_gap)},
                                  {"upper_planner", name},
                                  {"rounds", b.rounds},
                                  {"cells", b.cells},
                                  {"relaxed_order", b.order}};
              if (!b.message.empty()) j["message"] = b.message;
              j["plan"] = plan.usable() ? ToJson(plan) : nlohmann::json();
              nlohmann::json progress = nlohmann::json::array();
              for (const auto& p : b.progress)
                progress.push_back({{"time_s", p.time_s}, {"lower_bound", p.lower_bound},
                                    {"upper_bound", NumberOrNull(p.upper_bound)}});
              j["progress"] = progress;
              std::cout << j.dump(2) << "\n";
            } else {
              std::cout << std::fixed << std::setprecision(6);
              std::cout << "status       " << ToString(b.status)
                        << (b.message.empty() ? "" : " (" + b.message + ")") << "\n";
              std::cout << "lower bound  " << b.lower_bound << " (" << b.lower_bound / rt << " Rt)\n";
              if (std::isfinite(upper))
                std::cout << "upper bound  " << upper << " (" << upper / rt << " Rt, " << name << ")\n"
                          << "gap          " << 100.0 * gap << " %"
                          << (own ? " (the planner's path: " + std::to_string(100.0 * planner_gap) + " %)" : "")
                          << "\n";
              else
                std::cout << "upper bound  none" << (name.empty() ? " (no planner serves this scenario)" : "") << "\n";
              std::cout << "rounds       " << b.rounds << ", cells " << b.cells << "\n";
            }
            return 0;
          }};
}

}  // namespace sensepath::cli
