// Plan JSON as `sensepath verify` reads it (core/plan_result.h PlanResultFromJson), then the
// re-fly of its segments on the built-in scenario (core/planner.h FillFromPath), as verify does.
#include <nlohmann/json.hpp>

#include "fuzz.h"
#include "sensepath/core/error.h"
#include "sensepath/core/planner.h"
#include "sensepath/experiments/builtin.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sensepath;
  static const Scenario scenario = experiments::DemoScenario();
  PlanResult plan;
  try {
    plan = PlanResultFromJson(nlohmann::json::parse(fuzz::Bytes(data, size)));
  } catch (const nlohmann::json::exception&) {
    return 0;
  } catch (const InputError&) {
    return 0;
  }
  // Re-fly paths of a sane size only: a path a thousand times around the world is valid input
  // but makes each execution slow, not wrong.
  if (plan.path.segments().size() > 1000 ||
      plan.path.length() > 1000 * scenario.vehicle.turn_radius)
    return 0;
  PlanResult reflown;
  reflown.path = plan.path;
  FillFromPath(scenario, reflown);
  return 0;
}
