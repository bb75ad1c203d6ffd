// Experiment configs, YAML and JSON (experiments/config.h ParseYamlOrJson, then
// ParseExperimentConfig against the built-in registry). Scenario files named by a config are
// looked up in a folder that does not exist, so only the config's own bytes are read.
#include <nlohmann/json.hpp>

#include "fuzz.h"
#include "sensepath/core/error.h"
#include "sensepath/experiments/builtin.h"
#include "sensepath/experiments/config.h"
#include "sensepath/experiments/runner.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sensepath;
  static const PlannerRegistry registry = experiments::BuiltinRegistry();
  try {
    const nlohmann::json j = experiments::ParseYamlOrJson(fuzz::Bytes(data, size), "fuzz.yaml");
    const experiments::ExperimentConfig c =
        experiments::ParseExperimentConfig(j, "/nonexistent-fuzz-dir", registry);
    experiments::ExpandRuns(c, 2);
  } catch (const InputError&) {
  }
  return 0;
}
