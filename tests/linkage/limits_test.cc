// Budgets of the constrained-end planners (dubins-* and linkage-*): each budget a planner has,
// made tiny, ends the run with that budget's status, a message naming it and the best string so
// far; and the time limit holds however many orders there are (n! is never built).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>

#include "sensepath/dubins/register.h"
#include "sensepath/linkage/register.h"
#include "support/scenarios.h"

namespace sensepath {
namespace {

PlannerRegistry Registry() {
  PlannerRegistry r;
  dubins::RegisterDubinsPlanners(r);
  linkage::RegisterLinkagePlanners(r);
  return r;
}

struct Budgeted {
  std::string planner;
  KeyValues options;
  PlanStatus status;
  std::string names;  ///< the message names the budget
};

TEST(ConstrainedEndBudgets, EachTinyBudgetGivesItsStatusAndTheBestPathSoFar) {
  const auto r = Registry();
  const Scenario s = testing::ThesisScenarios(3, 1, 21)[0];
  const std::vector<Budgeted> cases = {
      {"dubins-nlopt", {{"max_evaluations", "50"}}, PlanStatus::kEvaluationLimit, "max_evaluations"},
      {"dubins-nlopt", {{"algorithm", "LN_BOBYQA"}, {"local_evaluations", "3"}},
       PlanStatus::kEvaluationLimit, "local_evaluations"},
      {"dubins-ipopt", {{"max_iterations", "1"}}, PlanStatus::kEvaluationLimit, "max_iterations"},
      {"dubins-bracket", {{"max_iterations", "1"}}, PlanStatus::kEvaluationLimit, "max_iterations"},
      {"dubins-bracket-boundary", {{"max_iterations", "1"}}, PlanStatus::kEvaluationLimit,
       "max_iterations"},
      {"dubins-parabola", {{"max_sweeps", "1"}}, PlanStatus::kEvaluationLimit, "max_sweeps"},
      {"dubins-reduced", {{"max_iterations", "1"}}, PlanStatus::kEvaluationLimit, "max_iterations"},
      {"linkage-nlopt", {{"max_evaluations", "50"}}, PlanStatus::kEvaluationLimit, "max_evaluations"},
      {"linkage-ipopt", {{"max_iterations", "1"}}, PlanStatus::kEvaluationLimit, "max_iterations"},
      {"linkage-bracket", {{"max_iterations", "1"}}, PlanStatus::kEvaluationLimit, "max_iterations"},
  };
  for (const Budgeted& c : cases) {
    const PlanResult res = r.Create(c.planner, c.options)->Plan(s);
    EXPECT_EQ(res.status, c.status) << c.planner << ": " << ToString(res.status) << " " << res.message;
    EXPECT_NE(res.message.find(c.names), std::string::npos) << c.planner << ": " << res.message;
    EXPECT_TRUE(res.senses_all) << c.planner;
    EXPECT_EQ(testing::IndependentCheck(s, res), "") << c.planner;
  }
  // The same planners with budgets they do not reach converge and say ok.
  EXPECT_EQ(r.Create("dubins-bracket")->Plan(s).status, PlanStatus::kOk);
  EXPECT_EQ(r.Create("dubins-nlopt", {{"algorithm", "LN_BOBYQA"}, {"local_algorithm", "none"}})
                ->Plan(s).status,
            PlanStatus::kOk);

  // A time limit too short for anything: time_limit, the first string evaluated.
  PlanOptions instant;
  instant.time_limit_s = 1e-9;
  for (const std::string& name : r.names()) {
    const PlanResult res = r.Create(name)->Plan(s, instant);
    EXPECT_EQ(res.status, PlanStatus::kTimeLimit) << name << ": " << res.message;
    EXPECT_NE(res.message.find("time limit"), std::string::npos) << name << ": " << res.message;
    EXPECT_TRUE(res.senses_all) << name;
  }
  // The global grid's segment tables over a memory limit: memory_limit, a grid string kept.
  PlanOptions little;
  little.memory_limit_mb = 0.5;  // one block of 360^2 lengths is 1 MB
  const PlanResult mem = r.Create("dubins-global")->Plan(s, little);
  EXPECT_EQ(mem.status, PlanStatus::kMemoryLimit) << mem.message;
  EXPECT_NE(mem.message.find("memory limit"), std::string::npos) << mem.message;
  EXPECT_TRUE(mem.senses_all);
}

// Many targets: n! orders (4e7 at 11, 8e47 at 40) are searched one by one and the run returns
// within its time limit, +10 % + 0.1 s, with its best string so far and without growing.
class ManyTargets : public ::testing::TestWithParam<std::string> {};

TEST_P(ManyTargets, OneSecondLimitHoldsFor11To40Targets) {
  const auto r = Registry();
  const auto planner = r.Create(GetParam());
  PlanOptions o;
  o.time_limit_s = 1.0;
  for (int n : {11, 20, 40}) {
    const Scenario s = testing::ThesisScenarios(n, 1, 40 + n)[0];
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult res = planner->Plan(s, o);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LE(wall, 1.1 * o.time_limit_s + 0.1) << GetParam() << " on " << n << " targets";
    EXPECT_EQ(res.status, PlanStatus::kTimeLimit) << GetParam() << " on " << n << ": " << res.message;
    EXPECT_TRUE(res.senses_all) << GetParam() << " on " << n;
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  EXPECT_LT(usage.ru_maxrss, 1024 * 1024) << "peak resident KiB";  // under 1 GiB
}

INSTANTIATE_TEST_SUITE_P(ConstrainedEnd, ManyTargets,
                         ::testing::Values("dubins-global", "dubins-bracket",
                                           "dubins-bracket-boundary", "dubins-parabola",
                                           "dubins-reduced", "dubins-nlopt", "dubins-ipopt",
                                           "linkage-global", "linkage-bracket", "linkage-nlopt",
                                           "linkage-ipopt"),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           std::string name = param.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace sensepath
