// `sensepath dubins`: shortest Dubins paths (thesis §1.2.2) for pose pairs read from stdin.
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "sensepath/core/error.h"
#include "sensepath/core/options.h"
#include "sensepath/dubins/dubins_path.h"

namespace sensepath::cli {

namespace {

// Parses "x0,y0,h0,x1,y1,h1,rho"; throws InputError naming the line.
std::vector<double> ParseLine(const std::string& line, int number) {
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
    v.push_back(*x);
  }
  if (!line.empty() && line.back() == ',') v.push_back(std::nan(""));  // trailing comma
  if (v.size() != 7)
    throw InputError(where + "expected 7 comma-separated numbers x0,y0,h0,x1,y1,h1,rho, got " +
                     std::to_string(v.size()));
  if (!(v[6] > 0.0)) throw InputError(where + "rho must be positive");
  return v;
}

}  // namespace

Command AddDubinsCommand(CLI::App& parent) {
  auto all = std::make_shared<bool>(false);
  CLI::App* app = parent.add_subcommand(
      "dubins",
      "Shortest Dubins paths: reads CSV lines x0,y0,h0,x1,y1,h1,rho (headings in rad) on stdin, "
      "writes length,word per line");
  app->add_flag("--all", *all,
                "Write the lengths of all six words instead, in the order LSL,RSR,LSR,RSL,RLR,LRL "
                "(inf when a word does not exist)");
  return {app, [all]() -> int {
            std::cout.precision(std::numeric_limits<double>::max_digits10);
            std::string line;
            int number = 0;
            while (std::getline(std::cin, line)) {
              ++number;
              if (!line.empty() && line.back() == '\r') line.pop_back();
              const size_t first = line.find_first_not_of(" \t");
              if (first == std::string::npos || line[first] == '#') continue;
              const std::vector<double> v = ParseLine(line, number);
              const Pose from{v[0], v[1], v[2]}, to{v[3], v[4], v[5]};
              if (*all) {
                const auto words = dubins::DubinsAllWords(from, to, v[6]);
                for (int i = 0; i < dubins::kWordCount; ++i) {
                  if (i) std::cout << ",";
                  if (words[i].feasible) std::cout << words[i].length();
                  else std::cout << "inf";
                }
                std::cout << "\n";
              } else {
                const dubins::DubinsPath p = dubins::DubinsShortest(from, to, v[6]);
                std::cout << p.length() << "," << dubins::ToString(p.word) << "\n";
              }
            }
            return 0;
          }};
}

}  // namespace sensepath::cli
