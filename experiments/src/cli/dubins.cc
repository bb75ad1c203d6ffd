// `sensepath dubins`: shortest Dubins paths (thesis §1.2.2) for pose pairs read from stdin.
#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include "commands.h"
#include "sensepath/dubins/dubins_path.h"
#include "sensepath/experiments/dubins_csv.h"

namespace sensepath::cli {

Command AddDubinsCommand(CLI::App& parent) {
  auto all = std::make_shared<bool>(false);
  CLI::App* app = parent.add_subcommand(
      "dubins",
      "Shortest Dubins paths: reads CSV lines x0,y0,h0,x1,y1,h1,rho (headings in rad) on stdin, "
      "writes length,word per line (an empty line for a blank or # comment line)");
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
              // Output line k always answers input line k.
              if (experiments::IsBlankDubinsLine(line)) {
                std::cout << "\n";
                continue;
              }
              const auto v = experiments::ParseDubinsLine(line, number);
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
