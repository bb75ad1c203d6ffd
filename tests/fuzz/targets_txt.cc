// The thesis's targets.txt (core/scenario.h ParseTargetsTxt): any bytes are read or refused
// with InputError; what is read writes back to targets.txt that reads to as many scenarios.
#include <cstdlib>

#include "fuzz.h"
#include "sensepath/core/error.h"
#include "sensepath/core/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sensepath;
  std::vector<Scenario> scenarios;
  try {
    scenarios = ParseTargetsTxt(fuzz::Bytes(data, size), "fuzz");
  } catch (const InputError&) {
    return 0;
  }
  const std::vector<Scenario> again = ParseTargetsTxt(ScenariosToTargetsTxt(scenarios), "again");
  if (again.size() != scenarios.size()) std::abort();
  return 0;
}
