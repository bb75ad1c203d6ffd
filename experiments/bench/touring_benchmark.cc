// touring beside the exact tree search `optimal` on seeded scenarios of the thesis distribution
// (§4.1.1): per set "T:F" (T targets, optimal at a step of F ft, sensing along the steps), the
// mean length of both (R_t), how many of touring's paths are longer than optimal's, the mean
// ratio, and touring's mean and max wall time per plan. A plain driver, not Google Benchmark:
// each planner runs once per scenario. The DTSPN benchmark is `sensepath dtspn-bench`.
//
//   touring_benchmark [--count N] [--seed S] [--sets 3:150,3:300,8:400] [--opt key=value ...]

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "sensepath/experiments/builtin.h"
#include "sensepath/experiments/generate.h"

int main(int argc, char** argv) {
  using namespace sensepath;
  int count = 20;
  uint64_t seed = 1;
  std::string sets = "3:150,3:300,8:400";
  std::vector<std::string> opts;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--count") count = std::atoi(value.c_str());
    else if (flag == "--seed") seed = std::strtoull(value.c_str(), nullptr, 10);
    else if (flag == "--sets") sets = value;
    else if (flag == "--opt") opts.push_back(value);
    else {
      std::cerr << "touring_benchmark: unknown flag " << flag << "\n";
      return 2;
    }
  }
  const auto registry = experiments::BuiltinRegistry();
  const auto touring = registry.Create("touring", ParseKeyValues(opts));
  const auto optimal = registry.Create("optimal", {{"sensing", "along"}});
  std::cout << "set      scenarios  touring Rt  optimal Rt  ratio   longer  touring mean s  max s\n";
  std::stringstream list(sets);
  for (std::string set; std::getline(list, set, ',');) {
    const int targets = std::atoi(set.substr(0, set.find(':')).c_str());
    const double step_ft = std::atof(set.substr(set.find(':') + 1).c_str());
    double sum_t = 0, sum_o = 0, time = 0, max_time = 0;
    int longer = 0;
    for (int k = 0; k < count; ++k) {
      experiments::GenerateOptions g;
      g.targets = targets;
      g.seed = seed;
      const Scenario s = experiments::GenerateScenario(g, k);
      const PlanResult t = touring->Plan(s);
      PlanOptions o;
      o.step_rad = step_ft / s.vehicle.turn_radius;
      const PlanResult r = optimal->Plan(s, o);
      if (!t.usable() || !r.usable()) std::cerr << "scenario " << k << ": a path is not usable\n";
      sum_t += t.length / s.vehicle.turn_radius;
      sum_o += r.length / s.vehicle.turn_radius;
      longer += t.length > r.length * (1 + 1e-9);
      time += t.stats.wall_s;
      max_time = std::max(max_time, t.stats.wall_s);
    }
    std::printf("%-8s %10d %11.4f %11.4f %6.4f %8d %15.4f %6.3f\n", set.c_str(), count, sum_t / count,
                sum_o / count, sum_t / sum_o, longer, time / count, max_time);
  }
  return 0;
}
