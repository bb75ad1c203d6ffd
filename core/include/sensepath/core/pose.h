#pragma once
// A planar vehicle configuration (thesis §3.1.1: P = (x, y, psi)).

#include <Eigen/Core>
#include <cmath>

namespace sensepath {

/// Largest coordinate magnitude accepted as input, in turning radii. A double resolves a
/// position of magnitude m to m * 2.2e-16, so up to 1e9 turning radii a pose is known to better
/// than the Dubins kernel's stated resolution (1e-6 turning radii, dubins_path.h); far beyond,
/// squared distances in turning radii overflow and lengths become infinite. Readers refuse
/// larger coordinates rather than plan with positions that mean nothing.
inline constexpr double kMaxAbsCoordinateRt = 1e9;

/// The rotation of §3.1.3 from a world offset (dx, dy) to the body frame of a vehicle whose
/// heading has cosine c and sine s (x forward along track, y to the left). The one
/// implementation: Pose::ToBody and the discrete tree's frames call it.
inline Eigen::Vector2d RotateToBody(double c, double s, double dx, double dy) {
  return {c * dx + s * dy, -s * dx + c * dy};
}

struct Pose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;  ///< radians, counter-clockwise from world +x

  Eigen::Vector2d position() const { return {x, y}; }

  /// World point -> body frame (x forward along track, y to the left), the rotation of §3.1.3.
  Eigen::Vector2d ToBody(const Eigen::Vector2d& world) const {
    return RotateToBody(std::cos(heading), std::sin(heading), world.x() - x, world.y() - y);
  }
  /// Body-frame point -> world.
  Eigen::Vector2d ToWorld(const Eigen::Vector2d& body) const {
    const double c = std::cos(heading), s = std::sin(heading);
    return {x + c * body.x() - s * body.y(), y + s * body.x() + c * body.y()};
  }
};

}  // namespace sensepath
