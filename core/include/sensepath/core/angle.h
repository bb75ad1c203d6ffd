#pragma once
// Angle helpers. Headings are radians, counter-clockwise from world +x (docs/design.md, "Units and frames").

#include <cmath>
#include <numbers>

namespace sensepath {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Largest heading magnitude accepted as input, rad. Headings are reduced modulo kTwoPi, which
/// differs from 2 pi by about 2.4e-16, so a heading h wraps with an error of up to
/// |h| / (2 pi) * 2.4e-16 rad: 4e-11 rad at 1e6 rad, but 0.4 rad at 1e16, where the angle means
/// nothing. Readers refuse larger magnitudes rather than plan for an arbitrary heading.
inline constexpr double kMaxAbsHeadingRad = 1e6;

/// Wraps an angle to [0, 2*pi).
inline double WrapTwoPi(double a) {
  double w = std::fmod(a, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  // fmod of a tiny negative number can round up to exactly 2*pi.
  return w >= kTwoPi ? 0.0 : w;
}

/// Wraps an angle to (-pi, pi].
inline double WrapPi(double a) {
  double w = WrapTwoPi(a);
  return w > kPi ? w - kTwoPi : w;
}

inline double Degrees(double rad) { return rad * 180.0 / kPi; }
inline double Radians(double deg) { return deg * kPi / 180.0; }

}  // namespace sensepath
