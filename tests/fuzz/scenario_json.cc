// Scenario JSON and JSON Lines (core/scenario.h ParseScenarioJson): any bytes are read or
// refused with InputError; what is read writes back to JSON Lines that read to the same
// scenarios.
#include <cstdlib>

#include "fuzz.h"
#include "sensepath/core/error.h"
#include "sensepath/core/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sensepath;
  std::vector<Scenario> scenarios;
  try {
    scenarios = ParseScenarioJson(fuzz::Bytes(data, size), "fuzz");
  } catch (const InputError&) {
    return 0;
  }
  const std::string lines = ScenariosToJsonLines(scenarios);
  const std::vector<Scenario> again = ParseScenarioJson(lines, "again");  // must not throw
  if (again.size() != scenarios.size() || ScenariosToJsonLines(again) != lines) std::abort();
  return 0;
}
