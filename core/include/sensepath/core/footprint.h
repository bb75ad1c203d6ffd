#pragma once
// The sensor footprint: a convex region fixed in the body frame (x forward, y left).
// The thesis's footprint (§3.1.3) is a rectangle centred under the vehicle, 820 ft along track
// by 2000 ft cross track; any convex polygon may replace it (§3.5.6). A disk centred under the
// vehicle is the third kind: it senses a target whenever the vehicle is within its radius,
// whatever the heading (the sensing model of the Dubins TSP with neighbourhoods).

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sensepath {

class Footprint {
 public:
  /// Rectangle centred under the vehicle. Throws InputError unless both sides are positive.
  static Footprint Rectangle(double along_track, double cross_track);
  /// Convex polygon, vertices in the body frame in either winding. Throws InputError if it has
  /// fewer than 3 vertices, a non-finite coordinate, zero area, or is not convex.
  static Footprint Polygon(std::vector<Eigen::Vector2d> vertices);
  /// Disk of `radius` centred under the vehicle. Throws InputError unless radius is positive.
  static Footprint Disk(double radius);
  /// The thesis default: 820 x 2000 ft rectangle.
  static Footprint Thesis() { return Rectangle(820.0, 2000.0); }

  /// True when the body-frame point lies inside the footprint, edges included (§3.1.3 uses
  /// |x| <= x_sensor and |y| <= y_sensor). `slack` widens every edge outward by that distance.
  bool Contains(const Eigen::Vector2d& body_point, double slack = 0.0) const;

  bool is_rectangle() const { return is_rectangle_; }
  bool is_disk() const { return radius_ > 0.0; }
  double along_track() const { return along_; }  ///< rectangle only
  double cross_track() const { return cross_; }  ///< rectangle only
  double radius() const { return radius_; }      ///< disk only (0 for a polygon)
  /// Counter-clockwise vertices in the body frame (polygons; empty for a disk).
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }
  /// Outward unit normals and offsets: inside <=> normal_i . p <= offset_i for every edge i
  /// (polygons; empty for a disk, so code that reads them must not be given a disk).
  const std::vector<Eigen::Vector2d>& normals() const { return normals_; }
  const std::vector<double>& offsets() const { return offsets_; }
  /// Largest distance from the vehicle (body origin) to a footprint point.
  double reach() const { return reach_; }
  /// Distance from a body-frame point to the footprint (0 inside). With the point at a turn
  /// centre (0, +-R_t) it is the radius of the disc that circling never senses (§3.1.4).
  double DistanceTo(const Eigen::Vector2d& body_point) const;

 private:
  void Build();

  bool is_rectangle_ = false;
  double along_ = 0.0, cross_ = 0.0;
  double radius_ = 0.0;
  std::vector<Eigen::Vector2d> vertices_;
  std::vector<Eigen::Vector2d> normals_;
  std::vector<double> offsets_;
  double reach_ = 0.0;
};

}  // namespace sensepath
