#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/builtin.h"
#include "sensepath/experiments/svg.h"

namespace sensepath::cli {

Command AddDemoCommand(CLI::App& parent) {
  struct Args {
    std::string svg = "demo.svg";
    double time_limit_s = 30.0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* app = parent.add_subcommand(
      "demo", "Run every registered planner on the built-in 3-target scenario; print a table");
  app->add_option("--svg", a->svg, "Where to draw every plan")->capture_default_str();
  app->add_option("--time-limit", a->time_limit_s,
                  "Wall-time limit per planner, s; 0 = none (default 30)");
  return {app, [a]() -> int {
            const Scenario scenario = experiments::DemoScenario();
            const auto registry = experiments::BuiltinRegistry();
            const double rt = scenario.vehicle.turn_radius;
            if (!std::isfinite(a->time_limit_s) || a->time_limit_s < 0)
              throw InputError("--time-limit must be non-negative, in s (0 = none)");
            PlanOptions options;
            if (a->time_limit_s > 0) options.time_limit_s = a->time_limit_s;
            std::cout << "built-in scenario: start (" << scenario.start.x << ", " << scenario.start.y
                      << ", " << scenario.start.heading << " rad), " << scenario.targets.size()
                      << " targets, Rt = " << rt << " ft, footprint 820 x 2000 ft, step "
                      << std::setprecision(4) << options.step_rad << " rad\n\n";
            std::cout << std::left << std::setw(26) << "planner" << std::setw(18) << "status"
                      << std::right << std::setw(12) << "length ft" << std::setw(11) << "length Rt"
                      << "  " << std::left << std::setw(10) << "order" << std::right
                      << std::setw(12) << "wall s" << "\n";
            std::vector<PlanResult> results;
            bool all_ok = true;
            for (const auto& e : registry.entries()) {
              const PlanResult r = registry.Create(e.name)->Plan(scenario, options);
              std::ostringstream order;
              for (size_t i = 0; i < r.order.size(); ++i) order << (i ? "," : "") << r.order[i];
              std::cout << std::left << std::setw(26) << e.name << std::setw(18) << ToString(r.status)
                        << std::right << std::fixed << std::setprecision(1) << std::setw(12)
                        << r.length << std::setprecision(3) << std::setw(11) << r.length / rt
                        << "  " << std::left << std::setw(10) << order.str() << std::right
                        << std::setprecision(6) << std::setw(12) << r.stats.wall_s << "\n";
              all_ok = all_ok && r.senses_all;
              results.push_back(r);
            }
            // A panel per planner family, so each of the planners can be told apart.
            std::vector<experiments::SvgPanel> panels = {
                {"Discrete-step tree searchers (thesis ch. 3)", {}},
                {"Constrained-end Dubins strings (thesis §2.2)", {}},
                {"Constrained-end linkage strings (thesis §2.3)", {}}};
            for (const PlanResult& r : results)
              panels[r.planner.rfind("dubins-", 0) == 0 ? 1 : r.planner.rfind("linkage-", 0) == 0 ? 2 : 0]
                  .plans.push_back(r);
            std::erase_if(panels, [](const experiments::SvgPanel& p) { return p.plans.empty(); });
            std::ostringstream title;
            title << "sensepath demo: " << results.size() << " planners on the built-in "
                  << scenario.targets.size() << "-target scenario, step " << std::setprecision(4)
                  << options.step_rad << " rad, time limit "
                  << (a->time_limit_s > 0 ? std::to_string(std::lround(a->time_limit_s)) + " s"
                                          : std::string("none"));
            experiments::WriteTextFile(a->svg,
                                       experiments::RenderSvgPanels(scenario, panels, title.str()));
            std::cout << "\nwrote " << a->svg << "\n";
            return all_ok ? 0 : 1;
          }};
}

}  // namespace sensepath::cli
