// The discrete planners are unit-free and frame-free: a scenario scaled by any factor, moved,
// rotated or mirrored (y -> -y, headings negated) is the same problem, so every planner must
// give the same length in turn radii and the same status. The oracle is the planner itself on
// the untransformed scenario; what is tested is that no length, default or draw depends on the
// scenario's unit or frame.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "sensepath/core/registry.h"
#include "sensepath/discrete/register.h"
#include "sensepath/experiments/builtin.h"
#include "support/scenarios.h"
#include "support/transforms.h"

namespace sensepath::discrete {
namespace {

using sensepath::testing::Mirrored;
using sensepath::testing::Moved;
using sensepath::testing::Scaled;

PlannerRegistry Registry() {
  PlannerRegistry r;
  RegisterDiscretePlanners(r);
  return r;
}

double LengthRt(const PlanResult& r) { return r.length / r.turn_radius; }

// The planners with options that end by their own convergence test on these scenarios (no
// time limit, so nothing depends on the machine).
struct Case {
  std::string name;
  KeyValues options;
  double step_rad;
};
std::vector<Case> Cases() {
  return {{"potential-single", {}, 0.2353},
          {"potential-multi", {}, 0.2353},
          {"branch-single", {}, 0.2353},
          {"branch-multi", {}, 0.2353},
          {"branch-single", {{"region", "targets"}}, 0.2353},
          {"lrta", {}, 0.4706},
          {"lrta", {{"heuristic", "listing"}, {"cull", "listing"}}, 0.4706},
          {"nilrta", {{"run_limit", "200"}}, 0.2353},
          {"optimal", {}, 0.2353}};
}

std::string Label(const Case& c) {
  std::string out = c.name;
  for (const auto& [k, v] : c.options) out += " " + k + "=" + v;
  return out;
}

// Every case on `scenarios` and on transform(scenario): same status, same length_rt to 1e-6.
void ExpectInvariant(const std::vector<Scenario>& scenarios,
                     const std::function<Scenario(const Scenario&)>& transform,
                     const std::string& what) {
  const PlannerRegistry registry = Registry();
  for (const Case& c : Cases()) {
    const auto planner = registry.Create(c.name, c.options);
    PlanOptions o;
    o.step_rad = c.step_rad;
    o.seed = 7;
    for (const Scenario& s : scenarios) {
      const PlanResult a = planner->Plan(s, o);
      const PlanResult b = planner->Plan(transform(s), o);
      ASSERT_EQ(a.status, PlanStatus::kOk) << Label(c) << " " << s.id << ": " << a.message;
      EXPECT_EQ(ToString(b.status), ToString(a.status)) << Label(c) << " " << what << " " << s.id;
      EXPECT_NEAR(LengthRt(b), LengthRt(a), 1e-6 * LengthRt(a))
          << Label(c) << " " << what << " " << s.id;
    }
  }
}

TEST(DiscreteInvariance, DemoScenarioAtUnitTurnRadiusAsInFeet) {
  // The built-in demo scenario with every length divided by 1700: R_t = 1, footprint
  // 0.48235 x 1.17647, same headings. Its tree optimum is 12 steps of 400 ft, 2.824 R_t.
  const Scenario feet = experiments::DemoScenario();
  const Scenario unit = Scaled(feet, 1.0 / 1700.0);
  ASSERT_NEAR(unit.vehicle.turn_radius, 1.0, 1e-15);
  ASSERT_NEAR(unit.sensor.along_track(), 0.48235, 1e-5);
  ASSERT_NEAR(unit.sensor.cross_track(), 1.17647, 1e-5);
  const PlannerRegistry registry = Registry();
  PlanOptions o;
  o.step_rad = 400.0 / 1700.0;
  const double optimum = 12 * 400.0 / 1700.0;
  for (const std::string name : {"lrta", "nilrta", "optimal", "potential-single", "potential-multi",
                                 "branch-single", "branch-multi"}) {
    const auto planner = registry.Create(name);
    const PlanResult in_feet = planner->Plan(feet, o), in_rt = planner->Plan(unit, o);
    for (const PlanResult* r : {&in_feet, &in_rt}) {
      EXPECT_EQ(r->status, PlanStatus::kOk) << name << ": " << r->message;
      EXPECT_TRUE(r->senses_all) << name;
      EXPECT_GE(LengthRt(*r), optimum - 1e-9) << name;  // nothing beats the tree's optimum
    }
    EXPECT_NEAR(LengthRt(in_rt), LengthRt(in_feet), 1e-12) << name;
    // The searches that find the optimum here: its first step turns away from the targets and
    // its last goes straight where the field turns, two single-step bends of the potential
    // path that the branching's passes find.
    if (name == "lrta" || name == "nilrta" || name == "optimal" || name == "branch-multi") {
      EXPECT_NEAR(LengthRt(in_rt), optimum, 1e-9) << name;
    }
  }
}

TEST(DiscreteInvariance, BranchingFindsTheDemoOptimumWhateverTheSeedAndUnit) {
  // Not one lucky seed: every seed of ten finds the 12-step optimum, in feet and at R_t = 1.
  const Scenario feet = experiments::DemoScenario();
  const Scenario unit = Scaled(feet, 1.0 / 1700.0);
  const auto planner = Registry().Create("branch-multi");
  const double optimum = 12 * 400.0 / 1700.0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    PlanOptions o;
    o.step_rad = 400.0 / 1700.0;
    o.seed = seed;
    for (const Scenario* s : {&feet, &unit}) {
      const PlanResult r = planner->Plan(*s, o);
      ASSERT_EQ(r.status, PlanStatus::kOk) << r.message;
      EXPECT_NEAR(LengthRt(r), optimum, 1e-9) << "seed " << seed << " R_t " << s->vehicle.turn_radius;
    }
  }
}

TEST(DiscreteInvariance, ScaledScenariosGiveTheSameLengthInTurnRadii) {
  const auto scenarios = testing::ThesisScenarios(0, 8, 31);  // 1..8 targets
  for (double k : {1.0 / 1700, 1.0 / 17, 17.0, 1e4})
    ExpectInvariant(scenarios, [k](const Scenario& s) { return Scaled(s, k); },
                    "scale " + std::to_string(k));
}

TEST(DiscreteInvariance, MovedRotatedAndMirroredScenariosGiveTheSameLength) {
  const auto scenarios = testing::ThesisScenarios(0, 6, 32);
  ExpectInvariant(scenarios, [](const Scenario& s) { return Moved(s, 0.0, 0, 0, 12345.5, -6789.25); },
                  "translation");
  for (double angle : {0.7, 2.0, -2.9})
    ExpectInvariant(scenarios, [angle](const Scenario& s) { return Moved(s, angle, 1000, -500, 0, 0); },
                    "rotation " + std::to_string(angle));
  ExpectInvariant(scenarios, Mirrored, "mirror");
  ExpectInvariant(scenarios, [](const Scenario& s) { return Mirrored(Moved(s, 1.1, 0, 0, 300, 40)); },
                  "rotation and mirror");
}

TEST(DiscreteInvariance, AnAsymmetricPolygonSensorIsMirroredWithTheWorld) {
  // Mirroring the world mirrors a sensor fixed to the vehicle too: the same problem.
  std::vector<Scenario> scenarios = testing::ThesisScenarios(3, 3, 33);
  for (Scenario& s : scenarios)
    s.sensor = Footprint::Polygon({{-400, -300}, {500, -900}, {600, 1200}, {-300, 800}});
  ExpectInvariant(scenarios, Mirrored, "mirror, asymmetric sensor");
}

}  // namespace
}  // namespace sensepath::discrete
