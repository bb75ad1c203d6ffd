#include "sensepath/core/unit_frame.h"

#include <cmath>
#include <vector>

namespace sensepath {

namespace {

double Snap(double v) { return std::ldexp(std::nearbyint(std::ldexp(v, 32)), -32); }

}  // namespace

UnitFrame::UnitFrame(const Scenario& scenario)
    : origin_(scenario.free_start ? scenario.targets.at(0) : scenario.start.position()),
      unit_(scenario.vehicle.turn_radius) {}

double UnitFrame::ToUnit(double length) const { return Snap(length / unit_); }

Eigen::Vector2d UnitFrame::ToUnit(const Eigen::Vector2d& p) const {
  return {Snap((p.x() - origin_.x()) / unit_), Snap((p.y() - origin_.y()) / unit_)};
}

Pose UnitFrame::ToUnit(const Pose& q) const {
  const Eigen::Vector2d p = ToUnit(q.position());
  return {p.x(), p.y(), q.heading};
}

Scenario UnitFrame::ToUnit(const Scenario& s) const {
  Scenario u = s;
  u.start = s.free_start ? s.start : ToUnit(s.start);
  u.vehicle.turn_radius = 1.0;
  u.vehicle.speed = s.vehicle.speed / unit_;
  for (auto& t : u.targets) t = ToUnit(t);
  for (double& r : u.regions) r = r > 0.0 ? ToUnit(r) : 0.0;
  if (s.sensor.is_disk()) {
    u.sensor = Footprint::Disk(ToUnit(s.sensor.radius()));
  } else if (s.sensor.is_rectangle()) {
    u.sensor = Footprint::Rectangle(ToUnit(s.sensor.along_track()), ToUnit(s.sensor.cross_track()));
  } else {
    std::vector<Eigen::Vector2d> v;
    for (const auto& p : s.sensor.vertices()) v.push_back({ToUnit(p.x()), ToUnit(p.y())});
    u.sensor = Footprint::Polygon(v);
  }
  return u;
}

Eigen::Vector2d UnitFrame::FromUnit(const Eigen::Vector2d& p) const { return origin_ + unit_ * p; }

Pose UnitFrame::FromUnit(const Pose& q) const {
  const Eigen::Vector2d p = FromUnit(q.position());
  return {p.x(), p.y(), q.heading};
}

Path UnitFrame::FromUnit(const Path& path) const {
  Path out(FromUnit(path.start()), unit_);
  for (const Segment& s : path.segments()) out.Append(s.kind, s.length * unit_);
  return out;
}

}  // namespace sensepath
