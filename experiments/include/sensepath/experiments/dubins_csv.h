#pragma once
// The line format of `sensepath dubins`: "x0,y0,h0,x1,y1,h1,rho" (headings in rad, blanks
// around a number allowed), parsed with every check the verb makes.

#include <array>
#include <string>

namespace sensepath::experiments {

/// The seven numbers of line `number`; throws InputError "dubins: line N: ..." naming the
/// problem (not a number, non-finite, wrong count, rho not positive, |heading| > 1e6 rad).
std::array<double, 7> ParseDubinsLine(const std::string& line, int number);

/// True for a blank or comment ('#') line, which gets an empty output line.
bool IsBlankDubinsLine(const std::string& line);

}  // namespace sensepath::experiments
