#include "sensepath/core/angle.h"

#include <gtest/gtest.h>

namespace sensepath {
namespace {

TEST(Angle, WrapTwoPiRange) {
  for (double a : {-100.0, -kTwoPi, -kPi, -1e-18, 0.0, 1e-18, kPi, kTwoPi, 7.0, 1e6}) {
    const double w = WrapTwoPi(a);
    EXPECT_GE(w, 0.0) << a;
    EXPECT_LT(w, kTwoPi) << a;
    EXPECT_NEAR(std::remainder(w - a, kTwoPi), 0.0, 1e-9) << a;
  }
}

TEST(Angle, WrapPiRange) {
  EXPECT_DOUBLE_EQ(WrapPi(kPi), kPi);
  EXPECT_NEAR(WrapPi(-kPi), kPi, 1e-15);
  EXPECT_NEAR(WrapPi(3 * kPi / 2), -kPi / 2, 1e-15);
  EXPECT_NEAR(WrapPi(0.25), 0.25, 1e-15);
}

}  // namespace
}  // namespace sensepath
