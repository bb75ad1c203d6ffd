#include "sensepath/discrete/heuristic.h"

#include <cmath>
#include <limits>

#include "sensepath/core/error.h"

namespace sensepath::discrete {

InitialHeuristic InitialHeuristicFromString(const std::string& name) {
  if (name == "far") return InitialHeuristic::kFar;
  if (name == "near") return InitialHeuristic::kNear;
  if (name == "listing") return InitialHeuristic::kListing;
  if (name == "table") return InitialHeuristic::kTable;
  throw InputError("heuristic must be far, near, listing or table, not '" + name + "'");
}

double SensorWidth(const Footprint& sensor) {
  return sensor.is_rectangle() ? sensor.cross_track() : 2.0 * sensor.reach();
}

InitialHeuristicEvaluator::InitialHeuristicEvaluator(InitialHeuristic kind, const TreeModel& model)
    : kind_(kind),
      all_(model.all()),
      n_(model.target_count()),
      half_width_(0.5 * SensorWidth(model.scenario().sensor)),
      ds_(model.ds()) {
  const auto& t = model.scenario().targets;
  for (int i = 0; i < n_; ++i) {
    tx_.push_back(t[i].x());
    ty_.push_back(t[i].y());
  }
  pair_.resize(static_cast<size_t>(n_) * n_);
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < n_; ++j) pair_[i * n_ + j] = (t[i] - t[j]).norm();
}

double InitialHeuristicEvaluator::operator()(const Frame& f, TargetMask sensed) const {
  if (sensed == all_) return 0.0;
  int nearest = -1;
  double d2_near = std::numeric_limits<double>::infinity(), d2_far = 0.0;
  for (int i = 0; i < n_; ++i) {
    if (sensed & (TargetMask{1} << i)) continue;
    const double dx = f.x - tx_[i], dy = f.y - ty_[i];
    const double d2 = dx * dx + dy * dy;
    if (d2 < d2_near) {
      d2_near = d2;
      nearest = i;
    }
    d2_far = std::max(d2_far, d2);
  }
  if (kind_ == InitialHeuristic::kFar) return std::max(0.0, std::sqrt(d2_far) - half_width_);
  int farthest = -1;
  double t_far = 0.0;
  const double* row = &pair_[static_cast<size_t>(nearest) * n_];
  for (int i = 0; i < n_; ++i) {
    if (sensed & (TargetMask{1} << i)) continue;
    if (row[i] > t_far) {
      t_far = row[i];
      farthest = i;
    }
  }
  const double d_near = std::sqrt(d2_near);
  if (farthest < 0) return std::max(0.0, d_near - half_width_);
  double first = d_near;
  if (kind_ == InitialHeuristic::kListing) {
    const double dx = f.x - tx_[farthest], dy = f.y - ty_[farthest];
    first = std::sqrt(dx * dx + dy * dy);
  }
  const double a = std::max(0.0, first - (half_width_ + ds_));
  const double b = std::max(0.0, t_far - 2.0 * (half_width_ + ds_));
  return a + b;
}

}  // namespace sensepath::discrete
