#include "sensepath/touring/problem.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sensepath/core/angle.h"
#include "sensepath/core/sense.h"

namespace sensepath::touring {

Problem Problem::FromScenario(const Scenario& scenario, double inset) {
  Problem p;
  p.scenario_ = scenario;
  p.ends_ = !scenario.closed() ? Ends::kOpen : scenario.free_start ? Ends::kFreeStart : Ends::kClosed;
  p.start_ = scenario.start;
  p.rho_ = scenario.vehicle.turn_radius;
  p.inset_ = inset;
  p.targets_ = scenario.targets;
  p.reference_ = scenario.start.heading;
  if (p.ends_ == Ends::kFreeStart) {
    const Eigen::Vector2d d = p.size() >= 2 ? Eigen::Vector2d(p.targets_[1] - p.targets_[0]) : Eigen::Vector2d::Zero();
    p.reference_ = d.squaredNorm() > 0.0 ? std::atan2(d.y(), d.x()) : 0.0;
  }
  const Footprint& f = scenario.sensor;
  for (size_t i = 0; i < scenario.targets.size(); ++i)
    p.radius_.push_back(scenario.region(i) > 0 ? scenario.region(i) : f.is_disk() ? f.radius() : 0.0);
  if (!f.is_disk()) {
    p.polygon_ = f.vertices();
    double perimeter = 0.0;
    p.cumulative_.push_back(0.0);
    for (size_t k = 0; k < p.polygon_.size(); ++k) {
      perimeter += (p.polygon_[(k + 1) % p.polygon_.size()] - p.polygon_[k]).norm();
      p.cumulative_.push_back(perimeter);
      p.centroid_ += p.polygon_[k];
    }
    for (double& c : p.cumulative_) c /= perimeter;
    p.centroid_ /= static_cast<double>(p.polygon_.size());
  }
  double least = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < p.polygon_.size(); ++k) {
    const Eigen::Vector2d a = p.polygon_[k], e = p.polygon_[(k + 1) % p.polygon_.size()] - a;
    least = std::min(least, std::abs(e.x() * (p.centroid_.y() - a.y()) - e.y() * (p.centroid_.x() - a.x())) / e.norm());
  }
  for (double r : p.radius_)
    if (r > 0.0) least = std::min(least, r);
  p.depth_ = std::isfinite(least) ? inset * least : 0.0;
  for (int i = 0; i < p.size(); ++i)
    p.start_senses_.push_back(p.ends_ != Ends::kFreeStart && SensedAt(scenario, i, scenario.start, 0.0));
  return p;
}

Pose Problem::Configuration(int i, double heading, double u) const {
  u -= std::floor(u);
  const Eigen::Vector2d& t = targets_[i];
  if (is_disk(i)) {
    const double r = radius_[i] * (1.0 - inset_), a = reference_ + kTwoPi * u;
    return {t.x() + r * std::cos(a), t.y() + r * std::sin(a), heading};
  }
  // The target at body point b of the footprint's boundary: p = t - R(psi) b.
  size_t k = 0;
  while (k + 2 < cumulative_.size() && u >= cumulative_[k + 1]) ++k;
  const double w = (u - cumulative_[k]) / (cumulative_[k + 1] - cumulative_[k]);
  const Eigen::Vector2d& a = polygon_[k];
  const Eigen::Vector2d& b = polygon_[(k + 1) % polygon_.size()];
  const Eigen::Vector2d body = centroid_ + (1.0 - inset_) * (a + w * (b - a) - centroid_);
  const double c = std::cos(heading), s = std::sin(heading);
  return {t.x() - (c * body.x() - s * body.y()), t.y() - (s * body.x() + c * body.y()), heading};
}

double Problem::BoundaryParameter(int i, const Pose& q) const {
  const Eigen::Vector2d& t = targets_[i];
  if (is_disk(i)) {
    const double u = WrapTwoPi(std::atan2(q.y - t.y(), q.x - t.x()) - reference_) / kTwoPi;
    return u >= 1.0 ? 0.0 : u;
  }
  const Eigen::Vector2d body = q.ToBody(t);
  double nearest = std::numeric_limits<double>::infinity(), u = 0.0;
  for (size_t k = 0; k < polygon_.size(); ++k) {
    const Eigen::Vector2d& a = polygon_[k];
    const Eigen::Vector2d e = polygon_[(k + 1) % polygon_.size()] - a;
    const double w = std::clamp((body - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const double d = (a + w * e - body).norm();
    if (d < nearest) nearest = d, u = cumulative_[k] + w * (cumulative_[k + 1] - cumulative_[k]);
  }
  return u >= 1.0 ? 0.0 : u;
}

std::vector<std::pair<int, Pose>> Problem::Probe(const Pose& from, int count,
                                                 const std::vector<int>& wanted) const {
  std::vector<std::pair<int, Pose>> out;
  // Far enough to reach every target from anywhere in the scenario.
  const double reach = 4.0 * LengthScale(scenario_);
  auto fly = [&](const Pose& q, SegmentKind kind, double length) {
    for (int i : wanted)
      if (const auto s = FirstSensing(q, kind, length, rho_, scenario_, i))
        out.emplace_back(i, Advance(q, kind, *s, rho_));
  };
  for (SegmentKind side : {SegmentKind::kLeft, SegmentKind::kRight}) {
    fly(from, side, kTwoPi * rho_);
    for (int k = 0; k < count; ++k)
      fly(Advance(from, side, kTwoPi * rho_ * k / count, rho_), SegmentKind::kStraight, reach);
  }
  return out;
}

std::vector<double> Problem::BoundaryPositions(int i, int count) const {
  std::vector<double> u;
  if (is_disk(i)) {
    for (int k = 0; k < count; ++k) u.push_back(static_cast<double>(k) / count);
    return u;
  }
  for (size_t k = 0; k + 1 < cumulative_.size(); ++k) {
    const double share = cumulative_[k + 1] - cumulative_[k];
    const int m = std::max(1, static_cast<int>(std::lround(share * count)));
    for (int j = 0; j < m; ++j) u.push_back(cumulative_[k] + share * j / m);
  }
  return u;
}

}  // namespace sensepath::touring
