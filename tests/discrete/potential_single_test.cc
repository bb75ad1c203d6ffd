#include "sensepath/discrete/potential_single.h"

#include <gtest/gtest.h>

#include "sensepath/discrete/register.h"
#include "support/scenarios.h"

namespace sensepath::discrete {
namespace {

// The pruned tree never holds a right turn within two steps of a left (and vice versa): check
// on the step sequence, expanding merged segments back into steps.
bool RespectsLookBack(const Path& path, double ds) {
  std::vector<SegmentKind> steps;
  for (const Segment& s : path.segments())
    for (long k = 0; k < std::lround(s.length / ds); ++k) steps.push_back(s.kind);
  for (size_t i = 0; i < steps.size(); ++i)
    for (size_t j = i + 1; j < std::min(steps.size(), i + 3); ++j)
      if ((steps[i] == SegmentKind::kLeft && steps[j] == SegmentKind::kRight) ||
          (steps[i] == SegmentKind::kRight && steps[j] == SegmentKind::kLeft))
        return false;
  return true;
}

TEST(PotentialSingle, ThousandThesisScenariosAreAllSensed) {
  PlannerRegistry registry;
  RegisterDiscretePlanners(registry);
  const auto planner = registry.Create("potential-single");
  const auto scenarios = testing::ThesisScenarios(0, 1000, 2026);  // 1..8 targets
  for (const Scenario& s : scenarios) {
    PlanOptions o;
    const PlanResult r = planner->Plan(s, o);
    ASSERT_EQ(r.status, PlanStatus::kOk) << s.id << ": " << r.message;
    ASSERT_TRUE(r.senses_all) << s.id;
    EXPECT_EQ(testing::IndependentCheck(s, r), "") << s.id;
    EXPECT_EQ(r.order.size(), s.targets.size());
    EXPECT_NEAR(r.length, r.stats.iterations * o.step_length(1700), 1e-6);
    EXPECT_TRUE(RespectsLookBack(r.path, o.step_length(1700))) << s.id;
  }
}

TEST(PotentialSingle, AlongSensingAndFullTreeAlsoTerminate) {
  PlannerRegistry registry;
  RegisterDiscretePlanners(registry);
  const auto along = registry.Create("potential-single", {{"sensing", "along"}, {"tree", "full"}});
  for (const Scenario& s : testing::ThesisScenarios(0, 300, 7)) {
    for (double step : {0.1765, 0.4706, 0.7}) {
      PlanOptions o;
      o.step_rad = step;
      const PlanResult r = along->Plan(s, o);
      ASSERT_TRUE(r.senses_all) << s.id << " step " << step << ": " << r.message;
      EXPECT_EQ(testing::IndependentCheck(s, r), "") << s.id;
    }
  }
}

TEST(PotentialSingle, TargetAtStartGivesEmptyPath) {
  Scenario s;
  s.targets = {{100, 100}};
  PlannerRegistry registry;
  RegisterDiscretePlanners(registry);
  const PlanResult r = registry.Create("potential-single")->Plan(s);
  EXPECT_EQ(r.status, PlanStatus::kOk);
  EXPECT_EQ(r.length, 0);
  ASSERT_EQ(r.visits.size(), 1u);
  EXPECT_EQ(r.visits[0].s, 0);
}

TEST(PotentialSingle, StepCapIsAStatusWithTheBestPath) {
  PlannerRegistry registry;
  RegisterDiscretePlanners(registry);
  const auto planner = registry.Create("potential-single", {{"max_steps", "2"}});
  Scenario s;
  s.targets = {{20000, 0}};
  const PlanResult r = planner->Plan(s);
  EXPECT_EQ(r.status, PlanStatus::kStepLimit);
  EXPECT_FALSE(r.senses_all);
  EXPECT_EQ(r.path.segments().size(), 1u);
}

}  // namespace
}  // namespace sensepath::discrete
