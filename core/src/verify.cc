#include "sensepath/core/verify.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/core/planner.h"

namespace sensepath {

namespace {

std::string Differs(const char* what, double stated, double actual) {
  std::ostringstream m;
  m.precision(12);
  m << "stated " << what << " " << stated << " differs from " << actual;
  return m.str();
}

}  // namespace

std::string VerifyPlan(const Scenario& scenario, const PlanResult& plan, PlanResult* reflown_out) {
  const double scale = LengthScale(scenario);
  const Pose& a = plan.path.start();
  const Pose& b = scenario.start;
  if (!scenario.free_start &&
      (std::hypot(a.x - b.x, a.y - b.y) > 1e-9 * scale || std::abs(WrapPi(a.heading - b.heading)) > 1e-9))
    return "plan.start is not the scenario's start pose";
  const double rt = scenario.vehicle.turn_radius;
  if (std::abs(plan.turn_radius - rt) > 1e-9 * rt ||
      std::abs(plan.path.turn_radius() - rt) > 1e-9 * rt)
    return "plan.turn_radius differs from the scenario's vehicle.turn_radius";
  PlanResult reflown;
  reflown.path = plan.path;
  FillFromPath(scenario, reflown);
  if (reflown_out) *reflown_out = reflown;
  if (std::abs(reflown.length - plan.length) > 1e-9 * std::max(plan.length, scale))
    return Differs("length", plan.length, reflown.length) + ", the segments' sum";
  for (size_t i = 0; i < scenario.targets.size(); ++i)
    if (std::find(reflown.order.begin(), reflown.order.end(), static_cast<int>(i)) == reflown.order.end())
      return "target " + std::to_string(i) + " is never sensed" +
             (scenario.region(i) > 0 ? " (never within its region's radius)" : "");
  if (!reflown.closes) {
    const Pose e = reflown.path.end();
    std::ostringstream m;
    m.precision(12);
    m << "the closed tour ends at (" << e.x << ", " << e.y << ", " << e.heading
      << "), not at its start pose (" << a.x << ", " << a.y << ", " << a.heading << ")";
    return m.str();
  }
  if (plan.order != reflown.order) return "stated order differs from the re-flown order";
  if (plan.visits.size() != reflown.visits.size()) return "stated visits differ from the re-flown ones";
  for (size_t k = 0; k < plan.visits.size(); ++k) {
    if (plan.visits[k].target != reflown.visits[k].target ||
        std::abs(plan.visits[k].s - reflown.visits[k].s) > 1e-6 * scale)
      return "visit of target " + std::to_string(plan.visits[k].target) +
             " differs from the re-flown sensing point";
  }
  return "";
}

std::string VerifyPlanJson(const Scenario& scenario, const nlohmann::json& j, PlanResult* reflown) {
  const PlanResult plan = PlanResultFromJson(j);
  if (!j.contains("length_rt") || !j["length_rt"].is_number())
    throw InputError("plan.length_rt must be a number");
  const double stated = j["length_rt"].get<double>();
  const double actual = plan.length / plan.turn_radius;
  if (!(std::abs(stated - actual) <= 1e-9 * std::max(1.0, std::abs(actual))))
    return Differs("length_rt", stated, actual) + ", length / turn_radius";
  return VerifyPlan(scenario, plan, reflown);
}

}  // namespace sensepath
