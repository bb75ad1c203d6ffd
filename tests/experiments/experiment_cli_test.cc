// End-to-end tests of the experiment verbs: generate, experiment (errors, SIGKILL and resume,
// shards and merge), report, and the quick figure pipeline.
#include <gtest/gtest.h>

#include <algorithm>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "sensepath/core/scenario.h"
#include "sensepath/experiments/generate.h"
#include "sensepath/experiments/results_db.h"
#include "support/cli.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using sensepath::experiments::ResultsDb;
using sensepath::experiments::RunRow;
using sensepath::testing::CliRun;
using sensepath::testing::Slurp;

class ExperimentCli : public sensepath::testing::CliTest {
 protected:
  // Rows without the columns that depend on timing or host.
  static std::vector<std::string> Stable(const std::string& db_path) {
    ResultsDb db(db_path);
    std::vector<std::string> out;
    for (const RunRow& r : db.Rows()) {
      json p = json::parse(r.path_json);
      p.erase("stats");
      out.push_back(r.run_key + "|" + r.scenario_id + "|" + r.label + "|" + r.options + "|" +
                    std::to_string(r.step_rad) + "|" + r.status + "|" +
                    std::to_string(r.length) + "|" + p.dump());
    }
    std::sort(out.begin(), out.end());
    return out;
  }
};

TEST_F(ExperimentCli, GenerateSameSeedSameBytes) {
  ASSERT_EQ(Sensepath("generate --targets 4 --count 50 --seed 9 --out a.jsonl").code, 0);
  ASSERT_EQ(Sensepath("generate --targets 4 --count 50 --seed 9 --out b.jsonl").code, 0);
  const std::string a = Slurp(dir_ / "a.jsonl");
  EXPECT_EQ(a, Slurp(dir_ / "b.jsonl"));
  sensepath::experiments::GenerateOptions o;
  o.targets = 4;
  o.count = 50;
  o.seed = 9;
  EXPECT_EQ(a, sensepath::ScenariosToJsonLines(sensepath::experiments::GenerateScenarios(o)));
  const auto back = sensepath::ReadScenarios((dir_ / "a.jsonl").string());
  ASSERT_EQ(back.size(), 50u);
  EXPECT_EQ(back[0].targets.size(), 4u);
  const CliRun stdout_run = Sensepath("generate --targets 4 --count 50 --seed 9");
  EXPECT_EQ(stdout_run.out, a);
  EXPECT_NE(Sensepath("generate --targets 4 --count 50 --seed 10").out, a);
  ASSERT_EQ(Sensepath("generate --targets 2 --count 3 --format targets --out t.txt").code, 0);
  EXPECT_EQ(sensepath::ReadScenarios((dir_ / "t.txt").string()).size(), 3u);
  ExpectOneLineError("generate --count 0", "--count");
  ExpectOneLineError("generate --format xml", "--format");
}

const char* kConfig = R"(name: sweep
scenarios:
  generate: {targets: [2, 3], count: 6, seed: 4}
planners:
  - name: potential-single
  - {name: potential-single, label: along, options: {sensing: along}}
  - {name: nilrta, options: {run_limit: 50}}
steps_rad: [0.235, 0.353]
time_limit_s: 60
)";

TEST_F(ExperimentCli, EveryShippedConfigIsValid) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(source_ + "/experiments/configs")) {
    const std::string ext = e.path().extension().string();
    if (ext != ".yaml" && ext != ".json") continue;
    const CliRun r = Sensepath("experiment '" + e.path().string() + "' --dry-run");
    EXPECT_EQ(r.code, 0) << e.path() << "\n" << r.err;
    EXPECT_TRUE(json::accept(r.out)) << r.out;
    ++n;
  }
  EXPECT_GE(n, 14);
}

TEST_F(ExperimentCli, EveryExperimentVerbHasHelp) {
  for (const char* verb : {"generate", "experiment", "merge", "report"}) {
    const CliRun r = Sensepath(std::string(verb) + " --help");
    EXPECT_EQ(r.code, 0) << verb;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << verb << r.out;
  }
}

TEST_F(ExperimentCli, BadConfigsGiveOneLineNamingTheField) {
  Write("unknown.yaml", "scenarios: {generate: {targets: 3, count: 2}}\nplanners: [warp-drive]\n");
  ExpectOneLineError("experiment unknown.yaml", "planners[0].name: unknown planner 'warp-drive'");
  Write("optional.yaml", "scenarios: {generate: {targets: 3, count: 2}}\n"
                         "planners: [{name: warp-drive, optional: true}]\n");
  ExpectOneLineError("experiment optional.yaml", "planners[0].optional: unknown field");
  Write("missing.yaml", "scenarios: {generate: {targets: 3, count: 2}}\n");
  ExpectOneLineError("experiment missing.yaml", "planners: missing field");
  Write("missing2.yaml", "scenarios: {generate: {targets: 3}}\nplanners: [potential-single]\n");
  ExpectOneLineError("experiment missing2.yaml", "scenarios.generate.count: missing field");
  Write("negative.yaml", "scenarios: {generate: {targets: 3, count: 2}}\nplanners: [potential-single]\n"
                         "steps_rad: [0.2, -0.3]\n");
  ExpectOneLineError("experiment negative.yaml", "steps_rad: every step must be positive");
  Write("nofile.yaml", "scenarios: {file: gone.jsonl}\nplanners: [potential-single]\n");
  ExpectOneLineError("experiment nofile.yaml", "scenarios.file");
  ExpectOneLineError("experiment nofile.yaml", "gone.jsonl");
  Write("badopt.json", R"({"scenarios": {"generate": {"targets": 3, "count": 2}},
    "planners": [{"name": "potential-single", "options": {"warp": 9}}]})");
  ExpectOneLineError("experiment badopt.json", "planners[0].options");
  Write("malformed.json", "{\"scenarios\": ");
  ExpectOneLineError("experiment malformed.json", "malformed JSON");
  ExpectOneLineError("experiment absent.yaml", "absent.yaml");
  Write("ok.yaml", kConfig);
  ExpectOneLineError("experiment ok.yaml --shard 3/2", "--shard");
  ExpectOneLineError("experiment ok.yaml --db /nonexistent/dir/x.sqlite", "--db");
}

TEST_F(ExperimentCli, QuickConfigRunsAndResumes) {
  const std::string quick = source_ + "/experiments/configs/quick.yaml";
  CliRun r = Sensepath("experiment '" + quick + "' --db q.sqlite --jobs 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("runs done"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("\r"), std::string::npos) << "no progress bar when stderr is a file";
  const int64_t n = ResultsDb((dir_ / "q.sqlite").string()).Count();
  EXPECT_GT(n, 0);
  r = Sensepath("experiment '" + quick + "' --db q.sqlite --jobs 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find(" 0 runs done, " + std::to_string(n) + " already"), std::string::npos) << r.err;
}

TEST_F(ExperimentCli, SigkillLosesOnlyRunsInFlightAndResumeEqualsOneRun) {
  // ~6000 fast runs: long enough to be killed part way.
  Write("big.yaml", "name: big\nscenarios: {generate: {targets: 3, count: 1000, seed: 2}}\n"
                    "planners: [potential-single, {name: potential-single, label: along, "
                    "options: {sensing: along}}]\nsteps_rad: [0.177, 0.235, 0.294]\n");
  ASSERT_EQ(Sensepath("experiment big.yaml --db whole.sqlite --jobs 2").code, 0);
  const auto whole = Stable((dir_ / "whole.sqlite").string());
  ASSERT_EQ(whole.size(), 6000u);

  const std::string db = (dir_ / "killed.sqlite").string();
  const std::string config = (dir_ / "big.yaml").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stderr);
    execl(bin_.c_str(), bin_.c_str(), "experiment", config.c_str(), "--db", db.c_str(), "--jobs",
          "2", static_cast<char*>(nullptr));
    _exit(127);
  }
  int64_t seen = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!fs::exists(db)) continue;
    try {
      seen = ResultsDb(db).Count();
    } catch (const std::exception&) {
      continue;
    }
    if (seen >= 300) break;
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const int64_t kept = ResultsDb(db).Count();
  EXPECT_GE(kept, seen);
  EXPECT_LT(kept, 6000) << "the run finished before it was killed; the test proves less";
  const CliRun r = Sensepath("experiment big.yaml --db killed.sqlite --jobs 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find(std::to_string(kept) + " already"), std::string::npos) << r.err;
  EXPECT_EQ(Stable(db), whole);
}

TEST_F(ExperimentCli, ProgressBarWithEtaOnATerminal) {
  if (std::system("command -v script > /dev/null 2>&1") != 0) GTEST_SKIP() << "no script(1)";
  Write("s.yaml", kConfig);
  // script(1) gives the command a pseudo-terminal, so stderr is a tty.
  const int status = std::system(("cd '" + dir_.string() + "' && timeout 60 script -qec \"'" +
                                  bin_ + "' experiment s.yaml --db tty.sqlite\" /dev/null > tty.txt")
                                     .c_str());
  ASSERT_EQ(WEXITSTATUS(status), 0);
  const std::string tty = Slurp(dir_ / "tty.txt");
  EXPECT_NE(tty.find("\r["), std::string::npos) << tty;
  EXPECT_NE(tty.find("ETA"), std::string::npos) << tty;
  EXPECT_NE(tty.find("72/72 100%"), std::string::npos) << tty;
  EXPECT_NE(tty.find("runs done"), std::string::npos) << tty;
}

TEST_F(ExperimentCli, ShardsMergeToOneRun) {
  Write("s.yaml", kConfig);
  ASSERT_EQ(Sensepath("experiment s.yaml --db all.sqlite --jobs 2").code, 0);
  ASSERT_EQ(Sensepath("experiment s.yaml --db serial.sqlite --jobs 1").code, 0);
  // Results do not depend on --jobs; the keys do, through each run's share of memory.
  auto without_keys = [](std::vector<std::string> rows) {
    for (auto& r : rows) r = r.substr(r.find('|'));
    std::sort(rows.begin(), rows.end());
    return rows;
  };
  EXPECT_EQ(without_keys(Stable((dir_ / "serial.sqlite").string())),
            without_keys(Stable((dir_ / "all.sqlite").string())));
  for (int k = 1; k <= 3; ++k) {
    const CliRun r = Sensepath("experiment s.yaml --jobs 1 --shard " + std::to_string(k) +
                                  "/3 --db part" + std::to_string(k) + ".sqlite");
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const CliRun m = Sensepath("merge merged.sqlite part1.sqlite part2.sqlite part3.sqlite");
  ASSERT_EQ(m.code, 0) << m.err;
  EXPECT_NE(m.err.find("72 runs added"), std::string::npos) << m.err;
  EXPECT_EQ(Stable((dir_ / "merged.sqlite").string()), Stable((dir_ / "serial.sqlite").string()));
  ExpectOneLineError("merge out.sqlite nothere.sqlite", "nothere.sqlite");
}

TEST_F(ExperimentCli, ReportTablesInEveryFormat) {
  Write("s.yaml", kConfig);
  ASSERT_EQ(Sensepath("experiment s.yaml --db r.sqlite").code, 0);
  CliRun r = Sensepath("report --db r.sqlite");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| potential-single | 0.235 | 2 | 6 |"), std::string::npos) << r.out;
  r = Sensepath("report --db r.sqlite --format csv --metric wall_s");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("planner,step_rad,targets,runs,not_ok,unsensed,mean_wall_s", 0), 0u) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1 + 3 * 2 * 2);  // labels x steps x targets
  r = Sensepath("report --db r.sqlite --format latex --paired along,potential-single");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\\begin{tabular}"), std::string::npos);
  EXPECT_NE(r.out.find("mean+3sd"), std::string::npos);
  r = Sensepath("report --db r.sqlite --fit --fit-min 0.2 --fit-max 0.4");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("b (zero step)"), std::string::npos);
  r = Sensepath("report --db r.sqlite --format csv --pdf along --pdf-step 0.353 --pdf-targets 3");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1 + 5000);  // §4.1.2: 5,000 bins
  EXPECT_EQ(r.out.rfind("z,density,cumulative,length_rt\n", 0), 0u);
  EXPECT_NE(r.out.find(",1,"), std::string::npos) << "cumulative reaches 1";
  ExpectOneLineError("report --db r.sqlite --pdf ghost", "--pdf");
  ExpectOneLineError("report --db r.sqlite --metric speed", "--metric");
  ExpectOneLineError("report --db none.sqlite", "none.sqlite");
  ExpectOneLineError("report --db r.sqlite --paired along,ghost", "ghost");
}

// CSV text as rows of named fields.
std::vector<std::map<std::string, std::string>> ParseCsv(const std::string& text) {
  std::vector<std::map<std::string, std::string>> rows;
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> header;
  auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    return f;
  };
  while (std::getline(in, line)) {
    if (header.empty()) {
      header = split(line);
      continue;
    }
    const auto f = split(line);
    std::map<std::string, std::string> row;
    for (size_t i = 0; i < header.size() && i < f.size(); ++i) row[header[i]] = f[i];
    rows.push_back(row);
  }
  return rows;
}

TEST_F(ExperimentCli, GapsQuickConfigReportsEachPlannersGapToTheBound) {
  const std::string config = source_ + "/experiments/configs/gaps-quick.yaml";
  CliRun r = Sensepath("experiment '" + config + "' --db g.sqlite --jobs 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("3 lower bounds done"), std::string::npos) << r.err;
  const ResultsDb db((dir_ / "g.sqlite").string(), ResultsDb::Mode::kReadOnly);
  std::map<std::string, double> bound;
  for (const auto& b : db.Bounds()) bound[b.scenario_hash] = b.lower_bound;
  ASSERT_EQ(bound.size(), 3u);
  // The gaps, from the stored lengths and bounds, by planner.
  std::map<std::string, std::vector<double>> gaps;
  for (const RunRow& row : db.Rows()) {
    ASSERT_TRUE(row.senses_all) << row.label;
    EXPECT_LE(bound.at(row.scenario_hash), row.length * (1 + 1e-9)) << row.label;
    gaps[row.label].push_back(row.length / bound.at(row.scenario_hash) - 1.0);
  }
  EXPECT_EQ(gaps.size(), 9u) << "every planner of the config ran";
  r = Sensepath("report --db g.sqlite --metric gap --format csv");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto table = ParseCsv(r.out);
  ASSERT_EQ(table.size(), 9u) << r.out;
  for (const auto& row : table) {
    std::vector<double> x = gaps.at(row.at("planner"));
    std::sort(x.begin(), x.end());
    ASSERT_EQ(x.size(), 3u);
    const double mean = (x[0] + x[1] + x[2]) / 3.0;
    // Six significant digits in the table.
    EXPECT_NEAR(std::stod(row.at("mean_gap")), mean, 1e-5 * std::max(1.0, mean)) << r.out;
    EXPECT_NEAR(std::stod(row.at("median_gap")), x[1], 1e-5 * std::max(1.0, x[1])) << r.out;
    const double p95 = x[1] + 0.9 * (x[2] - x[1]);
    EXPECT_NEAR(std::stod(row.at("p95_gap")), p95, 1e-5 * std::max(1.0, p95)) << r.out;
    EXPECT_EQ(row.at("no_bound"), "0");
  }
  r = Sensepath("report --db g.sqlite --metric gap");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("| planner | step_rad | targets | runs | not_ok | unsensed | no_bound | "
                       "mean_gap | median_gap | p95_gap | max_gap |"),
            std::string::npos)
      << r.out;
  // The runs carry their bound and gap; JSON null where a run has none.
  r = Sensepath("report --db g.sqlite --runs --format json");
  ASSERT_EQ(r.code, 0) << r.err;
  const json first = json::parse(r.out.substr(0, r.out.find('\n')));
  EXPECT_EQ(first["lower_bound"].get<double>(), bound.at(first["scenario_hash"]));
  // Merged into a database of the same runs without bounds, the bounds come along.
  const std::string plain = Slurp(config);
  Write("plain.yaml", plain.substr(0, plain.find("bound:")));
  ASSERT_EQ(Sensepath("experiment plain.yaml --db m.sqlite --jobs 2").code, 0);
  r = Sensepath("report --db m.sqlite --metric gap --format csv");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("holds no lower bounds"), std::string::npos) << r.err;
  for (const auto& row : ParseCsv(r.out)) {
    EXPECT_EQ(row.at("no_bound"), "3") << r.out;
    EXPECT_EQ(row.at("mean_gap"), "-") << r.out;
  }
  ASSERT_EQ(Sensepath("merge m.sqlite g.sqlite").code, 0);
  EXPECT_EQ(ResultsDb((dir_ / "m.sqlite").string()).Bounds().size(), 3u);
  r = Sensepath("report --db m.sqlite --metric gap --format csv");
  for (const auto& row : ParseCsv(r.out)) EXPECT_EQ(row.at("no_bound"), "0") << r.out;
}

TEST_F(ExperimentCli, SigkillDuringTheBoundsThenResumeKeepsEachBoundOnce) {
  // The runs first (the same runs: a run's key does not depend on the bound), then the bound
  // phase alone, killed once a bound is stored.
  const std::string quick = Slurp(source_ + "/experiments/configs/gaps-quick.yaml");
  Write("runs.yaml", quick.substr(0, quick.find("bound:")));
  Write("b.yaml", quick);
  ASSERT_EQ(Sensepath("experiment runs.yaml --db k.sqlite --jobs 1").code, 0);
  const std::string db = (dir_ / "k.sqlite").string();
  const std::string config = (dir_ / "b.yaml").string();
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    freopen("/dev/null", "w", stderr);
    execl(bin_.c_str(), bin_.c_str(), "experiment", config.c_str(), "--db", db.c_str(), "--jobs",
          "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    try {
      if (ResultsDb(db, ResultsDb::Mode::kReadOnly).BoundCount() >= 1) break;
    } catch (const std::exception&) {
    }
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  std::vector<sensepath::experiments::BoundRow> kept;
  std::map<std::string, int> kept_points;
  {
    const ResultsDb d(db, ResultsDb::Mode::kReadOnly);
    kept = d.Bounds();
    for (const auto& p : d.Progress()) ++kept_points[p.bound_key];
  }
  ASSERT_GE(kept.size(), 1u);
  EXPECT_LT(kept.size(), 3u) << "the sweep finished before it was killed; the test proves less";
  const CliRun r = Sensepath("experiment b.yaml --db k.sqlite --jobs 1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find(std::to_string(3 - kept.size()) + " lower bounds done, " +
                       std::to_string(kept.size()) + " already"),
            std::string::npos)
      << r.err;
  const ResultsDb d(db, ResultsDb::Mode::kReadOnly);
  const auto bounds = d.Bounds();
  ASSERT_EQ(bounds.size(), 3u);
  std::set<std::string> hashes;
  for (const auto& b : bounds) hashes.insert(b.scenario_hash);
  EXPECT_EQ(hashes.size(), 3u);
  std::map<std::string, int> points;
  for (const auto& p : d.Progress()) ++points[p.bound_key];
  for (const auto& b : kept) {
    EXPECT_EQ(points[b.bound_key], kept_points[b.bound_key]) << "progress of a stored bound";
    EXPECT_GT(points[b.bound_key], 0);
  }
  for (const auto& b : bounds) EXPECT_GT(points[b.bound_key], 0) << b.scenario_id;
}

// Every figure the pipeline draws, by thesis number.
const char* kFigures[] = {"fig2_6", "fig2_9", "fig3_11", "fig3_13", "fig3_14", "fig3_15",
                          "fig3_16", "fig3_17", "fig3_19", "fig3_20", "fig4_1", "fig4_2",
                          "fig4_3", "fig4_4", "fig4_5", "fig4_6", "fig4_7", "fig4_8",
                          "fig4_9", "fig4_10", "fig4_11", "fig4_12", "fig4_13", "fig4_14",
                          "fig4_15", "fig4_16", "gaps_progress"};

TEST_F(ExperimentCli, QuickFiguresPipelineWritesEveryFigure) {
  const std::string cmd = "cd '" + dir_.string() + "' && timeout 170 '" + source_ +
                          "/experiments/plots/make-figures' --quick --bin '" + bin_ +
                          "' --out figs --max-scenarios 1 --time-limit 0.2 > fig.out 2> fig.err";
  const int status = std::system(cmd.c_str());
  ASSERT_EQ(WEXITSTATUS(status), 0) << Slurp(dir_ / "fig.err");
  for (const char* f : kFigures)
    for (const char* ext : {".png", ".pdf", ".txt"}) {
      const fs::path p = dir_ / "figs" / (std::string(f) + ext);
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 0u) << p;
    }
  const std::string caption = Slurp(dir_ / "figs" / "fig4_13.txt");
  EXPECT_NE(caption.find("potential-single"), std::string::npos) << caption;
}

}  // namespace
