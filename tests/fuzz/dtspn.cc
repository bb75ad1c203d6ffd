// A DTSPN instance (core/scenario.h ParseDtspn): any bytes are read or refused with
// InputError; what is read is a valid closed tour with a free start whose JSON form reads back
// to the same regions.
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "fuzz.h"
#include "sensepath/core/error.h"
#include "sensepath/core/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sensepath;
  Scenario s;
  try {
    s = ParseDtspn(fuzz::Bytes(data, size), "fuzz", 1.0);
  } catch (const InputError&) {
    return 0;
  }
  s.Validate();  // a scenario the reader accepted is valid: an InputError here is a finding
  if (!s.closed() || !s.free_start) std::abort();
  const Scenario again = ScenarioFromJson(ScenarioToJson(s));
  if (again.targets.size() != s.targets.size() || again.regions != s.regions) std::abort();
  return 0;
}
