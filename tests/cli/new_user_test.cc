// What a new user runs into first: directories given for files, absurd numbers, limits given as
// 0 or negative in each verb, option combinations that cannot work, binary garbage in a
// message, and --version. Each is one clear line (exit 2) or a correct answer, never a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "support/cli.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using sensepath::testing::CliRun;

class NewUser : public sensepath::testing::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    Write("s.json", R"({"vehicle": {"x": 0, "y": 0, "heading": 1.2},
      "targets": [[1500, 800], [2100, 1900], [400, 2600]]})");
    fs::create_directories(dir_ / "folder");
  }
  static bool AllPrintable(const std::string& s) {
    return std::all_of(s.begin(), s.end(), [](char c) {
      return c == '\n' || (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f);
    });
  }
};

TEST_F(NewUser, VersionIsPrinted) {
  const CliRun r = Sensepath("--version");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("sensepath ", 0), 0u) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

TEST_F(NewUser, ADirectoryForAFileIsOneLineSayingSo) {
  ExpectOneLineError("plan --planner potential-single --scenario folder", "'folder' is a directory");
  ExpectOneLineError("verify --scenario s.json --plan folder", "--plan: 'folder' is a directory");
  ExpectOneLineError("verify --scenario folder --plan s.json", "--scenario: 'folder' is a directory");
  ExpectOneLineError("landscape --scenario folder --param dubins", "'folder' is a directory");
  ExpectOneLineError("experiment folder", "config: 'folder' is a directory");
  ExpectOneLineError("report --db folder", "--db: 'folder' is a directory");
  ExpectOneLineError("merge folder s.json", "merge: 's.json'");
  ASSERT_EQ(Sensepath("generate --count 2 --out set.jsonl").code, 0);
  Write("c.yaml", "scenarios: {file: folder}\nplanners: [potential-single]\n");
  ExpectOneLineError("experiment c.yaml", "is a directory");
}

TEST_F(NewUser, AbsurdNumbersAreRefusedAtInput) {
  ExpectOneLineError("generate --world 1e308", "--world must be in (0, 1e6] Rt");
  ExpectOneLineError("generate --world 0", "--world");
  Write("h16.json", R"({"vehicle": {"x": 0, "y": 0, "heading": 1e16}, "targets": [[1, 2]]})");
  Write("h308.json", R"({"vehicle": {"x": 0, "y": 0, "heading": -1e308}, "targets": [[1, 2]]})");
  for (const char* f : {"h16.json", "h308.json"})
    for (const char* planner : {"potential-single", "optimal", "dubins-bracket"})
      ExpectOneLineError(std::string("plan --planner ") + planner + " --scenario " + f,
                         "vehicle.heading must be within +-1e6 rad");
  Write("far.json", R"({"vehicle": {"x": 0, "y": 0, "heading": 0, "turn_radius": 1e-300}, "targets": [[1, 2]]})");
  ExpectOneLineError("plan --planner potential-single --scenario far.json",
                     "targets[0] must be within 1e9 turning radii of the origin");
  Write("h5.json", R"({"vehicle": {"x": 0, "y": 0, "heading": 100000.5}, "targets": [[1500, 800]]})");
  EXPECT_EQ(Sensepath("plan --planner potential-single --scenario h5.json").code, 0)
      << "a large but meaningful heading is planned";
}

TEST_F(NewUser, AHugeGenerateStreams) {
  // A billion scenarios would need ~100 GB at once; streamed, the first lines come at once.
  // The address-space cap turns any attempt to hold the set into a failure of this test.
  const std::string cmd = "cd '" + dir_.string() + "' && (ulimit -v 2000000; '" + bin_ +
                          "' generate --count 1000000000 | head -n 3 > head.txt)";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string head = sensepath::testing::Slurp(dir_ / "head.txt");
  ASSERT_EQ(std::count(head.begin(), head.end(), '\n'), 3) << head;
  EXPECT_TRUE(json::accept(head.substr(0, head.find('\n'))));
  ExpectOneLineError("generate --count 2 --out folder", "--out");
}

TEST_F(NewUser, OneRuleForLimitsInEveryVerb) {
  const std::string plan = "plan --planner potential-single --scenario s.json ";
  for (const char* flag : {"--time-limit 0", "--node-limit 0", "--memory-limit 0"})
    EXPECT_EQ(Sensepath(plan + flag).code, 0) << flag << ": 0 means none (or the default)";
  ExpectOneLineError(plan + "--time-limit -1", "--time-limit must be non-negative");
  ExpectOneLineError(plan + "--node-limit -1", "--node-limit must be non-negative (0 = none)");
  ExpectOneLineError(plan + "--memory-limit -1", "--memory-limit must be non-negative");
  ExpectOneLineError(plan + "--time-limit inf", "--time-limit");
  Write("c.yaml", "scenarios: {generate: {targets: 3, count: 2}}\nplanners: [potential-single]\n"
                  "time_limit_s: 60\n");
  for (const char* flag : {"--time-limit -1", "--node-limit -1", "--memory-limit -1"})
    ExpectOneLineError(std::string("experiment c.yaml --dry-run ") + flag, "must be non-negative");
  CliRun r = Sensepath("experiment c.yaml --dry-run --time-limit 0 --node-limit 5 --memory-limit 100");
  ASSERT_EQ(r.code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["time_limit_s"], 0.0) << "the flag overrides the config, 0 = none";
  EXPECT_EQ(j["node_limit"], 5);
  EXPECT_EQ(j["memory_limit_mb"], 100.0);
  Write("neg.yaml", "scenarios: {generate: {targets: 3, count: 2}}\nplanners: [potential-single]\n"
                    "time_limit_s: -1\n");
  ExpectOneLineError("experiment neg.yaml", "time_limit_s: must be non-negative (0 = none)");
  ASSERT_EQ(Sensepath("demo --time-limit 0 --svg d.svg").code, 0) << "demo: 0 = none as well";
  for (const char* verb : {"plan", "experiment", "demo"}) {
    r = Sensepath(std::string(verb) + " --help");
    EXPECT_NE(r.out.find("0 = none"), std::string::npos) << verb << r.out;
  }
}

TEST_F(NewUser, HelpStatesTheStepDefaultInTurningRadii) {
  const CliRun r = Sensepath("plan --help");
  EXPECT_NE(r.out.find("0.2353"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("400 ft at the thesis's Rt of 1700 ft"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("(default 400 ft)"), std::string::npos) << r.out;
}

TEST_F(NewUser, LandscapeOptionCombinationsAreCheckedFirst) {
  const std::string l = "landscape --scenario s.json --points 100000 --dims 0,1 ";
  // Each of these would have needed a 1e10-point grid first: refused at once instead.
  ExpectOneLineError(l + "--param dubins --trace-planner lrta --trace-out t.csv",
                     "'lrta' does not search the --param dubins variables");
  ExpectOneLineError(l + "--param dubins --trace-planner linkage-nlopt --trace-out t.csv",
                     "use a dubins-* planner");
  ExpectOneLineError(l + "--param linkage --trace-planner dubins-nlopt --trace-out t.csv",
                     "use a linkage-* planner");
  ExpectOneLineError(l + "--param dubins --trace-planner dubins-nlopt", "--trace-out");
  ExpectOneLineError(l + "--param dubins --trace-out t.csv", "--trace-planner");
  ExpectOneLineError(l + "--param dubins --trace-planner warp --trace-out t.csv", "unknown planner");
  EXPECT_FALSE(fs::exists(dir_ / "t.csv"));
}

TEST_F(NewUser, BinaryGarbageIsEscapedInMessages) {
  Write("bin.txt", std::string("\x01\x02\x00\x7f\xfe garbage\x1b[2J\n3\n", 22));
  CliRun r = Sensepath("plan --planner potential-single --scenario bin.txt");
  ExpectOneLineError(r, "bin.txt");
  EXPECT_TRUE(AllPrintable(r.err)) << r.err;
  EXPECT_NE(r.err.find("\\x00"), std::string::npos) << "cut at the NUL byte: " << r.err;
  Write("bin.json", std::string("{\"vehicle\": \"\x01\x00\xff\"}", 21));
  r = Sensepath("plan --planner potential-single --scenario bin.json");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(AllPrintable(r.err)) << r.err;
  r = Sensepath(std::string("plan --planner '\x01\x1b[31m' --scenario s.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(AllPrintable(r.err)) << r.err;
}

}  // namespace
