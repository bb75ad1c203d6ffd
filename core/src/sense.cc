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

std::optional<double> FirstWithin(const Pose& pose, SegmentKind kind, double length,
                                  double turn_radius, const Eigen::Vector2d& target, double radius,
                                  double slack) {
  const double r = radius + slack;
  const Eigen::Vector2d d0 = pose.position() - target;
  const double c = d0.squaredNorm() - r * r;
  if (c <= 0.0) return 0.0;
  if (!(length > 0.0)) return std::nullopt;
  const double ch = std::cos(pose.heading), sh = std::sin(pose.heading);
  if (kind == SegmentKind::kStraight) {
    // |d0 + s u|^2 = r^2: s^2 + 2 b s + c = 0 with b = u.d0. With c > 0 both roots have the sign
    // of -b, so only an approach (b < 0) enters; the smaller root, in the form that does not
    // cancel, is c / (-b + sqrt(b^2 - c)).
    const double b = ch * d0.x() + sh * d0.y();
    const double disc = b * b - c;
    if (b >= 0.0 || disc < 0.0) return std::nullopt;
    const double s = c / (-b + std::sqrt(disc));
    if (s <= length) return s;
    return std::nullopt;
  }
  const double sigma = kind == SegmentKind::kLeft ? 1.0 : -1.0;
  const double R = turn_radius;
  // Turn centre, and the vehicle's bearing from it: theta(u) = a0 + sigma u after turning u.
  const Eigen::Vector2d centre(pose.x - sigma * R * sh, pose.y + sigma * R * ch);
  const Eigen::Vector2d w = target - centre;
  const double d = w.norm();
  if (d < 1e-12 * R) return std::nullopt;  // the distance stays R > r: never within
  const double k = (R * R + d * d - r * r) / (2.0 * R * d);
  if (k > 1.0) return std::nullopt;   // the circle never comes within r
  if (k <= -1.0) return 0.0;          // always within (not reached: c > 0 above)
  const double beta = std::acos(k);
  const double a0 = std::atan2(pose.y - centre.y(), pose.x - centre.x());
  const double phi = std::atan2(w.y(), w.x());
  // Within while |theta - phi| <= beta (mod 2 pi); theta, moving in direction sigma, enters at
  // phi - sigma beta.
  const double u = WrapTwoPi(sigma * (phi - a0) - beta);
  if (u * R <= length) return u * R;
  return std::nullopt;
}

bool SensedAt(const Scenario& scenario, size_t target, const Pose& pose, double slack) {
  const Eigen::Vector2d& t = scenario.targets[target];
  if (const double r = scenario.region(target); r > 0.0)
    return (pose.position() - t).norm() <= r + slack;
  return scenario.sensor.Contains(pose.ToBody(t), slack);
}

std::optional<double> FirstSensing(const Pose& pose, SegmentKind kind, double length,
                                   double turn_radius, const Scenario& scenario, size_t target,
                                   double slack) {
  const Eigen::Vector2d& t = scenario.targets[target];
  if (const double r = scenario.region(target); r > 0.0)
    return FirstWithin(pose, kind, length, turn_radius, t, r, slack);
  return FirstSensing(pose, kind, length, turn_radius, scenario.sensor, t, slack);
}

std::optional<double> FirstSensing(const Pose& pose, SegmentKind kind, double length,
                                   double turn_radius, const Footprint& sensor,
                                   const Eigen::Vector2d& target, double slack) {
  // A disk centred under the vehicle contains the target exactly when the vehicle is within
  // its radius of it, whatever the heading.
  if (sensor.is_disk())
    return FirstWithin(pose, kind, length, turn_radius, target, sensor.radius(), slack);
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
    if (SensedAt(scenario, t, pose, slack)) first[t] = 0.0;
  for (const Segment& seg : path.segments()) {
    for (size_t t = 0; t < scenario.targets.size(); ++t) {
      if (first[t]) continue;
      if (auto s = FirstSensing(pose, seg.kind, seg.length, path.turn_radius(), scenario, t, slack))
        first[t] = s0 + *s;
    }
    pose = Advance(pose, seg.kind, seg.length, path.turn_radius());
    s0 += seg.length;
  }
  return first;
}

}  // namespace sensepath
