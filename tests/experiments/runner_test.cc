// Experiment configs, run keys, shards, the results database and the report tables.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cmath>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "sensepath/core/error.h"
#include "sensepath/experiments/builtin.h"
#include "sensepath/experiments/config.h"
#include "sensepath/experiments/report.h"
#include "sensepath/experiments/runner.h"

namespace sensepath::experiments {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class Runner : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sensepath_runner_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  static json Base() {
    return json::parse(R"({"name": "t",
      "scenarios": {"generate": {"targets": [2, 3], "count": 4, "seed": 3}},
      "planners": [{"name": "potential-single"},
                   {"name": "potential-single", "label": "along", "options": {"sensing": "along"}}],
      "steps_rad": [0.235, 0.353], "seeds": [1, 2], "time_limit_s": 10})");
  }
  // Message of the InputError that parsing `j` throws ("" if none).
  std::string ErrorOf(const json& j) {
    try {
      ParseExperimentConfig(j, dir_.string(), registry_);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  PlannerRegistry registry_ = BuiltinRegistry();
};

TEST_F(Runner, ExpandsConfigInOrder) {
  const ExperimentConfig c = ParseExperimentConfig(Base(), "", registry_);
  EXPECT_EQ(c.scenarios.size(), 8u);
  EXPECT_EQ(c.scenarios[0].targets.size(), 2u);
  EXPECT_EQ(c.scenarios[7].targets.size(), 3u);
  ASSERT_EQ(c.planners.size(), 2u);
  EXPECT_EQ(c.planners[1].options.at("sensing"), "along");
  const auto runs = ExpandRuns(c, 1);
  EXPECT_EQ(runs.size(), 8u * 2 * 2 * 2);
  EXPECT_EQ(runs[0].scenario, 0);
  EXPECT_EQ(runs[0].planner, 0);
  EXPECT_EQ(ExpandRuns(c, 1)[5].key, runs[5].key);  // deterministic
}

TEST_F(Runner, YamlAndJsonConfigsAgree) {
  std::ofstream(Path("c.yaml")) << "name: t\nscenarios:\n  generate: {targets: [2, 3], count: 4, seed: 3}\n"
                                   "planners:\n  - name: potential-single\n"
                                   "  - {name: potential-single, label: along, options: {sensing: along}}\n"
                                   "steps_rad: [0.235, 0.353]\nseeds: [1, 2]\ntime_limit_s: 10\n";
  std::ofstream(Path("c.json")) << Base().dump();
  const auto y = ExpandRuns(ReadExperimentConfig(Path("c.yaml"), registry_), 1);
  const auto j = ExpandRuns(ReadExperimentConfig(Path("c.json"), registry_), 1);
  ASSERT_EQ(y.size(), j.size());
  for (size_t i = 0; i < y.size(); ++i) EXPECT_EQ(y[i].key, j[i].key);
}

TEST_F(Runner, RunKeyIsIndependentOfTheConfigThatListsIt) {
  json other = Base();
  other["name"] = "other";
  other["planners"] = json::parse(R"([{"name": "potential-single", "label": "renamed",
                                       "options": {"sensing": "along"}}])");
  other["steps_rad"] = {0.353};
  const auto a = ExpandRuns(ParseExperimentConfig(Base(), "", registry_), 1);
  const auto b = ExpandRuns(ParseExperimentConfig(other, "", registry_), 1);
  std::set<std::string> keys;
  for (const auto& r : a) keys.insert(r.key);
  for (const auto& r : b) EXPECT_TRUE(keys.count(r.key)) << "same run, same key";
  // Giving a default explicitly is the same run as leaving it out.
  json explicit_default = Base();
  explicit_default["planners"][0]["options"] = {{"sensing", "nodes"}, {"max_steps", 5000}};
  EXPECT_EQ(ExpandRuns(ParseExperimentConfig(explicit_default, "", registry_), 1)[0].key, a[0].key);
  // Anything that changes the result changes the key.
  const auto& r = a[0];
  const ExperimentConfig c = ParseExperimentConfig(Base(), "", registry_);
  const std::string opts = CanonicalOptions(c.planners[0].all_options);
  const std::string k = RunKey(r.scenario_hash, "potential-single", opts, 0.235, 1, 10, 0, r.memory_limit_mb);
  EXPECT_EQ(k, r.key);
  EXPECT_NE(k, RunKey(r.scenario_hash, "potential-single", opts, 0.235, 1, 11, 0, r.memory_limit_mb));
  EXPECT_NE(k, RunKey(r.scenario_hash, "potential-single", opts, 0.235, 2, 10, 0, r.memory_limit_mb));
  EXPECT_NE(k, RunKey(r.scenario_hash, "potential-single", opts, 0.2351, 1, 10, 0, r.memory_limit_mb));
  EXPECT_NE(k, RunKey(r.scenario_hash, "potential-single", "{}", 0.235, 1, 10, 0, r.memory_limit_mb));
}

TEST_F(Runner, TheMemoryLimitARunGetsIsStoredAndInItsKey) {
  // Without memory_limit_mb every run gets its share of the default: 60 % of physical memory
  // over --jobs. Runs with other shares (other hosts, other --jobs) are other runs.
  const ExperimentConfig c = ParseExperimentConfig(Base(), "", registry_);
  const auto one = ExpandRuns(c, 1), two = ExpandRuns(c, 2);
  EXPECT_EQ(one[0].memory_limit_mb, std::floor(DefaultMemoryLimitMb()));
  EXPECT_EQ(two[0].memory_limit_mb, std::floor(DefaultMemoryLimitMb() / 2));
  EXPECT_NE(one[0].key, two[0].key);
  json fixed = Base();
  fixed["memory_limit_mb"] = 512;
  const ExperimentConfig f = ParseExperimentConfig(fixed, "", registry_);
  EXPECT_EQ(ExpandRuns(f, 1)[0].key, ExpandRuns(f, 2)[0].key) << "an explicit limit is every run's";
  EXPECT_EQ(ExpandRuns(f, 3)[0].memory_limit_mb, 512);
  ResultsDb db(Path("m.sqlite"));
  std::ostringstream log;
  RunnerOptions o;
  o.jobs = 2;
  json small = Base();
  small["scenarios"]["generate"]["count"] = 1;
  RunExperiment(ParseExperimentConfig(small, "", registry_), registry_, db, o, log);
  for (const RunRow& r : db.Rows()) EXPECT_EQ(r.memory_limit_mb, two[0].memory_limit_mb);
}

TEST_F(Runner, BadConfigsNameTheField) {
  json j = Base();
  j["planners"][0]["name"] = "warp-drive";
  EXPECT_NE(ErrorOf(j).find("planners[0].name: unknown planner 'warp-drive'"), std::string::npos)
      << ErrorOf(j);
  // Every planner is registered: an entry may not ask to be skipped when it is not.
  j = Base();
  j["planners"][1]["optional"] = true;
  EXPECT_NE(ErrorOf(j).find("planners[1].optional: unknown field (allowed: label, name, options)"),
            std::string::npos)
      << ErrorOf(j);
  j["planners"][1]["name"] = "warp-drive";
  EXPECT_NE(ErrorOf(j).find("planners[1].optional: unknown field"), std::string::npos) << ErrorOf(j);
  j = Base();
  j.erase("planners");
  EXPECT_NE(ErrorOf(j).find("planners: missing field"), std::string::npos) << ErrorOf(j);
  j = Base();
  j["scenarios"]["generate"].erase("count");
  EXPECT_NE(ErrorOf(j).find("scenarios.generate.count: missing field"), std::string::npos);
  j = Base();
  j["steps_rad"] = {0.2, -0.1};
  EXPECT_NE(ErrorOf(j).find("steps_rad"), std::string::npos);
  j = Base();
  j["scenarios"] = {{"file", "nowhere.jsonl"}};
  EXPECT_NE(ErrorOf(j).find("scenarios.file"), std::string::npos);
  EXPECT_NE(ErrorOf(j).find("nowhere.jsonl"), std::string::npos);
  j = Base();
  j["planners"][1]["options"]["warp"] = 9;
  EXPECT_NE(ErrorOf(j).find("planners[1].options"), std::string::npos);
  EXPECT_NE(ErrorOf(j).find("warp"), std::string::npos);
  j = Base();
  j["stepz_rad"] = 1;
  EXPECT_NE(ErrorOf(j).find("stepz_rad: unknown field"), std::string::npos);
  j = Base();
  j["time_limit_s"] = -1;
  EXPECT_NE(ErrorOf(j).find("time_limit_s"), std::string::npos);
}

TEST_F(Runner, ScenarioFileSourcesResolveAgainstTheConfig) {
  std::ofstream(Path("set.jsonl"))
      << R"({"vehicle": {"x": 0, "y": 0, "heading": 1.2}, "targets": [[1500, 800], [2100, 1900]]})"
      << "\n"
      << R"({"vehicle": {"x": 10, "y": 0, "heading": 0.2}, "targets": [[1500, 800]]})" << "\n";
  json j = Base();
  j["scenarios"] = json::array({{{"file", "set.jsonl"}}, {{"file", "set.jsonl"}, {"name", "again"}, {"limit", 1}}});
  j["steps_ft"] = {400};
  j.erase("steps_rad");
  const ExperimentConfig c = ParseExperimentConfig(j, dir_.string(), registry_);
  ASSERT_EQ(c.scenarios.size(), 3u);
  EXPECT_EQ(c.scenarios[0].id, "set:0");
  EXPECT_EQ(c.scenarios[2].id, "again:0");
  EXPECT_NEAR(c.steps_rad.at(0), 400.0 / 1700.0, 1e-15);
}

TEST_F(Runner, ShardsPartitionTheRunList) {
  const auto runs = ExpandRuns(ParseExperimentConfig(Base(), "", registry_), 1);
  std::multiset<std::string> all;
  for (int k = 1; k <= 3; ++k)
    for (const auto& r : Shard(runs, k, 3)) all.insert(r.key);
  EXPECT_EQ(all.size(), runs.size());
  for (const auto& r : runs) EXPECT_EQ(all.count(r.key), 1u);
  int k, n;
  ParseShard("2/5", &k, &n);
  EXPECT_EQ(k, 2);
  EXPECT_EQ(n, 5);
  EXPECT_THROW(ParseShard("0/5", &k, &n), InputError);
  EXPECT_THROW(ParseShard("6/5", &k, &n), InputError);
  EXPECT_THROW(ParseShard("2-5", &k, &n), InputError);
}

// Columns that do not depend on timing or host.
std::vector<std::string> Stable(const std::vector<RunRow>& rows) {
  std::vector<std::string> out;
  for (const RunRow& r : rows) {
    json p = json::parse(r.path_json);
    p.erase("stats");
    std::ostringstream s;
    s << r.run_key << "|" << r.scenario_hash << "|" << r.planner << "|" << r.label << "|"
      << r.options << "|" << r.step_rad << "|" << r.targets << "|" << r.seed << "|" << r.status
      << "|" << r.length << "|" << r.nodes_expanded << "|" << p.dump();
    out.push_back(s.str());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST_F(Runner, ResumesAndShardsMergeToOneRun) {
  const ExperimentConfig c = ParseExperimentConfig(Base(), "", registry_);
  std::ostringstream log;
  RunnerOptions o;
  o.jobs = 2;
  ResultsDb full(Path("full.sqlite"));
  const RunnerSummary s1 = RunExperiment(c, registry_, full, o, log);
  EXPECT_EQ(s1.ran, 64);
  EXPECT_EQ(full.Count(), 64);
  const RunnerSummary s2 = RunExperiment(c, registry_, full, o, log);
  EXPECT_EQ(s2.ran, 0);
  EXPECT_EQ(s2.skipped, 64);

  for (int k = 1; k <= 3; ++k) {
    ResultsDb shard(Path("shard" + std::to_string(k) + ".sqlite"));
    o.shard_k = k;
    o.shard_n = 3;
    RunExperiment(c, registry_, shard, o, log);
  }
  ResultsDb merged(Path("merged.sqlite"));
  int64_t added = 0;
  for (int k = 1; k <= 3; ++k) added += merged.MergeFrom(Path("shard" + std::to_string(k) + ".sqlite"));
  EXPECT_EQ(added, 64);
  EXPECT_EQ(merged.MergeFrom(Path("shard1.sqlite")), 0);  // idempotent
  EXPECT_EQ(Stable(merged.Rows()), Stable(full.Rows()));

  const RunRow r = full.Rows().front();
  EXPECT_FALSE(r.code_version.empty());
  const json all = json::parse(r.all_options);
  EXPECT_TRUE(all.contains("sensing")) << r.all_options;
  EXPECT_TRUE(all.contains("max_steps")) << r.all_options;
  EXPECT_FALSE(r.hostname.empty());
  EXPECT_FALSE(r.cpu.empty());
  EXPECT_EQ(json::parse(r.path_json)["schema"], "sensepath.plan/1");
  EXPECT_EQ(json::parse(r.scenario_json)["targets"].size(), static_cast<size_t>(r.targets));
  EXPECT_NEAR(r.length_rt * 1700.0, r.length, 1e-6);
}

TEST_F(Runner, DatabasesCarryTheirSchemaVersion) {
  { ResultsDb db(Path("v.sqlite")); }
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(Path("v.sqlite").c_str(), &db), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &st, nullptr);
  ASSERT_EQ(sqlite3_step(st), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(st, 0), kResultsSchemaVersion);
  sqlite3_finalize(st);
  sqlite3_exec(db, "PRAGMA user_version = 7", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  for (auto mode : {ResultsDb::Mode::kReadOnly, ResultsDb::Mode::kReadWrite}) {
    try {
      ResultsDb again(Path("v.sqlite"), mode);
      ADD_FAILURE() << "a newer schema was opened";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("schema version 7"), std::string::npos) << e.what();
    }
  }
}

TEST_F(Runner, OlderDatabasesGainNewColumnsAndMerge) {
  // A database written before the all_options column existed.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(Path("old.sqlite").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db,
                         "CREATE TABLE runs (run_key TEXT NOT NULL UNIQUE, label TEXT, "
                         "step_rad REAL, targets INTEGER, status TEXT, senses_all INTEGER, "
                         "length_rt REAL);"
                         "INSERT INTO runs VALUES ('k1', 'old', 0.2, 3, 'ok', 1, 4.5);",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  ResultsDb merged(Path("new.sqlite"));
  // Read-only, the missing columns read as empty.
  EXPECT_EQ(ResultsDb(Path("old.sqlite"), ResultsDb::Mode::kReadOnly).Rows().at(0).label, "old");
  EXPECT_EQ(merged.MergeFrom(Path("old.sqlite")), 1);
  const auto rows = merged.Rows();
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].label, "old");
  EXPECT_DOUBLE_EQ(rows[0].length_rt, 4.5);
  ResultsDb reopened(Path("old.sqlite"));  // gains the missing columns
  EXPECT_EQ(reopened.Rows().size(), 1u);
}

TEST_F(Runner, ReportGroupsByPlannerStepAndTargets) {
  const ExperimentConfig c = ParseExperimentConfig(Base(), "", registry_);
  std::ostringstream log;
  ResultsDb db(Path("r.sqlite"));
  RunExperiment(c, registry_, db, {}, log);
  const auto rows = db.Rows();
  const auto groups = GroupSummaries(rows, "length_rt");
  ASSERT_EQ(groups.size(), 2u * 2 * 2);  // label x step x targets
  EXPECT_EQ(groups[0].label, "potential-single");
  EXPECT_EQ(groups[0].runs, 8);  // 4 scenarios x 2 seeds
  std::vector<double> x;
  for (const RunRow& r : rows)
    if (r.label == groups[0].label && r.targets == groups[0].targets &&
        std::fabs(r.step_rad - groups[0].step_rad) < 1e-9)
      x.push_back(r.length_rt);
  EXPECT_NEAR(groups[0].stats.mean, Mean(x), 1e-12);
  const auto paired = PairedSummaries(rows, "along", "potential-single", "length_rt");
  ASSERT_EQ(paired.size(), 4u);
  EXPECT_EQ(paired[0].stats.n, 8);
  EXPECT_THROW(PairedSummaries(rows, "nope", "along", "length_rt"), InputError);
  const auto fits = FitReports(rows, "length_rt", 0.2, 0.4);
  EXPECT_EQ(fits.size(), 4u);  // 2 labels x 2 target counts
  for (const char* f : {"md", "csv", "latex"})
    EXPECT_FALSE(RenderTable(SummaryTable(groups, "length_rt"), f).empty());
  EXPECT_THROW(RenderTable({}, "html"), InputError);
  EXPECT_THROW(GroupSummaries(rows, "speed"), InputError);
}

TEST(LatestRuns, ARunAgainUnderAnotherKeyReplacesTheEarlierOne) {
  // An upgrade that adds a planner option changes the run keys, so a resumed sweep runs those
  // planners again; a report must count each scenario once, with the newer run.
  auto row = [](const std::string& key, const std::string& label, const std::string& scenario,
                double step, int64_t seed, double length) {
    RunRow r;
    r.run_key = key;
    r.label = label;
    r.scenario_hash = scenario;
    r.step_rad = step;
    r.seed = seed;
    r.length_rt = length;
    return r;
  };
  const std::vector<RunRow> rows = {
      row("k1", "a", "s1", 0.2, 1, 1.0), row("k2", "a", "s2", 0.2, 1, 2.0),
      row("k3", "b", "s1", 0.2, 1, 3.0),  // another label: kept
      row("k4", "a", "s1", 0.3, 1, 4.0),  // another step: kept
      row("k5", "a", "s1", 0.2, 2, 5.0),  // another seed: kept
      row("k6", "a", "s1", 0.2, 1, 6.0),  // k1 again under a new key: replaces it
  };
  int64_t superseded = -1;
  const auto latest = LatestRuns(rows, &superseded);
  EXPECT_EQ(superseded, 1);
  std::vector<std::string> keys;
  for (const RunRow& r : latest) keys.push_back(r.run_key);
  EXPECT_EQ(keys, (std::vector<std::string>{"k2", "k3", "k4", "k5", "k6"}));
  EXPECT_EQ(LatestRuns({rows[0], rows[1]}, &superseded).size(), 2u);
  EXPECT_EQ(superseded, 0);
}

}  // namespace
}  // namespace sensepath::experiments
