#include "sensepath/experiments/generate.h"

#include <cmath>
#include <random>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"

namespace sensepath::experiments {

namespace {
// Uniform on [0, 1) from the top 53 bits: exact and portable.
double Unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
}  // namespace

Scenario GenerateScenario(const GenerateOptions& o, int index) {
  if (o.targets < 1 || o.targets > 64) throw InputError("--targets must be in 1..64");
  if (!(o.world_rt > 0 && o.world_rt <= kMaxWorldRt))
    throw InputError("world size must be in (0, 1e6] turning radii");
  // One generator per scenario, seeded from (seed, index) by SplitMix64-style mixing.
  uint64_t z = o.seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(index) + 1;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  std::mt19937_64 rng(z ^ (z >> 31));
  const double side = o.world_rt * o.vehicle.turn_radius;
  if (!std::isfinite(side)) throw InputError("world size times the turn radius is not finite");
  Scenario s;
  s.id = std::to_string(index);
  s.vehicle = o.vehicle;
  s.sensor = o.sensor;
  s.start.x = side * Unit(rng);
  s.start.y = side * Unit(rng);
  s.start.heading = kTwoPi * Unit(rng);
  for (int t = 0; t < o.targets; ++t) {
    const double x = side * Unit(rng);
    const double y = side * Unit(rng);
    s.targets.emplace_back(x, y);
  }
  return s;
}

std::vector<Scenario> GenerateScenarios(const GenerateOptions& o) {
  if (o.count < 0) throw InputError("--count must be non-negative");
  std::vector<Scenario> out;
  out.reserve(o.count);
  for (int k = 0; k < o.count; ++k) out.push_back(GenerateScenario(o, k));
  return out;
}

}  // namespace sensepath::experiments
