#include "sensepath/experiments/builtin.h"

#include "sensepath/discrete/register.h"
#include "sensepath/dubins/register.h"
#include "sensepath/linkage/register.h"
#include "sensepath/touring/register.h"

namespace sensepath::experiments {

PlannerRegistry BuiltinRegistry() {
  PlannerRegistry registry;
  discrete::RegisterDiscretePlanners(registry);
  dubins::RegisterDubinsPlanners(registry);
  linkage::RegisterLinkagePlanners(registry);
  touring::RegisterTouringPlanners(registry);
  return registry;
}

search::ParameterizationRegistry BuiltinParameterizations() {
  search::ParameterizationRegistry registry;
  dubins::RegisterDubinsParameterizations(registry);
  linkage::RegisterLinkageParameterizations(registry);
  return registry;
}

Scenario DemoScenario() {
  Scenario s;
  s.id = "demo";
  s.start = {300.0, 500.0, 0.35};
  s.targets = {{2600.0, 1900.0}, {3400.0, 800.0}, {1700.0, 3300.0}};
  return s;
}

}  // namespace sensepath::experiments
