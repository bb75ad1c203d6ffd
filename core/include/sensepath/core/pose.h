#pragma once
// A planar vehicle configuration (thesis §3.1.1: P = (x, y, psi)).

#include <Eigen/Core>
#include <cmath>

namespace sensepath {

struct Pose {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;  ///< radians, counter-clockwise from world +x

  Eigen::Vector2d position() const { return {x, y}; }

  /// World point -> body frame (x forward along track, y to the left), the rotation of §3.1.3.
  Eigen::Vector2d ToBody(const Eigen::Vector2d& world) const {
    const double c = std::cos(heading), s = std::sin(heading);
    const double dx = world.x() - x, dy = world.y() - y;
    return {c * dx + s * dy, -s * dx + c * dy};
  }
  /// Body-frame point -> world.
  Eigen::Vector2d ToWorld(const Eigen::Vector2d& body) const {
    const double c = std::cos(heading), s = std::sin(heading);
    return {x + c * body.x() - s * body.y(), y + s * body.x() + c * body.y()};
  }
};

}  // namespace sensepath
