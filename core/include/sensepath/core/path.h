#pragma once
// A flyable path: a start pose and a sequence of left-turn, right-turn and straight segments
// flown at the vehicle's turn radius (the primitives of Dubins paths, §1.2.2, and of the
// discrete-step tree, §3.2). Poses along it are exact, not sampled.

#include <string>
#include <vector>

#include "sensepath/core/pose.h"

namespace sensepath {

enum class SegmentKind : char { kLeft = 'L', kRight = 'R', kStraight = 'S' };

struct Segment {
  SegmentKind kind = SegmentKind::kStraight;
  double length = 0.0;  ///< arc length, >= 0
};

/// The pose reached from `from` after flying `length` of a segment of `kind` at `turn_radius`.
Pose Advance(const Pose& from, SegmentKind kind, double length, double turn_radius);

class Path {
 public:
  Path() = default;
  Path(Pose start, double turn_radius) : start_(start), turn_radius_(turn_radius) {}

  const Pose& start() const { return start_; }
  double turn_radius() const { return turn_radius_; }
  const std::vector<Segment>& segments() const { return segments_; }
  bool empty() const { return segments_.empty(); }

  /// Appends a segment; consecutive segments of the same kind are merged, zero-length ones
  /// dropped, so a path has one canonical form.
  void Append(SegmentKind kind, double length);
  void Append(const Path& other);

  double length() const;
  Pose end() const;
  /// Exact pose at arc length s (clamped to [0, length()]).
  Pose PoseAt(double s) const;
  /// Poses every `ds` of arc length at most (each segment in equal pieces), first and last pose
  /// and every knot included; `arc_lengths`, when given, receives the arc length of each pose.
  std::vector<Pose> Sample(double ds, std::vector<double>* arc_lengths = nullptr) const;
  /// Pose at the start of each segment plus the end pose (segments().size() + 1 entries).
  std::vector<Pose> Knots() const;
  /// "L300.0 S120.5 ..." for messages.
  std::string ToString() const;

 private:
  Pose start_;
  double turn_radius_ = 1.0;
  std::vector<Segment> segments_;
};

}  // namespace sensepath
