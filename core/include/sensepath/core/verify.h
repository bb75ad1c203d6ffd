#pragma once
// The check behind `sensepath verify`: a plan is re-flown on its scenario, and every claim it
// makes must hold for the continuous path (docs/formats.md, "verify").

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "sensepath/core/plan_result.h"
#include "sensepath/core/scenario.h"

namespace sensepath {

/// Re-flies `plan.path` on `scenario` and checks, in this order: the start is the scenario's
/// start pose (any start when the scenario leaves it free), the turn radius is the scenario's,
/// `length` is the segments' sum, every target is sensed (a disk region by the vehicle's
/// distance, a sensor by containment), a closed tour ends at its start pose (position and
/// heading to 1e-9 relative to LengthScale), and the stated order and visits are the re-flown
/// ones. Returns "" when all hold, else the first problem, one line. `reflown`, when given,
/// receives the re-flown result.
std::string VerifyPlan(const Scenario& scenario, const PlanResult& plan,
                       PlanResult* reflown = nullptr);

/// VerifyPlan of a plan in JSON (schema sensepath.plan/1), which states `length_rt` too: it
/// must be length / turn_radius. Throws InputError naming the field of a malformed plan.
std::string VerifyPlanJson(const Scenario& scenario, const nlohmann::json& plan,
                           PlanResult* reflown = nullptr);

}  // namespace sensepath
