#include "sensepath/core/sense.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "sensepath/core/angle.h"

namespace sensepath {

namespace {

// Tolerance on the membership test of candidate instants, which come from closed-form roots.
constexpr double kRootTolerance = 1e-7;

}  // namespace

std::optional<double> FirstSensing(const Pose& pose, SegmentKind kind, double length,
                                   double turn_radius, const Footprint& sensor,
                                   const Eigen::Vector2d& target, double slack) {
  const Eigen::Vector2d q0 = pose.ToBody(target);
  if (sensor.Contains(q0, slack)) return 0.0;
  if (!(length > 0.0)) return std::nullopt;

  const auto& normals = sensor.normals();
  const auto& offsets = sensor.offsets();
  // The set of instants at which the target is inside a convex footprint is a finite union of
  // closed intervals, so its first instant is 0 or the instant at which one edge constraint
  // n.q <= c becomes satisfied. Collect those candidates, then test them in order.
  std::vector<double> candidates;
  std::function<Eigen::Vector2d(double)> body_at;

  if (kind == SegmentKind::kStraight) {
    // Flying straight, the target moves backwards in the body frame: q(s) = q0 - (s, 0).
    for (size_t i = 0; i < normals.size(); ++i) {
      const double nx = normals[i].x();
      if (nx > 0.0) {
        const double s = (normals[i].dot(q0) - offsets[i] - slack) / nx;
        if (s >= 0.0 && s <= length) candidates.push_back(s);
      }
    }
    body_at = [q0](double s) { return Eigen::Vector2d(q0.x() - s, q0.y()); };
  } else {
    // Turning at radius R about the centre c = (0, sigma R) (body frame), the target circles c:
    // q(u) = c + rho (cos(phi0 - sigma u), sin(phi0 - sigma u)), u = s / R the angle turned.
    const double sigma = kind == SegmentKind::kLeft ? 1.0 : -1.0;
    const Eigen::Vector2d c(0.0, sigma * turn_radius);
    const Eigen::Vector2d w = q0 - c;
    const double rho = w.norm();
    if (rho < 1e-12) return std::nullopt;  // target at the turn centre never moves
    const double phi0 = std::atan2(w.y(), w.x());
    const double total = length / turn_radius;
    for (size_t i = 0; i < normals.size(); ++i) {
      // n.c + rho cos(phi - alpha) <= offset + slack  <=>  cos(phi - alpha) <= k.
      const double k = (offsets[i] + slack - normals[i].dot(c)) / rho;
      if (k >= 1.0 || k < -1.0) continue;  // always or never satisfied: no entry instant
      const double alpha = std::atan2(normals[i].y(), normals[i].x());
      const double beta = std::acos(k);
      // The constraint holds for phi - alpha in [beta, 2 pi - beta]; it becomes satisfied when
      // phi, moving in direction -sigma, reaches the bound on its side.
      const double phi_entry = sigma > 0 ? alpha + kTwoPi - beta : alpha + beta;
      double u = WrapTwoPi(sigma * (phi0 - phi_entry));
      for (; u <= total; u += kTwoPi) candidates.push_back(u * turn_radius);
    }
    body_at = [=](double s) {
      const double phi = phi0 - sigma * s / turn_radius;
      return Eigen::Vector2d(c.x() + rho * std::cos(phi), c.y() + rho * std::sin(phi));
    };
  }

  std::sort(candidates.begin(), candidates.end());
  for (double s : candidates)
    if (sensor.Contains(body_at(s), slack + kRootTolerance)) return s;
  return std::nullopt;
}

std::vector<std::optional<double>> Sense(const Scenario& scenario, const Path& path,
                                         double slack) {
  std::vector<std::optional<double>> first(scenario.targets.size());
  Pose pose = path.start();
  double s0 = 0.0;
  for (size_t t = 0; t < scenario.targets.size(); ++t)
    if (scenario.sensor.Contains(pose.ToBody(scenario.targets[t]), slack)) first[t] = 0.0;
  for (const Segment& seg : path.segments()) {
    for (size_t t = 0; t < scenario.targets.size(); ++t) {
      if (first[t]) continue;
      if (auto s = FirstSensing(pose, seg.kind, seg.length, path.turn_radius(), scenario.sensor,
                                scenario.targets[t], slack))
        first[t] = s0 + *s;
    }
    pose = Advance(pose, seg.kind, seg.length, path.turn_radius());
    s0 += seg.length;
  }
  return first;
}

}  // namespace sensepath
