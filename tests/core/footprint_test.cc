#include "sensepath/core/footprint.h"

#include <gtest/gtest.h>

#include "sensepath/core/error.h"

namespace sensepath {
namespace {

TEST(Footprint, ThesisRectangleEdgesIncluded) {
  const Footprint f = Footprint::Thesis();
  EXPECT_TRUE(f.Contains({0, 0}));
  EXPECT_TRUE(f.Contains({410, 1000}));    // corner
  EXPECT_TRUE(f.Contains({-410, -1000}));  // corner
  EXPECT_TRUE(f.Contains({410, 0}));       // edge
  EXPECT_TRUE(f.Contains({0, -1000}));     // edge
  EXPECT_FALSE(f.Contains({410.0001, 0}));
  EXPECT_FALSE(f.Contains({0, 1000.0001}));
  EXPECT_FALSE(f.Contains({-411, 999}));
  EXPECT_TRUE(f.Contains({0, 1000.0001}, 1e-3));
  EXPECT_DOUBLE_EQ(f.reach(), std::hypot(410.0, 1000.0));
}

TEST(Footprint, PolygonMatchesRectangle) {
  const Footprint r = Footprint::Rectangle(820, 2000);
  // Clockwise on purpose: the reader accepts either winding.
  const Footprint p = Footprint::Polygon({{-410, 1000}, {410, 1000}, {410, -1000}, {-410, -1000}});
  EXPECT_FALSE(p.is_rectangle());
  for (double x = -500; x <= 500; x += 10)
    for (double y = -1100; y <= 1100; y += 10) EXPECT_EQ(r.Contains({x, y}), p.Contains({x, y})) << x << "," << y;
  EXPECT_TRUE(p.Contains({410, 1000}));
  EXPECT_TRUE(p.Contains({410, -1000}));
}

TEST(Footprint, TriangleAndDistance) {
  const Footprint t = Footprint::Polygon({{0, 0}, {100, 0}, {0, 100}});
  EXPECT_TRUE(t.Contains({50, 50}));  // on the hypotenuse
  EXPECT_FALSE(t.Contains({50.01, 50.01}));
  EXPECT_NEAR(t.DistanceTo({-3, 50}), 3.0, 1e-12);
  EXPECT_NEAR(t.DistanceTo({100, 100}), std::hypot(50.0, 50.0), 1e-9);
  EXPECT_EQ(t.DistanceTo({10, 10}), 0.0);
  // The §3.1.4 blind disc of the thesis footprint: R_t - 1000 ft about a turn centre.
  EXPECT_NEAR(Footprint::Thesis().DistanceTo({0, 1700}), 700.0, 1e-12);
}

TEST(Footprint, RejectsBadShapes) {
  EXPECT_THROW(Footprint::Rectangle(0, 10), InputError);
  EXPECT_THROW(Footprint::Rectangle(10, -1), InputError);
  EXPECT_THROW(Footprint::Rectangle(NAN, 1), InputError);
  EXPECT_THROW(Footprint::Polygon({{0, 0}, {1, 0}}), InputError);
  EXPECT_THROW(Footprint::Polygon({{0, 0}, {1, 0}, {2, 0}}), InputError);             // no area
  EXPECT_THROW(Footprint::Polygon({{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}}), InputError);  // concave
  try {
    Footprint::Polygon({{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("convex"), std::string::npos);
  }
}

}  // namespace
}  // namespace sensepath
