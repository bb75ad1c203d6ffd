#pragma once
// A planar vehicle configuration (thesis §3.1.1: P = (x, y, psi)).

#include <Eigen/Core>
#include <cmath>

namespace sensepath {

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
