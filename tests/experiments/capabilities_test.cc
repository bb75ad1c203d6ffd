// Every registered planner against what it declares it serves (the registry's list, so a new
// planner is covered with no edit): on a scenario needing a capability it declares, its path
// must pass VerifyPlan and the independent re-fly; on one needing a capability it lacks, it
// must refuse with invalid_input and one line saying which.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sensepath/core/error.h"
#include "sensepath/core/verify.h"
#include "sensepath/experiments/builtin.h"
#include "sensepath/experiments/config.h"
#include "support/dtspn.h"
#include "support/scenarios.h"

namespace sensepath::experiments {
namespace {

struct Case {
  std::string what;
  Scenario scenario;
};

std::vector<Case> Cases() {
  const Scenario demo = DemoScenario();
  std::vector<Case> out;
  Scenario s = demo;
  s.sensor = Footprint::Disk(0.35 * demo.vehicle.turn_radius);
  out.push_back({"disk sensor", s});
  s = demo;
  s.regions = {0.2 * demo.vehicle.turn_radius, 0.0, 0.3 * demo.vehicle.turn_radius};
  out.push_back({"disk regions beside the footprint", s});
  s = demo;
  s.regions.assign(demo.targets.size(), 0.25 * demo.vehicle.turn_radius);
  s.sensor = Footprint::Disk(0.1 * demo.vehicle.turn_radius);  // used by no target
  out.push_back({"disk regions only", s});
  s = demo;
  s.tour = Tour::kClosed;
  out.push_back({"closed tour", s});
  s.free_start = true;
  s.start = {};
  out.push_back({"closed tour, free start", s});
  return out;
}

TEST(Capabilities, EveryPlannerServesWhatItDeclaresAndRefusesTheRest) {
  const auto registry = BuiltinRegistry();
  int served = 0, refused = 0;
  for (const auto& e : registry.entries()) {
    const auto planner = registry.Create(e.name);
    EXPECT_EQ(planner->capabilities().ToJson(), e.capabilities.ToJson()) << e.name;
    for (const Case& c : Cases()) {
      const std::string missing = e.capabilities.Missing(c.scenario);
      const PlanResult r = planner->Plan(c.scenario);
      if (missing.empty()) {
        ++served;
        EXPECT_TRUE(r.usable()) << e.name << ", " << c.what << ": " << ToString(r.status) << " " << r.message;
        EXPECT_NE(r.status, PlanStatus::kFailed) << e.name << ", " << c.what;
        EXPECT_EQ(VerifyPlan(c.scenario, r), "") << e.name << ", " << c.what;
        EXPECT_EQ(testing::IndependentCheck(c.scenario, r), "") << e.name << ", " << c.what;
      } else {
        ++refused;
        EXPECT_EQ(r.status, PlanStatus::kInvalidInput) << e.name << ", " << c.what;
        EXPECT_EQ(r.message, e.name + ": " + missing) << c.what;
      }
    }
  }
  EXPECT_GT(served, 0);
  EXPECT_GT(refused, 0);
}

TEST(Capabilities, TheThesisPlannersServeOpenPathsWithFootprintsAndNoClosedTours) {
  const auto registry = BuiltinRegistry();
  for (const auto& e : registry.entries()) {
    EXPECT_TRUE(e.capabilities.open_paths) << e.name;
    EXPECT_TRUE(e.capabilities.footprints) << e.name;
  }
  // What each family declares, as the README's table says.
  for (const char* name : {"dubins-global", "dubins-bracket", "dubins-nlopt", "dubins-ipopt"}) {
    ASSERT_NE(registry.Find(name), nullptr);
    EXPECT_TRUE(registry.Find(name)->capabilities.disk_regions) << name;
    EXPECT_TRUE(registry.Find(name)->capabilities.disk_sensor) << name;
  }
  for (const char* name : {"potential-single", "branch-multi"}) {
    EXPECT_TRUE(registry.Find(name)->capabilities.disk_sensor) << name;
    EXPECT_FALSE(registry.Find(name)->capabilities.disk_regions) << name;
  }
  for (const char* name : {"lrta", "optimal", "linkage-global"}) {
    const Capabilities& c = registry.Find(name)->capabilities;
    EXPECT_FALSE(c.disk_sensor || c.disk_regions || c.closed_tours || c.free_start) << name;
  }
}

TEST(Config, ReadsADtspnInstanceOnlyWhenAskedForWithItsTurnRadius) {
  const auto registry = BuiltinRegistry();
  const std::string dir = testing::DtspnDataDir();
  nlohmann::json j = {{"scenarios", {{"file", "dtspn-06-02-050-1.txt"}, {"format", "dtspn"}, {"turn_radius", 0.5}}},
                      {"planners", {"potential-single"}}};
  const ExperimentConfig c = ParseExperimentConfig(j, dir, registry);
  ASSERT_EQ(c.scenarios.size(), 1u);
  EXPECT_TRUE(c.scenarios[0].closed());
  EXPECT_TRUE(c.scenarios[0].free_start);
  EXPECT_EQ(c.scenarios[0].vehicle.turn_radius, 0.5);
  const auto error = [&](const nlohmann::json& config) {
    try {
      ParseExperimentConfig(config, dir, registry);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  nlohmann::json bad = j;
  bad["scenarios"].erase("turn_radius");
  EXPECT_NE(error(bad).find("turn_radius: given with format: dtspn, and only then"), std::string::npos) << error(bad);
  bad = j;
  bad["scenarios"]["turn_radius"] = -1;
  EXPECT_NE(error(bad).find("turn_radius: must be positive"), std::string::npos) << error(bad);
  bad = j;
  bad["scenarios"]["format"] = "xml";
  EXPECT_NE(error(bad).find("format must be auto, json, targets or dtspn"), std::string::npos) << error(bad);
  bad = j;
  bad["scenarios"].erase("format");
  EXPECT_NE(error(bad).find("turn_radius: given with format: dtspn"), std::string::npos) << error(bad);
}

}  // namespace
}  // namespace sensepath::experiments
