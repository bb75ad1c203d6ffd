#include "sensepath/core/planner.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unistd.h>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/core/sense.h"

namespace sensepath {

void PlanOptions::Validate() const {
  if (!std::isfinite(step_rad) || step_rad <= 0.0)
    throw InputError("step must be a positive finite number");
  if (step_rad >= kPi)
    throw InputError("step must be below pi rad (a step of half a turn or more)");
  if (std::isnan(time_limit_s) || time_limit_s <= 0.0)
    throw InputError("time limit must be positive");
  if (node_limit < 0) throw InputError("node limit must be non-negative");
  if (!std::isfinite(memory_limit_mb) || memory_limit_mb < 0.0)
    throw InputError("memory limit must be non-negative");
}

double DefaultMemoryLimitMb() {
  static const double mb = [] {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    // Unknown size: assume a small machine rather than none.
    const double bytes = pages > 0 && page > 0 ? static_cast<double>(pages) * page : 4.0 * (1 << 30);
    return 0.6 * bytes / (1024.0 * 1024.0);
  }();
  return mb;
}

Budget::Budget(const PlanOptions& options)
    : start_(Clock::now()),
      limit_s_(options.time_limit_s),
      node_limit_(options.node_limit),
      memory_limit_bytes_((options.memory_limit_mb > 0 ? options.memory_limit_mb : DefaultMemoryLimitMb()) *
                          1024.0 * 1024.0) {}

double Budget::elapsed_s() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

bool Budget::TimeUpNow() const { return elapsed_s() >= limit_s_; }

bool Budget::TimeUp() {
  if (time_up_) return true;
  if ((calls_++ & 255u) == 0 && std::isfinite(limit_s_)) time_up_ = TimeUpNow();
  return time_up_;
}

bool Budget::NodesExceeded(int64_t live_nodes, int64_t bytes_per_node) const {
  if (node_limit_ > 0 && live_nodes >= node_limit_) return true;
  return memory_limit_bytes_ > 0 &&
         static_cast<double>(live_nodes) * static_cast<double>(bytes_per_node) >= memory_limit_bytes_;
}

std::string Capabilities::Missing(const Scenario& scenario) const {
  if (scenario.closed() && !closed_tours) return "closed tours are not supported";
  if (scenario.free_start && !free_start)
    return "a free start (a closed tour without a start pose) is not supported";
  if (!scenario.closed() && !open_paths) return "open paths are not supported";
  if (scenario.has_regions() && !disk_regions)
    return "disk regions (targets [x, y, r]) are not supported";
  if (scenario.uses_sensor()) {
    if (scenario.sensor.is_disk() && !disk_sensor) return "disk sensors are not supported";
    if (!scenario.sensor.is_disk() && !footprints)
      return "rectangle and polygon sensors are not supported";
  }
  return "";
}

nlohmann::json Capabilities::ToJson() const {
  return {{"open_paths", open_paths}, {"closed_tours", closed_tours}, {"free_start", free_start},
          {"footprints", footprints}, {"disk_sensor", disk_sensor}, {"disk_regions", disk_regions}};
}

std::string Capabilities::ToString() const {
  std::string out;
  const auto add = [&](bool served, const char* what) {
    if (served) out += (out.empty() ? "" : ", ") + std::string(what);
  };
  add(open_paths, "open paths");
  add(closed_tours, "closed tours");
  add(free_start, "free start");
  add(footprints, "footprints");
  add(disk_sensor, "disk sensor");
  add(disk_regions, "disk regions");
  return out;
}

bool ReturnsToStart(const Path& path, double scale) {
  const Pose a = path.start(), b = path.end();
  return std::hypot(b.x - a.x, b.y - a.y) <= 1e-9 * scale &&
         std::abs(WrapPi(b.heading - a.heading)) <= 1e-9;
}

void FillFromPath(const Scenario& scenario, PlanResult& result) {
  result.turn_radius = scenario.vehicle.turn_radius;
  result.length = result.path.length();
  const auto first = Sense(scenario, result.path);
  std::vector<int> idx;
  for (int i = 0; i < static_cast<int>(first.size()); ++i)
    if (first[i]) idx.push_back(i);
  std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return *first[a] < *first[b]; });
  result.order = idx;
  result.visits.clear();
  for (int i : idx) result.visits.push_back({i, *first[i], *first[i] / scenario.vehicle.speed});
  result.senses_all = idx.size() == first.size();
  result.closes = !scenario.closed() || ReturnsToStart(result.path, LengthScale(scenario));
}

PlanResult Planner::Plan(const Scenario& scenario, const PlanOptions& options) const {
  const auto t0 = Budget::Clock::now();
  PlanResult result;
  try {
    scenario.Validate();
    options.Validate();
    if (const std::string error = OptionsError(); !error.empty()) throw InputError(name_ + ": " + error);
    if (const std::string missing = capabilities_.Missing(scenario); !missing.empty())
      throw InputError(name_ + ": " + missing);
    Budget budget(options);
    result = DoPlan(scenario, options, budget);
    result.stats.time_to_best_s = budget.best_at_s();
  } catch (const InputError& e) {
    result = PlanResult{};
    result.status = PlanStatus::kInvalidInput;
    result.message = e.what();
    result.path = Path(scenario.start, scenario.vehicle.turn_radius);
  } catch (const std::exception& e) {
    // Always-on invariant checks and allocation failures end here, never in the caller.
    result = PlanResult{};
    result.status = PlanStatus::kFailed;
    result.message = std::string("internal error: ") + e.what();
    result.path = Path(scenario.start, scenario.vehicle.turn_radius);
  }
  result.planner = name_;
  FillFromPath(scenario, result);
  if (result.status == PlanStatus::kOk && !result.senses_all) {
    result.status = PlanStatus::kFailed;
    result.message = "the returned path does not sense every target";
  } else if (result.status == PlanStatus::kOk && !result.closes) {
    result.status = PlanStatus::kFailed;
    result.message = "the closed tour does not return to its start pose";
  }
  result.stats.wall_s = std::chrono::duration<double>(Budget::Clock::now() - t0).count();
  return result;
}

}  // namespace sensepath
