#pragma once
// Dubins paths (thesis §1.2.2; L. E. Dubins 1957): the shortest path of bounded curvature between
// two poses is a turn-straight-turn (CSC) or turn-turn-turn (CCC) path with every turn at the
// minimum radius rho. There are six words: LSL, RSR, LSR, RSL, RLR, LRL.
//
// Three entry points:
//   * DubinsShortestLength(): the length only, the hot kernel of the constrained-end
//     optimizers. No allocation; one sine/cosine pair per pose (its own polynomial, within 2
//     ulp, both poses in one vector; none with a precomputed DubinsEndpoint); a square root for the
//     same-side CSC words (their turns sum to the heading change, or one more turn: an arc test
//     decides); one (table-reduced, not libm) atan2 for the mixed CSC words and one for the CCC
//     words (whose turn count is again an arc test). Mirror words are computed in pairs, one
//     per SIMD lane (src/lanes.h), the three pairs independent of each other.
//   * DubinsShortestLengths(): the same for many pairs at once, four per AVX2 vector.
//   * DubinsShortest() / DubinsAllWords(): the words with their three segment lengths, for
//     paths, `sensepath dubins --all` and the tests.
// Both length calls run a build for AVX2 on x86-64 CPUs that have it and a portable build
// elsewhere; all give the same lengths to the last bit (the same operations in the same
// order). SENSEPATH_DUBINS_PORTABLE=1 in the environment selects the portable build.
// Lengths are exact up to rounding, and exact at the edges of the words' existence, where
// optimizers converge (zero-length turns and straights, tangent circles, coincident poses): each
// boundary decision is taken with a tolerance at the level of the inputs' rounding and resolved
// to the shorter side, so rounding never adds a spurious full turn (2*pi*rho) or declares a
// word that exists infeasible. Near a tangency of circles the straight or middle arc is known
// only to the square root of that rounding (about 1e-7 rho for coordinates within a few rho of
// the origin, growing as the square root of their magnitude); the length stays exact to first
// order there, the segments reach the goal within that square root. That square root is the
// kernel's resolution in the poses: two poses closer than it to a word's edge are resolved to
// the shorter side, so a pose a billionth of a turn radius straight behind the goal with the
// same heading gets the coincident poses' length 0, not the full turn its literal coordinates
// need.

#include <array>
#include <span>
#include <string>

#include "sensepath/core/path.h"
#include "sensepath/core/pose.h"

namespace sensepath::dubins {

enum class Word : int { kLSL = 0, kRSR = 1, kLSR = 2, kRSL = 3, kRLR = 4, kLRL = 5 };
inline constexpr int kWordCount = 6;
inline constexpr std::array<Word, kWordCount> kAllWords = {Word::kLSL, Word::kRSR, Word::kLSR,
                                                           Word::kRSL, Word::kRLR, Word::kLRL};

/// "LSL", "RSR", ...
const char* ToString(Word word);
/// The three segment kinds of a word.
std::array<SegmentKind, 3> Kinds(Word word);

/// One Dubins word between two poses. Segment lengths are in units of rho (for a turn, the
/// angle turned in radians); `feasible` is false when the word does not exist for the pair.
struct DubinsPath {
  Word word = Word::kLSL;
  bool feasible = false;
  std::array<double, 3> t{};  ///< normalised segment lengths
  double rho = 1.0;

  double normalized_length() const { return t[0] + t[1] + t[2]; }
  double length() const { return rho * normalized_length(); }
  /// The path flown from `start` as core segments (zero-length segments dropped).
  Path ToPath(const Pose& start) const;
};

/// A pose with its heading's cosine and sine precomputed, so loops over fixed heading grids
/// (the global search of §2.2.1) need no trigonometry at all.
struct DubinsEndpoint {
  double x = 0.0, y = 0.0;
  double c = 1.0, s = 0.0;  ///< cos(heading), sin(heading)
  double heading = 0.0;     ///< radians, any value (only differences are used)

  DubinsEndpoint() = default;
  explicit DubinsEndpoint(const Pose& pose);
  DubinsEndpoint(double px, double py, double heading_rad);
};

/// Length of the shortest Dubins path from `from` to `to` at radius `rho` (> 0).
double DubinsShortestLength(const DubinsEndpoint& from, const DubinsEndpoint& to, double rho);
double DubinsShortestLength(const Pose& from, const Pose& to, double rho);

/// DubinsShortestLength of many pairs, out[i] for (from[i], to[i]): the same lengths to the
/// last bit, four pairs per instruction on x86-64 CPUs with AVX2, else one by one. The sizes
/// must agree (std::invalid_argument).
void DubinsShortestLengths(std::span<const Pose> from, std::span<const Pose> to, double rho,
                           std::span<double> out);
/// The same from one endpoint to many (a row of dubins-global's segment tables).
void DubinsShortestLengths(const DubinsEndpoint& from, std::span<const DubinsEndpoint> to,
                           double rho, std::span<double> out);

/// The shortest word with its segments (the word DubinsShortestLength picks).
DubinsPath DubinsShortest(const Pose& from, const Pose& to, double rho);

/// All six words (in kAllWords order); infeasible words have feasible == false.
std::array<DubinsPath, kWordCount> DubinsAllWords(const Pose& from, const Pose& to, double rho);

/// One word, or feasible == false.
DubinsPath DubinsWord(Word word, const Pose& from, const Pose& to, double rho);

}  // namespace sensepath::dubins
