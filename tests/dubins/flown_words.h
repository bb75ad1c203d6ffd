#pragma once
// Pose pairs at the edges of the Dubins words' existence, for the kernel's oracles: from a
// seeded random pose, fly a short word (L, R, S, LS, ..., LSL, RSL, LRL, ...) whose pieces are
// often zero or tiny (0, 1e-15 .. 1e-5 rho), or exactly a quarter, half or three-quarter turn,
// and whose headings are often exact multiples of pi/2 and written in any 2 pi representation.
// The shortest Dubins path between the two ends is never longer than what was flown (it is the
// shortest of all paths of bounded curvature, Dubins 1957), and it is exactly what was flown
// when the flown word is itself a Dubins word and optimal. An optimizer converging to an optimum
// pushes segments to zero length, so these are the pairs a kernel must get right.
//
// The word is flown here in closed form (a chord of 2 rho sin(a/2) along the mean heading for
// an arc), independently of the code under test (dubins_path.h and core's Path).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "sensepath/core/angle.h"
#include "sensepath/core/pose.h"

namespace sensepath::dubins::testing {

/// One flown word: its ends, its turn radius and the length flown.
struct FlownPair {
  Pose from, to;
  double rho = 1.0;
  double length = 0.0;  ///< flown, in the same unit as the poses
  std::string word;     ///< e.g. "LSR"
  std::vector<double> pieces;  ///< normalised length of each piece of `word`
};

/// The pose reached from `p` after `piece` ('L', 'R' or 'S') of normalised length `t` (radians
/// for a turn, rho for a straight) at radius rho. The heading is left unwrapped.
inline Pose FlyPiece(const Pose& p, char piece, double t, double rho) {
  if (piece == 'S')
    return {p.x + rho * t * std::cos(p.heading), p.y + rho * t * std::sin(p.heading), p.heading};
  const double sign = piece == 'L' ? 1.0 : -1.0;
  const double chord = 2.0 * rho * std::sin(0.5 * t), mid = p.heading + sign * 0.5 * t;
  return {p.x + chord * std::cos(mid), p.y + chord * std::sin(mid), p.heading + sign * t};
}

/// Draws FlownPairs from a seeded generator.
class FlownWords {
 public:
  explicit FlownWords(uint64_t seed) : rng_(seed) {}

  /// A random start pose at radius rho (positions within 10 rho of the origin).
  Pose Start(double rho) {
    const double x = Pick(8) == 0 ? 0.0 : rho * Uniform(-10.0, 10.0);
    const double y = Pick(8) == 0 ? 0.0 : rho * Uniform(-10.0, 10.0);
    return {x, y, Heading()};
  }

  /// A random short word flown from `from`.
  FlownPair Fly(const Pose& from, double rho) {
    static constexpr std::array<const char*, 17> kWords = {
        "L", "R", "S", "LS", "SL", "RS", "SR", "LR", "RL", "LSL", "RSR", "LSR", "RSL", "LRL", "RLR",
        "SLS", "SRS"};
    FlownPair f;
    f.from = from;
    f.rho = rho;
    f.word = kWords[Pick(kWords.size())];
    Pose p = from;
    double t_sum = 0.0;
    for (char piece : f.word) {
      const double t = Piece(piece);
      p = FlyPiece(p, piece, t, rho);
      f.pieces.push_back(t);
      t_sum += t;
    }
    f.length = rho * t_sum;
    f.to = {p.x, p.y, Represent(p.heading)};
    return f;
  }

 private:
  size_t Pick(size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng_); }
  double Uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  double Tiny() { return std::pow(10.0, Uniform(-15.0, -5.0)); }

  // A heading: random, or an exact multiple of pi/2 (where sine and cosine are exact or nearly
  // zero), possibly nudged by a tiny angle.
  double Heading() {
    switch (Pick(4)) {
      case 0: return static_cast<double>(static_cast<int>(Pick(9)) - 4) * 0.5 * kPi;
      case 1: return static_cast<double>(static_cast<int>(Pick(9)) - 4) * 0.5 * kPi +
                     (Pick(2) ? Tiny() : -Tiny());
      default: return Uniform(-kPi, kPi);
    }
  }

  // The same heading in one of its 2 pi representations.
  double Represent(double h) {
    switch (Pick(4)) {
      case 0: return WrapPi(h);
      case 1: return WrapTwoPi(h);
      case 2: return h + kTwoPi * static_cast<double>(static_cast<int>(Pick(5)) - 2);
      default: return h;
    }
  }

  // A piece's normalised length: zero, tiny, a quarter/half/three-quarter turn (maybe nudged),
  // or random (a turn of up to a full circle, a straight of up to 6 rho).
  double Piece(char piece) {
    switch (Pick(6)) {
      case 0: return 0.0;
      case 1: return Tiny();
      case 2:
        if (piece != 'S') return static_cast<double>(1 + Pick(3)) * 0.5 * kPi + (Pick(2) ? 0.0 : Tiny());
        return Uniform(0.0, 2.0);
      default: return piece == 'S' ? Uniform(0.0, 6.0) : Uniform(0.0, kTwoPi);
    }
  }

  std::mt19937_64 rng_;
};

/// The turn radii of the oracles: 1e-3 to 1e4, log-spread (half decades).
inline std::array<double, 15> OracleRadii() {
  std::array<double, 15> r{};
  for (int k = 0; k < 15; ++k) r[k] = std::pow(10.0, -3.0 + 0.5 * k);
  return r;
}

}  // namespace sensepath::dubins::testing
