// The oracle of the closed-tour and disk-region checks: OptimalDTSPN's published best tours for
// four of Behdani and Smith's DTSPN instances (tests/data/dtspn/instances), rebuilt from their
// visit configurations with sensepath's shortest Dubins paths, are feasible closed tours: they
// must re-fly through VerifyPlan at their published lengths, and the smallest change that makes
// them infeasible must be caught.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "sensepath/core/planner.h"
#include "sensepath/core/verify.h"
#include "sensepath/dubins/dubins_path.h"
#include "support/dtspn.h"
#include "support/scenarios.h"

namespace sensepath {
namespace {

TEST(DtspnTours, TheTestInstancesAreTheOnesDescribed) {
  const auto tours = testing::ReadDtspnTours();
  ASSERT_EQ(tours.size(), 4u);
  std::vector<double> radii;
  for (const auto& t : tours) {
    const Scenario s = testing::DtspnScenario(t);
    EXPECT_TRUE(s.closed() && s.free_start) << t.name;
    EXPECT_EQ(s.regions.size(), s.targets.size());
    for (double r : s.regions) EXPECT_EQ(r, t.turn_radius) << t.name;  // uniform, = rho
    EXPECT_LE(t.lower_bound, t.upper_bound);
    radii.push_back(t.turn_radius);
  }
  EXPECT_EQ(radii, (std::vector<double>{0.25, 0.5, 1.0, 0.25}));
}

TEST(DtspnTours, EachLegIsTheStatedDubinsLengthAndTheyAddUpToTheUpperBound) {
  for (const auto& t : testing::ReadDtspnTours()) {
    const size_t n = t.visits.size();
    double sum = 0.0;
    for (size_t k = 0; k < n; ++k) {
      const double leg = dubins::DubinsShortestLength(t.visits[k], t.visits[(k + 1) % n], t.turn_radius);
      EXPECT_NEAR(leg, t.legs[k], 1e-6 * t.legs[k]) << t.name << " leg " << k;
      sum += leg;
    }
    EXPECT_NEAR(sum, t.upper_bound, 1e-6 * t.upper_bound) << t.name;
    EXPECT_NEAR(testing::DtspnTourPlan(t).length, t.upper_bound, 1e-6 * t.upper_bound) << t.name;
  }
}

TEST(DtspnTours, RebuiltToursReFlyAsClosedToursSensingEveryDisk) {
  for (const auto& t : testing::ReadDtspnTours()) {
    const Scenario s = testing::DtspnScenario(t);
    PlanResult plan = testing::DtspnTourPlan(t);
    FillFromPath(s, plan);
    EXPECT_TRUE(plan.senses_all) << t.name;
    EXPECT_TRUE(plan.closes) << t.name;
    EXPECT_EQ(VerifyPlan(s, plan), "") << t.name;
    // Through the JSON a user would hand to `sensepath verify`.
    EXPECT_EQ(VerifyPlanJson(s, ToJson(plan)), "") << t.name;
    // Independently of core's sensing: own kinematics, distances at fine samples.
    EXPECT_EQ(testing::IndependentCheck(s, plan), "") << t.name;
    // Every published visit lies on its region's boundary or inside (to rounding).
    for (const Pose& v : t.visits) {
      double nearest = INFINITY;
      for (size_t i = 0; i < s.targets.size(); ++i)
        nearest = std::min(nearest, (v.position() - s.targets[i]).norm() - s.region(i));
      EXPECT_LE(nearest, 1e-12 * LengthScale(s)) << t.name;
    }
  }
}

TEST(DtspnTours, BrokenToursAreCaught) {
  for (const auto& t : testing::ReadDtspnTours()) {
    const Scenario s = testing::DtspnScenario(t);
    const PlanResult good = testing::DtspnTourPlan(t);
    // Its closing leg stopped 1e-6 turn radii short: every region is still sensed (visit 0 is
    // the start), but the tour ends short of its start.
    PlanResult open = good;
    open.path = Path(t.visits.front(), t.turn_radius);
    const auto& segments = good.path.segments();
    for (size_t k = 0; k < segments.size(); ++k)
      open.path.Append(segments[k].kind,
                       segments[k].length - (k + 1 == segments.size() ? 1e-6 * t.turn_radius : 0.0));
    open.length = open.path.length();
    FillFromPath(s, open);
    EXPECT_TRUE(open.senses_all) << t.name;
    EXPECT_FALSE(open.closes) << t.name;
    EXPECT_NE(VerifyPlan(s, open).find("the closed tour ends at"), std::string::npos) << t.name;
    // Shrinking every region by 1e-3 of its radius leaves some region unsensed: the visits are
    // on the boundaries.
    Scenario smaller = s;
    for (double& r : smaller.regions) r *= 1.0 - 1e-3;
    PlanResult shrunk = good;
    FillFromPath(smaller, shrunk);
    EXPECT_FALSE(shrunk.senses_all) << t.name;
    EXPECT_NE(VerifyPlan(smaller, good).find("is never sensed (never within its region's radius)"),
              std::string::npos) << t.name;
    // The published lower bound holds for the tour.
    EXPECT_GE(good.length, t.lower_bound) << t.name;
  }
}

}  // namespace
}  // namespace sensepath
