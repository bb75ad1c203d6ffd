#include "sensepath/linkage/linkage_string.h"

#include <algorithm>
#include <cmath>

#include "sensepath/core/error.h"

namespace sensepath::linkage {

std::vector<SensorPoint> SensorPoints(const Footprint& f, double standoff, const std::string& mode) {
  if (!std::isfinite(standoff)) throw InputError("standoff must be finite");
  // The footprint's extent along the body line x = standoff: [y_lo, y_hi].
  double y_lo = -std::numeric_limits<double>::infinity(), y_hi = -y_lo;
  const auto& n = f.normals();
  const auto& c = f.offsets();
  for (size_t i = 0; i < n.size(); ++i) {
    // n.x * s + n.y * y <= c
    const double rest = c[i] - n[i].x() * standoff;
    if (std::abs(n[i].y()) < 1e-12) {
      if (rest < -1e-9) throw InputError("standoff " + std::to_string(standoff) + " lies outside the footprint");
    } else if (n[i].y() > 0) {
      y_hi = std::min(y_hi, rest / n[i].y());
    } else {
      y_lo = std::max(y_lo, rest / n[i].y());
    }
  }
  if (y_lo > y_hi + 1e-9)
    throw InputError("standoff " + std::to_string(standoff) + " lies outside the footprint");
  auto inside = [&](double d) {
    if (d < y_lo - 1e-9 || d > y_hi + 1e-9)
      throw InputError("offset " + std::to_string(d) + " lies outside the footprint at standoff " +
                       std::to_string(standoff));
    return SensorPoint{standoff, d};
  };
  if (mode == "both") return {inside(y_hi), inside(y_lo)};
  if (mode == "plus") return {inside(y_hi)};
  if (mode == "minus") return {inside(y_lo)};
  if (mode == "zero") return {inside(0.0)};
  size_t used = 0;
  double d = 0;
  try {
    d = std::stod(mode, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (mode.empty() || used != mode.size() || !std::isfinite(d))
    throw InputError("offset must be both, plus, minus, zero or a number, not '" + mode + "'");
  return {inside(d)};
}

BreakageFix BreakageFixFromString(const std::string& name) {
  if (name == "lengthen") return BreakageFix::kLengthen;
  if (name == "other_turn") return BreakageFix::kOtherTurn;
  throw InputError("breakage must be lengthen or other_turn, not '" + name + "'");
}

Path LinkageString::ToPath(const Pose& start, double turn_radius) const {
  Path path(start, turn_radius);
  for (const auto& s : segments) s.AppendTo(path);
  return path;
}

LinkageString BuildLinkageString(const LinkageProblem& p, const std::vector<int>& order,
                                 const std::vector<double>& phi) {
  LinkageString out;
  Pose pose = p.start;
  for (size_t k = 0; k < order.size(); ++k) {
    out.segments.push_back(BestLinkage(pose, p.targets[order[k]], phi[k], p.sensors, p.turn_radius, p.fix));
    out.length += out.segments.back().length();
    pose = out.segments.back().end;
  }
  return out;
}

double LinkageStringLength(const LinkageProblem& p, const std::vector<int>& order,
                           const std::vector<double>& phi) {
  double total = 0.0;
  Pose pose = p.start;
  for (size_t k = 0; k < order.size(); ++k) {
    const LinkageSegment s = BestLinkage(pose, p.targets[order[k]], phi[k], p.sensors, p.turn_radius, p.fix);
    total += s.length();
    pose = s.end;
  }
  return total;
}

std::function<double(const std::vector<double>&)> LinkageObjective(LinkageProblem problem,
                                                                   std::vector<int> order) {
  return [problem = std::move(problem), order = std::move(order)](const std::vector<double>& phi) {
    return LinkageStringLength(problem, order, phi);
  };
}

}  // namespace sensepath::linkage
