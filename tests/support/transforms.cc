#include "support/transforms.h"

#include <cmath>
#include <vector>

namespace sensepath::testing {
namespace {

Footprint ScaledSensor(const Footprint& f, double k, bool mirror) {
  if (f.is_disk()) return Footprint::Disk(f.radius() * k);
  if (f.is_rectangle()) return Footprint::Rectangle(f.along_track() * k, f.cross_track() * k);
  std::vector<Eigen::Vector2d> v;
  for (const auto& p : f.vertices()) v.push_back({k * p.x(), (mirror ? -k : k) * p.y()});
  return Footprint::Polygon(v);
}

}  // namespace

Scenario Scaled(const Scenario& s, double k) {
  Scenario t = s;
  t.start.x *= k;
  t.start.y *= k;
  t.vehicle.turn_radius *= k;
  t.vehicle.speed *= k;
  for (auto& p : t.targets) p *= k;
  for (double& r : t.regions) r *= k;
  t.sensor = ScaledSensor(s.sensor, k, false);
  return t;
}

Scenario Moved(const Scenario& s, double angle, double cx, double cy, double dx, double dy) {
  const double c = std::cos(angle), sn = std::sin(angle);
  auto map = [&](double x, double y) {
    return Eigen::Vector2d(cx + c * (x - cx) - sn * (y - cy) + dx,
                           cy + sn * (x - cx) + c * (y - cy) + dy);
  };
  Scenario t = s;
  if (!s.free_start) {
    const Eigen::Vector2d p = map(s.start.x, s.start.y);
    t.start = {p.x(), p.y(), s.start.heading + angle};
  }
  for (auto& q : t.targets) q = map(q.x(), q.y());
  return t;
}

Scenario Mirrored(const Scenario& s) {
  Scenario t = s;
  if (!s.free_start) t.start = {s.start.x, -s.start.y, -s.start.heading};
  for (auto& q : t.targets) q.y() = -q.y();
  t.sensor = ScaledSensor(s.sensor, 1.0, true);
  return t;
}

}  // namespace sensepath::testing
