#include <cmath>
#include <string>

#include "support/scenarios.h"

namespace sensepath::testing {

std::string IndependentCheck(const Scenario& scenario, const PlanResult& plan) {
  double sum = 0.0;
  for (const Segment& s : plan.path.segments()) sum += s.length;
  if (std::abs(sum - plan.length) > 1e-6 * std::max(1.0, sum)) return "length is not the segments' sum";
  std::vector<bool> seen(scenario.targets.size(), false);
  auto look = [&](double x, double y, double heading) {
    const double c = std::cos(heading), s = std::sin(heading);
    for (size_t i = 0; i < scenario.targets.size(); ++i) {
      const double dx = scenario.targets[i].x() - x, dy = scenario.targets[i].y() - y;
      if (scenario.sensor.Contains({c * dx + s * dy, -s * dx + c * dy}, 1e-6)) seen[i] = true;
    }
  };
  // Own integration of the kinematics: centre-of-turn form, not the chord form of core.
  double x = plan.path.start().x, y = plan.path.start().y, h = plan.path.start().heading;
  const double r = plan.path.turn_radius();
  look(x, y, h);
  for (const Segment& seg : plan.path.segments()) {
    const int n = std::max(1, static_cast<int>(std::ceil(seg.length)));
    const double x0 = x, y0 = y, h0 = h;
    for (int k = 1; k <= n; ++k) {
      const double s = seg.length * k / n;
      if (seg.kind == SegmentKind::kStraight) {
        x = x0 + s * std::cos(h0), y = y0 + s * std::sin(h0), h = h0;
      } else {
        const double sg = seg.kind == SegmentKind::kLeft ? 1.0 : -1.0;
        const double cx = x0 - sg * r * std::sin(h0), cy = y0 + sg * r * std::cos(h0);
        h = h0 + sg * s / r;
        x = cx + sg * r * std::sin(h), y = cy - sg * r * std::cos(h);
      }
      look(x, y, h);
    }
  }
  for (size_t i = 0; i < seen.size(); ++i)
    if (!seen[i]) return "target " + std::to_string(i) + " never inside the footprint";
  return "";
}

}  // namespace sensepath::testing
