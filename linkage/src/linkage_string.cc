#include "sensepath/linkage/linkage_string.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "sensepath/core/error.h"
#include "sensepath/core/options.h"

namespace sensepath::linkage {

OffsetRange OffsetRangeAt(const Footprint& f, double standoff) {
  if (!std::isfinite(standoff)) throw InputError("standoff must be finite");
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
  const double inset = kEdgeInset * std::max(0.0, y_hi - y_lo);
  return {y_lo + inset, std::max(y_lo, y_hi) - inset};
}

std::vector<SensorPoint> SensorPoints(const Footprint& f, double standoff, const std::string& mode) {
  const OffsetRange range = OffsetRangeAt(f, standoff);
  const double y_lo = range.lo, y_hi = range.hi;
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
  const std::optional<double> d = ParseNumber(mode);
  if (!d || !std::isfinite(*d))
    throw InputError("offset must be both, plus, minus, zero or a number, not '" + mode + "'");
  return {inside(*d)};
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

namespace {

// Segment k of the string from `pose`, under x (see LinkageProblem::free_offset).
LinkageSegment Segment(const LinkageProblem& p, int k, int target, const Pose& pose,
                       const std::vector<double>& x) {
  if (!p.free_offset)
    return BestLinkage(pose, p.targets[target], x[k], p.sensors, p.turn_radius, p.fix);
  const OffsetRange& r = *p.free_offset;
  const double d = 0.5 * (r.lo + r.hi) + 0.5 * (r.hi - r.lo) * std::sin(x[p.size() + k]);
  return BestLinkage(pose, p.targets[target], x[k], {SensorPoint{p.sensors[0].standoff, d}},
                     p.turn_radius, p.fix);
}

void CheckSizes(const LinkageProblem& p, const std::vector<int>& order, const std::vector<double>& x) {
  if (static_cast<int>(order.size()) != p.size() || static_cast<int>(x.size()) != p.dim())
    throw InputError("linkage string: " + std::to_string(p.size()) + " targets need an order of " +
                     std::to_string(p.size()) + " and " + std::to_string(p.dim()) + " variables");
}

}  // namespace

LinkageString BuildLinkageString(const LinkageProblem& p, const std::vector<int>& order,
                                 const std::vector<double>& x) {
  CheckSizes(p, order, x);
  LinkageString out;
  Pose pose = p.start;
  for (int k = 0; k < p.size(); ++k) {
    out.segments.push_back(Segment(p, k, order[k], pose, x));
    out.length += out.segments.back().length();
    pose = out.segments.back().end;
  }
  return out;
}

double LinkageStringLength(const LinkageProblem& p, const std::vector<int>& order,
                           const std::vector<double>& x) {
  CheckSizes(p, order, x);
  double total = 0.0;
  Pose pose = p.start;
  for (int k = 0; k < p.size(); ++k) {
    const LinkageSegment s = Segment(p, k, order[k], pose, x);
    total += s.length();
    pose = s.end;
  }
  return total;
}

double LinkageStringLengthAndGradient(const LinkageProblem& p, const std::vector<int>& order,
                                      const std::vector<double>& x, double* grad) {
  CheckSizes(p, order, x);
  const int n = p.size(), dim = p.dim();
  std::fill(grad, grad + dim, 0.0);
  // d(x, y, heading of the current pose) / d x_j, for every variable j.
  std::vector<std::array<double, 3>> dpose(dim, {0.0, 0.0, 0.0});
  double total = 0.0;
  Pose pose = p.start;
  for (int k = 0; k < n; ++k) {
    const LinkageSegment s = Segment(p, k, order[k], pose, x);
    const LinkageDerivatives d = DifferentiateLinkage(s, p.targets[order[k]], p.turn_radius);
    // d offset / d theta_k (a free offset), else the offset is fixed.
    const double doffset =
        p.free_offset ? 0.5 * (p.free_offset->hi - p.free_offset->lo) * std::cos(x[n + k]) : 0.0;
    for (int j = 0; j < dim; ++j) {
      const std::array<double, 5> in = {dpose[j][0], dpose[j][1], dpose[j][2], j == k ? 1.0 : 0.0,
                                        p.free_offset && j == n + k ? doffset : 0.0};
      auto dot = [&in](const std::array<double, 5>& row) {
        double v = 0.0;
        for (int i = 0; i < 5; ++i) v += row[i] * in[i];
        return v;
      };
      grad[j] += dot(d.length);
      dpose[j] = {dot(d.x), dot(d.y), dot(d.heading)};
    }
    total += s.length();
    pose = s.end;
  }
  return total;
}

}  // namespace sensepath::linkage
