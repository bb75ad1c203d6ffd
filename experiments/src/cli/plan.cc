#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/builtin.h"
#include "sensepath/experiments/svg.h"
#include "sensepath/experiments/text_io.h"

namespace sensepath::cli {

namespace {

void PrintSummary(const PlanResult& r, std::ostream& out) {
  const double rt = r.turn_radius;
  out << std::fixed;
  out << "planner   " << r.planner << "\n";
  out << "status    " << ToString(r.status) << (r.message.empty() ? "" : " (" + r.message + ")")
      << "\n";
  out << std::setprecision(1) << "length    " << r.length << " (" << std::setprecision(3)
      << r.length / rt << " Rt)\n";
  out << "order    ";
  for (int t : r.order) out << " " << t;
  out << "\n";
  for (const Visit& v : r.visits)
    out << std::setprecision(1) << "  target " << v.target << " sensed at s = " << v.s
        << std::setprecision(2) << " (t = " << v.t << " s)\n";
  out << "segments  " << r.path.ToString() << "\n";
  out << std::setprecision(6) << "wall      " << r.stats.wall_s << " s (best at "
      << r.stats.time_to_best_s << " s)\n";
  out << "stats     evaluations " << r.stats.evaluations << ", nodes " << r.stats.nodes_expanded
      << " (peak " << r.stats.peak_nodes << "), iterations " << r.stats.iterations << "\n";
}

}  // namespace

Command AddPlanCommand(CLI::App& parent) {
  struct Args {
    ScenarioFlags scenario;
    std::string planner, svg;
    std::vector<std::string> opts;
    bool json = false, trace = false;
    PlanFlags flags;
  };
  auto a = std::make_shared<Args>();
  CLI::App* app = parent.add_subcommand("plan", "Plan a path for one scenario with one planner");
  a->scenario.AddTo(*app);
  app->add_option("--planner", a->planner, "Planner name (see `sensepath planners`)")->required();
  app->add_option("--opt", a->opts, "Planner option key=value (repeatable)");
  a->flags.AddTo(*app);
  app->add_flag("--json", a->json, "Print the plan as JSON (schema sensepath.plan/1)");
  app->add_flag("--trace", a->trace, "Keep the points an optimizer evaluated (in --json)");
  app->add_option("--svg", a->svg, "Also draw the plan to this SVG file");
  return {app, [a]() -> int {
            const Scenario scenario = a->scenario.Read();
            PlanOptions options = a->flags.Resolve(scenario.vehicle.turn_radius);
            options.record_trace = a->trace;
            const auto registry = experiments::BuiltinRegistry();
            const auto planner = registry.Create(a->planner, ParseKeyValues(a->opts));
            const PlanResult r = planner->Plan(scenario, options);
            if (r.status == PlanStatus::kInvalidInput) throw InputError(r.message);
            if (a->json) std::cout << ToJson(r).dump(2) << "\n";
            else PrintSummary(r, std::cout);
            if (!a->svg.empty()) experiments::WriteTextFile(a->svg, experiments::RenderSvg(scenario, {r}));
            if (!r.senses_all || !r.closes) {
              std::cerr << "sensepath: plan: " << ToString(r.status) << ": "
                        << (!r.message.empty() ? Printable(r.message)
                            : !r.senses_all    ? "not every target is sensed"
                                               : "the closed tour does not return to its start pose")
                        << "\n";
              return 1;
            }
            return 0;
          }};
}

}  // namespace sensepath::cli
