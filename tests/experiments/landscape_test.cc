#include "sensepath/experiments/landscape.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/linkage/linkage_string.h"
#include "support/scenarios.h"

namespace sensepath::experiments {
namespace {

TEST(Roughness, KnownLandscapes) {
  // A smooth sine of amplitude 1 Rt: total variation 4 Rt over a period, no jump; adding a step
  // of 3 Rt gives exactly one jump of 3 Rt.
  search::Landscape l;
  for (int i = 0; i < 720; ++i) l.axis0.push_back(kTwoPi * i / 720);
  for (double x : l.axis0) l.values.push_back(1700.0 * std::sin(x));
  const Roughness smooth = MeasureRoughness(l, 1700.0);
  EXPECT_EQ(smooth.lines, 1);
  EXPECT_EQ(smooth.jumps_per_line, 0.0);
  EXPECT_NEAR(smooth.total_variation_rt, 4.0, 1e-2);  // the open grid misses the last half degree
  for (size_t i = 360; i < l.values.size(); ++i) l.values[i] += 3 * 1700.0;
  const Roughness step = MeasureRoughness(l, 1700.0);
  EXPECT_EQ(step.jumps_per_line, 1.0);
  EXPECT_NEAR(step.largest_jump_rt, 3.0, 1e-2);
}

TEST(Landscape, LinkageGridMatchesTheObjective) {
  const Scenario s = testing::ThesisScenarios(2, 1, 3)[0];
  LandscapeRequest r;
  r.param = "linkage";
  r.dim0 = 0;
  r.dim1 = 1;
  r.points = 12;
  const auto l = ComputeLandscape(s, r);
  ASSERT_EQ(l.values.size(), 144u);
  linkage::LinkageProblem p;
  p.start = s.start;
  p.targets = s.targets;
  p.turn_radius = 1700;
  p.sensors = linkage::SensorPoints(s.sensor, 0, "both");
  // Planned in turning radii (positions rounded to 2^-32 of them): equal to about 1e-10 relative.
  EXPECT_NEAR(l.value(3, 7), linkage::LinkageStringLength(p, {0, 1}, {l.axis0[3], l.axis1[7]}),
              1e-9 * l.value(3, 7));
  EXPECT_EQ(LandscapeDimension(s, "dubins"), 1);
  EXPECT_EQ(LandscapeDimension(s, "linkage"), 2);
  // A free offset adds one variable per segment; sweep the offset angle of segment two.
  EXPECT_EQ(LandscapeDimension(s, "linkage", {{"offset", "free"}}), 4);
  LandscapeRequest rf = r;
  rf.options = {{"offset", "free"}};
  rf.dim0 = 3;
  rf.dim1 = -1;
  rf.base = {l.axis0[3], l.axis1[7], 0.5 * kPi, 0.0};
  const auto lf = ComputeLandscape(s, rf);
  ASSERT_EQ(lf.values.size(), 12u);
  p.free_offset = linkage::OffsetRangeAt(s.sensor, 0);
  for (int i = 0; i < 12; ++i)
    EXPECT_NEAR(lf.values[i],
                linkage::LinkageStringLength(p, {0, 1}, {l.axis0[3], l.axis1[7], 0.5 * kPi, lf.axis0[i]}),
                1e-9 * lf.values[i]);
  r.param = "dubins";
  r.dim1 = 1;  // dubins has a single free heading with two targets
  EXPECT_THROW(ComputeLandscape(s, r), InputError);
  r.param = "bogus";
  EXPECT_THROW(ComputeLandscape(s, r), InputError);
  // A grid that cannot finish is refused before any work: 1e10 points.
  r.param = "linkage";
  r.points = 100000;
  try {
    ComputeLandscape(s, r);
    ADD_FAILURE() << "a 1e10-point landscape was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("over the limit"), std::string::npos) << e.what();
  }
}

TEST(Landscape, CloseTargetsAreMoreRuggedThanFarOnes) {
  // The claim of §2.3 (Fig. 2.9), over seeded pairs rather than one example.
  double close_jumps = 0, far_jumps = 0;
  for (const Scenario& base : testing::ThesisScenarios(2, 8, 21)) {
    Scenario close = base, far = base;
    const Eigen::Vector2d mid = 0.5 * (base.targets[0] + base.targets[1]);
    close.targets = {mid + Eigen::Vector2d(-400, 150), mid + Eigen::Vector2d(400, -150)};
    far.targets = {base.start.position() + Eigen::Vector2d(8000, 3000),
                   base.start.position() + Eigen::Vector2d(-6000, 12000)};
    LandscapeRequest r;
    r.param = "linkage";
    r.dim1 = 1;
    r.points = 90;
    close_jumps += MeasureRoughness(ComputeLandscape(close, r), 1700).jumps_per_line;
    far_jumps += MeasureRoughness(ComputeLandscape(far, r), 1700).jumps_per_line;
  }
  EXPECT_GT(close_jumps, far_jumps);
}

}  // namespace
}  // namespace sensepath::experiments
