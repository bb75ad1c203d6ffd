// End-to-end tests of the `sensepath` executable: exit codes, one-line errors, JSON schema.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sensepath/experiments/generate.h"
#include "support/cli.h"
#include "support/scenarios.h"

namespace {

namespace fs = std::filesystem;
using sensepath::testing::CliRun;

class Cli : public sensepath::testing::CliTest {};

const char* kGood = R"({"vehicle": {"x": 0, "y": 0, "heading": 1.2},
  "sensor": {"type": "rectangle", "along_track": 820, "cross_track": 2000},
  "targets": [[1500, 800], [2100, 1900], [400, 2600]]})";

TEST_F(Cli, DemoPrintsTableAndWritesSvg) {
  const CliRun r = Sensepath("demo");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("potential-single"), std::string::npos);
  EXPECT_NE(r.out.find("length Rt"), std::string::npos);
  EXPECT_GT(fs::file_size(dir_ / "demo.svg"), 1000u);
}

TEST_F(Cli, EveryVerbHasHelp) {
  for (const char* verb : {"", "demo", "plan", "planners", "verify"}) {
    const CliRun r = Sensepath(std::string(verb) + " --help");
    EXPECT_EQ(r.code, 0) << verb;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << verb << r.out;
  }
  const CliRun p = Sensepath("planners");
  EXPECT_EQ(p.code, 0);
  EXPECT_NE(p.out.find("max_steps=5000"), std::string::npos) << p.out;
}

TEST_F(Cli, PlanJsonFollowsSchemaAndVerifies) {
  Write("s.json", kGood);
  const CliRun r = Sensepath("plan --scenario s.json --planner potential-single --json --svg p.svg");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["schema"], "sensepath.plan/1");
  for (const char* k : {"planner", "status", "start", "turn_radius", "segments", "length",
                        "length_rt", "order", "visits", "stats"})
    EXPECT_TRUE(j.contains(k)) << k;
  double sum = 0;
  for (const auto& s : j["segments"]) {
    const std::string kind = s["kind"];
    EXPECT_TRUE(kind == "L" || kind == "R" || kind == "S");
    sum += s["length"].get<double>();
  }
  EXPECT_NEAR(sum, j["length"].get<double>(), 1e-9);
  EXPECT_NEAR(j["length_rt"].get<double>(), sum / 1700, 1e-12);
  EXPECT_EQ(j["order"].size(), 3u);
  EXPECT_EQ(j["visits"].size(), 3u);
  EXPECT_EQ(j["start"]["heading"], 1.2);
  EXPECT_TRUE(fs::exists(dir_ / "p.svg"));
  Write("plan.json", r.out);
  const CliRun v = Sensepath("verify --scenario s.json --plan plan.json");
  EXPECT_EQ(v.code, 0) << v.out << v.err;
  EXPECT_NE(v.out.find("valid"), std::string::npos);

  // A tampered plan is refused: wrong length, a dropped segment, a wrong order.
  auto bad = j;
  bad["length"] = j["length"].get<double>() + 1;
  Write("bad1.json", bad.dump());
  EXPECT_EQ(Sensepath("verify --scenario s.json --plan bad1.json").code, 1);
  bad = j;
  bad["segments"].erase(bad["segments"].size() - 1);
  Write("bad2.json", bad.dump());
  EXPECT_EQ(Sensepath("verify --scenario s.json --plan bad2.json").code, 1);
  bad = j;
  std::swap(bad["order"][0], bad["order"][1]);
  Write("bad3.json", bad.dump());
  EXPECT_EQ(Sensepath("verify --scenario s.json --plan bad3.json").code, 1);
}

TEST_F(Cli, HundredPotentialSinglePlansPassVerify) {
  // plan --json and verify through the executable, end to end, on 100 seeded thesis scenarios
  // (two processes each; PotentialSingle.ThousandThesisScenariosAreAllSensed covers 1,000
  // through the library).
  const auto scenarios = sensepath::testing::ThesisScenarios(0, 100, 4242);
  int checked = 0;
  for (const auto& s : scenarios) {
    Write("s.json", sensepath::ScenarioToJson(s).dump());
    const CliRun r = Sensepath("plan --scenario s.json --planner potential-single --json");
    ASSERT_EQ(r.code, 0) << s.id << r.err;
    Write("p.json", r.out);
    const CliRun v = Sensepath("verify --scenario s.json --plan p.json");
    ASSERT_EQ(v.code, 0) << s.id << v.out;
    ++checked;
  }
  EXPECT_EQ(checked, 100);
}

TEST_F(Cli, BadInputIsOneLineAndNonZero) {
  Write("good.json", kGood);
  Write("malformed.json", R"({"vehicle": {"x": 0, "y": 0, "heading": )");
  Write("nan.json", R"({"vehicle": {"x": NaN, "y": 0, "heading": 0}, "targets": [[1, 2]]})");
  Write("inf.json", R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": [[1, 1e999]]})");
  Write("none.json", R"({"vehicle": {"x": 0, "y": 0, "heading": 0}, "targets": []})");
  Write("radius.json", R"({"vehicle": {"x": 0, "y": 0, "heading": 0, "turn_radius": 0}, "targets": [[1, 2]]})");
  Write("negradius.json", R"({"vehicle": {"x": 0, "y": 0, "heading": 0, "turn_radius": -10}, "targets": [[1, 2]]})");
  Write("trunc.txt", "100,200,0.5\n3\n1,2\n3,4\n");
  Write("naninf.txt", "100,200,inf\n1\n1,2\n0\n");
  const std::string plan = "plan --planner potential-single --scenario ";
  ExpectOneLineError(plan + "missing.json", "--scenario: cannot read 'missing.json'");
  ExpectOneLineError(plan + "malformed.json", "malformed JSON");
  ExpectOneLineError(plan + "nan.json", "malformed JSON");
  ExpectOneLineError(plan + "inf.json", "number overflow");
  ExpectOneLineError(plan + "none.json", "no targets");
  ExpectOneLineError(plan + "radius.json", "turn_radius");
  ExpectOneLineError(plan + "negradius.json", "turn_radius");
  ExpectOneLineError(plan + "trunc.txt", "truncated");
  ExpectOneLineError(plan + "naninf.txt", "non-finite");
  ExpectOneLineError(plan + "good.json --step 0", "--step");
  ExpectOneLineError(plan + "good.json --step -400", "--step");
  ExpectOneLineError(plan + "good.json --step-rad nan", "--step-rad");
  ExpectOneLineError(plan + "good.json --step-rad 0", "--step-rad");
  ExpectOneLineError(plan + "good.json --step 400 --step-rad 0.2", "excludes");
  ExpectOneLineError("plan --scenario good.json --planner nope", "unknown planner 'nope'");
  ExpectOneLineError(plan + "good.json --opt bogus=1", "unknown option 'bogus'");
  ExpectOneLineError(plan + "good.json --opt max_steps", "malformed option");
  ExpectOneLineError(plan + "good.json --opt max_steps=abc", "max_steps");
  ExpectOneLineError("plan --scenario good.json --planner touring --opt bound_time_s=0", "bound_time_s");
  ExpectOneLineError("plan --scenario good.json --planner touring --opt bound=maybe", "bound");
  ExpectOneLineError(plan + "good.json --time-limit -1", "--time-limit");
  ExpectOneLineError("verify --scenario good.json --plan missing.json", "--plan: cannot read");
  ExpectOneLineError("verify --scenario good.json --plan malformed.json", "malformed JSON");
  ExpectOneLineError("frobnicate", "unknown verb 'frobnicate'");
}

}  // namespace
