// Dubins benchmarks, each measured side by side with its reference in one run:
//   1. shortest Dubins length on the same 1,000,000 random pose pairs: sensepath's
//      DubinsShortestLength (one call per pair) and DubinsShortestLengths (all pairs in one
//      call) against OMPL's DubinsStateSpace::distance; both ratios are printed;
//   2. dubins-global, 3 targets at 1 degree (777,600 strings), wall time;
//   3. every constrained-end planner, heading (dubins-*) and linkage (linkage-*, §2.3)
//      parameterizations, on 200 seeded thesis scenarios (3 targets): mean length,
//      evaluations and wall time, as a table against dubins-global.
// Pairs: positions uniform in [-4 rho, 4 rho]^2, headings uniform in [-pi, pi), rho = 1700,
// from std::mt19937_64 seed 2003. Debian's OMPL is built with assertions on and aborts on
// pairs where one of its words turns within ~1e-6 rad of a full circle (its mod2pi snapping
// trips its own check); such pairs are redrawn and their count printed.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <random>
#include <string>
#include <vector>

#include "sensepath/core/angle.h"
#include "sensepath/dubins/dubins_path.h"
#include "sensepath/dubins/register.h"
#include "sensepath/experiments/generate.h"
#include "sensepath/linkage/register.h"

namespace {

using sensepath::Pose;
constexpr double kRho = 1700.0;
constexpr int kPairs = 1000000;

double Unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

bool NearFullTurn(const Pose& a, const Pose& b) {
  for (const auto& w : sensepath::dubins::DubinsAllWords(a, b, kRho))
    if (w.feasible)
      for (int i : {0, 2})
        if (w.t[i] < 1e-6 || w.t[i] > sensepath::kTwoPi - 1e-6) return true;
  return false;
}

struct Pairs {
  std::vector<Pose> from, to;
  std::shared_ptr<ompl::base::DubinsStateSpace> space;
  std::vector<ompl::base::State*> ofrom, oto;
  int redrawn = 0;

  Pairs() : space(std::make_shared<ompl::base::DubinsStateSpace>(kRho)) {
    std::mt19937_64 rng(2003);
    auto pose = [&] {
      return Pose{(Unit(rng) * 8 - 4) * kRho, (Unit(rng) * 8 - 4) * kRho,
                  (Unit(rng) * 2 - 1) * sensepath::kPi};
    };
    while (static_cast<int>(from.size()) < kPairs) {
      const Pose a = pose(), b = pose();
      if (NearFullTurn(a, b)) {
        ++redrawn;
        continue;
      }
      from.push_back(a);
      to.push_back(b);
    }
    for (int i = 0; i < kPairs; ++i) {
      ofrom.push_back(space->allocState());
      oto.push_back(space->allocState());
      auto* x = ofrom.back()->as<ompl::base::SE2StateSpace::StateType>();
      x->setXY(from[i].x, from[i].y);
      x->setYaw(from[i].heading);
      auto* y = oto.back()->as<ompl::base::SE2StateSpace::StateType>();
      y->setXY(to[i].x, to[i].y);
      y->setYaw(to[i].heading);
    }
  }
};

Pairs& SharedPairs() {
  static Pairs pairs;
  return pairs;
}

void BM_SensepathShortestLength(benchmark::State& state) {
  const Pairs& p = SharedPairs();
  for (auto _ : state) {
    double sum = 0;
    for (int i = 0; i < kPairs; ++i)
      sum += sensepath::dubins::DubinsShortestLength(p.from[i], p.to[i], kRho);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kPairs);
}

// The same pairs through the many-pairs call (DubinsShortestLengths: four pairs per AVX2
// vector where the CPU has it), as dubins-global's tables use it.
void BM_SensepathShortestLengths(benchmark::State& state) {
  const Pairs& p = SharedPairs();
  std::vector<double> out(kPairs);
  for (auto _ : state) {
    sensepath::dubins::DubinsShortestLengths(p.from, p.to, kRho, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * kPairs);
}

void BM_OmplDistance(benchmark::State& state) {
  const Pairs& p = SharedPairs();
  for (auto _ : state) {
    double sum = 0;
    for (int i = 0; i < kPairs; ++i) sum += p.space->distance(p.ofrom[i], p.oto[i]);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * kPairs);
}

sensepath::Scenario GlobalScenario() {
  sensepath::experiments::GenerateOptions o;
  o.targets = 3;
  o.seed = 2003;
  return sensepath::experiments::GenerateScenario(o, 0);
}

void BM_DubinsGlobal3Targets1Deg(benchmark::State& state) {
  sensepath::PlannerRegistry registry;
  sensepath::dubins::RegisterDubinsPlanners(registry);
  const auto planner = registry.Create("dubins-global");
  const sensepath::Scenario s = GlobalScenario();
  int64_t strings = 0;
  for (auto _ : state) {
    const auto r = planner->Plan(s);
    strings = r.stats.evaluations;
    benchmark::DoNotOptimize(r.length);
  }
  state.counters["strings"] = static_cast<double>(strings);
}

BENCHMARK(BM_SensepathShortestLength)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_SensepathShortestLengths)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_OmplDistance)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_DubinsGlobal3Targets1Deg)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// Keeps each benchmark's CPU time per iteration for the ratio (both are single-threaded; CPU
// time is less disturbed than wall time on a shared machine).
class Recorder : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      const std::string name = r.benchmark_name();
      times[name.substr(0, name.find('/'))] = r.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> times;
};

void PlannerTable(int count, const std::string& only) {
  sensepath::PlannerRegistry registry;
  sensepath::dubins::RegisterDubinsPlanners(registry);
  sensepath::linkage::RegisterLinkagePlanners(registry);
  sensepath::experiments::GenerateOptions o;
  o.targets = 3;
  o.count = count;
  o.seed = 2003;
  const auto scenarios = sensepath::experiments::GenerateScenarios(o);
  std::vector<double> global_len(count);
  std::printf("\nconstrained-end planners, %d seeded thesis scenarios (3 targets, seed 2003), defaults\n",
              count);
  std::printf("%-24s %10s %10s %12s %10s %8s %8s\n", "planner", "mean Rt", "vs global",
              "mean evals", "mean wall", "<=glob", "usable");
  // Every planner at its defaults (dubins-global first: the reference), then the linkage with
  // the offset as a variable too (§2.3's "optionally d"), by the method made for many variables.
  std::vector<std::pair<std::string, sensepath::KeyValues>> rows;
  for (const auto& e : registry.entries()) rows.push_back({e.name, {}});
  rows.push_back({"linkage-nlopt", {{"offset", "free"}}});
  rows.push_back({"linkage-nlopt", {{"offset", "free"}, {"max_evaluations", "20000"}}});
  // A gradient algorithm with the exact gradient of the string length, multi-started from the
  // coarse grid as Ipopt is.
  rows.push_back({"dubins-nlopt", {{"algorithm", "LD_SLSQP"}}});
  // The same over the linkage, with the exact gradient of the linkage string length.
  rows.push_back({"linkage-nlopt", {{"algorithm", "LD_SLSQP"}}});
  // Ipopt without the stall test: to its own convergence test or max_iterations per order.
  rows.push_back({"dubins-ipopt", {{"stall_iterations", "0"}}});
  for (const auto& [name, opts] : rows) {
    // --table_planners=a,b keeps those rows (dubins-global, the reference, always).
    if (!only.empty() && name != "dubins-global" && ("," + only + ",").find("," + name + ",") == std::string::npos)
      continue;
    const auto planner = registry.Create(name, opts);
    double len = 0, ratio = 0, evals = 0, wall = 0;
    int le = 0, usable = 0;
    for (int i = 0; i < count; ++i) {
      const auto r = planner->Plan(scenarios[i]);
      if (name == "dubins-global") global_len[i] = r.length;
      len += r.length / kRho;
      ratio += r.length / global_len[i];
      evals += static_cast<double>(r.stats.evaluations);
      wall += r.stats.wall_s;
      le += r.length <= global_len[i] * (1 + 1e-9);
      usable += r.usable();
    }
    std::string label = name;
    for (const auto& [key, value] : opts) label += " " + key + "=" + value;
    std::printf("%-24s %10.4f %10.4f %12.0f %9.4fs %8d %8d\n", label.c_str(), len / count,
                ratio / count, evals / count, wall / count, le, usable);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int table = 200;
  std::string only;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::string(argv[i]).rfind("--table_planners=", 0) == 0) {
      only = argv[i] + 17;
      continue;
    }
    if (std::string(argv[i]).rfind("--table_scenarios=", 0) == 0) {
      table = std::stoi(argv[i] + 18);
      continue;
    }
    args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  std::printf("pairs: %d, redrawn where OMPL would assert: %d\n", kPairs, SharedPairs().redrawn);
  Recorder recorder;
  benchmark::RunSpecifiedBenchmarks(&recorder);
  const auto& t = recorder.times;
  for (const char* ours : {"BM_SensepathShortestLength", "BM_SensepathShortestLengths"})
    if (t.count(ours) && t.count("BM_OmplDistance"))
      std::printf("\nshortest Dubins length, same %d pairs (CPU time): sensepath %s %.1f ns/pair, "
                  "OMPL %.1f ns/pair, ratio %.2fx",
                  kPairs, std::string(ours).ends_with('s') ? "many at once" : "one call per pair",
                  t.at(ours) * 1e6 / kPairs, t.at("BM_OmplDistance") * 1e6 / kPairs,
                  t.at("BM_OmplDistance") / t.at(ours));
  std::printf("\n");
  if (table > 0) PlannerTable(table, only);
  return 0;
}
