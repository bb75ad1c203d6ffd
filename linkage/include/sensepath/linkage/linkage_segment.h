#pragma once
// The four-bar linkage reparameterization of a path segment (thesis §2.3, Figs. 2.7-2.8).
//
// In the vehicle's body frame the linkage has pin joints at P0 (the vehicle), P1 (end of the
// first turn), Pc (centre of the second turn) and Pt (the target). Link one is the chord of the
// first turn, at angle phi1 from the heading: 0 <= phi1 < pi is a left turn of 2 phi1 and
// pi <= phi1 < 2 pi a right turn of 4 pi - 2 phi1 (the thesis's l1 = 2 R phi1, resp.
// R (4 pi - 2 phi1)); either way the heading at P1 is psi0 + 2 phi1. A straight l2 (zero unless
// the linkage must be lengthened) leads to the second turn, direction epsilon (+1 right,
// -1 left, the thesis's convention), centred at Pc at distance R. The vehicle leaves that circle
// at P3 and flies the straight l4 to Ps, where the target lies at body coordinates
// (s, d): standoff s ahead, offset d to the left (link three, Fig. 2.8). So
//   Pt - Pc = (l4 + s) u(psi3) + (epsilon R + d) n(psi3),
// with u the heading and n its left normal, which closes the linkage when
//   |Pt - Pc| >= d_min = sqrt(s^2 + (epsilon R + d)^2).
// The OCR of the thesis's d_min and l3 formulas is unreadable; these are derived from that
// geometry and tested against an independent construction (tests/linkage).
// Below d_min the linkage breaks (§2.3): it is fixed by lengthening l2 until the centre has
// moved far enough, or by the other second-turn direction when that one closes.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "sensepath/core/path.h"

namespace sensepath::linkage {

/// Where the target sits in the body frame when it is sensed: standoff s ahead (s >= 0 for a
/// sensor that looks ahead), offset d to the left.
struct SensorPoint {
  double standoff = 0.0;
  double offset = 0.0;
};

struct LinkageSegment {
  Pose start;
  double phi1 = 0.0;
  int second_turn = 1;  ///< +1 right, -1 left (thesis epsilon)
  SensorPoint sensor;
  double l1 = 0.0, l2 = 0.0, l3 = 0.0, l4 = 0.0;
  bool lengthened = false;  ///< l2 > 0 because the linkage had to be closed
  Pose end;                 ///< Ps: the target is sensed here

  double length() const { return l1 + l2 + l3 + l4; }
  /// Appends turn, straight, turn, straight to `path` (zero-length pieces dropped).
  void AppendTo(Path& path) const;
};

/// The linkage for one second-turn direction. With `lengthen` a broken linkage is closed by the
/// shortest l2 that does it; without, a broken linkage gives nullopt.
std::optional<LinkageSegment> SolveLinkage(const Pose& start, const Eigen::Vector2d& target,
                                           double phi1, int second_turn, SensorPoint sensor,
                                           double turn_radius, bool lengthen);

/// The derivatives of a segment's length and end pose Ps (x, y, heading), each with respect to
/// (start x, start y, start heading, phi1, sensor offset) in that order. Inside one
/// configuration (the same second-turn direction, sensor point and lengthening, the first turn on
/// the same side of phi1 = pi) the segment is smooth in them; `seg` is one SolveLinkage or
/// BestLinkage built, to `target` with `turn_radius`.
struct LinkageDerivatives {
  std::array<double, 5> length{}, x{}, y{}, heading{};
};
LinkageDerivatives DifferentiateLinkage(const LinkageSegment& seg, const Eigen::Vector2d& target,
                                        double turn_radius);

/// How a broken linkage is repaired (§2.3).
enum class BreakageFix {
  kLengthen,   ///< shortest of both directions, each lengthened only if it is broken
  kOtherTurn,  ///< only directions that close as they are; lengthen only when neither does
};

/// The shortest segment over both second-turn directions and the candidate sensor points, under
/// `fix`. Always returns a flyable segment (lengthening always closes the linkage).
LinkageSegment BestLinkage(const Pose& start, const Eigen::Vector2d& target, double phi1,
                           const std::vector<SensorPoint>& sensors, double turn_radius,
                           BreakageFix fix);

}  // namespace sensepath::linkage
