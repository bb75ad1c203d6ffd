// sensepath dtspn-bench: a planner on a directory of DTSPN instances (Behdani and Smith's format,
// closed tours with free start through disk regions) against reference bounds, per instance and
// per number of regions: the ratio to the reference's best tour, the tours below its certified
// lower bound (each one is a bug: in the planner or in verify), and the times.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/core/verify.h"
#include "sensepath/experiments/builtin.h"
#include "sensepath/experiments/text_io.h"

namespace sensepath::cli {

namespace {

struct Reference {
  std::string name;
  int n = 0;
  double turn_radius = 0, lower_bound = 0, upper_bound = 0, time_s = 0;
};

// reference.csv: a header naming at least name, n, turn_radius, lower_bound, upper_bound and
// time_s, then one row per instance.
std::vector<Reference> ReadReference(const std::string& path) {
  std::istringstream in(experiments::ReadTextFile(path, "--reference"));
  auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    return out;
  };
  std::string line;
  std::getline(in, line);
  const auto header = split(line);
  auto column = [&](const std::string& key) {
    const auto it = std::find(header.begin(), header.end(), key);
    if (it == header.end()) throw InputError(path + ": no column '" + key + "' in the header");
    return static_cast<size_t>(it - header.begin());
  };
  const size_t name = column("name"), n = column("n"), rho = column("turn_radius"),
               lb = column("lower_bound"), ub = column("upper_bound"), time = column("time_s");
  std::vector<Reference> out;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    const auto f = split(line);
    auto number = [&](size_t k) {
      const auto v = k < f.size() ? ParseNumber(f[k]) : std::nullopt;
      if (!v || !std::isfinite(*v)) throw InputError(path + ":" + std::to_string(row) + ": column " + header[k] + " is not a number");
      return *v;
    };
    if (f.size() <= name) throw InputError(path + ":" + std::to_string(row) + ": too few columns");
    out.push_back({f[name], static_cast<int>(number(n)), number(rho), number(lb), number(ub), number(time)});
  }
  return out;
}

std::string InstanceFile(const std::string& dir, const std::string& name) {
  for (const std::string& p : {dir + "/" + name + ".txt", dir + "/instances/" + name + ".txt"})
    if (std::filesystem::exists(p)) return p;
  throw InputError("no instance file for '" + name + "' in " + dir + " or " + dir + "/instances");
}

}  // namespace

Command AddDtspnBenchCommand(CLI::App& parent) {
  struct Args {
    std::string instances, reference, planner = "touring";
    std::vector<std::string> opts;
    std::vector<int> sizes;
    int per_n = 0;
    PlanFlags plan;
    bool json = false, csv = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* app = parent.add_subcommand(
      "dtspn-bench",
      "Run a planner on DTSPN instances (closed tours, free start, disk regions) and compare "
      "with reference lower and upper bounds, per number of regions");
  app->add_option("--instances", a->instances, "Directory of instance files (<name>.txt, or instances/<name>.txt)")
      ->required();
  app->add_option("--reference", a->reference,
                  "CSV of name, n, turn_radius, lower_bound, upper_bound, time_s (default: reference.csv "
                  "in the instances directory)");
  app->add_option("--planner", a->planner, "Planner (default touring)");
  app->add_option("--opt", a->opts, "Planner option key=value (repeatable)");
  app->add_option("--n", a->sizes, "Only instances with these numbers of regions (repeatable)");
  app->add_option("--per-n", a->per_n, "At most this many instances per number of regions (0 = all)");
  a->plan.AddTo(*app);
  app->add_flag("--json", a->json, "Per instance and per n as JSON");
  app->add_flag("--csv", a->csv, "Per instance as CSV");
  return {app, [a]() -> int {
            if (a->json && a->csv) throw InputError("--json and --csv exclude each other");
            if (a->per_n < 0) throw InputError("--per-n must be >= 0");
            const auto registry = experiments::BuiltinRegistry();
            const auto planner = registry.Create(a->planner, ParseKeyValues(a->opts));
            const std::string reference = a->reference.empty() ? a->instances + "/reference.csv" : a->reference;
            std::map<int, int> taken;
            nlohmann::json rows = nlohmann::json::array();
            struct Summary {
              int count = 0, below = 0, invalid = 0;
              double ratio = 0, worst = 0, time = 0, max_time = 0, reference_time = 0;
            };
            std::map<int, Summary> by_n;
            for (const Reference& r : ReadReference(reference)) {
              if (!a->sizes.empty() && std::find(a->sizes.begin(), a->sizes.end(), r.n) == a->sizes.end()) continue;
              if (a->per_n > 0 && taken[r.n] >= a->per_n) continue;
              ++taken[r.n];
              const Scenario s = ReadScenario(InstanceFile(a->instances, r.name), ScenarioFormat::kDtspn, r.turn_radius);
              const PlanResult p = planner->Plan(s, a->plan.Resolve(r.turn_radius));
              const std::string problem = VerifyPlan(s, p);
              const bool below = problem.empty() && p.length < r.lower_bound * (1.0 - 1e-9);
              Summary& m = by_n[r.n];
              ++m.count;
              m.below += below;
              m.invalid += !problem.empty();
              const double ratio = p.length / r.upper_bound;
              m.ratio += ratio;
              m.worst = std::max(m.worst, ratio);
              m.time += p.stats.wall_s;
              m.max_time = std::max(m.max_time, p.stats.wall_s);
              m.reference_time += r.time_s;
              rows.push_back({{"name", r.name}, {"n", r.n}, {"turn_radius", r.turn_radius},
                              {"status", ToString(p.status)}, {"length", p.length},
                              {"lower_bound", r.lower_bound}, {"upper_bound", r.upper_bound},
                              {"ratio_to_upper_bound", ratio}, {"below_lower_bound", below},
                              {"valid", problem.empty()}, {"problem", problem}, {"time_s", p.stats.wall_s},
                              {"reference_time_s", r.time_s}});
            }
            if (rows.empty()) throw InputError("no instance of " + reference + " selected");
            nlohmann::json summary = nlohmann::json::array();
            bool bug = false;
            for (const auto& [n, m] : by_n) {
              summary.push_back({{"n", n}, {"instances", m.count}, {"mean_ratio", m.ratio / m.count},
                                 {"worst_ratio", m.worst}, {"below_lower_bound", m.below},
                                 {"invalid", m.invalid}, {"mean_time_s", m.time / m.count},
                                 {"max_time_s", m.max_time}, {"reference_mean_time_s", m.reference_time / m.count}});
              bug = bug || m.below > 0 || m.invalid > 0;
            }
            if (a->json) {
              std::cout << nlohmann::json{{"planner", a->planner}, {"instances", rows}, {"summary", summary}}.dump(1) << "\n";
            } else if (a->csv) {
              std::cout << "name,n,turn_radius,status,length,lower_bound,upper_bound,ratio_to_upper_bound,"
                           "below_lower_bound,valid,time_s,reference_time_s\n";
              std::cout << std::setprecision(12);
              for (const auto& r : rows)
                std::cout << r["name"].get<std::string>() << "," << r["n"] << "," << r["turn_radius"].get<double>() << ","
                          << r["status"].get<std::string>() << "," << r["length"].get<double>() << ","
                          << r["lower_bound"].get<double>() << "," << r["upper_bound"].get<double>() << ","
                          << r["ratio_to_upper_bound"].get<double>() << "," << r["below_lower_bound"] << ","
                          << r["valid"] << "," << r["time_s"].get<double>() << ","
                          << r["reference_time_s"].get<double>() << "\n";
            } else {
              std::cout << "   n  instances  mean ratio  worst ratio  below LB  invalid  mean time s  max time s"
                           "  reference mean time s\n"
                        << std::fixed;
              for (const auto& m : summary)
                std::cout << std::setw(4) << m["n"].get<int>() << std::setw(11) << m["instances"].get<int>()
                          << std::setprecision(5) << std::setw(12) << m["mean_ratio"].get<double>()
                          << std::setw(13) << m["worst_ratio"].get<double>() << std::setw(10)
                          << m["below_lower_bound"].get<int>() << std::setw(9) << m["invalid"].get<int>()
                          << std::setprecision(3) << std::setw(13) << m["mean_time_s"].get<double>()
                          << std::setw(12) << m["max_time_s"].get<double>() << std::setprecision(1)
                          << std::setw(23) << m["reference_mean_time_s"].get<double>() << "\n";
              for (const auto& r : rows)
                if (!r["valid"].get<bool>() || r["below_lower_bound"].get<bool>())
                  std::cout << r["name"].get<std::string>() << ": "
                            << (r["valid"].get<bool>() ? "below the lower bound" : r["problem"].get<std::string>()) << "\n";
            }
            return bug ? 1 : 0;
          }};
}

}  // namespace sensepath::cli
