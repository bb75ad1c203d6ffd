// Lower bounds in experiment sweeps: one bound per scenario content, every run at least its
// scenario's bound, the gap column, schema upgrades, resume and merge, report --metric gap.
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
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

class Gaps : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sensepath_gaps_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  // Three thesis scenarios listed twice (the second source has other ids, the same content),
  // planners that get near the optimum and one that does not.
  static json Config() {
    return json::parse(R"({"name": "g",
      "scenarios": [{"generate": {"targets": 3, "count": 3, "seed": 2003}},
                    {"generate": {"targets": 3, "count": 3, "seed": 2003}, "name": "again"}],
      "planners": ["potential-single", {"name": "nilrta", "options": {"run_limit": 20}},
                   "touring", "optimal"],
      "steps_ft": [300], "time_limit_s": 2,
      "bound": {"time_limit_s": 1, "heading_pieces": 4}})");
  }
  ExperimentConfig Parse(const json& j) { return ParseExperimentConfig(j, dir_.string(), registry_); }
  RunnerSummary Run(const json& j, ResultsDb& db, int k = 1, int n = 1) {
    RunnerOptions o;
    o.jobs = 2;
    o.shard_k = k;
    o.shard_n = n;
    return RunExperiment(Parse(j), registry_, db, o, log_);
  }
  std::string ErrorOf(const json& j) {
    try {
      Parse(j);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
  PlannerRegistry registry_ = BuiltinRegistry();
  std::ostringstream log_;
};

// The largest bound stored for each scenario content, read from `bounds` by the test itself.
std::map<std::string, double> BestBounds(const ResultsDb& db) {
  std::map<std::string, double> best;
  for (const BoundRow& b : db.Bounds())
    best[b.scenario_hash] = std::max(best.count(b.scenario_hash) ? best[b.scenario_hash] : 0.0,
                                     b.lower_bound);
  return best;
}

TEST_F(Gaps, TheBoundIsStoredOncePerScenarioWithItsProgress) {
  ResultsDb db(Path("g.sqlite"));
  const RunnerSummary s = Run(Config(), db);
  EXPECT_EQ(s.ran, 3 * 4) << "the same content is one run per planner";
  EXPECT_EQ(s.bounds_ran, 3);
  const auto bounds = db.Bounds();
  ASSERT_EQ(bounds.size(), 3u);
  std::set<std::string> hashes, keys;
  for (const BoundRow& b : bounds) {
    hashes.insert(b.scenario_hash);
    keys.insert(b.bound_key);
    EXPECT_EQ(b.time_limit_s, 1.0);
    EXPECT_EQ(json::parse(b.options)["heading_pieces"], 4) << b.options;
    EXPECT_GT(b.lower_bound, 0.0) << "three targets the start does not sense";
    EXPECT_NEAR(b.lower_bound_rt * 1700.0, b.lower_bound, 1e-6);
    EXPECT_LE(b.lower_bound, b.upper_bound);
    // The upper bound it refined against is the shortest run on that scenario.
    std::string key;
    EXPECT_EQ(b.upper_bound, db.BestLength(b.scenario_hash, &key));
    EXPECT_EQ(b.upper_run_key, key);
    EXPECT_LE(b.wall_s, 1.0 + 0.5) << "the bound's time limit";
  }
  EXPECT_EQ(hashes.size(), 3u);
  // Progress: points of stored bounds only, the lower bound never falling, ending at the bound.
  std::map<std::string, std::vector<ProgressRow>> by_key;
  for (const ProgressRow& p : db.Progress()) {
    ASSERT_TRUE(keys.count(p.bound_key)) << p.bound_key;
    by_key[p.bound_key].push_back(p);
  }
  for (const BoundRow& b : bounds) {
    const auto& points = by_key[b.bound_key];
    ASSERT_FALSE(points.empty()) << b.scenario_id;
    for (size_t i = 1; i < points.size(); ++i) {
      EXPECT_GE(points[i].time_s, points[i - 1].time_s);
      EXPECT_GE(points[i].lower_bound, points[i - 1].lower_bound);
    }
    EXPECT_EQ(points.back().scenario_hash, b.scenario_hash);
    EXPECT_LE(points.back().lower_bound, b.lower_bound);
    EXPECT_EQ(points.back().upper_bound, b.upper_bound);
  }
  // Without `bound:` nothing is computed.
  json plain = Config();
  plain.erase("bound");
  EXPECT_TRUE(ExpandBounds(Parse(plain)).empty());
}

TEST_F(Gaps, NoRunIsShorterThanItsScenariosBound) {
  // The soundness check: a bound above any flyable path that senses every target is wrong.
  ResultsDb db(Path("g.sqlite"));
  Run(Config(), db);
  const auto best = BestBounds(db);
  int checked = 0;
  for (const RunRow& r : db.Rows()) {
    ASSERT_TRUE(r.senses_all) << r.label << " " << r.scenario_id;
    ASSERT_TRUE(best.count(r.scenario_hash)) << r.scenario_id;
    EXPECT_EQ(r.lower_bound, best.at(r.scenario_hash));
    EXPECT_LE(r.lower_bound, r.length * (1 + 1e-9)) << r.label << " on " << r.scenario_id;
    ++checked;
  }
  EXPECT_EQ(checked, 3 * 4 * 2 / 2);
}

TEST_F(Gaps, BoundsOfScenariosWithAKnownPath) {
  // One target straight ahead, 5000 ft off: flying straight until the footprint's front edge
  // (410 ft ahead) reaches it senses it after 4590 ft, so no bound may exceed that. A target
  // the start already senses needs no path at all: its bound is 0.
  std::ofstream(Path("known.jsonl"))
      << R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[5000, 0]]})" << "\n"
      << R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[100, 0]]})" << "\n";
  json j = Config();
  j["scenarios"] = {{"file", "known.jsonl"}};
  j["planners"] = {"touring", "potential-single"};
  ResultsDb db(Path("k.sqlite"));
  Run(j, db);
  const auto bounds = db.Bounds();
  ASSERT_EQ(bounds.size(), 2u);
  for (const BoundRow& b : bounds) {
    if (b.scenario_id == "known:0") {
      EXPECT_LE(b.lower_bound, 4590.0 * (1 + 1e-9));
      EXPECT_GT(b.lower_bound, 0.0);
    } else {
      EXPECT_EQ(b.lower_bound, 0.0);
    }
  }
  for (const RunRow& r : db.Rows())
    if (r.scenario_id == "known:1") {
      EXPECT_EQ(r.length, 0.0);
      EXPECT_EQ(r.gap, 0.0) << "no path needed and none flown: no excess";
    } else {
      EXPECT_LE(r.lower_bound, r.length * (1 + 1e-9)) << r.label;
      EXPECT_NEAR(r.gap, r.length / r.lower_bound - 1.0, 1e-12);
    }
}

TEST_F(Gaps, TheGapColumnIsLengthOverTheBoundMinusOne) {
  ResultsDb db(Path("g.sqlite"));
  Run(Config(), db);
  const auto best = BestBounds(db);
  std::map<std::string, std::vector<double>> gaps;
  for (const RunRow& r : db.Rows()) {
    const double expected = r.length / best.at(r.scenario_hash) - 1.0;
    EXPECT_NEAR(r.gap, expected, 1e-12) << r.label;
    EXPECT_GE(r.gap, -1e-9) << "a negative gap is a run below its bound";
    gaps[r.label].push_back(expected);
  }
  // report --metric gap: the mean, median (middle of three) and max over each planner's runs.
  for (const GroupStats& g : GroupSummaries(db.Rows(), "gap")) {
    std::vector<double> x = gaps.at(g.label);
    std::sort(x.begin(), x.end());
    ASSERT_EQ(x.size(), 3u);
    EXPECT_EQ(g.no_value, 0);
    EXPECT_NEAR(g.stats.mean, (x[0] + x[1] + x[2]) / 3.0, 1e-12) << g.label;
    EXPECT_NEAR(g.stats.median, x[1], 1e-12) << g.label;
    EXPECT_NEAR(g.stats.p95, x[1] + 0.9 * (x[2] - x[1]), 1e-12) << g.label;  // (3 - 1) * 0.95
    EXPECT_NEAR(g.stats.max, x[2], 1e-12) << g.label;
  }
  const Table t = SummaryTable(GroupSummaries(db.Rows(), "gap"), "gap");
  EXPECT_EQ(t.header, (std::vector<std::string>{"planner", "step_rad", "targets", "runs", "not_ok",
                                                "unsensed", "no_bound", "mean_gap", "median_gap",
                                                "p95_gap", "max_gap"}));
  EXPECT_EQ(t.rows.size(), 4u);
}

TEST_F(Gaps, RunsWithoutABoundHaveNoGap) {
  json j = Config();
  j.erase("bound");
  ResultsDb db(Path("plain.sqlite"));
  Run(j, db);
  for (const RunRow& r : db.Rows()) {
    EXPECT_TRUE(std::isnan(r.lower_bound));
    EXPECT_TRUE(std::isnan(r.gap));
  }
  const auto groups = GroupSummaries(db.Rows(), "gap");
  ASSERT_FALSE(groups.empty());
  for (const GroupStats& g : groups) {
    EXPECT_EQ(g.no_value, 3);
    EXPECT_EQ(g.stats.n, 0);
  }
  // A later sweep with the bound adds it and every earlier run gets its gap.
  const RunnerSummary s = Run(Config(), db);
  EXPECT_EQ(s.ran, 0);
  EXPECT_EQ(s.bounds_ran, 3);
  for (const RunRow& r : db.Rows()) EXPECT_FALSE(std::isnan(r.gap)) << r.label;
}

TEST_F(Gaps, ResumingAStoppedSweepLosesAndDuplicatesNothing) {
  // Stopped after the bounds of the first scenario: the resume computes the other two only.
  json first = Config();
  first["scenarios"] = json::array({{{"generate", {{"targets", 3}, {"count", 1}, {"seed", 2003}}}}});
  ResultsDb db(Path("g.sqlite"));
  EXPECT_EQ(Run(first, db).bounds_ran, 1);
  const auto before = db.Bounds();
  const size_t progress_before = db.Progress().size();
  const RunnerSummary s = Run(Config(), db);
  EXPECT_EQ(s.bounds_ran, 2);
  EXPECT_EQ(s.bounds_skipped, 1);
  const auto after = db.Bounds();
  ASSERT_EQ(after.size(), 3u);
  EXPECT_EQ(after[0].bound_key, before[0].bound_key);
  EXPECT_EQ(after[0].lower_bound, before[0].lower_bound) << "a stored bound is kept as it is";
  size_t progress_first = 0;
  for (const ProgressRow& p : db.Progress()) progress_first += p.bound_key == before[0].bound_key;
  EXPECT_EQ(progress_first, progress_before);
  // Once complete, a resume does nothing.
  const RunnerSummary again = Run(Config(), db);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(again.bounds_ran, 0);
  EXPECT_EQ(again.bounds_skipped, 3);
  EXPECT_EQ(db.Bounds().size(), 3u);
  // Another bound setting is another bound of the same scenarios; runs see the larger.
  json finer = Config();
  finer["bound"]["heading_pieces"] = 8;
  EXPECT_EQ(Run(finer, db).bounds_ran, 3);
  EXPECT_EQ(db.Bounds().size(), 6u);
  const auto best = BestBounds(db);
  for (const RunRow& r : db.Rows()) EXPECT_EQ(r.lower_bound, best.at(r.scenario_hash));
}

TEST_F(Gaps, ShardsComputeEachBoundOnceAndMergeCarriesThem) {
  ResultsDb a(Path("a.sqlite")), b(Path("b.sqlite"));
  const RunnerSummary sa = Run(Config(), a, 1, 2), sb = Run(Config(), b, 2, 2);
  EXPECT_EQ(sa.bounds_ran + sb.bounds_ran, 3);
  ResultsDb merged(Path("m.sqlite"));
  merged.MergeFrom(Path("a.sqlite"));
  merged.MergeFrom(Path("b.sqlite"));
  EXPECT_EQ(merged.Count(), 12);
  ASSERT_EQ(merged.Bounds().size(), 3u);
  EXPECT_EQ(merged.Progress().size(), a.Progress().size() + b.Progress().size());
  merged.MergeFrom(Path("a.sqlite"));  // idempotent: no bound or progress point twice
  EXPECT_EQ(merged.Bounds().size(), 3u);
  EXPECT_EQ(merged.Progress().size(), a.Progress().size() + b.Progress().size());
  for (const RunRow& r : merged.Rows()) {
    EXPECT_FALSE(std::isnan(r.gap)) << r.scenario_id;
    EXPECT_LE(r.lower_bound, r.length * (1 + 1e-9));
  }
}

TEST_F(Gaps, OlderDatabasesAreReadAndUpgradedNewerRefused) {
  // A database of schema 2 (runs only).
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(Path("v2.sqlite").c_str(), &raw), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(raw,
                         "CREATE TABLE runs (run_key TEXT NOT NULL UNIQUE, label TEXT, "
                         "scenario_hash TEXT, step_rad REAL, targets INTEGER, status TEXT, "
                         "senses_all INTEGER, length REAL, length_rt REAL);"
                         "INSERT INTO runs VALUES ('k1', 'old', 'h', 0.2, 3, 'ok', 1, 6800, 4);"
                         "PRAGMA user_version = 2;",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(raw);
  auto version = [&](const std::string& name) {
    sqlite3* d = nullptr;
    sqlite3_open(Path(name).c_str(), &d);
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(d, "PRAGMA user_version", -1, &st, nullptr);
    sqlite3_step(st);
    const int v = sqlite3_column_int(st, 0);
    sqlite3_finalize(st);
    sqlite3_close(d);
    return v;
  };
  {  // Read-only: read as it is, no bounds, nothing written.
    const ResultsDb old(Path("v2.sqlite"), ResultsDb::Mode::kReadOnly);
    ASSERT_EQ(old.Rows().size(), 1u);
    EXPECT_TRUE(std::isnan(old.Rows()[0].gap));
    EXPECT_TRUE(old.Bounds().empty());
    EXPECT_TRUE(old.Progress().empty());
    EXPECT_EQ(old.BoundCount(), 0);
  }
  EXPECT_EQ(version("v2.sqlite"), 2);
  {  // Read-write: gains the tables, and a bound now gives the old run its gap.
    ResultsDb old(Path("v2.sqlite"));
    BoundRow b;
    b.bound_key = "b1";
    b.scenario_hash = "h";
    b.lower_bound = 3400;
    EXPECT_TRUE(old.InsertBound(b, {{"b1", "h", 0.5, 3400, 6800}}));
    EXPECT_FALSE(old.InsertBound(b, {{"b1", "h", 0.5, 3400, 6800}})) << "the key is unique";
    EXPECT_EQ(old.Progress().size(), 1u);
    EXPECT_DOUBLE_EQ(old.Rows().at(0).gap, 1.0);
  }
  EXPECT_EQ(version("v2.sqlite"), kResultsSchemaVersion);
  EXPECT_EQ(kResultsSchemaVersion, 3);
  // A newer schema is refused, in one line naming both versions.
  ASSERT_EQ(sqlite3_open(Path("v2.sqlite").c_str(), &raw), SQLITE_OK);
  sqlite3_exec(raw, "PRAGMA user_version = 4", nullptr, nullptr, nullptr);
  sqlite3_close(raw);
  try {
    ResultsDb newer(Path("v2.sqlite"), ResultsDb::Mode::kReadOnly);
    ADD_FAILURE() << "a newer schema was opened";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("schema version 4; this one reads up to 3"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
}

TEST_F(Gaps, BadBoundSectionsNameTheField) {
  json j = Config();
  j["bound"] = 5;
  EXPECT_NE(ErrorOf(j).find("bound: expected a mapping"), std::string::npos) << ErrorOf(j);
  j["bound"] = {{"warp", 1}};
  EXPECT_NE(ErrorOf(j).find("bound: unknown option 'warp'"), std::string::npos) << ErrorOf(j);
  j["bound"] = {{"time_limit_s", -1}};
  EXPECT_NE(ErrorOf(j).find("bound.time_limit_s"), std::string::npos) << ErrorOf(j);
  j["bound"] = {{"arc_pieces", 0}};
  EXPECT_NE(ErrorOf(j).find("arc_pieces"), std::string::npos) << ErrorOf(j);
  j["bound"] = nullptr;  // YAML's `bound:` with nothing after it
  EXPECT_TRUE(Parse(j).bound.enabled);
  j["bound"] = json::object();
  const ExperimentConfig c = Parse(j);
  EXPECT_TRUE(c.bound.enabled);
  EXPECT_EQ(c.bound.time_limit_s, 60.0);
  EXPECT_EQ(json::parse(c.bound.all_options)["arc_pieces"], 2);
}

}  // namespace
}  // namespace sensepath::experiments
