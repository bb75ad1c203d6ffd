#include "sensepath/linkage/planners.h"

#include <gtest/gtest.h>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/linkage/register.h"
#include "support/scenarios.h"

namespace sensepath::linkage {
namespace {

PlannerRegistry Registry() {
  PlannerRegistry r;
  RegisterLinkagePlanners(r);
  return r;
}

TEST(LinkagePlanners, EveryPathIsVerifiedOnThesisScenarios) {
  const auto registry = Registry();
  const KeyValues fast_grid = {{"resolution_deg", "30"}};
  for (const auto& name : registry.names()) {
    const auto planner = registry.Create(name, name == "linkage-global" ? fast_grid : KeyValues{});
    int n = 0;
    // The searches start from a coarse grid over every phi1 (36^n points per order at 10 deg),
    // so keep to 1-3 targets here; larger n is the benchmark's business.
    for (const Scenario& s : testing::ThesisScenarios(0, 24, 31)) {
      if (s.targets.size() > 3) continue;
      const PlanResult r = planner->Plan(s);
      ASSERT_TRUE(r.senses_all) << name << " " << s.id << ": " << r.message;
      EXPECT_EQ(testing::IndependentCheck(s, r), "") << name << " " << s.id;
      EXPECT_GT(r.stats.evaluations, 0) << name;
      EXPECT_EQ(r.details["phi1"].size(), s.targets.size()) << name;
      ++n;
    }
    EXPECT_GE(n, 9);
  }
}

TEST(LinkagePlanners, GridIsNeverLongerThanItsOwnPointsAndCountsStrings) {
  const auto registry = Registry();
  const auto global = registry.Create("linkage-global", {{"resolution_deg", "20"}});
  for (const Scenario& s : testing::ThesisScenarios(2, 10, 5)) {
    const PlanResult r = global->Plan(s);
    EXPECT_EQ(r.stats.evaluations, 2 * 18 * 18);  // n! p^n
    // Every grid point of every order is no shorter than the result.
    LinkageProblem p = GeometryOptions{}.Problem(s);
    for (const std::vector<int>& order : {std::vector<int>{0, 1}, std::vector<int>{1, 0}})
      for (int i = 0; i < 18; ++i)
        for (int j = 0; j < 18; ++j)
          EXPECT_GE(LinkageStringLength(p, order, {Radians(20.0 * i), Radians(20.0 * j)}) + 1e-6,
                    r.details["string_length"].get<double>());
  }
}

TEST(LinkagePlanners, DeterministicAndBadOptionsAreClear) {
  const auto registry = Registry();
  const Scenario s = testing::ThesisScenarios(3, 1, 9)[0];
  const auto a = registry.Create("linkage-nlopt", {{"algorithm", "GN_CRS2_LM"}})->Plan(s);
  const auto b = registry.Create("linkage-nlopt", {{"algorithm", "GN_CRS2_LM"}})->Plan(s);
  EXPECT_EQ(ToJson(a)["segments"], ToJson(b)["segments"]);
  EXPECT_THROW(registry.Create("linkage-bracket", {{"offset", "sideways"}}), InputError);
  EXPECT_THROW(registry.Create("linkage-global", {{"resolution_deg", "-1"}}), InputError);
  EXPECT_THROW(registry.Create("linkage-nlopt", {{"algorithm", "NOT_AN_ALGORITHM"}}), InputError);
  const auto far = registry.Create("linkage-bracket", {{"standoff", "500"}})->Plan(s);
  EXPECT_EQ(far.status, PlanStatus::kInvalidInput);  // 500 ft ahead is outside the 820 ft footprint
  EXPECT_NE(far.message.find("standoff"), std::string::npos);
  const auto huge = registry.Create("linkage-global", {{"resolution_deg", "0.5"}})->Plan(s);
  EXPECT_EQ(huge.status, PlanStatus::kInvalidInput);
  EXPECT_NE(huge.message.find("max_strings"), std::string::npos);
}

TEST(LinkagePlanners, OffsetUsesTheFootprintAndBeatsTheCentreLine) {
  // Using the sensor's width (offset +-1000 ft) can only shorten the best string found by the
  // grid: the zero-offset strings are among the candidates' neighbours but the full-width one
  // senses earlier. Check on average over scenarios (grid search, same resolution).
  const auto registry = Registry();
  double wide = 0, centre = 0;
  for (const Scenario& s : testing::ThesisScenarios(2, 20, 13)) {
    wide += registry.Create("linkage-global", {{"resolution_deg", "10"}})->Plan(s).length;
    centre += registry.Create("linkage-global", {{"resolution_deg", "10"}, {"offset", "zero"}})->Plan(s).length;
  }
  EXPECT_LT(wide, centre);
}

}  // namespace
}  // namespace sensepath::linkage
