// Dubins lengths at the edges of the words' existence: the flown-word oracle (the shortest path
// is never longer than a word flown between the same poses) for every kernel entry point, and
// OptimalDTSPN's published tour legs (optimal tours, whose legs are full of zero-length pieces).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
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
// that length and, flown, reach the goal: to 1e-6 (rho, rad), as a tangency of circles is known
// only to the square root of its rounding (about 1e-13 rho^2 for these coordinates).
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

// One leg of a published tour (tests/data/dtspn/legs.csv).
struct Leg {
  std::string instance;
  Pose from, to;
  double rho = 0.0, length = 0.0;
};

std::vector<Leg> ReadLegs(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<Leg> legs;
  std::string line;
  std::getline(in, line);  // instance,leg,x0,y0,heading0,x1,y1,heading1,turn_radius,leg_length
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<std::string> cells;
    std::string cell;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    if (cells.size() != 10) throw std::runtime_error("bad row in " + path + ": " + line);
    Leg leg;
    leg.instance = cells[0] + " leg " + cells[1];
    leg.from = {std::stod(cells[2]), std::stod(cells[3]), std::stod(cells[4])};
    leg.to = {std::stod(cells[5]), std::stod(cells[6]), std::stod(cells[7])};
    leg.rho = std::stod(cells[8]);
    leg.length = std::stod(cells[9]);
    legs.push_back(leg);
  }
  return legs;
}

// 409 legs of OptimalDTSPN's best tours (Vana, Deckerova, Faigl; tests/data/dtspn), many of them
// straight or single arcs with a vanishing straight, the edges where optimizers converge. Each
// published length agrees with sensepath's to 1e-4 relative (the published lengths carry a
// tolerance of about 1e-5 rho), except on legs whose published configurations are a little off
// the edge of a word, so that no path between them is as short as published: there OMPL's exact
// formulas agree with sensepath's, and the published length is exactly one full turn shorter.
// OMPL is the independent oracle on every leg.
TEST(DubinsBoundary, AgreesWithOptimalDtspnTourLegs) {
  const std::vector<Leg> legs = ReadLegs(std::string(SENSEPATH_TEST_DATA_DIR) + "/dtspn/legs.csv");
  ASSERT_EQ(legs.size(), 409u);
  int agree = 0, full_turn = 0;
  for (const Leg& leg : legs) {
    const double ours = DubinsShortestLength(leg.from, leg.to, leg.rho);
    std::vector<double> batch(1);
    DubinsShortestLengths(std::span(&leg.from, 1), std::span(&leg.to, 1), leg.rho, batch);
    ASSERT_EQ(batch[0], ours) << leg.instance;
    const DubinsPath best = DubinsShortest(leg.from, leg.to, leg.rho);
    ASSERT_NEAR(best.length(), ours, 1e-9 * (ours + leg.rho)) << leg.instance;
    auto space = std::make_shared<ompl::base::DubinsStateSpace>(leg.rho);
    ompl::base::ScopedState<ompl::base::SE2StateSpace> a(space), b(space);
    a->setXY(leg.from.x, leg.from.y);
    a->setYaw(leg.from.heading);
    b->setXY(leg.to.x, leg.to.y);
    b->setYaw(leg.to.heading);
    const double theirs = space->distance(a.get(), b.get());
    ASSERT_NEAR(ours, theirs, 1e-9 * std::max(ours, leg.rho)) << leg.instance;
    if (std::abs(ours - leg.length) <= 1e-4 * leg.length) {
      ++agree;
    } else {
      ASSERT_NEAR((ours - leg.length) / leg.rho, kTwoPi, 1e-4) << leg.instance << ": " << ours << " vs " << leg.length;
      ++full_turn;
    }
  }
  std::cout << "[ dtspn    ] " << agree << " of " << legs.size()
            << " published legs agree to 1e-4; " << full_turn
            << " are one full turn shorter than any path between their configurations\n";
  EXPECT_EQ(agree + full_turn, static_cast<int>(legs.size()));
  EXPECT_EQ(full_turn, 29);
}

}  // namespace
}  // namespace sensepath::dubins
