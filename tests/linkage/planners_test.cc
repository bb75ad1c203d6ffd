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
    // Every grid point of every order is no shorter than the result (the planner works in
    // turning radii, positions rounded to 2^-32 of them: equal to about 1e-10 relative).
    LinkageProblem p = GeometryOptions{}.Problem(s);
    for (const std::vector<int>& order : {std::vector<int>{0, 1}, std::vector<int>{1, 0}})
      for (int i = 0; i < 18; ++i)
        for (int j = 0; j < 18; ++j)
          EXPECT_GE(LinkageStringLength(p, order, {Radians(20.0 * i), Radians(20.0 * j)}) * (1 + 1e-9),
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

TEST(LinkagePlanners, FreeOffsetReachesBothEndsOfTheFootprint) {
  // theta = pi/2 is the largest offset, 3 pi/2 the smallest: the same strings as offset=plus
  // and offset=minus, segment by segment.
  for (const Scenario& s : testing::ThesisScenarios(2, 8, 17)) {
    GeometryOptions free, plus, minus;
    free.offset = "free";
    plus.offset = "plus";
    minus.offset = "minus";
    const LinkageProblem pf = free.Problem(s), pp = plus.Problem(s), pm = minus.Problem(s);
    ASSERT_EQ(pf.dim(), 4);
    for (double a : {0.3, 2.0, 4.1})
      for (double b : {1.1, 3.5, 5.9}) {
        EXPECT_NEAR(LinkageStringLength(pf, {1, 0}, {a, b, kPi / 2, kPi / 2}),
                    LinkageStringLength(pp, {1, 0}, {a, b}), 1e-6);
        EXPECT_NEAR(LinkageStringLength(pf, {1, 0}, {a, b, 1.5 * kPi, 1.5 * kPi}),
                    LinkageStringLength(pm, {1, 0}, {a, b}), 1e-6);
        // In between, every offset lies inside the footprint's range.
        const LinkageString str = BuildLinkageString(pf, {0, 1}, {a, b, a + b, a - b});
        for (const LinkageSegment& seg : str.segments) {
          EXPECT_GE(seg.sensor.offset, pf.free_offset->lo - 1e-9);
          EXPECT_LE(seg.sensor.offset, pf.free_offset->hi + 1e-9);
        }
      }
    EXPECT_THROW(LinkageStringLength(pf, {0, 1}, {0.1, 0.2}), InputError);  // 2n variables needed
  }
}

TEST(LinkagePlanners, FreeOffsetGridIsNeverLongerThanTheFixedOffsetGrid) {
  // At 30 deg the theta grid holds 90 and 270 deg, so every string of the offset=both grid
  // (either end of the footprint per segment) is a point of the offset=free grid.
  const auto registry = Registry();
  const auto both = registry.Create("linkage-global", {{"resolution_deg", "30"}});
  const auto free = registry.Create("linkage-global", {{"resolution_deg", "30"}, {"offset", "free"}});
  int shorter = 0;
  for (const Scenario& s : testing::ThesisScenarios(2, 6, 23)) {
    const PlanResult b = both->Plan(s), f = free->Plan(s);
    ASSERT_TRUE(f.senses_all) << s.id << f.message;
    EXPECT_EQ(testing::IndependentCheck(s, f), "") << s.id;
    EXPECT_EQ(f.stats.evaluations, 2 * 12 * 12 * 12 * 12);  // n! p^2n
    EXPECT_LE(f.length, b.length + 1e-6) << s.id;
    shorter += f.length < b.length - 1e-6;
  }
  EXPECT_GT(shorter, 0);  // an offset between the ends does win sometimes
}

TEST(LinkagePlanners, FreeOffsetPlansAreVerifiedAndOversizedGridsRefused) {
  const auto registry = Registry();
  const std::vector<std::pair<std::string, KeyValues>> planners = {
      {"linkage-nlopt", {{"offset", "free"}}},
      {"linkage-bracket", {{"offset", "free"}, {"initial_step_deg", "90"}, {"step_factor", "0.5"}}},
      {"linkage-ipopt", {{"offset", "free"}, {"start_step_deg", "90"}, {"max_iterations", "30"}}}};
  for (const auto& [name, opts] : planners) {
    const auto planner = registry.Create(name, opts);
    // 1-2 targets: 2-4 variables keep the bracketing grids small (5^2n per refinement).
    for (const Scenario& s : testing::ThesisScenarios(0, 16, 41)) {
      if (s.targets.size() > 2) continue;
      const PlanResult r = planner->Plan(s);
      ASSERT_TRUE(r.senses_all) << name << " " << s.id << ": " << r.message;
      EXPECT_EQ(testing::IndependentCheck(s, r), "") << name << " " << s.id;
      EXPECT_EQ(r.details["phi1_theta"].size(), 2 * s.targets.size()) << name;
    }
  }
  // The default 10 deg coarse grid in 6 variables would be 36^6 strings per order: refused.
  const Scenario s3 = testing::ThesisScenarios(3, 1, 9)[0];
  const PlanResult r = registry.Create("linkage-bracket", {{"offset", "free"}})->Plan(s3);
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  EXPECT_NE(r.message.find("over the limit"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace sensepath::linkage
