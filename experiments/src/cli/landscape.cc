#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/core/options.h"
#include "sensepath/dubins/dubins_string.h"
#include "sensepath/experiments/builtin.h"
#include "sensepath/experiments/landscape.h"
#include "sensepath/experiments/svg.h"
#include "sensepath/experiments/text_io.h"

namespace sensepath::cli {

namespace {
std::vector<double> ParseNumbers(const std::string& text, const char* flag) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::optional<double> v = ParseNumber(item);
    if (!v || !std::isfinite(*v))
      throw InputError(std::string(flag) + ": '" + text + "' is not a comma-separated list of numbers");
    out.push_back(*v);
  }
  return out;
}
// The trace planner must search the landscape's own parameterization: a tree searcher
// evaluates no points of it, a linkage planner not the headings of a dubins landscape.
void CheckTracePlanner(const std::string& planner, const std::string& param) {
  if (!experiments::BuiltinRegistry().Find(planner))
    throw InputError("--trace-planner: unknown planner '" + planner + "' (see `sensepath planners`)");
  const bool dubins = planner.rfind("dubins-", 0) == 0, linkage = planner.rfind("linkage-", 0) == 0;
  if (param == "linkage" ? !linkage : !dubins)
    throw InputError("--trace-planner: '" + planner + "' does not search the --param " + param +
                     " variables; use a " + (param == "linkage" ? "linkage-*" : "dubins-*") +
                     " planner");
}

}  // namespace

Command AddLandscapeCommand(CLI::App& parent) {
  struct Args {
    ScenarioFlags scenario;
    std::string param = "linkage", order, dims = "0", base, out, trace_planner, trace_out;
    int points = 360;
    std::vector<std::string> opts;
  };
  auto a = std::make_shared<Args>();
  CLI::App* app = parent.add_subcommand(
      "landscape", "Path length over a 1-D or 2-D grid of the constrained-end variables (Figs. 2.6, 2.9)");
  a->scenario.AddTo(*app);
  app->add_option("--param", a->param, "dubins (headings), dubins-reduced or linkage (phi1)")
      ->capture_default_str();
  app->add_option("--order", a->order, "Target order, e.g. 2,0,1 (default 0,1,...)");
  app->add_option("--dims", a->dims, "Swept variables: one (1-D) or two (2-D), e.g. 0,1")
      ->capture_default_str();
  app->add_option("--points", a->points, "Grid points per swept variable over [0, 2 pi)")
      ->capture_default_str();
  app->add_option("--base", a->base, "Values of the other variables, rad (default 0)");
  app->add_option("--opt", a->opts, "Linkage geometry key=value (standoff, offset, breakage)");
  app->add_option("--out", a->out, "CSV output (default stdout)");
  CLI::Option* trace_planner = app->add_option(
      "--trace-planner", a->trace_planner,
      "Also run this planner on the same order and write the points it evaluated: a dubins-* "
      "planner with --param dubins or dubins-reduced, a linkage-* planner with --param linkage "
      "(needs --trace-out)");
  CLI::Option* trace_out =
      app->add_option("--trace-out", a->trace_out, "CSV of the traced points (needs --trace-planner)");
  trace_planner->needs(trace_out);
  trace_out->needs(trace_planner);
  return {app, [a]() -> int {
            // Every combination is checked before any work.
            if (!a->trace_planner.empty()) CheckTracePlanner(a->trace_planner, a->param);
            const Scenario scenario = a->scenario.Read();
            experiments::LandscapeRequest r;
            r.param = a->param;
            r.points = a->points;
            r.linkage = ParseKeyValues(a->opts);
            if (!a->order.empty()) r.order = dubins::ParseOrder(a->order, scenario.targets.size());
            const auto dims = ParseNumbers(a->dims, "--dims");
            if (dims.empty() || dims.size() > 2) throw InputError("--dims takes one or two variables");
            r.dim0 = static_cast<int>(dims[0]);
            r.dim1 = dims.size() == 2 ? static_cast<int>(dims[1]) : -1;
            if (!a->base.empty()) r.base = ParseNumbers(a->base, "--base");
            const dubins::Landscape l = experiments::ComputeLandscape(scenario, r);
            if (a->out.empty()) std::cout << experiments::LandscapeCsv(l);
            else experiments::WriteTextFile(a->out, experiments::LandscapeCsv(l));
            const auto rough = experiments::MeasureRoughness(l, scenario.vehicle.turn_radius);
            (a->out.empty() ? std::cerr : std::cout)
                << "roughness: " << rough.lines << " lines, " << rough.jumps_per_line
                << " jumps per line, total variation " << rough.total_variation_rt
                << " Rt per line, largest jump " << rough.largest_jump_rt << " Rt\n";
            if (!a->trace_planner.empty()) {
              KeyValues kv;
              if (!a->order.empty()) kv["order"] = a->order;
              for (const auto& [k, v] : r.linkage) kv[k] = v;
              PlanOptions o;
              o.record_trace = true;
              const PlanResult res = experiments::BuiltinRegistry().Create(a->trace_planner, kv)->Plan(scenario, o);
              if (res.status == PlanStatus::kInvalidInput) throw InputError(res.message);
              const size_t dim = static_cast<size_t>(
                  experiments::LandscapeDimension(scenario, a->param, r.linkage));
              const size_t want = dim + 2;  // order index, the variables, length
              if (!res.trace.empty() && res.trace.front().size() != want)
                throw InputError("--trace-planner: '" + a->trace_planner + "' evaluates " +
                                 std::to_string(res.trace.front().size() - 2) +
                                 " variables, the --param " + a->param + " landscape has " +
                                 std::to_string(dim));
              std::ostringstream csv;
              csv.precision(10);
              csv << "order_index";
              const size_t width = res.trace.empty() ? 0 : res.trace.front().size();
              for (size_t k = 1; k + 1 < width; ++k) csv << ",x" << k - 1;
              csv << ",length\n";
              for (const auto& row : res.trace) {
                for (size_t k = 0; k < row.size(); ++k) csv << (k ? "," : "") << row[k];
                csv << "\n";
              }
              experiments::WriteTextFile(a->trace_out, csv.str());
            }
            return 0;
          }};
}

}  // namespace sensepath::cli
