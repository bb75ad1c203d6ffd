// The constrained-end planners: every path verified, the global grid optimality property, the
// string counts, determinism, options, and the generic searches on a smooth function.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/dubins/planners.h"
#include "sensepath/dubins/register.h"
#include "sensepath/dubins/dubins_string.h"
#include "sensepath/dubins/headings.h"
#include "sensepath/search/landscape.h"
#include "support/scenarios.h"

namespace sensepath::dubins {
namespace {

const std::vector<std::string> kPlanners = {"dubins-global",   "dubins-bracket",
                                            "dubins-bracket-boundary", "dubins-parabola",
                                            "dubins-reduced",  "dubins-nlopt", "dubins-ipopt"};

PlannerRegistry Registry() {
  PlannerRegistry r;
  RegisterDubinsPlanners(r);
  return r;
}

// Cheaper settings for the many-scenario tests (the defaults are exercised by the CLI demo).
KeyValues Fast(const std::string& name) {
  if (name == "dubins-global") return {{"resolution_deg", "4"}};
  if (name == "dubins-nlopt") return {{"max_evaluations", "300"}, {"local_evaluations", "100"}};
  if (name == "dubins-ipopt") return {{"max_iterations", "20"}};
  return {};
}

TEST(DubinsPlanners, AllRegisteredUnderTheirDesignNames) {
  const auto r = Registry();
  for (const auto& name : kPlanners) EXPECT_NE(r.Find(name), nullptr) << name;
  EXPECT_EQ(r.entries().size(), kPlanners.size());
}

TEST(DubinsPlanners, EveryPathIsVerifiedAndIsTheStatedString) {
  const auto r = Registry();
  std::vector<Scenario> scenarios = testing::ThesisScenarios(3, 8, 77);
  for (int n : {1, 2, 4}) {
    const auto more = testing::ThesisScenarios(n, 2, 78 + n);
    scenarios.insert(scenarios.end(), more.begin(), more.end());
  }
  for (const auto& name : kPlanners) {
    // Four targets in one fixed order keep the test fast (24 orders of 36^3 coarse points).
    KeyValues kv4 = Fast(name);
    kv4["order"] = "3,1,0,2";
    if (name == "dubins-global") kv4["resolution_deg"] = "10";
    const auto planner = r.Create(name, Fast(name));
    const auto planner4 = r.Create(name, kv4);
    for (const Scenario& s : scenarios) {
      const PlanResult res = (s.targets.size() == 4 ? planner4 : planner)->Plan(s);
      // DIRECT stops at max_evaluations, Ipopt may use up its iterations and the parabola
      // search its sweeps where the length jumps: each says so.
      if (name == "dubins-nlopt" || name == "dubins-ipopt" || name == "dubins-parabola")
        ASSERT_TRUE(res.status == PlanStatus::kOk || res.status == PlanStatus::kEvaluationLimit)
            << name << " " << s.id << " " << res.message;
      else
        ASSERT_EQ(res.status, PlanStatus::kOk) << name << " " << s.id << " " << res.message;
      ASSERT_TRUE(res.senses_all) << name << " " << s.id;
      EXPECT_EQ(testing::IndependentCheck(s, res), "") << name << " " << s.id;
      // The path is the string the planner claims, through the targets in its order.
      const StringProblem problem = StringProblem::From(s);
      const auto order = res.details["order"].get<std::vector<int>>();
      const auto psi = res.details["headings"].get<std::vector<double>>();
      EXPECT_NEAR(StringLength(problem, order, psi), res.length, 1e-6 * res.length) << name;
      const Path again = StringPath(problem, order, psi);
      EXPECT_NEAR(again.length(), res.length, 1e-9 * res.length);
      EXPECT_GT(res.stats.evaluations, 0) << name;
    }
  }
}

TEST(DubinsPlanners, GlobalIsNeverLongerThanAnyPlannerSnappedToItsGrid) {
  const auto r = Registry();
  const double res_deg = 3.0;
  const int p = 120;
  const auto global = r.Create("dubins-global", {{"resolution_deg", "3"}});
  for (const Scenario& s : testing::ThesisScenarios(3, 6, 91)) {
    const PlanResult g = global->Plan(s);
    ASSERT_TRUE(g.usable());
    const StringProblem problem = StringProblem::From(s);
    for (const auto& name : kPlanners) {
      if (name == "dubins-global") continue;
      const PlanResult o = r.Create(name, Fast(name))->Plan(s);
      const auto order = o.details["order"].get<std::vector<int>>();
      auto psi = o.details["headings"].get<std::vector<double>>();
      for (double& h : psi) h = kTwoPi * (static_cast<long>(std::lround(WrapTwoPi(h) / kTwoPi * p)) % p) / p;
      const double on_grid = StringLength(problem, order, psi);
      EXPECT_LE(g.length, on_grid + 1e-6) << name << " " << s.id << " at " << res_deg << " deg";
    }
  }
}

TEST(DubinsPlanners, GlobalEvaluatesEveryStringQuickly) {
  const auto r = Registry();
  const Scenario s = testing::ThesisScenarios(3, 1, 5)[0];
  const auto t0 = std::chrono::steady_clock::now();
  const PlanResult res = r.Create("dubins-global")->Plan(s);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(res.stats.evaluations, 6 * 360 * 360);  // n! p^(n-1) = 777,600
  EXPECT_EQ(res.details["strings"].get<int64_t>(), 777600);
  EXPECT_LT(wall, 5.0);  // < 1 s is the benchmark's target; the test box may be loaded
  std::cout << "[ global   ] 3 targets, 1 deg, 777600 strings: " << wall << " s\n";
  // Two targets at 2 degrees: 2 * 180 strings; one target: the attack path, one string.
  EXPECT_EQ(r.Create("dubins-global", {{"resolution_deg", "2"}})
                ->Plan(testing::ThesisScenarios(2, 1, 5)[0]).stats.evaluations, 360);
  EXPECT_EQ(r.Create("dubins-global")->Plan(testing::ThesisScenarios(1, 1, 5)[0]).stats.evaluations, 1);
  // A fixed order: p^(n-1) strings, the stated order.
  const PlanResult fixed = r.Create("dubins-global", {{"order", "2,0,1"}, {"resolution_deg", "5"}})->Plan(s);
  EXPECT_EQ(fixed.stats.evaluations, 72 * 72);
  EXPECT_EQ(fixed.details["order"].get<std::vector<int>>(), (std::vector<int>{2, 0, 1}));
}

TEST(DubinsPlanners, GlobalStopsAtTheTimeLimitWithTheBestSoFar) {
  const auto r = Registry();
  PlanOptions o;
  o.time_limit_s = 0.3;
  // 4 targets at 1 degree: 24 * 360^3 = 1.1e9 strings, far more than 0.3 s allows.
  const Scenario s = testing::ThesisScenarios(4, 1, 8)[0];
  const PlanResult res = r.Create("dubins-global")->Plan(s, o);
  EXPECT_EQ(res.status, PlanStatus::kTimeLimit) << res.message;
  EXPECT_TRUE(res.senses_all);
  EXPECT_LT(res.stats.evaluations, int64_t{24} * 360 * 360 * 360);
  EXPECT_GT(res.stats.evaluations, 0);
  EXPECT_EQ(res.stats.evaluations % 360, 0);  // whole rows of the last free heading
  EXPECT_EQ(testing::IndependentCheck(s, res), "");
}

TEST(DubinsPlanners, GlobalReturnsAStringEvenWhenTheLimitIsShorterThanTheTables) {
  const auto r = Registry();
  PlanOptions o;
  o.time_limit_s = 1e-6;
  const Scenario s = testing::ThesisScenarios(5, 1, 9)[0];  // 120 * 360^4 strings
  const PlanResult res = r.Create("dubins-global")->Plan(s, o);
  EXPECT_EQ(res.status, PlanStatus::kTimeLimit);
  EXPECT_TRUE(res.senses_all);
  EXPECT_EQ(testing::IndependentCheck(s, res), "");
}

TEST(DubinsPlanners, DeterministicGivenTheSeed) {
  const auto r = Registry();
  const Scenario s = testing::ThesisScenarios(3, 1, 12)[0];
  auto same = [&](const std::string& name, const KeyValues& a, const KeyValues& b, uint64_t seed) {
    PlanOptions o;
    o.seed = seed;
    const PlanResult x = r.Create(name, a)->Plan(s, o), y = r.Create(name, b)->Plan(s, o);
    EXPECT_EQ(x.path.ToString(), y.path.ToString()) << name;
    EXPECT_EQ(x.length, y.length) << name;
    EXPECT_EQ(x.stats.evaluations, y.stats.evaluations) << name;
  };
  for (const auto& name : kPlanners) same(name, Fast(name), Fast(name), 3);
  // The global search does not depend on the number of threads.
  same("dubins-global", {{"resolution_deg", "2"}, {"threads", "1"}},
       {{"resolution_deg", "2"}, {"threads", "3"}}, 1);
  // A stochastic NLopt algorithm repeats itself for one seed.
  const KeyValues crs = {{"algorithm", "GN_CRS2_LM"}, {"max_evaluations", "400"}};
  same("dubins-nlopt", crs, crs, 99);
}

TEST(DubinsPlanners, BadOptionsAreInputErrorsNamingTheProblem) {
  const auto r = Registry();
  auto message = [&](const std::string& name, const KeyValues& kv) -> std::string {
    try {
      r.Create(name, kv);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message("dubins-global", {{"resolution_deg", "-1"}}).find("resolution_deg"), std::string::npos);
  EXPECT_NE(message("dubins-global", {{"resolution_deg", "0"}}).find("resolution_deg"), std::string::npos);
  EXPECT_NE(message("dubins-nlopt", {{"algorithm", "GN_NOPE"}}).find("unknown NLopt algorithm 'GN_NOPE'"), std::string::npos);
  EXPECT_NE(message("dubins-nlopt", {{"max_evaluations", "0"}}).find("max_evaluations"), std::string::npos);
  EXPECT_NE(message("dubins-bracket", {{"order", "a,b"}}).find("order"), std::string::npos);
  EXPECT_NE(message("dubins-ipopt", {{"fd_step", "0"}}).find("fd_step"), std::string::npos);
  // An order that is not a permutation of the scenario's targets is an invalid input.
  const PlanResult bad = r.Create("dubins-bracket", {{"order", "0,0,1"}})->Plan(testing::ThesisScenarios(3, 1, 1)[0]);
  EXPECT_EQ(bad.status, PlanStatus::kInvalidInput);
  EXPECT_NE(bad.message.find("permutation"), std::string::npos);
  // Six targets at 1 deg would be 6! 360^5 = 4e15 strings: refused at once, not run for years.
  const PlanResult huge = r.Create("dubins-global")->Plan(testing::ThesisScenarios(6, 1, 1)[0]);
  EXPECT_EQ(huge.status, PlanStatus::kInvalidInput);
  EXPECT_NE(huge.message.find("max_strings"), std::string::npos) << huge.message;
}

TEST(DubinsPlanners, TraceRecordsEveryEvaluatedPoint) {
  const auto r = Registry();
  PlanOptions o;
  o.record_trace = true;
  const PlanResult res = r.Create("dubins-bracket", {{"order", "1,0,2"}})->Plan(testing::ThesisScenarios(3, 1, 2)[0], o);
  ASSERT_EQ(static_cast<int64_t>(res.trace.size()), res.stats.evaluations);
  for (const auto& row : res.trace) ASSERT_EQ(row.size(), 4u);  // order index, psi1, psi2, length
  double best = 1e300;
  for (const auto& row : res.trace) best = std::min(best, row.back());
  EXPECT_NEAR(best, res.details["string_length"].get<double>(), 1e-9);
}

TEST(DubinsLandscape, OneAndTwoDimensionalGrids) {
  const auto s = testing::ThesisScenarios(3, 1, 4)[0];
  using search::EvaluateLandscape;
  using search::Landscape;
  const StringProblem problem = StringProblem::From(s);
  const auto param = Headings::Make({}, s);
  // The objective is in turning radii (the unit frame rounds positions to 2^-32 of them, so it
  // agrees with the string in feet to about 1e-10 relative).
  ASSERT_EQ(param->length_unit(), s.vehicle.turn_radius);
  const search::Objective f = param->For({0, 1, 2});
  auto length = [&](double a, double b) {
    return StringLength(problem, {0, 1, 2}, {a, b}) / s.vehicle.turn_radius;
  };
  const Landscape one = EvaluateLandscape(f, {0.0, 1.0}, 0, 90, -1, 0, 0.0, kTwoPi);
  ASSERT_EQ(one.values.size(), 90u);
  EXPECT_NEAR(one.value(10), length(one.axis0[10], 1.0), 1e-9 * one.value(10));
  const Landscape two = EvaluateLandscape(f, {0.0, 0.0}, 0, 30, 1, 20, 0.0, kTwoPi);
  ASSERT_EQ(two.values.size(), 600u);
  EXPECT_NEAR(two.value(7, 11), length(two.axis0[7], two.axis1[11]), 1e-9 * two.value(7, 11));
  // The reduced objective (Fig. 2.6) is one-dimensional.
  const search::Objective g = FirstHeading::Make({}, s)->For({0, 1, 2});
  Landscape red = EvaluateLandscape(g, {0.0}, 0, 360, -1, 0, 0.0, kTwoPi);
  for (double& v : red.values) v *= s.vehicle.turn_radius;
  // No string is shorter than the polyline from the start through the targets in its order.
  const double polyline = (s.targets[0] - s.start.position()).norm() +
                          (s.targets[1] - s.targets[0]).norm() + (s.targets[2] - s.targets[1]).norm();
  for (double v : red.values) EXPECT_GE(v, polyline * (1.0 - 1e-12));
  EXPECT_THROW(EvaluateLandscape(f, {0.0, 0.0}, 0, 10, 0, 10, 0.0, 1.0), InputError);
}

}  // namespace
}  // namespace sensepath::dubins
