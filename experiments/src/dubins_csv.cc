#include "sensepath/experiments/dubins_csv.h"

#include <cctype>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/core/options.h"
#include "sensepath/core/pose.h"

namespace sensepath::experiments {

std::array<double, 7> ParseDubinsLine(const std::string& line, int number) {
  std::vector<double> v;
  std::stringstream in(line);
  std::string item;
  const std::string where = "dubins: line " + std::to_string(number) + ": ";
  while (std::getline(in, item, ',')) {
    std::string number_text = item;  // blanks around a number are fine
    while (!number_text.empty() && std::isspace(static_cast<unsigned char>(number_text.back())))
      number_text.pop_back();
    const std::optional<double> x = ParseNumber(number_text);
    if (!x) throw InputError(where + "'" + item + "' is not a number (expected x0,y0,h0,x1,y1,h1,rho)");
    if (!std::isfinite(*x)) throw InputError(where + "non-finite value '" + item + "'");
    const size_t k = v.size();
    if ((k == 2 || k == 5) && std::abs(*x) > kMaxAbsHeadingRad)
      throw InputError(where + (k == 2 ? "h0" : "h1") + " must be within +-1e6 rad");
    v.push_back(*x);
    if (v.size() > 7) break;
  }
  if (!line.empty() && line.back() == ',') v.push_back(std::nan(""));  // trailing comma
  if (v.size() != 7)
    throw InputError(where + "expected 7 comma-separated numbers x0,y0,h0,x1,y1,h1,rho, got " +
                     (v.size() > 7 ? std::string("more") : std::to_string(v.size())));
  if (!(v[6] > 0.0)) throw InputError(where + "rho must be positive");
  for (int k : {0, 1, 3, 4})
    if (!(std::abs(v[k]) <= kMaxAbsCoordinateRt * v[6]))
      throw InputError(where + "coordinates must be within 1e9 turning radii (rho) of the origin");
  return {v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
}

bool IsBlankDubinsLine(const std::string& line) {
  const size_t first = line.find_first_not_of(" \t\r");
  return first == std::string::npos || line[first] == '#';
}

}  // namespace sensepath::experiments
