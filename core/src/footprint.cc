#include "sensepath/core/footprint.h"

#include <algorithm>
#include <cmath>

#include "sensepath/core/error.h"

namespace sensepath {

namespace {
double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
}  // namespace

Footprint Footprint::Rectangle(double along_track, double cross_track) {
  if (!std::isfinite(along_track) || along_track <= 0.0)
    throw InputError("sensor.along_track must be a positive number");
  if (!std::isfinite(cross_track) || cross_track <= 0.0)
    throw InputError("sensor.cross_track must be a positive number");
  Footprint f;
  f.is_rectangle_ = true;
  f.along_ = along_track;
  f.cross_ = cross_track;
  const double a = along_track / 2.0, c = cross_track / 2.0;
  f.vertices_ = {{-a, -c}, {a, -c}, {a, c}, {-a, c}};
  f.Build();
  return f;
}

Footprint Footprint::Disk(double radius) {
  if (!std::isfinite(radius) || radius <= 0.0)
    throw InputError("sensor.radius must be a positive number");
  Footprint f;
  f.radius_ = radius;
  f.reach_ = radius;
  return f;
}

Footprint Footprint::Polygon(std::vector<Eigen::Vector2d> vertices) {
  if (vertices.size() < 3) throw InputError("sensor.vertices needs at least 3 vertices");
  for (const auto& v : vertices)
    if (!v.allFinite()) throw InputError("sensor.vertices has a non-finite coordinate");
  double area2 = 0.0;
  for (size_t i = 0; i < vertices.size(); ++i)
    area2 += Cross(vertices[i], vertices[(i + 1) % vertices.size()]);
  if (std::abs(area2) < 1e-9) throw InputError("sensor.vertices encloses no area");
  if (area2 < 0.0) std::reverse(vertices.begin(), vertices.end());
  const size_t n = vertices.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e1 = vertices[(i + 1) % n] - vertices[i];
    const Eigen::Vector2d e2 = vertices[(i + 2) % n] - vertices[(i + 1) % n];
    if (e1.norm() < 1e-12) throw InputError("sensor.vertices has a repeated vertex");
    if (Cross(e1, e2) < -1e-9 * e1.norm() * e2.norm())
      throw InputError("sensor.vertices is not a convex polygon");
  }
  Footprint f;
  f.vertices_ = std::move(vertices);
  f.Build();
  return f;
}

void Footprint::Build() {
  normals_.clear();
  offsets_.clear();
  reach_ = 0.0;
  const size_t n = vertices_.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = vertices_[(i + 1) % n] - vertices_[i];
    const Eigen::Vector2d normal = Eigen::Vector2d(e.y(), -e.x()).normalized();  // outward (CCW)
    normals_.push_back(normal);
    offsets_.push_back(normal.dot(vertices_[i]));
    reach_ = std::max(reach_, vertices_[i].norm());
  }
}

bool Footprint::Contains(const Eigen::Vector2d& p, double slack) const {
  if (is_disk()) return p.norm() <= radius_ + slack;
  if (is_rectangle_)  // the exact test of §3.1.3, no rounding from the normals
    return std::abs(p.x()) <= along_ / 2.0 + slack && std::abs(p.y()) <= cross_ / 2.0 + slack;
  for (size_t i = 0; i < normals_.size(); ++i)
    if (normals_[i].dot(p) > offsets_[i] + slack) return false;
  return true;
}

double Footprint::DistanceTo(const Eigen::Vector2d& p) const {
  if (is_disk()) return std::max(0.0, p.norm() - radius_);
  if (Contains(p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  const size_t n = vertices_.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = vertices_[i], b = vertices_[(i + 1) % n];
    const Eigen::Vector2d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

}  // namespace sensepath
