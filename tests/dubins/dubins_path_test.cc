// Dubins paths: OMPL as an oracle on random pairs and on pairs at the edges of the words'
// existence, the many-pairs call against the one-pair call, closed-form cases for every word,
// and degenerate cases.
#include "sensepath/dubins/dubins_path.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "flown_words.h"
#include "sensepath/core/angle.h"

namespace sensepath::dubins {
namespace {

constexpr double kRho = 1700.0;

// End-pose error of `path` flown from `from`, against `to`: position in rho, heading in rad.
double EndError(const Path& path, const Pose& to) {
  const Pose e = path.end();
  const double dpos = std::hypot(e.x - to.x, e.y - to.y) / path.turn_radius();
  const double dh = std::abs(WrapPi(e.heading - to.heading));
  return std::max(dpos, dh);
}

Path OmplPath(const ompl::base::DubinsStateSpace::DubinsPath& op, const Pose& from, double rho) {
  Path path(from, rho);
  for (int i = 0; i < 3; ++i) {
    const auto type = op.type_[i];
    const SegmentKind kind = type == ompl::base::DubinsStateSpace::DUBINS_LEFT    ? SegmentKind::kLeft
                             : type == ompl::base::DubinsStateSpace::DUBINS_RIGHT ? SegmentKind::kRight
                                                                                  : SegmentKind::kStraight;
    path.Append(kind, op.length_[i] * rho);
  }
  return path;
}

TEST(DubinsPath, AgreesWithOmplOn100000RandomPairs) {
  auto space = std::make_shared<ompl::base::DubinsStateSpace>(kRho);
  ompl::base::ScopedState<ompl::base::SE2StateSpace> a(space), b(space);
  std::mt19937_64 rng(20031);
  std::uniform_real_distribution<double> pos(-4.0 * kRho, 4.0 * kRho), ang(-kPi, kPi);
  int agree = 0;
  std::vector<std::string> ompl_wrong;
  int ompl_would_abort = 0;
  for (int k = 0; k < 100000; ++k) {
    const Pose from{pos(rng), pos(rng), ang(rng)}, to{pos(rng), pos(rng), ang(rng)};
    // Debian builds OMPL with assertions on; it aborts when one of its words turns within ~1e-6
    // rad of a full circle (its mod2pi snapping trips its own check). Such pairs are skipped.
    bool near_full_turn = false;
    for (const DubinsPath& w : DubinsAllWords(from, to, kRho))
      if (w.feasible)
        for (int i : {0, 2}) near_full_turn |= w.t[i] < 1e-6 || w.t[i] > kTwoPi - 1e-6;
    if (near_full_turn) {
      ++ompl_would_abort;
      continue;
    }
    a->setXY(from.x, from.y);
    a->setYaw(from.heading);
    b->setXY(to.x, to.y);
    b->setYaw(to.heading);
    const double theirs = space->distance(a.get(), b.get());
    const double ours = DubinsShortestLength(from, to, kRho);
    const DubinsPath best = DubinsShortest(from, to, kRho);
    ASSERT_NEAR(best.length(), ours, 1e-9 * ours) << k;
    ASSERT_LT(EndError(best.ToPath(from), to), 1e-7) << k;
    double min_all = 1e300;
    for (const DubinsPath& w : DubinsAllWords(from, to, kRho))
      if (w.feasible) min_all = std::min(min_all, w.length());
    ASSERT_NEAR(min_all, ours, 1e-9 * ours) << k;
    if (std::abs(ours - theirs) <= 1e-9 * std::max(theirs, kRho)) {
      ++agree;
      continue;
    }
    // Disagreement: both paths are flown independently. Ours must reach the goal and be the
    // shorter; then OMPL's answer is wrong (too long, or its path misses the goal).
    const Path op = OmplPath(space->dubins(a.get(), b.get()), from, kRho);
    const bool ompl_reaches = EndError(op, to) < 1e-6;
    ASSERT_TRUE(!ompl_reaches || ours < theirs)
        << "pair " << k << ": ours " << ours << " OMPL " << theirs << " (OMPL's path reaches)";
    std::ostringstream name;
    name.precision(17);
    name << "pair " << k << " (" << from.x << "," << from.y << "," << from.heading << ") -> ("
         << to.x << "," << to.y << "," << to.heading << "): ours " << ours << " " << ToString(best.word)
         << ", OMPL " << theirs << (ompl_reaches ? " (longer)" : " (does not reach)");
    ompl_wrong.push_back(name.str());
  }
  std::cout << "[ oracle   ] " << agree << " of 100000 pairs agree with OMPL to 1e-9; OMPL wrong on "
            << ompl_wrong.size() << "; skipped (OMPL would abort) " << ompl_would_abort << "\n";
  for (size_t i = 0; i < ompl_wrong.size() && i < 5; ++i) std::cout << "    " << ompl_wrong[i] << "\n";
  EXPECT_GE(agree, 99000);
}

// OMPL's answer for one pair: its length and the pose its path reaches, flown here.
struct OmplAnswer {
  double length = std::nan("");  // NaN where OMPL aborts
  Pose end;
};

// OMPL's answers for many pairs. Debian builds OMPL with assertions on, and it aborts on some
// pairs at the edge of a word (its mod2pi snapping near a full turn trips its own checks), as
// the degenerate pairs are: they are computed in a child process, restarted past each pair it
// aborts on (that pair keeps NaN). The child writes its answers to a pipe, nothing to disk.
std::vector<OmplAnswer> OmplAnswers(const std::vector<testing::FlownPair>& pairs) {
  std::vector<OmplAnswer> answers(pairs.size());
  size_t next = 0;
  while (next < pairs.size()) {
    int fd[2];
    if (pipe(fd) != 0) throw std::runtime_error("pipe failed");
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      close(fd[0]);
      const int null = open("/dev/null", O_WRONLY);  // OMPL's assertion message
      dup2(null, 2);
      for (size_t i = next; i < pairs.size(); ++i) {
        const testing::FlownPair& f = pairs[i];
        auto space = std::make_shared<ompl::base::DubinsStateSpace>(f.rho);
        ompl::base::ScopedState<ompl::base::SE2StateSpace> a(space), b(space);
        a->setXY(f.from.x, f.from.y);
        a->setYaw(f.from.heading);
        b->setXY(f.to.x, f.to.y);
        b->setYaw(f.to.heading);
        const auto path = space->dubins(a.get(), b.get());
        OmplAnswer answer;
        answer.length = f.rho * path.length();
        answer.end = f.from;
        for (int k = 0; k < 3; ++k) {
          const auto type = path.type_[k];
          const char piece = type == ompl::base::DubinsStateSpace::DUBINS_LEFT    ? 'L'
                             : type == ompl::base::DubinsStateSpace::DUBINS_RIGHT ? 'R'
                                                                                  : 'S';
          answer.end = testing::FlyPiece(answer.end, piece, path.length_[k], f.rho);
        }
        if (write(fd[1], &answer, sizeof answer) != sizeof answer) _exit(1);
      }
      _exit(0);
    }
    close(fd[1]);
    OmplAnswer answer;
    while (read(fd[0], &answer, sizeof answer) == sizeof answer) answers[next++] = answer;
    close(fd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (next < pairs.size()) ++next;  // the child aborted on this pair
  }
  return answers;
}

// OMPL on 22,500 pairs at the edges of the words' existence: short words flown from seeded poses
// (flown_words.h) at 15 turn radii from 1e-3 to 1e4. OMPL decides these edges with its own
// tolerances (up to about 1e-6), so the two may differ where a pose is a little off an edge;
// every difference is explained: where sensepath is the shorter its path reaches the goal, and
// where OMPL is the shorter, its path does not reach the goal, and sensepath is no longer than
// OMPL's path between the poses that path does join.
TEST(DubinsPath, AgreesWithOmplAtTheEdgesOfTheWords) {
  testing::FlownWords draw(1957);
  std::vector<testing::FlownPair> pairs;
  for (const double rho : testing::OracleRadii())
    for (int k = 0; k < 1500; ++k) pairs.push_back(draw.Fly(draw.Start(rho), rho));
  const std::vector<OmplAnswer> ompl = OmplAnswers(pairs);
  int agree = 0, ours_shorter = 0, ompl_misses = 0, aborted = 0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const testing::FlownPair& f = pairs[i];
    if (std::isnan(ompl[i].length)) {
      ++aborted;
      continue;
    }
    const double ours = DubinsShortestLength(f.from, f.to, f.rho), theirs = ompl[i].length;
    if (std::abs(ours - theirs) <= 1e-7 * f.rho) {
      ++agree;
    } else if (ours < theirs) {
      const DubinsPath best = DubinsShortest(f.from, f.to, f.rho);
      ASSERT_LT(EndError(best.ToPath(f.from), f.to), 1e-6) << i;
      ++ours_shorter;
    } else {
      ASSERT_LE(DubinsShortestLength(f.from, ompl[i].end, f.rho), theirs + 1e-7 * f.rho) << i;
      ++ompl_misses;
    }
  }
  std::cout << "[ oracle   ] " << agree << " of " << pairs.size()
            << " degenerate pairs agree with OMPL to 1e-7 rho; sensepath shorter on " << ours_shorter
            << ", OMPL shorter with a path that misses the goal on " << ompl_misses
            << "; OMPL aborts on " << aborted << "\n";
  EXPECT_GE(agree, 22000);
  EXPECT_LE(aborted, 30);
}

// Flies a word from known segment lengths, then asks the word's formula to recover them.
TEST(DubinsPath, EveryWordRecoversItsOwnSegments) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> arc(0.05, kTwoPi - 0.05), straight(0.0, 6.0),
      middle(kPi + 0.05, kTwoPi - 0.05), ang(-kPi, kPi), pos(-3.0 * kRho, 3.0 * kRho);
  for (Word w : kAllWords) {
    const bool ccc = w == Word::kRLR || w == Word::kLRL;
    for (int k = 0; k < 2000; ++k) {
      const std::array<double, 3> t = {arc(rng), ccc ? middle(rng) : straight(rng), arc(rng)};
      const Pose from{pos(rng), pos(rng), ang(rng)};
      DubinsPath truth;
      truth.word = w;
      truth.feasible = true;
      truth.rho = kRho;
      truth.t = t;
      const Pose to = truth.ToPath(from).end();
      const DubinsPath got = DubinsWord(w, from, to, kRho);
      ASSERT_TRUE(got.feasible) << ToString(w) << " " << k;
      for (int i = 0; i < 3; ++i) ASSERT_NEAR(got.t[i], t[i], 1e-8) << ToString(w) << " " << k << " " << i;
      // The shortest is never longer than this word, and reaches the goal.
      const DubinsPath best = DubinsShortest(from, to, kRho);
      ASSERT_LE(best.length(), truth.length() * (1 + 1e-12));
      ASSERT_LT(EndError(best.ToPath(from), to), 1e-7);
    }
  }
}

TEST(DubinsPath, ManyPairsAtOnceAgreeWithOneByOne) {
  // DubinsShortestLengths runs another kernel (four pairs per vector where the CPU has AVX2),
  // built to do the same operations per word: the same lengths to the last bit as
  // DubinsShortestLength, on random pairs, on pairs at the edges of the words (flown_words.h),
  // on degenerate ones (the same pose, a goal on the start's circles, centres 4 rho apart,
  // headings at +-pi and past 1e5 rad), for every count (the tail past a multiple of four goes
  // one by one).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-4 * kRho, 4 * kRho), ang(-kPi, kPi);
  std::vector<Pose> from, to;
  for (int k = 0; k < 20000; ++k) {
    from.push_back({pos(rng), pos(rng), ang(rng)});
    to.push_back({pos(rng), pos(rng), ang(rng)});
  }
  const Pose o{0, 0, 0};
  for (const Pose& p : {o, Pose{0, 0, kPi}, Pose{0, 0, -kPi}, Pose{0, 2 * kRho, kPi},
                        Pose{4 * kRho, 0, kPi}, Pose{kRho, kRho, kPi / 2}, Pose{0, 0, 1e6},
                        Pose{10, 0, kPi}, Pose{4 * kRho + 1e-9, 0, 0}, Pose{0, -2 * kRho, kPi}}) {
    from.push_back(o);
    to.push_back(p);
    from.push_back(p);
    to.push_back(o);
  }
  for (size_t n : {from.size(), size_t{0}, size_t{1}, size_t{3}, size_t{4}, size_t{7}}) {
    std::vector<double> out(n);
    DubinsShortestLengths(std::span(from).first(n), std::span(to).first(n), kRho, out);
    for (size_t i = 0; i < n; ++i) ASSERT_EQ(out[i], DubinsShortestLength(from[i], to[i], kRho)) << i;
  }
  // At the edges of the words, at every turn radius of the flown-word oracle.
  testing::FlownWords draw(4);
  for (const double rho : testing::OracleRadii()) {
    std::vector<Pose> a, b;
    for (int k = 0; k < 2000; ++k) {
      const testing::FlownPair f = draw.Fly(draw.Start(rho), rho);
      a.push_back(f.from);
      b.push_back(f.to);
    }
    std::vector<double> out(a.size());
    DubinsShortestLengths(a, b, rho, out);
    for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(out[i], DubinsShortestLength(a[i], b[i], rho)) << rho << " " << i;
  }
  // From one endpoint to many: the rows of dubins-global's tables.
  const DubinsEndpoint start(from[0]);
  std::vector<DubinsEndpoint> ends;
  for (const Pose& p : to) ends.emplace_back(p);
  std::vector<double> row(ends.size());
  DubinsShortestLengths(start, ends, kRho, row);
  for (size_t i = 0; i < ends.size(); ++i) ASSERT_EQ(row[i], DubinsShortestLength(start, ends[i], kRho)) << i;
  std::vector<double> short_out(3);
  EXPECT_THROW(DubinsShortestLengths(std::span(from).first(4), std::span(to).first(4), kRho, short_out),
               std::invalid_argument);
}

TEST(DubinsPath, ClosedFormCases) {
  const double r = kRho, s = 5.0 * kRho;
  // Straight ahead: the length is the distance; the word is a same-side CSC with no turns.
  EXPECT_NEAR(DubinsShortestLength(Pose{0, 0, 0.3}, Pose{1e4 * std::cos(0.3), 1e4 * std::sin(0.3), 0.3}, r), 1e4, 1e-8);
  // U-turns to the left and right with a straight between: pi r + s.
  EXPECT_NEAR(DubinsShortestLength(Pose{0, 0, 0}, Pose{0, 2 * r + s, kPi}, r), kPi * r + s, 1e-8);
  EXPECT_EQ(DubinsShortest(Pose{0, 0, 0}, Pose{0, 2 * r + s, kPi}, r).word, Word::kLSL);
  EXPECT_NEAR(DubinsShortestLength(Pose{0, 0, 0}, Pose{0, -2 * r - s, kPi}, r), kPi * r + s, 1e-8);
  EXPECT_EQ(DubinsShortest(Pose{0, 0, 0}, Pose{0, -2 * r - s, kPi}, r).word, Word::kRSR);
  // Quarter turn, straight, quarter turn the other way (a lane change): pi r + s.
  EXPECT_NEAR(DubinsShortestLength(Pose{0, 0, 0}, Pose{2 * r, 2 * r + s, 0}, r), kPi * r + s, 1e-8);
  EXPECT_EQ(DubinsShortest(Pose{0, 0, 0}, Pose{2 * r, 2 * r + s, 0}, r).word, Word::kLSR);
  EXPECT_NEAR(DubinsShortestLength(Pose{0, 0, 0}, Pose{2 * r, -2 * r - s, 0}, r), kPi * r + s, 1e-8);
  EXPECT_EQ(DubinsShortest(Pose{0, 0, 0}, Pose{2 * r, -2 * r - s, 0}, r).word, Word::kRSL);
  // A pure arc of angle a: length a r.
  for (double a : {0.1, 1.0, 2.0, 3.0}) {
    EXPECT_NEAR(DubinsShortestLength(Pose{0, 0, 0}, Pose{r * std::sin(a), r * (1 - std::cos(a)), a}, r), a * r, 1e-7) << a;
    EXPECT_NEAR(DubinsShortestLength(Pose{0, 0, 0}, Pose{r * std::sin(a), -r * (1 - std::cos(a)), -a}, r), a * r, 1e-7) << a;
  }
  // Turning on the spot is impossible: the same point with the heading reversed is a CCC of
  // length (2 pi - 2 asin(1/4)) + 2 (pi/2 + asin(1/4))... checked against the word formula.
  const Pose o{0, 0, 0}, back{0, 0, kPi};
  const DubinsPath turn = DubinsShortest(o, back, r);
  EXPECT_LT(EndError(turn.ToPath(o), back), 1e-9);
  // RLR/LRL: a goal just behind with the heading reversed is reached by three turns.
  const DubinsPath ccc = DubinsShortest(Pose{0, 0, kPi / 2}, Pose{0.5 * r, 0, -kPi / 2}, r);
  EXPECT_TRUE(ccc.word == Word::kRLR || ccc.word == Word::kLRL) << ToString(ccc.word);
  EXPECT_GT(ccc.t[1], kPi);
}

TEST(DubinsPath, DegenerateCases) {
  const double r = kRho;
  // Coincident poses: zero, whatever the heading's representation.
  for (double h : {0.0, kPi, -kPi, kTwoPi, 1e-17, -1e-17, 3 * kPi})
    EXPECT_NEAR(DubinsShortestLength(Pose{5, 7, h}, Pose{5, 7, h}, r), 0.0, 1e-9) << h;
  // +-pi are the same heading, and so are h and h + 2 pi.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> pos(-3 * r, 3 * r), ang(-kPi, kPi);
  for (int k = 0; k < 2000; ++k) {
    const Pose a{pos(rng), pos(rng), ang(rng)}, b{pos(rng), pos(rng), ang(rng)};
    const double l = DubinsShortestLength(a, b, r);
    EXPECT_NEAR(DubinsShortestLength(Pose{a.x, a.y, a.heading + kTwoPi}, Pose{b.x, b.y, b.heading - kTwoPi}, r), l, 1e-8 * l);
  }
  EXPECT_NEAR(DubinsShortestLength(Pose{0, 0, kPi}, Pose{-1000, 0, -kPi}, r), 1000, 1e-9);
  // Collinear, goal straight behind with the same heading: a loop is needed, never zero or NaN.
  for (double d : {0.0, 1e-9, 1.0, 100.0, 3.99 * r, 4.0 * r, 4.01 * r, 10 * r}) {
    const Pose from{0, 0, 0}, to{-d, 0, 0};
    const DubinsPath p = DubinsShortest(from, to, r);
    EXPECT_TRUE(std::isfinite(p.length())) << d;
    EXPECT_LT(EndError(p.ToPath(from), to), 1e-7) << d;
    if (d > 1e-6 * r) {
      EXPECT_GT(p.length(), d);
    }
  }
  // The CCC / CSC switch where the end-circle distance crosses 4 rho: no NaN, no spurious jump
  // (the length has a square-root singularity there, so a 1e-3 ft step may move it by a few
  // ft, never by a loop of 2 pi rho), the path always reaches the goal.
  double prev = -1;
  for (int k = -200; k <= 200; ++k) {
    const double x = 4.0 * r + k * 1e-3;
    const Pose from{0, 0, kPi / 2}, to{x - 2 * r, 0, -kPi / 2};  // right circles 4 rho apart at k = 0
    const DubinsPath p = DubinsShortest(from, to, r);
    ASSERT_TRUE(std::isfinite(p.length())) << k;
    ASSERT_LT(EndError(p.ToPath(from), to), 1e-7) << k;
    ASSERT_NEAR(p.length(), DubinsShortestLength(from, to, r), 1e-9 * p.length());
    if (prev >= 0) {
      EXPECT_NEAR(p.length(), prev, 10.0) << k;
    }
    prev = p.length();
  }
  // Zero straights: goal on the start's left circle with the tangent heading.
  for (double a = 0.25; a < kTwoPi; a += 0.25) {
    const Pose to{r * std::sin(a), r * (1 - std::cos(a)), a};
    const DubinsPath p = DubinsShortest(Pose{}, to, r);
    EXPECT_LT(EndError(p.ToPath(Pose{}), to), 1e-7) << a;
    EXPECT_LE(p.length(), a * r + 1e-7) << a;
  }
  // Infeasible words say so, the others are finite.
  // (The mixed words need end circles at least 2 rho apart; here they are 10 ft apart.)
  const auto all = DubinsAllWords(Pose{0, 0, 0}, Pose{10, 0, kPi}, r);
  EXPECT_FALSE(all[static_cast<int>(Word::kLSR)].feasible);
  EXPECT_FALSE(all[static_cast<int>(Word::kRSL)].feasible);
  EXPECT_TRUE(all[static_cast<int>(Word::kLSL)].feasible);
  EXPECT_TRUE(std::isfinite(all[static_cast<int>(Word::kLSL)].length()));
  const auto straight = DubinsAllWords(Pose{0, 0, 0}, Pose{10, 0, 0}, r);
  EXPECT_NEAR(straight[static_cast<int>(Word::kLSL)].length(), 10, 1e-9);
  EXPECT_NEAR(straight[static_cast<int>(Word::kRSR)].length(), 10, 1e-9);
}

}  // namespace
}  // namespace sensepath::dubins
