#pragma once
// Seeded scenario sets of the thesis distribution (§4.1.1): targets and start position uniform
// in a 2.35 R_t x 2.35 R_t square, heading uniform. The stream is built from std::mt19937_64's
// raw output (fully specified by the standard), never from std::uniform_real_distribution
// (implementation-defined), so the same seed gives the same scenarios on any machine.

#include <cstdint>
#include <vector>

#include "sensepath/core/scenario.h"

namespace sensepath::experiments {

/// Largest world side, turning radii: far beyond the thesis's 2.35, and small enough that every
/// coordinate and distance stays exact to well below a millionth of a turn radius.
inline constexpr double kMaxWorldRt = 1e6;

struct GenerateOptions {
  int targets = 3;
  int count = 1;
  uint64_t seed = 1;
  double world_rt = 2.35;        ///< side of the square world in turn radii
  Vehicle vehicle;               ///< thesis defaults
  Footprint sensor = Footprint::Thesis();
};

/// Scenario k is a function of (seed, k) only, so any slice of a set can be regenerated (and a
/// set of any size written one scenario at a time). Both throw InputError for a target count
/// outside 1..64 or a world outside (0, kMaxWorldRt].
std::vector<Scenario> GenerateScenarios(const GenerateOptions& options);
Scenario GenerateScenario(const GenerateOptions& options, int index);

}  // namespace sensepath::experiments
