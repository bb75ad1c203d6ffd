// Dubins lengths at the edges of the words' existence: the flown-word oracle (the shortest path
// is never longer than a word flown between the same poses) for every kernel entry point, and
// OptimalDTSPN's published tour legs (optimal tours, whose legs are full of zero-length pieces).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "flown_words.h"
#include "sensepath/core/angle.h"
#include "sensepath/dubins/dubins_path.h"

namespace sensepath::dubins {
namespace {

using testing::FlownPair;
using testing::FlownWords;
using testing::FlyPiece;

// End-pose error, in rho and radians, of `path`'s segments flown from `from` by the test's own
// integration, against `to`.
double EndError(const DubinsPath& path, const Pose& from, const Pose& to) {
  const char* kinds = ToString(path.word);
  Pose p = from;
  for (int i = 0; i < 3; ++i) p = FlyPiece(p, kinds[i], path.t[i], path.rho);
  return std::max(std::hypot(p.x - to.x, p.y - to.y) / path.rho,
                  std::abs(WrapPi(p.heading - to.heading)));
}

std::string Describe(const FlownPair& f) {
  std::ostringstream s;
  s.precision(17);
  s << f.word << " flown";
  for (double t : f.pieces) s << " " << t;
  s << " (" << f.length / f.rho << " rho) at rho " << f.rho << ": (" << f.from.x
    << "," << f.from.y << "," << f.from.heading << ") -> (" << f.to.x << "," << f.to.y << ","
    << f.to.heading << ")";
  return s.str();
}

// 150,000 flown words, 10,000 at each of 15 turn radii from 1e-3 to 1e4: every entry point's
// shortest length is at most the flown length + 1e-7 rho, and DubinsShortest's segments have
// that length and, flown, reach the goal.
TEST(DubinsBoundary, NeverLongerThanAFlownWord) {
  constexpr int kStarts = 2500, kWordsPerStart = 4;
  constexpr double kSlack = 1e-7;
  FlownWords draw(20240611);
  int pairs = 0;
  double worst_miss = 0.0;
  std::map<std::string, int> failures;
  std::vector<std::string> first;
  auto fail = [&](const std::string& what, const FlownPair& f, double got) {
    if (failures[what]++ < 3 && first.size() < 12) {
      std::ostringstream s;
      s.precision(17);
      s << what << ": " << got / f.rho << " rho for " << Describe(f);
      first.push_back(s.str());
    }
  };
  for (const double rho : testing::OracleRadii()) {
    std::vector<FlownPair> flown;
    std::vector<Pose> from, to;
    std::vector<double> row_lengths;
    for (int s = 0; s < kStarts; ++s) {
      const Pose start = draw.Start(rho);
      std::vector<DubinsEndpoint> ends;
      for (int k = 0; k < kWordsPerStart; ++k) {
        flown.push_back(draw.Fly(start, rho));
        from.push_back(flown.back().from);
        to.push_back(flown.back().to);
        ends.emplace_back(flown.back().to);
      }
      // From one endpoint to many: the rows of dubins-global's tables.
      std::vector<double> row(ends.size());
      DubinsShortestLengths(DubinsEndpoint(start), ends, rho, row);
      row_lengths.insert(row_lengths.end(), row.begin(), row.end());
    }
    std::vector<double> batch(from.size());
    DubinsShortestLengths(from, to, rho, batch);
    for (size_t i = 0; i < flown.size(); ++i) {
      const FlownPair& f = flown[i];
      const double bound = f.length + kSlack * rho;
      const double one = DubinsShortestLength(f.from, f.to, rho);
      if (!(one <= bound)) fail("DubinsShortestLength", f, one);
      if (!(batch[i] <= bound)) fail("DubinsShortestLengths (pairs)", f, batch[i]);
      if (!(row_lengths[i] <= bound)) fail("DubinsShortestLengths (row)", f, row_lengths[i]);
      const DubinsPath best = DubinsShortest(f.from, f.to, rho);
      if (!(best.length() <= bound)) fail("DubinsShortest", f, best.length());
      if (!(std::abs(best.length() - one) <= 1e-9 * (one + rho)))
        fail("DubinsShortest differs from DubinsShortestLength", f, best.length());
      const double miss = EndError(best, f.from, f.to);
      worst_miss = std::max(worst_miss, miss);
      if (!(miss < 1e-6)) fail("DubinsShortest misses the goal", f, best.length());
      ++pairs;
    }
  }
  int total = 0;
  for (const auto& [what, n] : failures) {
    std::cout << "[ flown    ] " << what << ": " << n << " of " << pairs << " pairs fail\n";
    total += n;
  }
  std::cout << "[ flown    ] worst end error of DubinsShortest: " << worst_miss << "\n";
  for (const std::string& line : first) std::cout << "    " << line << "\n";
  EXPECT_EQ(pairs, 150000);
  EXPECT_EQ(total, 0);
}

}  // namespace
}  // namespace sensepath::dubins
