// Budgets of the discrete planners: a plan stopped by a budget reports that budget's status
// (never ok) with a message naming the limit, and still carries its best verified path; limits
// are honoured on many targets; degenerate steps are refused before any work.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "sensepath/core/registry.h"
#include "sensepath/discrete/register.h"
#include "support/scenarios.h"

namespace sensepath::discrete {
namespace {

PlannerRegistry Registry() {
  PlannerRegistry r;
  RegisterDiscretePlanners(r);
  return r;
}

const std::vector<std::string> kAll = {"potential-single", "potential-multi", "branch-single",
                                       "branch-multi",     "lrta",            "nilrta",
                                       "optimal"};
const std::vector<std::string> kTreeSearches = {"lrta", "nilrta", "optimal"};

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(DiscreteBudgets, EveryPlannerIsCoveredHere) {
  // A planner added to the registry must be added to the lists above.
  const PlannerRegistry registry = Registry();
  EXPECT_EQ(registry.names().size(), kAll.size());
  for (const std::string& name : registry.names())
    EXPECT_NE(std::find(kAll.begin(), kAll.end(), name), kAll.end()) << name;
}

TEST(DiscreteBudgets, ANanosecondIsATimeLimitNeverOk) {
  const PlannerRegistry registry = Registry();
  for (const std::string& name : kAll) {
    const auto planner = registry.Create(name);
    for (const Scenario& s : testing::ThesisScenarios(3, 5, 41)) {
      PlanOptions o;
      o.time_limit_s = 1e-9;
      const PlanResult r = planner->Plan(s, o);
      EXPECT_EQ(r.status, PlanStatus::kTimeLimit) << name << " " << s.id << ": " << r.message;
      EXPECT_TRUE(Contains(r.message, "time limit of 1e-09 s reached")) << name << ": " << r.message;
      if (name.rfind("potential", 0) == 0) continue;  // a walk has no path before its end
      // The searches and the branching start from the potential path: they return it.
      EXPECT_TRUE(Contains(r.message, "best path so far")) << name << ": " << r.message;
      ASSERT_TRUE(r.senses_all) << name << " " << s.id;
      EXPECT_EQ(testing::IndependentCheck(s, r), "") << name << " " << s.id;
    }
  }
}

TEST(DiscreteBudgets, NodeAndMemoryLimitsOfTheTreeSearches) {
  const PlannerRegistry registry = Registry();
  for (const std::string& name : kTreeSearches) {
    const auto planner = registry.Create(name);
    for (const Scenario& s : testing::ThesisScenarios(8, 4, 17)) {
      PlanOptions few_nodes;
      few_nodes.step_rad = 0.1765;
      few_nodes.node_limit = 20;
      const PlanResult q = planner->Plan(s, few_nodes);
      EXPECT_EQ(q.status, PlanStatus::kNodeLimit) << name << " " << s.id;
      EXPECT_TRUE(Contains(q.message, "node limit of 20 live tree nodes reached; best path so far"))
          << name << ": " << q.message;
      ASSERT_TRUE(q.senses_all) << name << " " << s.id;
      EXPECT_EQ(testing::IndependentCheck(s, q), "") << name;

      PlanOptions little_memory;
      little_memory.step_rad = 0.1765;
      little_memory.memory_limit_mb = 0.001;
      const PlanResult m = planner->Plan(s, little_memory);
      EXPECT_EQ(m.status, PlanStatus::kMemoryLimit) << name << " " << s.id;
      EXPECT_TRUE(Contains(m.message, "memory limit of 0.001 MiB of tree nodes reached; best path so far"))
          << name << ": " << m.message;
      ASSERT_TRUE(m.senses_all) << name << " " << s.id;
      EXPECT_EQ(testing::IndependentCheck(s, m), "") << name;
    }
  }
}

TEST(DiscreteBudgets, StepCapsOfTheWalksAndTheBranching) {
  const PlannerRegistry registry = Registry();
  Scenario far;
  far.targets = {{30000, 0}};
  for (const std::string name : {"potential-single", "potential-multi"}) {
    const PlanResult r = registry.Create(name, {{"max_steps", "3"}})->Plan(far);
    EXPECT_EQ(r.status, PlanStatus::kStepLimit) << name;
    EXPECT_TRUE(Contains(r.message, "step cap of 3 reached")) << name << ": " << r.message;
    EXPECT_FALSE(r.senses_all);
    EXPECT_NEAR(r.length, 3 * PlanOptions{}.step_length(1700), 1e-9) << name;
  }
  for (const std::string name : {"branch-single", "branch-multi"}) {
    // Without branching the potential path alone must reach the target.
    const PlanResult r =
        registry.Create(name, {{"max_steps", "3"}, {"max_branch_depth", "0"}})->Plan(far);
    EXPECT_EQ(r.status, PlanStatus::kStepLimit) << name;
    EXPECT_TRUE(Contains(r.message, "within max_steps")) << name << ": " << r.message;
  }
}

TEST(DiscreteBudgets, BranchingPassesEndAtTheLocalPathBudgetOrTheirCount) {
  const PlannerRegistry registry = Registry();
  for (const Scenario& s : testing::ThesisScenarios(3, 5, 6)) {
    for (int budget : {0, 1, 37, 500}) {
      const PlanResult r =
          registry.Create("branch-multi", {{"max_local_paths", std::to_string(budget)}})->Plan(s);
      ASSERT_EQ(r.status, PlanStatus::kOk) << r.message;
      EXPECT_LE(r.stats.iterations, budget) << s.id;
      EXPECT_GE(r.details["passes"].get<int>(), 1) << s.id;
      EXPECT_LE(r.details["passes"].get<int>(), std::max(budget, 1)) << s.id;
    }
    for (int passes : {1, 3}) {
      const PlanResult r =
          registry.Create("branch-single", {{"passes", std::to_string(passes)}})->Plan(s);
      EXPECT_EQ(r.details["passes"].get<int>(), passes) << s.id;
    }
    // Without branching there is nothing to draw again: one pass, no local path.
    const PlanResult r = registry.Create("branch-single", {{"branch_probability", "0"}})->Plan(s);
    EXPECT_EQ(r.details["passes"].get<int>(), 1) << s.id;
    EXPECT_EQ(r.stats.iterations, 0) << s.id;
  }
}

TEST(DiscreteBudgets, StepsBeyondAQuarterTurnAreRefusedBeforeAnyWork) {
  const PlannerRegistry registry = Registry();
  const Scenario s = testing::ThesisScenarios(3, 1, 5).front();
  for (const std::string& name : kAll) {
    for (double step : {3.14, 1.6}) {
      PlanOptions o;
      o.step_rad = step;
      const PlanResult r = registry.Create(name)->Plan(s, o);
      EXPECT_EQ(r.status, PlanStatus::kInvalidInput) << name << " " << step;
      EXPECT_TRUE(Contains(r.message, "step must be in (0, 1.570796] rad")) << name << ": " << r.message;
      EXPECT_EQ(r.stats.iterations, 0) << name;
    }
    PlanOptions quarter;
    quarter.step_rad = 1.5707963267948966;
    quarter.time_limit_s = 0.5;
    EXPECT_NE(registry.Create(name)->Plan(s, quarter).status, PlanStatus::kInvalidInput) << name;
  }
}

// Every planner with a 1 s limit on many targets: it returns in time (generously: the limit
// plus 10 % plus 0.1 s) with an honest status: ok only when
// its own test ended it (a potential walk or the branching done, a converged search).
void ExpectLimitHonoured(int targets) {
  const PlannerRegistry registry = Registry();
  const Scenario s = testing::ThesisScenarios(targets, 1, 100 + targets).front();
  for (const std::string& name : kAll) {
    PlanOptions o;
    o.time_limit_s = 1.0;
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult r = registry.Create(name)->Plan(s, o);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LE(wall, 1.1 + 0.1) << name << " " << targets << " targets: " << r.message;
    EXPECT_LE(r.stats.wall_s, wall);
    if (r.status == PlanStatus::kOk) {
      EXPECT_TRUE(r.senses_all) << name;
      if (name == "lrta") {
        EXPECT_TRUE(r.details["converged"].get<bool>()) << name;  // nilrta: run_limit
      }
      if (r.details.contains("proved_optimal")) {
        EXPECT_TRUE(r.details["proved_optimal"].get<bool>()) << name;
      }
    } else {
      EXPECT_TRUE(r.status == PlanStatus::kTimeLimit || r.status == PlanStatus::kStepLimit)
          << name << " " << targets << ": " << ToString(r.status) << " " << r.message;
      if (r.status == PlanStatus::kTimeLimit) {
        EXPECT_GE(r.stats.wall_s, 1.0) << name;
      }
    }
    std::cout << name << " on " << targets << " targets: " << ToString(r.status) << " in " << wall
              << " s\n";
  }
}

TEST(DiscreteBudgets, OneSecondOnElevenTargets) { ExpectLimitHonoured(11); }
TEST(DiscreteBudgets, OneSecondOnTwentyTargets) { ExpectLimitHonoured(20); }
TEST(DiscreteBudgets, OneSecondOnFortyTargets) { ExpectLimitHonoured(40); }

TEST(DiscreteBudgets, OptimalOnAFarTargetStopsAtItsLimit) {
  Scenario far;
  far.targets = {{60000, 40000}};
  PlanOptions o;
  o.time_limit_s = 1.0;
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult r = Registry().Create("optimal")->Plan(far, o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(r.status, PlanStatus::kTimeLimit) << r.message;
  EXPECT_TRUE(r.senses_all);
  EXPECT_LE(wall, 1.1 + 0.1);
}

}  // namespace
}  // namespace sensepath::discrete
