#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "support/scenarios.h"

namespace sensepath::testing {

std::string IndependentCheck(const Scenario& scenario, const PlanResult& plan) {
  double sum = 0.0;
  for (const Segment& s : plan.path.segments()) sum += s.length;
  if (std::abs(sum - plan.length) > 1e-6 * std::max(1.0, sum)) return "length is not the segments' sum";
  std::vector<bool> seen(scenario.targets.size(), false);
  auto look = [&](double x, double y, double heading, double tolerance) {
    const double c = std::cos(heading), s = std::sin(heading);
    for (size_t i = 0; i < scenario.targets.size(); ++i) {
      const double dx = scenario.targets[i].x() - x, dy = scenario.targets[i].y() - y;
      if (const double r = scenario.region(i); r > 0.0) {
        if (std::hypot(dx, dy) <= r + tolerance) seen[i] = true;
      } else if (scenario.sensor.Contains({c * dx + s * dy, -s * dx + c * dy}, tolerance)) {
        seen[i] = true;
      }
    }
  };
  // Own integration of the kinematics: centre-of-turn form, not the chord form of core. Poses
  // every foot of arc, and also at the arc length where the plan says each target is first
  // sensed: a target that only grazes the footprint's edge (the linkage at the largest offset
  // with no final straight, §2.3) is inside at that one instant, which 1 ft samples can miss.
  // The claimed point is where the plan's own check first came within 1e-6 ft of the edge, so
  // it is re-checked with 1e-5 ft (rounding of the re-flown pose); samples keep 1e-6 ft.
  constexpr double kSampleTolerance = 1e-6, kClaimTolerance = 1e-5;
  double x = plan.path.start().x, y = plan.path.start().y, h = plan.path.start().heading;
  const double r = plan.path.turn_radius();
  const double sub_step = r / 1700.0;  // 1 ft at the thesis's turn radius
  look(x, y, h, kSampleTolerance);
  double at = 0.0;  // arc length at the segment's start
  for (const Segment& seg : plan.path.segments()) {
    const int n = std::max(1, static_cast<int>(std::ceil(seg.length / sub_step)));
    std::vector<std::pair<double, double>> samples;  // (arc length into the segment, tolerance)
    for (int k = 1; k <= n; ++k) samples.emplace_back(seg.length * k / n, kSampleTolerance);
    for (const Visit& v : plan.visits)
      if (v.s >= at && v.s < at + seg.length) samples.emplace_back(v.s - at, kClaimTolerance);
    std::sort(samples.begin(), samples.end());  // the last, seg.length, leaves x, y, h at the end
    const double x0 = x, y0 = y, h0 = h;
    for (const auto& [s, tolerance] : samples) {
      if (seg.kind == SegmentKind::kStraight) {
        x = x0 + s * std::cos(h0), y = y0 + s * std::sin(h0), h = h0;
      } else {
        const double sg = seg.kind == SegmentKind::kLeft ? 1.0 : -1.0;
        const double cx = x0 - sg * r * std::sin(h0), cy = y0 + sg * r * std::cos(h0);
        h = h0 + sg * s / r;
        x = cx + sg * r * std::sin(h), y = cy - sg * r * std::cos(h);
      }
      look(x, y, h, tolerance);
    }
    at += seg.length;
  }
  for (size_t i = 0; i < seen.size(); ++i)
    if (!seen[i]) return "target " + std::to_string(i) + " never inside the footprint";
  if (scenario.closed()) {
    const Pose& s0 = plan.path.start();
    const double scale = std::max({r, std::abs(s0.x), std::abs(s0.y)});
    if (std::hypot(x - s0.x, y - s0.y) > 1e-7 * scale ||
        std::abs(std::remainder(h - s0.heading, 2.0 * M_PI)) > 1e-7)
      return "the closed tour does not end at its start pose";
  }
  return "";
}

}  // namespace sensepath::testing
