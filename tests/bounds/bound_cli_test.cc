// `sensepath bound` end to end: one JSON object whose bound is below its own upper bound and
// whose plan passes verify; bad input is one line and exit 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/cli.h"

namespace sensepath::testing {
namespace {

class BoundCli : public CliTest {};

TEST_F(BoundCli, JsonHasTheBoundThePlanAndAGapThatVerifies) {
  const auto scenario = Write("s.json", R"({"vehicle": {"x": 0, "y": 0, "heading": 1.2, "turn_radius": 1700},
    "targets": [[1500, 800], [2100, 1900], [400, 2600]]})");
  const CliRun r = Sensepath("bound --scenario " + scenario.string() + " --time-limit 2 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("schema"), "sensepath.bound/1");
  const double lower = j.at("lower_bound"), upper = j.at("upper_bound"), gap = j.at("gap");
  EXPECT_GT(lower, 0.0);
  EXPECT_LE(lower, upper);
  EXPECT_NEAR(gap, upper / lower - 1.0, 1e-9);
  EXPECT_NE(j.at("status"), "ok");  // a 2 s budget does not close the gap: a limit says so
  EXPECT_FALSE(j.at("progress").empty());
  EXPECT_EQ(j.at("plan").at("schema"), "sensepath.plan/1");
  Write("plan.json", j.at("plan").dump());
  const CliRun v = Sensepath("verify --scenario " + scenario.string() + " --plan plan.json");
  EXPECT_EQ(v.code, 0) << v.out << v.err;
}

TEST_F(BoundCli, BadInputIsOneLine) {
  const auto scenario = Write("s.json", R"({"vehicle": {"x": 0, "y": 0, "heading": 0},
    "targets": [[1500, 800]]})");
  ExpectOneLineError("bound --scenario " + scenario.string() + " --opt arc_pieces=0", "arc_pieces");
  ExpectOneLineError("bound --scenario " + scenario.string() + " --opt nope=1", "nope");
  ExpectOneLineError("bound --scenario " + scenario.string() + " --time-limit -1", "--time-limit");
  ExpectOneLineError("bound --scenario missing.json", "missing.json");
}

}  // namespace
}  // namespace sensepath::testing
