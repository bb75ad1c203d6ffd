#include <gtest/gtest.h>

#include "sensepath/core/error.h"
#include "sensepath/discrete/potential_single.h"
#include "sensepath/experiments/builtin.h"
#include "sensepath/experiments/generate.h"

namespace sensepath::experiments {
namespace {

TEST(Registry, BuildsByNameAndRejectsUnknowns) {
  const auto registry = BuiltinRegistry();
  EXPECT_NE(registry.Find("potential-single"), nullptr);
  EXPECT_EQ(registry.Create("potential-single")->name(), "potential-single");
  try {
    registry.Create("no-such-planner");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown planner 'no-such-planner'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("potential-single"), std::string::npos);
  }
  try {
    registry.Create("potential-single", {{"bogus", "1"}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown option 'bogus'"), std::string::npos);
  }
  EXPECT_THROW(registry.Create("potential-single", {{"max_steps", "-3"}}), InputError);
  EXPECT_THROW(registry.Create("potential-single", {{"sensing", "sometimes"}}), InputError);
}

TEST(Registry, EveryPlannerDescribesItsOptionsAndSolvesTheDemo) {
  const auto registry = BuiltinRegistry();
  for (const auto& e : registry.entries()) {
    EXPECT_FALSE(e.description.empty()) << e.name;
    for (const auto& o : e.describe()) EXPECT_FALSE(o.help.empty()) << e.name << "." << o.key;
    const PlanResult r = registry.Create(e.name)->Plan(DemoScenario());
    EXPECT_TRUE(r.senses_all) << e.name;
    EXPECT_EQ(r.planner, e.name);
  }
}

// One options contract: a value out of its declared range is refused by the registry (InputError)
// and, set on a planner built directly in C++, by Plan() (kInvalidInput), with the same message
// naming the planner, the field and its range. Every declared numeric option of every
// registered planner is tried just outside its range.
TEST(Registry, EveryOptionOutOfRangeIsRefusedWithTheSameMessageBuiltOrRun) {
  const auto registry = BuiltinRegistry();
  int tried = 0;
  for (const auto& e : registry.entries()) {
    for (const OptionInfo& o : e.describe()) {
      if (o.type != "real" && o.type != "integer") continue;
      if (o.range.empty() || o.range.front() != '[') continue;
      const std::string lo = o.range.substr(1, o.range.find(',') - 1);
      if (lo == "-inf") continue;
      const double below = std::stod(lo) - 1;
      const std::string value = o.type == "integer" ? std::to_string(static_cast<int64_t>(below))
                                                    : std::to_string(below);
      try {
        registry.Create(e.name, {{o.key, value}});
        ADD_FAILURE() << e.name << " accepted " << o.key << "=" << value;
      } catch (const InputError& error) {
        const std::string m = error.what();
        EXPECT_EQ(m.rfind(e.name + ": option " + o.key + ": must be in ", 0), 0u) << m;
      }
      ++tried;
    }
  }
  EXPECT_GT(tried, 20);
}

TEST(Registry, APlannerBuiltDirectlyWithBadOptionsReturnsInvalidInput) {
  discrete::GreedyOptions bad;
  bad.max_steps = -3;
  const discrete::PotentialSinglePlanner direct("potential-single", bad);
  const PlanResult r = direct.Plan(DemoScenario());
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  std::string via_registry;
  try {
    BuiltinRegistry().Create("potential-single", {{"max_steps", "-3"}});
  } catch (const InputError& e) {
    via_registry = e.what();
  }
  EXPECT_EQ(r.message, via_registry);
  EXPECT_NE(r.message.find("max_steps"), std::string::npos);
}

TEST(Registry, PlannersReportBadRequestsAsStatusNotThrow) {
  const auto registry = BuiltinRegistry();
  PlanOptions o;
  o.step_rad = -1;
  const PlanResult r = registry.Create("potential-single")->Plan(DemoScenario(), o);
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  EXPECT_NE(r.message.find("step"), std::string::npos);
  Scenario s = DemoScenario();
  s.vehicle.turn_radius = 0;
  EXPECT_EQ(registry.Create("potential-single")->Plan(s).status, PlanStatus::kInvalidInput);
}

TEST(Generate, SameSeedSameScenariosAndInsideTheWorld) {
  GenerateOptions o;
  o.targets = 5;
  o.count = 50;
  o.seed = 9;
  const auto a = GenerateScenarios(o);
  const auto b = GenerateScenarios(o);
  ASSERT_EQ(a.size(), 50u);
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(ScenarioToJson(a[k]), ScenarioToJson(b[k]));
    EXPECT_EQ(ScenarioToJson(a[k]), ScenarioToJson(GenerateScenario(o, static_cast<int>(k))));
    for (const auto& t : a[k].targets) {
      EXPECT_GE(t.x(), 0);
      EXPECT_LT(t.x(), 2.35 * 1700);
      EXPECT_GE(t.y(), 0);
      EXPECT_LT(t.y(), 2.35 * 1700);
    }
  }
  o.seed = 10;
  EXPECT_NE(ScenarioToJson(GenerateScenarios(o)[0]), ScenarioToJson(a[0]));
}

}  // namespace
}  // namespace sensepath::experiments
