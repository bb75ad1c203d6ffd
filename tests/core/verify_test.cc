// Closed tours, free starts and disk regions through Planner::Plan() and VerifyPlan: the
// capability check, the closing condition and the checks of `sensepath verify`.
#include "sensepath/core/verify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/core/planner.h"

namespace sensepath {
namespace {

// A planner that flies fixed segments from the scenario's start (or from `start` when the
// scenario leaves it free).
struct FixedPath {
  Pose start;
  std::vector<Segment> segments;
  void Declare(OptionSet&) {}
  bool IsValid(std::string*) const { return true; }
};

class FixedPlanner : public PlannerWithOptions<FixedPath> {
 public:
  using PlannerWithOptions::PlannerWithOptions;

 private:
  PlanResult DoPlan(const Scenario& s, const PlanOptions&, Budget&) const override {
    PlanResult r;
    r.path = Path(s.free_start ? options_.start : s.start, s.vehicle.turn_radius);
    for (const Segment& seg : options_.segments) r.path.Append(seg.kind, seg.length);
    return r;
  }
};

// A closed tour at turn radius rt: three targets on the circle of one left turn from the start
// (0, 0, 0) about (0, rt), each with a small disk region.
Scenario CircleTour(double rt) {
  Scenario s;
  s.tour = Tour::kClosed;
  s.vehicle.turn_radius = rt;
  s.targets = {{rt, rt}, {0, 2 * rt}, {-rt, rt}};
  s.regions = {0.01 * rt, 0.01 * rt, 0.01 * rt};
  return s;
}

FixedPath Turn(double angle, double rt, Pose start = {}) {
  return {start, {{SegmentKind::kLeft, angle * rt}}};
}

TEST(Capabilities, SayWhatIsMissingInOneLine) {
  Scenario s;
  s.targets = {{1, 1}, {2, 2}};
  const Capabilities thesis;  // open paths, footprints
  EXPECT_EQ(thesis.Missing(s), "");
  s.tour = Tour::kClosed;
  EXPECT_EQ(thesis.Missing(s), "closed tours are not supported");
  Capabilities closed{.closed_tours = true};
  EXPECT_EQ(closed.Missing(s), "");
  s.free_start = true;
  EXPECT_EQ(closed.Missing(s), "a free start (a closed tour without a start pose) is not supported");
  s.tour = Tour::kOpen;
  s.free_start = false;
  s.regions = {0.0, 3.0};
  EXPECT_EQ(thesis.Missing(s), "disk regions (targets [x, y, r]) are not supported");
  s.regions.clear();
  s.sensor = Footprint::Disk(1.0);
  EXPECT_EQ(thesis.Missing(s), "disk sensors are not supported");
  // A sensor no target uses asks for nothing.
  s.regions = {1.0, 1.0};
  const Capabilities regions_only{.footprints = false, .disk_regions = true};
  EXPECT_EQ(regions_only.Missing(s), "");
  s.sensor = Footprint::Thesis();
  s.regions = {1.0, 0.0};
  EXPECT_EQ(regions_only.Missing(s), "rectangle and polygon sensors are not supported");
  s.regions.clear();
  s.tour = Tour::kClosed;
  const Capabilities closed_only{.open_paths = false, .closed_tours = true};
  EXPECT_EQ(closed_only.Missing(s), "");
  s.tour = Tour::kOpen;
  EXPECT_EQ(closed_only.Missing(s), "open paths are not supported");

  EXPECT_EQ(thesis.ToString(), "open paths, footprints");
  const nlohmann::json j = Capabilities{.disk_sensor = true}.ToJson();
  EXPECT_EQ(j["disk_sensor"], true);
  EXPECT_EQ(j["closed_tours"], false);
  EXPECT_EQ(j.size(), 6u);
}

TEST(Plan, RefusesWhatThePlannerDoesNotServe) {
  const Scenario s = CircleTour(1.0);
  const FixedPlanner thesis("fixed", Turn(kTwoPi, 1.0));
  const PlanResult r = thesis.Plan(s);
  EXPECT_EQ(r.status, PlanStatus::kInvalidInput);
  EXPECT_EQ(r.message, "fixed: closed tours are not supported");
  EXPECT_FALSE(r.usable());

  const FixedPlanner closed("fixed", Turn(kTwoPi, 1.0), {.closed_tours = true});
  EXPECT_EQ(closed.Plan(s).message, "fixed: disk regions (targets [x, y, r]) are not supported");
  Scenario free = s;
  free.free_start = true;
  EXPECT_EQ(closed.Plan(free).message,
            "fixed: a free start (a closed tour without a start pose) is not supported");
}

TEST(Plan, AClosedTourMustReturnToItsStart) {
  const Capabilities serves{.closed_tours = true, .free_start = true, .disk_regions = true};
  for (double rt : {1e-3, 0.25, 1.0, 1700.0, 1e4}) {
    const Scenario s = CircleTour(rt);
    const PlanResult full = FixedPlanner("fixed", Turn(kTwoPi, rt), serves).Plan(s);
    EXPECT_EQ(full.status, PlanStatus::kOk) << rt << " " << full.message;
    EXPECT_TRUE(full.closes);
    EXPECT_TRUE(full.usable());
    EXPECT_EQ(full.order, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(VerifyPlan(s, full), "") << rt;
    // Three quarters of the turn senses every target but ends elsewhere: not ok.
    const PlanResult part = FixedPlanner("fixed", Turn(0.75 * kTwoPi, rt), serves).Plan(s);
    EXPECT_TRUE(part.senses_all);
    EXPECT_FALSE(part.closes);
    EXPECT_FALSE(part.usable());
    EXPECT_EQ(part.status, PlanStatus::kFailed);
    EXPECT_EQ(part.message, "the closed tour does not return to its start pose");
    // The same path as an open path is fine.
    Scenario open = s;
    open.tour = Tour::kOpen;
    EXPECT_EQ(FixedPlanner("fixed", Turn(0.75 * kTwoPi, rt), serves).Plan(open).status, PlanStatus::kOk);
  }
}

TEST(Plan, AFreeStartIsTheOneThePlannerChose) {
  Scenario s = CircleTour(2.0);
  s.free_start = true;
  // Start at the top of the circle heading west: the same circle, another start.
  const Pose top{0, 4, kPi};
  const Capabilities serves{.closed_tours = true, .free_start = true, .disk_regions = true};
  const PlanResult r = FixedPlanner("fixed", Turn(kTwoPi, 2.0, top), serves).Plan(s);
  EXPECT_EQ(r.status, PlanStatus::kOk) << r.message;
  EXPECT_EQ(r.path.start().y, 4);
  EXPECT_EQ(r.order, (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(VerifyPlan(s, r), "");
  EXPECT_EQ(ToJson(r)["start"]["heading"], kPi);
}

TEST(VerifyPlan, ChecksStartClosingRegionsLengthAndVisits) {
  const double rt = 0.5;
  const Scenario s = CircleTour(rt);
  const Capabilities serves{.closed_tours = true, .disk_regions = true};
  const PlanResult good = FixedPlanner("fixed", Turn(kTwoPi, rt), serves).Plan(s);
  ASSERT_EQ(VerifyPlan(s, good), "");

  PlanResult p = good;
  p.path = Path({0, 0, 0}, rt);
  p.path.Append(SegmentKind::kLeft, 0.75 * kTwoPi * rt);
  p.length = p.path.length();
  EXPECT_NE(VerifyPlan(s, p).find("the closed tour ends at ("), std::string::npos) << VerifyPlan(s, p);

  // A tour that stops 1e-6 turn radii short of closing is caught; rounding is not.
  p.path = Path({0, 0, 0}, rt);
  p.path.Append(SegmentKind::kLeft, kTwoPi * rt - 1e-6 * rt);
  p.length = p.path.length();
  EXPECT_NE(VerifyPlan(s, p).find("closed tour ends"), std::string::npos);

  p = good;
  p.path = Path({0, 1e-3, 0}, rt);
  p.path.Append(SegmentKind::kLeft, kTwoPi * rt);
  EXPECT_EQ(VerifyPlan(s, p), "plan.start is not the scenario's start pose");
  Scenario free = s;
  free.free_start = true;
  EXPECT_NE(VerifyPlan(free, p), "plan.start is not the scenario's start pose");

  // A disk region is sensed by distance: move target 1 out of reach of the circle by twice
  // its radius.
  Scenario far = s;
  far.targets[1].y() += 0.02 * rt;
  EXPECT_EQ(VerifyPlan(far, good), "target 1 is never sensed (never within its region's radius)");
  // The (huge) thesis footprint would have sensed it: the region overrides the sensor.
  far.regions.clear();
  EXPECT_EQ(VerifyPlan(far, good).find("never sensed"), std::string::npos);

  p = good;
  p.length *= 1.001;
  EXPECT_NE(VerifyPlan(s, p).find("stated length"), std::string::npos);
  p = good;
  p.visits[1].s += 1e-3 * rt;
  EXPECT_EQ(VerifyPlan(s, p), "visit of target 1 differs from the re-flown sensing point");
  p = good;
  std::swap(p.order[0], p.order[1]);
  EXPECT_EQ(VerifyPlan(s, p), "stated order differs from the re-flown order");
}

TEST(VerifyPlanJson, ChecksLengthInTurningRadii) {
  const Scenario s = CircleTour(0.5);
  const PlanResult good =
      FixedPlanner("fixed", Turn(kTwoPi, 0.5), {.closed_tours = true, .disk_regions = true}).Plan(s);
  nlohmann::json j = ToJson(good);
  EXPECT_EQ(VerifyPlanJson(s, j), "");
  EXPECT_DOUBLE_EQ(j["length_rt"].get<double>(), kTwoPi);
  j["length_rt"] = 99;
  EXPECT_NE(VerifyPlanJson(s, j).find("stated length_rt 99 differs"), std::string::npos);
  j.erase("length_rt");
  EXPECT_THROW(VerifyPlanJson(s, j), InputError);
}

}  // namespace
}  // namespace sensepath
