// The CSV lines of `sensepath dubins` (experiments/dubins_csv.h), then the Dubins kernel on
// what they give: every word and the shortest, which must be finite and no shorter than the
// straight-line distance, within the kernel's stated resolution (dubins_path.h: near a tangency
// of circles the poses are known to the square root of their rounding, about 1e-7 rho, so two
// poses that close are taken at the shorter side: a pose 1.6e-9 rho straight behind the goal may
// get the length of the coincident pose).
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "fuzz.h"
#include "sensepath/core/error.h"
#include "sensepath/dubins/dubins_path.h"
#include "sensepath/experiments/dubins_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace sensepath;
  std::istringstream in(fuzz::Bytes(data, size));
  std::string line;
  for (int number = 1; std::getline(in, line) && number <= 64; ++number) {
    if (experiments::IsBlankDubinsLine(line)) continue;
    std::array<double, 7> v;
    try {
      v = experiments::ParseDubinsLine(line, number);
    } catch (const InputError&) {
      continue;
    }
    const Pose from{v[0], v[1], v[2]}, to{v[3], v[4], v[5]};
    dubins::DubinsAllWords(from, to, v[6]);
    const double length = dubins::DubinsShortest(from, to, v[6]).length();
    const double chord = std::hypot(v[3] - v[0], v[4] - v[1]);
    // Finite inputs whose distances overflow are the only excuse for a non-finite length.
    if (std::isfinite(chord) && std::isfinite(chord / v[6]) &&
        (!std::isfinite(length) || length < chord * (1 - 1e-9) - 1e-6 * v[6]))
      std::abort();
  }
  return 0;
}
