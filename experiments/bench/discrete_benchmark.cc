// Discrete-step planners (thesis ch. 3) side by side with the thesis's own listing (restored
// from Appendix A, built out of tree from the directory SENSEPATH_LISTING_DIR given at configure
// time, run as a separate process on the same scenarios written in its targets.txt format). A plain driver, not Google Benchmark: each
// planner runs once per scenario and the table gives mean/median/max of length (R_t), wall
// time, nodes and peak node memory, and the ratios ours/listing.
//
//   discrete_benchmark [--count N] [--first K] [--seed S] [--listing PATH] [--sets 3:300,3:400,8:400]
//                      [--planners a,b,...] [--lrta-wall S] [--lrta-sets 3:300,3:400]
//                      [--no-listing-lrta] [--csv FILE]
//
// A set "T:F" is T targets at a step of F ft (dpsi = F / 1700 rad). The listing runs NILRTA*
// (RUN_LIMIT 10,000) and LRTA* (DELTA_H_O) with a --lrta-wall cap per scenario (default 20 s);
// LRTA* (ours and the listing's) runs only on the sets of --lrta-sets (it need not converge on
// 8 targets). `lrta`/`nilrta` run with the listing's heuristic and cull unless options are given
// as name[key=value;...]. Planners are warmed up on the first scenario before timing, so the
// optimal planner's one-off table build (reported) is not in its per-scenario times. Each
// finished column is reported on stderr with its wall time, as a full run takes 35-45 minutes.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

#include "sensepath/core/registry.h"
#include "sensepath/core/scenario.h"
#include "sensepath/discrete/register.h"
#include "sensepath/experiments/generate.h"

namespace {

using sensepath::PlanOptions;
using sensepath::PlanResult;
using sensepath::Scenario;

struct Run {
  double length_rt = 0, wall_s = 0, iterations = 0, nodes = 0, peak_bytes = 0;
  bool capped = false, ok = true, proved = false;
  int steps = 0;
};

struct Column {
  std::string label;
  std::vector<Run> runs;
};

double Mean(std::vector<double> v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / v.size();
}
double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
double Max(const std::vector<double>& v) { return v.empty() ? 0 : *std::max_element(v.begin(), v.end()); }

template <class F>
std::vector<double> Get(const Column& c, F f) {
  std::vector<double> v;
  for (const Run& r : c.runs) v.push_back(f(r));
  return v;
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

// Runs the listing's batch driver; one CSV line per scenario.
std::vector<Run> RunListing(const std::string& batch, const std::string& scen_file, int step_ft,
                            const std::string& mode, double wall) {
  std::ostringstream cmd;
  cmd << batch << ' ' << scen_file << ' ' << step_ft << ' ' << mode << " --wall " << wall
      << " --runlimit 10000 --header";
  FILE* p = popen(cmd.str().c_str(), "r");
  std::vector<Run> runs;
  if (!p) return runs;
  char line[4096];
  bool header = true;
  while (fgets(line, sizeof line, p)) {
    if (header) {
      header = false;
      continue;
    }
    const auto f = Split(line, ',');
    if (f.size() < 25) continue;
    Run r;
    r.steps = std::atoi(f[7].c_str());
    r.length_rt = std::atof(f[9].c_str());
    r.wall_s = std::atof(f[10].c_str());
    r.nodes = std::atof(f[13].c_str());
    r.iterations = std::atof(f[14].c_str());
    r.capped = f[15] == "1";
    r.peak_bytes = std::atof(f[22].c_str()) * 112.0;  // estimate: CKnot + its bool[] + malloc
    r.ok = f[23] == "1";
    runs.push_back(r);
  }
  pclose(p);
  return runs;
}

// One stderr line per finished column, so that a long run shows where it is.
void Progress(const std::string& set, const std::string& label, size_t plans,
              std::chrono::steady_clock::time_point start) {
  const double s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "discrete_benchmark: set %s: %s done, %zu plans in %.1f s\n",
               set.c_str(), label.c_str(), plans, s);
}

}  // namespace

int main(int argc, char** argv) {
  int count = 200, first = 0;
  uint64_t seed = 2003;
#ifdef SENSEPATH_LISTING_BATCH
  std::string listing = SENSEPATH_LISTING_BATCH;
#else
  std::string listing = "build/listing/batch";
#endif
  std::string sets = "3:300,3:400,8:400";
  std::string planners =
      "potential-single,potential-multi,branch-single,branch-multi,nilrta,lrta,optimal";
  double lrta_wall = 20.0;
  bool listing_lrta = true;
  std::string lrta_sets = "3:300,3:400";
  std::string csv;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "discrete_benchmark: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--count") count = std::atoi(next().c_str());
    else if (a == "--first") first = std::atoi(next().c_str());
    else if (a == "--seed") seed = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--listing") listing = next();
    else if (a == "--sets") sets = next();
    else if (a == "--planners") planners = next();
    else if (a == "--lrta-wall") lrta_wall = std::atof(next().c_str());
    else if (a == "--no-listing-lrta") listing_lrta = false;
    else if (a == "--lrta-sets") lrta_sets = next();
    else if (a == "--csv") csv = next();
    else if (a == "--help" || a == "-h") {
      std::printf(
          "usage: discrete_benchmark [--count N] [--first K] [--seed S] [--listing PATH]\n"
          "         [--sets 3:300,3:400,8:400] [--planners a,b[key=value;...],...]\n"
          "         [--lrta-wall S] [--lrta-sets 3:300,3:400] [--no-listing-lrta] [--csv FILE]\n"
          "Runs the discrete planners and the thesis listing (when built) on the same seeded\n"
          "scenarios, one set T:F (T targets, step F ft at Rt = 1700 ft) at a time, and prints\n"
          "each set's table and the ratios ours / listing.\n");
      return 0;
    } else {
      std::cerr << "discrete_benchmark: unknown argument " << a << "\n";
      return 2;
    }
  }
  const bool have_listing = std::ifstream(listing).good();
  if (!have_listing)
    std::cerr << "discrete_benchmark: no listing at " << listing
              << " (configure with -DSENSEPATH_LISTING_DIR=<listing source> or give --listing); "
                 "ours only\n";

  sensepath::PlannerRegistry registry;
  sensepath::discrete::RegisterDiscretePlanners(registry);
  std::ofstream csv_out;
  if (!csv.empty()) {
    csv_out.open(csv);
    csv_out << "set,planner,scenario,steps,length_rt,wall_s,iterations,nodes,peak_bytes,capped\n";
  }

  for (const std::string& set : Split(sets, ',')) {
    const auto parts = Split(set, ':');
    const int targets = std::atoi(parts.at(0).c_str());
    const int step_ft = std::atoi(parts.at(1).c_str());
    sensepath::experiments::GenerateOptions g;
    g.targets = targets;
    g.seed = seed + 1000 * targets + step_ft;
    std::vector<Scenario> scenarios;
    for (int k = first; k < first + count; ++k)
      scenarios.push_back(sensepath::experiments::GenerateScenario(g, k));
    PlanOptions po;
    po.step_rad = step_ft / 1700.0;
    po.seed = 1;

    const auto lrta_here = Split(lrta_sets, ',');
    const bool run_lrta = std::find(lrta_here.begin(), lrta_here.end(), set) != lrta_here.end();
    std::vector<Column> cols;
    std::vector<std::string> notes;
    for (const std::string& spec : Split(planners, ',')) {
      // "name" or "name[key=value;key=value]" with a label.
      std::string name = spec;
      sensepath::KeyValues kv;
      const auto lb = spec.find('[');
      if (lb != std::string::npos) {
        name = spec.substr(0, lb);
        for (const auto& item : Split(spec.substr(lb + 1, spec.size() - lb - 2), ';')) {
          const auto eq = item.find('=');
          kv[item.substr(0, eq)] = item.substr(eq + 1);
        }
      } else if (name == "lrta" || name == "nilrta") {
        kv = {{"heuristic", "listing"}, {"cull", "listing"}};  // the listing's algorithm
      }
      if (name == "lrta" && !run_lrta) continue;
      const auto planner = registry.Create(name, kv);
      {  // warm-up (caches), untimed
        PlanOptions o = po;
        o.time_limit_s = 1.0;
        const PlanResult w = planner->Plan(scenarios.front(), o);
        if (w.details.contains("table_build_s"))
          notes.push_back(spec + ": one-off table build " +
                          std::to_string(w.details["table_build_s"].get<double>()) + " s, " +
                          std::to_string(w.details["table_bytes"].get<double>() / 1e6) + " MB");
      }
      Column col{spec, {}};
      const auto column_start = std::chrono::steady_clock::now();
      for (const Scenario& s : scenarios) {
        PlanOptions o = po;
        if (name == "lrta") o.time_limit_s = lrta_wall;
        const PlanResult r = planner->Plan(s, o);
        Run run;
        run.length_rt = r.length / s.vehicle.turn_radius;
        run.steps = static_cast<int>(std::lround(r.length / (po.step_rad * s.vehicle.turn_radius)));
        run.wall_s = r.stats.wall_s;
        run.iterations = static_cast<double>(r.stats.iterations);
        run.nodes = static_cast<double>(r.stats.nodes_expanded);
        const double bpn = r.details.contains("bytes_per_node") ? r.details["bytes_per_node"].get<double>() : 0.0;
        run.peak_bytes = static_cast<double>(r.stats.peak_nodes) * bpn;
        run.capped = r.status == sensepath::PlanStatus::kTimeLimit;
        run.ok = r.senses_all;
        run.proved = r.details.contains("proved_optimal") && r.details["proved_optimal"].get<bool>();
        col.runs.push_back(run);
      }
      Progress(set, spec, col.runs.size(), column_start);
      cols.push_back(std::move(col));
    }
    const std::string scen_file = "/tmp/discrete_benchmark_" + std::to_string(getpid()) + ".txt";
    if (have_listing) {
      std::ofstream(scen_file) << sensepath::ScenariosToTargetsTxt(scenarios);
      auto start = std::chrono::steady_clock::now();
      cols.push_back({"listing NILRTA*", RunListing(listing, scen_file, step_ft, "RUN_LIMIT", 60)});
      Progress(set, "listing NILRTA*", cols.back().runs.size(), start);
      if (listing_lrta && run_lrta) {
        start = std::chrono::steady_clock::now();
        cols.push_back({"listing LRTA*", RunListing(listing, scen_file, step_ft, "DELTA_H_O", lrta_wall)});
        Progress(set, "listing LRTA*", cols.back().runs.size(), start);
      }
      std::remove(scen_file.c_str());
    }

    std::printf("\n== %d targets, step %d ft (dpsi %.4f rad), %d scenarios, seed %llu ==\n",
                targets, step_ft, po.step_rad, count, static_cast<unsigned long long>(g.seed));
    std::printf("%-34s %6s %6s %6s | %9s %9s %9s | %11s %9s %10s | %6s %5s\n", "planner",
                "meanRt", "medRt", "maxRt", "mean_s", "med_s", "max_s", "nodes", "trials",
                "peakMB", "capped", "fail");
    for (const Column& c : cols) {
      int capped = 0, fail = 0;
      for (const Run& r : c.runs) {
        capped += r.capped;
        fail += !r.ok;
      }
      std::printf("%-34s %6.3f %6.3f %6.3f | %9.5f %9.5f %9.4f | %11.0f %9.0f %10.3f | %6d %5d\n",
                  c.label.c_str(), Mean(Get(c, [](const Run& r) { return r.length_rt; })),
                  Median(Get(c, [](const Run& r) { return r.length_rt; })),
                  Max(Get(c, [](const Run& r) { return r.length_rt; })),
                  Mean(Get(c, [](const Run& r) { return r.wall_s; })),
                  Median(Get(c, [](const Run& r) { return r.wall_s; })),
                  Max(Get(c, [](const Run& r) { return r.wall_s; })),
                  Mean(Get(c, [](const Run& r) { return r.nodes; })),
                  Mean(Get(c, [](const Run& r) { return r.iterations; })),
                  Max(Get(c, [](const Run& r) { return r.peak_bytes; })) / 1e6, capped, fail);
      if (csv_out)
        for (size_t k = 0; k < c.runs.size(); ++k)
          csv_out << set << ',' << c.label << ',' << k << ',' << c.runs[k].steps << ','
                  << c.runs[k].length_rt << ',' << c.runs[k].wall_s << ','
                  << c.runs[k].iterations << ',' << c.runs[k].nodes << ','
                  << c.runs[k].peak_bytes << ',' << c.runs[k].capped << '\n';
    }
    for (const std::string& n : notes) std::printf("  note: %s\n", n.c_str());
    // Ratios ours / listing on the same scenarios.
    auto find = [&](const std::string& label) -> const Column* {
      for (const Column& c : cols)
        if (c.label == label) return &c;
      return nullptr;
    };
    const Column* l_ni = find("listing NILRTA*");
    const Column* l_lr = find("listing LRTA*");
    auto per_trial = [](const Column& c) {
      double w = 0, t = 0;
      for (const Run& r : c.runs) {
        w += r.wall_s;
        t += r.iterations;
      }
      return t > 0 ? w / t : 0.0;
    };
    auto ratio_line = [&](const Column* ours, const Column* theirs) {
      if (!ours || !theirs || theirs->runs.size() != ours->runs.size()) return;
      const double wo = Mean(Get(*ours, [](const Run& r) { return r.wall_s; }));
      const double wt = Mean(Get(*theirs, [](const Run& r) { return r.wall_s; }));
      const double lo = Mean(Get(*ours, [](const Run& r) { return r.length_rt; }));
      const double lt = Mean(Get(*theirs, [](const Run& r) { return r.length_rt; }));
      int shorter = 0, longer = 0;
      for (size_t k = 0; k < ours->runs.size(); ++k) {
        shorter += ours->runs[k].steps < theirs->runs[k].steps;
        longer += ours->runs[k].steps > theirs->runs[k].steps;
      }
      // Per trial: pooled (total wall / total trials) and the median over scenarios of the
      // per-scenario ratio (robust to the few huge trees); only for the trial-based searches.
      std::vector<double> per;
      for (size_t k = 0; k < ours->runs.size(); ++k) {
        const Run &a = ours->runs[k], &b = theirs->runs[k];
        if (a.iterations > 0 && b.iterations > 0 && b.wall_s > 0)
          per.push_back((a.wall_s / a.iterations) / (b.wall_s / b.iterations));
      }
      const bool trials = ours->label.rfind("optimal", 0) != 0;
      char per_text[160] = "";
      if (trials)
        std::snprintf(per_text, sizeof per_text, ", per trial x%.3g pooled, x%.3g median",
                      per_trial(*theirs) > 0 ? per_trial(*ours) / per_trial(*theirs) : 0.0,
                      Median(per));
      std::printf("  %-22s / %-16s: mean wall x%.4g (speed-up %.1f)%s, mean length x%.4f; "
                  "shorter on %d, longer on %d of %zu\n",
                  ours->label.c_str(), theirs->label.c_str(), wo / wt, wt / wo, per_text, lo / lt,
                  shorter, longer, ours->runs.size());
    };
    for (const Column& c : cols) {
      if (c.label.rfind("listing", 0) == 0) continue;
      if (c.label.rfind("nilrta", 0) == 0) ratio_line(&c, l_ni);
      if (c.label.rfind("lrta", 0) == 0 || c.label.rfind("optimal", 0) == 0) ratio_line(&c, l_lr);
      if (c.label.rfind("optimal", 0) == 0) ratio_line(&c, l_ni);
    }
    std::fflush(stdout);
  }
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  std::printf("\npeak RSS of this process %.1f MB", ru.ru_maxrss / 1024.0);
  getrusage(RUSAGE_CHILDREN, &ru);
  std::printf(", of the listing processes %.1f MB\n", ru.ru_maxrss / 1024.0);
  return 0;
}
