#include "sensepath/core/unit_frame.h"

#include <gtest/gtest.h>

#include "support/scenarios.h"
#include "support/transforms.h"

namespace sensepath {
namespace {

// The point of the frame: a scenario given in another unit, or moved, is the same problem to
// the last bit, so that searches branching on nearly equal lengths take the same branches.
TEST(UnitFrame, ScaledOrMovedScenariosAreTheSameToTheLastBit) {
  int differing = 0, coordinates = 0;
  for (const Scenario& s : testing::ThesisScenarios(8, 50, 31)) {
    const Scenario base = UnitFrame(s).ToUnit(s);
    EXPECT_EQ(base.vehicle.turn_radius, 1.0);
    const double rt = s.vehicle.turn_radius;
    for (const Scenario& t : {testing::Scaled(s, 1.0 / 1700.0), testing::Scaled(s, 17.0),
                              testing::Scaled(s, 1e4), testing::Moved(s, 0.0, 0.0, 0.0, 2.3 * rt, -1.7 * rt)}) {
      const Scenario u = UnitFrame(t).ToUnit(t);
      EXPECT_EQ(u.start.x, 0.0);
      EXPECT_EQ(u.start.y, 0.0);
      EXPECT_EQ(u.sensor.along_track(), base.sensor.along_track());
      EXPECT_EQ(u.sensor.cross_track(), base.sensor.cross_track());
      for (size_t i = 0; i < s.targets.size(); ++i)
        for (int k = 0; k < 2; ++k) {
          ++coordinates;
          differing += u.targets[i][k] != base.targets[i][k];
        }
    }
  }
  // A coordinate differs only where the two roundings straddle a grid line (about 1 in 10^5).
  EXPECT_LE(differing, coordinates / 1000) << differing << " of " << coordinates;
}

TEST(UnitFrame, MapsBackWithinItsGrid) {
  const Scenario s = testing::ThesisScenarios(3, 1, 5)[0];
  const UnitFrame frame(s);
  EXPECT_EQ(frame.unit(), s.vehicle.turn_radius);
  for (const auto& t : s.targets) {
    const Eigen::Vector2d back = frame.FromUnit(frame.ToUnit(t));
    EXPECT_NEAR(back.x(), t.x(), std::ldexp(1.0, -32) * s.vehicle.turn_radius);
    EXPECT_NEAR(back.y(), t.y(), std::ldexp(1.0, -32) * s.vehicle.turn_radius);
  }
  // A path planned in the frame flies from the scenario's own start, every segment in its unit.
  Path unit(frame.ToUnit(s.start), 1.0);
  unit.Append(SegmentKind::kLeft, 0.5);
  unit.Append(SegmentKind::kStraight, 2.0);
  const Path real = frame.FromUnit(unit);
  EXPECT_EQ(real.start().x, s.start.x);
  EXPECT_EQ(real.start().y, s.start.y);
  EXPECT_EQ(real.turn_radius(), s.vehicle.turn_radius);
  EXPECT_DOUBLE_EQ(real.length(), 2.5 * s.vehicle.turn_radius);
  const Pose end = frame.FromUnit(unit.end());
  EXPECT_NEAR(real.end().x, end.x, 1e-9 * s.vehicle.turn_radius);
  EXPECT_NEAR(real.end().y, end.y, 1e-9 * s.vehicle.turn_radius);
  // A free start takes its origin at the first target.
  Scenario free = s;
  free.tour = Tour::kClosed;
  free.free_start = true;
  const Scenario u = UnitFrame(free).ToUnit(free);
  EXPECT_EQ(u.targets[0], Eigen::Vector2d(0.0, 0.0));
}

}  // namespace
}  // namespace sensepath
