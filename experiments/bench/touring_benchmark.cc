// touring beside the exact tree search `optimal` on seeded scenarios of the thesis distribution
// (§4.1.1): per set "T:F" (T targets, optimal at a step of F ft, sensing along the steps), the
// mean length of both (R_t), how many of touring's paths are longer than optimal's, the mean
// ratio, touring's mean and max wall time per plan and optimal's mean and max, and how many of
// optimal's runs ended at their time or memory limit with the best path so far rather than a
// proven optimum ("unproven"; at 150 ft a few scenarios need tens of GB of tree nodes). Touring runs at
// its default step (its only use of the step is the seed's tree search), so it plans each
// scenario once whatever F. Every path is checked with VerifyPlan. A plain driver, not Google
// Benchmark: each planner runs once per scenario. The DTSPN benchmark is `sensepath dtspn-bench`.
//
//   touring_benchmark [--count N] [--first K] [--seed S] [--sets 3:150,3:300,8:400]
//                     [--opt key=value ...] [--per-scenario 1] [--reference-time-limit S]
//                     [--reference-memory-mb M]
//
// --per-scenario 1 prints one line per scenario as it finishes (lengths and both times), so a
// long run shows its progress and which scenarios are slow.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "sensepath/core/verify.h"
#include "sensepath/experiments/builtin.h"
#include "sensepath/experiments/generate.h"

int main(int argc, char** argv) {
  using namespace sensepath;
  int count = 20, first = 0;
  bool per_scenario = false;
  uint64_t seed = 1;
  std::string sets = "3:150,3:300,8:400";
  std::vector<std::string> opts;
  double reference_time_s = 60.0, reference_memory_mb = 4000.0;
  for (int i = 1; i < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      std::printf(
          "usage: touring_benchmark [--count N] [--first K] [--seed S] [--sets 3:150,3:300,8:400]\n"
          "         [--opt key=value ...] [--per-scenario 1] [--reference-time-limit S]\n"
          "         [--reference-memory-mb M]\n"
          "Runs touring and optimal (sensing along, at F ft) on the same seeded scenarios, one set\n"
          "T:F at a time, and prints per set the mean lengths, how often touring is longer, both\n"
          "planners' times and how many of optimal's runs ended at a limit (unproven).\n");
      return 0;
    }
    if (i + 1 >= argc) {
      std::cerr << "touring_benchmark: " << flag << " needs a value\n";
      return 2;
    }
    const std::string value = argv[i + 1];
    if (flag == "--count") count = std::atoi(value.c_str());
    else if (flag == "--first") first = std::atoi(value.c_str());
    else if (flag == "--seed") seed = std::strtoull(value.c_str(), nullptr, 10);
    else if (flag == "--sets") sets = value;
    else if (flag == "--opt") opts.push_back(value);
    else if (flag == "--per-scenario") per_scenario = value != "0";
    else if (flag == "--reference-time-limit") reference_time_s = std::atof(value.c_str());
    else if (flag == "--reference-memory-mb") reference_memory_mb = std::atof(value.c_str());
    else {
      std::cerr << "touring_benchmark: unknown flag " << flag << "\n";
      return 2;
    }
  }
  if (count < 1 || first < 0 || !(reference_time_s > 0.0) || !(reference_memory_mb > 0.0)) {
    std::cerr << "touring_benchmark: --count must be at least 1, --first at least 0 and the reference limits positive\n";
    return 2;
  }
  const auto registry = experiments::BuiltinRegistry();
  std::unique_ptr<Planner> touring, optimal;
  try {
    touring = registry.Create("touring", ParseKeyValues(opts));
    optimal = registry.Create("optimal", {{"sensing", "along"}});
  } catch (const InputError& e) {
    std::cerr << "touring_benchmark: " << e.what() << "\n";
    return 2;
  }
  // Touring's result per (targets, scenario): the same plan serves every step of a target count.
  std::map<std::pair<int, int>, PlanResult> touring_runs;
  auto check = [](const Scenario& s, const PlanResult& r, const char* who, int k) {
    if (!r.usable()) std::cerr << "scenario " << k << ": " << who << "'s path is not usable\n";
    else if (const std::string e = VerifyPlan(s, r); !e.empty())
      std::cerr << "scenario " << k << ": " << who << "'s path fails verify: " << e << "\n";
  };
  struct Set {
    std::string name;
    int targets;
    double step_ft;
  };
  std::vector<Set> parsed;
  std::stringstream list(sets);
  for (std::string set; std::getline(list, set, ',');) {
    const int targets = std::atoi(set.substr(0, set.find(':')).c_str());
    const double step_ft = set.find(':') == std::string::npos ? 0.0 : std::atof(set.substr(set.find(':') + 1).c_str());
    if (targets < 1 || targets > 64 || !(step_ft > 0.0)) {
      std::cerr << "touring_benchmark: a set is T:F with 1 <= T <= 64 targets and a step of F > 0 ft, not " << set
                << "\n";
      return 2;
    }
    parsed.push_back({set, targets, step_ft});
  }
  std::vector<std::string> rows;
  for (const auto& [set, targets, step_ft] : parsed) {
    double sum_t = 0, sum_o = 0, time = 0, max_time = 0, time_o = 0, max_time_o = 0;
    int longer = 0, unproven = 0;
    for (int k = first; k < first + count; ++k) {
      experiments::GenerateOptions g;
      g.targets = targets;
      g.seed = seed;
      const Scenario s = experiments::GenerateScenario(g, k);
      auto it = touring_runs.find({targets, k});
      if (it == touring_runs.end()) {
        it = touring_runs.emplace(std::make_pair(targets, k), touring->Plan(s)).first;
        check(s, it->second, "touring", k);
      }
      const PlanResult& t = it->second;
      PlanOptions o;
      o.step_rad = step_ft / s.vehicle.turn_radius;
      o.time_limit_s = reference_time_s;
      o.memory_limit_mb = reference_memory_mb;
      const PlanResult r = optimal->Plan(s, o);
      unproven += r.status != PlanStatus::kOk;
      check(s, r, "optimal", k);
      const double rt = s.vehicle.turn_radius;
      sum_t += t.length / rt;
      sum_o += r.length / rt;
      const bool worse = t.length > r.length * (1 + 1e-9);
      longer += worse;
      time += t.stats.wall_s;
      max_time = std::max(max_time, t.stats.wall_s);
      time_o += r.stats.wall_s;
      max_time_o = std::max(max_time_o, r.stats.wall_s);
      if (per_scenario)
        std::printf("%-8s scenario %4d  touring %.4f Rt %.3f s  optimal %.4f Rt %.3f s %s%s\n", set.c_str(), k,
                    t.length / rt, t.stats.wall_s, r.length / rt, r.stats.wall_s, ToString(r.status),
                    worse ? "  touring longer" : "");
      std::fflush(stdout);
    }
    char row[256];
    std::snprintf(row, sizeof row, "%-8s %10d %11.4f %11.4f %6.4f %8d %15.4f %6.3f %16.3f %6.2f %9d", set.c_str(),
                  count, sum_t / count, sum_o / count, sum_t / sum_o, longer, time / count, max_time, time_o / count,
                  max_time_o, unproven);
    rows.push_back(row);
  }
  std::cout << "set      scenarios  touring Rt  optimal Rt  ratio   longer  touring mean s  max s  optimal mean s  max s  unproven\n";
  for (const std::string& row : rows) std::cout << row << "\n";
  return 0;
}
