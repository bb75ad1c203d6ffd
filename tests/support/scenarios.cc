#include "support/scenarios.h"

#include "sensepath/experiments/generate.h"

namespace sensepath::testing {

std::vector<Scenario> ThesisScenarios(int targets, int count, uint64_t seed) {
  std::vector<Scenario> out;
  for (int k = 0; k < count; ++k) {
    experiments::GenerateOptions o;
    o.targets = targets > 0 ? targets : 1 + k % 8;
    o.seed = seed;
    out.push_back(experiments::GenerateScenario(o, k));
  }
  return out;
}

}  // namespace sensepath::testing
