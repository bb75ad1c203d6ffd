#include "sensepath/dubins/dubins_path.h"

#include <cmath>
#include <cstdint>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "sensepath/core/angle.h"

namespace sensepath::dubins {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A shortest path never turns a full circle: an angle this close to 2*pi is a rounding of 0.
constexpr double kLoopSnap = 1e-9;
// Tolerance of the "is the straight between the two headings" test, in units of rho.
constexpr double kArcSlack = 1e-10;

// [0, 2*pi) with values within kLoopSnap of 2*pi (or rounding below 0) taken as 0.
inline double Floor(double x) {
  // Truncation is one instruction on every x86-64; std::floor is a call without SSE4.1.
  if (!(std::abs(x) < 1e15)) return std::floor(x);
  const double k = static_cast<double>(static_cast<int64_t>(x));
  return k - static_cast<double>(k > x);  // branch-free: the sign of x is unpredictable
}

inline double Mod2Pi(double a) {
  constexpr double kInvTwoPi = 1.0 / kTwoPi;
  double r = a - kTwoPi * Floor(a * kInvTwoPi);
  if (r >= kTwoPi - kLoopSnap || r < 0.0) r = 0.0;
  return r;
}

inline double Cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// The geometry shared by every word, in units of rho, in the world frame (the thesis's
// rotation into the start frame, §1.2.2, is not needed: every formula below is invariant).
struct Frame {
  double X, Y;     // goal minus start, over rho
  double c0, s0, c1, s1;
  double h0, h1;   // headings in [0, 2*pi)
};

inline Frame MakeFrame(const DubinsEndpoint& a, const DubinsEndpoint& b, double rho) {
  const double inv = 1.0 / rho;
  return {(b.x - a.x) * inv, (b.y - a.y) * inv, a.c, a.s, b.c, b.s, a.heading, b.heading};
}

// Vector between the turn centres: start left circle to goal left circle (LSL, LRL) etc.
// Left centre of a pose is pos + (-s, c), right centre pos + (s, -c).
inline void CentresLL(const Frame& f, double& vx, double& vy) {
  vx = f.X - f.s1 + f.s0;
  vy = f.Y + f.c1 - f.c0;
}
inline void CentresRR(const Frame& f, double& vx, double& vy) {
  vx = f.X + f.s1 - f.s0;
  vy = f.Y - f.c1 + f.c0;
}
inline void CentresLR(const Frame& f, double& vx, double& vy) {
  vx = f.X + f.s1 + f.s0;
  vy = f.Y - f.c1 - f.c0;
}
inline void CentresRL(const Frame& f, double& vx, double& vy) {
  vx = f.X - f.s1 - f.s0;
  vy = f.Y + f.c1 + f.c0;
}

// Angle of b measured from a, in [0, 2*pi), snapped (see Mod2Pi).
inline double AngleFrom(double ax, double ay, double bx, double by) {
  return Mod2Pi(std::atan2(Cross(ax, ay, bx, by), ax * bx + ay * by));
}

DubinsPath Infeasible(Word w, double rho) {
  DubinsPath p;
  p.word = w;
  p.rho = rho;
  p.feasible = false;
  p.t = {kInf, kInf, kInf};
  return p;
}

// Exact segments of one word. The straight of a CSC word, the middle arc of a CCC word.
DubinsPath Segments(Word word, const Frame& f, double rho) {
  DubinsPath out;
  out.word = word;
  out.rho = rho;
  out.feasible = true;
  double vx, vy;
  switch (word) {
    case Word::kLSL: {
      // Outer tangent of two left circles: the straight is parallel to the centre line.
      CentresLL(f, vx, vy);
      const double p = std::hypot(vx, vy);
      const double psi = p > kArcSlack ? std::atan2(vy, vx) : f.h0;  // no straight: no direction
      out.t = {Mod2Pi(psi - f.h0), p, Mod2Pi(f.h1 - psi)};
      return out;
    }
    case Word::kRSR: {
      CentresRR(f, vx, vy);
      const double p = std::hypot(vx, vy);
      const double psi = p > kArcSlack ? std::atan2(vy, vx) : f.h0;  // no straight: no direction
      out.t = {Mod2Pi(f.h0 - psi), p, Mod2Pi(psi - f.h1)};
      return out;
    }
    case Word::kLSR: {
      // Inner tangent: centre line V = e (p - 2i) for the straight's unit direction e.
      CentresLR(f, vx, vy);
      const double p2 = vx * vx + vy * vy - 4.0;
      if (p2 < 0.0) return Infeasible(word, rho);
      const double p = std::sqrt(p2);
      const double ex = vx * p - 2.0 * vy, ey = 2.0 * vx + vy * p;
      out.t = {AngleFrom(f.c0, f.s0, ex, ey), p, AngleFrom(f.c1, f.s1, ex, ey)};
      return out;
    }
    case Word::kRSL: {
      CentresRL(f, vx, vy);  // V = e (p + 2i)
      const double p2 = vx * vx + vy * vy - 4.0;
      if (p2 < 0.0) return Infeasible(word, rho);
      const double p = std::sqrt(p2);
      const double ex = vx * p + 2.0 * vy, ey = -2.0 * vx + vy * p;
      out.t = {AngleFrom(ex, ey, f.c0, f.s0), p, AngleFrom(ex, ey, f.c1, f.s1)};
      return out;
    }
    case Word::kRLR: {
      // The middle circle touches both end circles: a triangle of sides 2, 2, |V|. Its middle
      // arc is the long one, 2*pi - angle at the middle centre (Dubins: in a shortest CCC path
      // the middle arc exceeds pi).
      CentresRR(f, vx, vy);
      const double l2 = vx * vx + vy * vy;
      if (l2 > 16.0) return Infeasible(word, rho);
      const double p = kTwoPi - std::acos(std::max(-1.0, 1.0 - l2 / 8.0));
      const double t = Mod2Pi(std::atan2(Cross(vx, vy, f.c0, f.s0), vx * f.c0 + vy * f.s0) +
                              0.5 * p);
      out.t = {t, p, Mod2Pi(f.h0 - f.h1 - t + p)};
      return out;
    }
    case Word::kLRL: {
      CentresLL(f, vx, vy);
      const double l2 = vx * vx + vy * vy;
      if (l2 > 16.0) return Infeasible(word, rho);
      const double p = kTwoPi - std::acos(std::max(-1.0, 1.0 - l2 / 8.0));
      const double t = Mod2Pi(std::atan2(Cross(f.c0, f.s0, vx, vy), vx * f.c0 + vy * f.s0) +
                              0.5 * p);
      out.t = {t, p, Mod2Pi(f.h1 - f.h0 - t + p)};
      return out;
    }
  }
  return Infeasible(word, rho);
}

// ---- The fast kernel ----
// The six words come in mirror pairs (LSL/RSR, LSR/RSL, RLR/LRL) whose formulas differ only in
// signs, so each pair is computed at once, one word per lane of a two-double SIMD vector (GCC's
// vector extension; SSE2 on x86-64): a pair costs about one word's latency, and no branch picks
// between two unpredictable outcomes. `sg` is +1 in lane 0 and -1 in lane 1.
typedef double V2 __attribute__((vector_size(16)));
typedef int64_t M2 __attribute__((vector_size(16)));  // lane masks: -1 true, 0 false

inline V2 Splat(double a) { return V2{a, a}; }
inline V2 Sqrt(V2 x) {
#if defined(__SSE2__)
  return _mm_sqrt_pd(x);
#else
  return V2{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}
inline V2 Abs(V2 x) { return x < 0.0 ? -x : x; }
inline V2 Mod2Pi(V2 a) { return V2{Mod2Pi(a[0]), Mod2Pi(a[1])}; }
inline bool Any(M2 m) { return (m[0] | m[1]) != 0; }
inline V2 Swap(V2 a) { return V2{a[1], a[0]}; }
constexpr V2 kSigns = {1.0, -1.0};

// True (per lane) when direction v lies on the counter-clockwise arc from unit u to unit w whose
// angle is m in [0, 2*pi). Then a turn-straight-turn of the same turn sense turns m in total;
// otherwise it turns m + 2*pi. On the boundary (within kArcSlack) the answer is "inside", the
// smaller.
inline M2 InCcwArc(V2 ux, V2 uy, V2 wx, V2 wy, V2 vx, V2 vy, V2 m) {
  const M2 after_u = ux * vy - uy * vx >= -kArcSlack;
  const M2 before_w = vx * wy - vy * wx >= -kArcSlack;
  // An arc of at most pi: both half-planes, and not the opposite direction (m near 0).
  const M2 ahead = vx * (ux + wx) + vy * (uy + wy) >= -kArcSlack;
  const M2 small = m <= kPi;
  return (small & after_u & before_w & ahead) | (~small & (after_u | before_w));
}

// atan2(y, x) in (-pi, pi] per lane to within about 1 ulp, without libm's call and branches:
// the ratio t = min/max of |x|, |y| is reduced by the nearest c = k/16 with
// atan(t) = atan(c) + atan((t - c) / (1 + t c)), done as one division of the unreduced
// numbers; |u| <= 1/32, so Taylor terms to u^11 leave a truncation below 1e-19 relative.
// Lanes with (x, y) = 0 or non-finite give garbage, never undefined behaviour (the index is
// clamped); callers mask them.
inline V2 Atan2(V2 y, V2 x) {
  static constexpr double kAtanK16[17] = {
      0.0, 0.06241880999595735, 0.12435499454676144, 0.18534794999569476, 0.24497866312686414,
      0.30288486837497142, 0.35877067027057225, 0.41241044159738732, 0.46364760900080609,
      0.51238946031073773, 0.55859931534356244, 0.60228734613496415, 0.64350110879328437,
      0.68231655487474807, 0.71882999962162453, 0.75315128096219441, 0.78539816339744828};
  const V2 ax = Abs(x), ay = Abs(y);
  const M2 steep = ay > ax;
  const V2 num = steep ? ax : ay, den = steep ? ay : ax;
  const V2 t = num / den * 16.0 + 0.5;
  auto index = [](double v) { return v >= 0.0 && v < 17.0 ? static_cast<int>(v) : 0; };
  const int k0 = index(t[0]), k1 = index(t[1]);
  const V2 c = V2{static_cast<double>(k0), static_cast<double>(k1)} * (1.0 / 16.0);
  const V2 u = (num - c * den) / (den + c * num);
  const V2 u2 = u * u;
  V2 r = V2{kAtanK16[k0], kAtanK16[k1]} +
         (u + u * u2 * (-1.0 / 3 + u2 * (1.0 / 5 + u2 * (-1.0 / 7 + u2 * (1.0 / 9 +
                                                                      u2 * (-1.0 / 11))))));
  r = steep ? 0.5 * kPi - r : r;
  r = x < 0.0 ? kPi - r : r;
  return y < 0.0 ? -r : r;
}

// The half of the angle of z = (zc, zs), |z| = norm, as an unnormalised vector whose angle is
// in [0, pi) (the angle of z taken in [0, 2*pi), snapped as Mod2Pi). Half-angle identities:
// tan(a/2) = zs / (|z| + zc) = (|z| - zc) / zs; each is used where it is well conditioned.
inline void HalfAngle(V2 zc, V2 zs, V2 norm, V2& hx, V2& hy) {
  const M2 right = zc >= 0.0, upper = zs >= -kLoopSnap * norm;
  hx = right ? (upper ? norm + zc : -(norm + zc)) : zs;
  hy = right ? (upper ? (zs > 0.0 ? zs : 0.0) : -zs) : norm - zc;
}

// A lower bound on the angle of z = (zc, zs) in [0, 2*pi) (snapped as Mod2Pi), times |z| = norm,
// with no inverse trigonometry and no division: for x = zc / norm, acos(x) >= (pi/2)(1 - x) on
// [0, 1] (concave, above its chord) and acos(x) >= pi/2 - x on [-1, 0] (convex, above its
// tangent); an angle past pi is at least pi.
inline V2 ScaledAngleLowerBound(V2 zc, V2 zs, V2 norm) {
  const V2 chord = 0.5 * kPi * (norm - zc), tangent = 0.5 * kPi * norm - zc;
  const V2 upper = zc >= 0.0 ? chord : tangent;
  return zs >= -kLoopSnap * norm ? upper : kPi * norm;
}

// LSR (lane 0) and RSL (lane 1), +infinity where the word cannot beat `best`. LSR:
// V = e (p - 2i) with e the straight's direction, t from the start heading to e and q from the
// goal heading to e; RSL: V = e (p + 2i), both turns measured from e. `min_turn` is a lower
// bound on t + q from the heading change alone (t - q is the heading change). The turns are
// bounded without inverse trigonometry first; t + q takes one atan2: the two half angles
// multiplied as complex numbers, their sum in [0, 2*pi).
inline V2 MixedLengths(const Frame& f, double min_turn, double best) {
  // Summed in the order of CentresLR/RL, so that the rounding is Segments()' own.
  const V2 vx = (f.X + kSigns * f.s1) + kSigns * f.s0, vy = (f.Y - kSigns * f.c1) - kSigns * f.c0;
  const V2 l2 = vx * vx + vy * vy;
  // Infeasible, or p + min_turn >= best already (tested on squares, before the square root).
  const double slack = best - min_turn;
  const M2 candidate = (l2 >= 4.0) & (l2 - 4.0 < slack * slack);
  if (!(slack > 0.0) || !Any(candidate)) return Splat(kInf);
  const V2 p = Sqrt(l2 > 4.0 ? l2 - 4.0 : 0.0);
  const V2 ex = vx * p - 2.0 * kSigns * vy, ey = 2.0 * kSigns * vx + vy * p;
  // |e| = |V| |p -+ 2i| = |V|^2
  V2 tc = f.c0 * ex + f.s0 * ey, ts = kSigns * (f.c0 * ey - f.s0 * ex);
  V2 qc = f.c1 * ex + f.s1 * ey, qs = kSigns * (f.c1 * ey - f.s1 * ex);
  const V2 room = best - p;
  const M2 may = candidate & (room > min_turn) &
                 (ScaledAngleLowerBound(tc, ts, l2) + ScaledAngleLowerBound(qc, qs, l2) < room * l2);
  if (!Any(may)) return Splat(kInf);
  // Lanes that cannot win get angle 0 inputs, so the atan2 sees no zero vector.
  const V2 norm = may ? l2 : 1.0;
  tc = may ? tc : 1.0;
  ts = may ? ts : 0.0;
  qc = may ? qc : 1.0;
  qs = may ? qs : 0.0;
  V2 ax, ay, bx, by;
  HalfAngle(tc, ts, norm, ax, ay);
  HalfAngle(qc, qs, norm, bx, by);
  V2 half = Atan2(ax * by + ay * bx, ax * bx - ay * by);
  half = half < 0.0 ? half + kTwoPi : half;
  return may ? p + 2.0 * half : kInf;
}

// RLR (lane 0) and LRL (lane 1), +infinity where the word cannot beat `best` or the end circles
// are over 4 rho apart. V (length l) joins the end circles; the middle circle's angle mu has
// cos(mu) = x = 1 - l^2/8, sin(mu/2) = sh = l/4, and the middle arc is p = 2*pi - mu (Dubins:
// in a shortest CCC path it exceeds pi). First a bound with no inverse trigonometry: with
// y + y^3/6 <= asin(y) <= y + (pi/2 - 1) y^3 on [0, 1], p lies in [p_lo, p_hi], and the end
// arcs turn at least the heading change left over. Then t + q is `turn` or turn + 2*pi, by
// whether the first arc t is at most `turn`, decided with no atan2 of t: RLR's t is the angle
// of (u / V) e(p/2), LRL's of (V / u) e(p/2), e(p/2) = (-cos(mu/2), sin(mu/2)); `turn` is the
// angle of (u / w) e(p) (RLR) or (w / u) e(p) (LRL), e(p) = (x, -sin(mu)): an arc test.
inline V2 CccLengths(const Frame& f, V2 vx, V2 vy, V2 l, V2 l2, double best) {
  const M2 near = l2 <= 16.0;
  if (!Any(near)) return Splat(kInf);
  const V2 dh = kSigns * (f.h0 - f.h1);  // t + q is congruent to dh + p modulo 2*pi
  const V2 y = 0.25 * l, y3 = y * y * y;
  const V2 p_lo = kTwoPi - 2.0 * (y + (0.5 * kPi - 1.0) * y3);
  const V2 p_hi = kTwoPi - 2.0 * (y + y3 / 6.0);
  const V2 a = Mod2Pi(dh + p_lo);
  const V2 bound = p_lo + (a + (p_hi - p_lo) < kTwoPi ? a : 0.0);
  const M2 may = near & (bound < best);
  if (!Any(may)) return Splat(kInf);
  const V2 sh = y, ch = Sqrt(1.0 - sh * sh > 0.0 ? 1.0 - sh * sh : 0.0);
  const V2 x = 1.0 - l2 / 8.0 > -1.0 ? 1.0 - l2 / 8.0 : -1.0;
  const V2 p = kTwoPi - 2.0 * Atan2(sh, ch);  // mu = 2 asin(l/4)
  const V2 turn = Mod2Pi(dh + p);             // t + q, or t + q - 2*pi
  const V2 sm = 2.0 * sh * ch;
  // z0 = u / V (RLR) or V / u (LRL); a0 = u / w (RLR) or w / u (LRL).
  const V2 z0x = vx * f.c0 + vy * f.s0, z0y = kSigns * (vx * f.s0 - vy * f.c0);
  const double a0x = f.c0 * f.c1 + f.s0 * f.s1;
  const V2 a0y = kSigns * (f.c1 * f.s0 - f.s1 * f.c0);
  const V2 zx = -z0x * ch - z0y * sh, zy = z0x * sh - z0y * ch;  // z0 * (-ch, sh)
  const V2 wx = a0x * x + a0y * sm, wy = a0y * x - a0x * sm;      // a0 * (x, -sm)
  const M2 within = InCcwArc(Splat(1.0), Splat(0.0), wx, wy, zx, zy, turn);
  return may ? p + turn + (within ? 0.0 : kTwoPi) : kInf;
}

// The shortest normalised length and its word. Words are bounded from below by cheap
// quantities first and their inverse trigonometry is computed only if they can win.
inline double Shortest(const Frame& f, Word* best_word) {
  // Same-side CSC, LSL (lane 0) and RSR: the two turns sum to the heading change m (or m + 2*pi
  // when the straight is not between the headings), so only a square root is needed. Left
  // centre of a pose is pos + (-s, c), right centre pos + (s, -c).
  const double m_left = Mod2Pi(f.h1 - f.h0);
  const double m_right = m_left > 0.0 ? kTwoPi - m_left : 0.0;  // Mod2Pi(h0 - h1)
  const V2 m = {m_left, m_right};
  // Summed in the order of CentresLL/RR, so that the rounding is Segments()' own.
  const V2 vx = (f.X - kSigns * f.s1) + kSigns * f.s0, vy = (f.Y + kSigns * f.c1) - kSigns * f.c0;
  const V2 l2 = vx * vx + vy * vy, l = Sqrt(l2);
  const V2 ux = {f.c0, f.c1}, uy = {f.s0, f.s1};  // LSL from the start heading, RSR from the goal's
  const M2 inside = InCcwArc(ux, uy, Swap(ux), Swap(uy), vx, vy, m);
  const V2 same = l + m + (inside ? 0.0 : kTwoPi);
  double best = same[1] < same[0] ? same[1] : same[0];
  Word word = same[1] < same[0] ? Word::kRSR : Word::kLSL;
  const V2 mixed = MixedLengths(f, std::min(m_left, m_right), best);
  if (mixed[0] < best) {
    best = mixed[0];
    word = Word::kLSR;
  }
  if (mixed[1] < best) {
    best = mixed[1];
    word = Word::kRSL;
  }
  // CCC over the same-side centres: RLR joins the right circles (lane 1 above), LRL the left.
  const V2 ccc = CccLengths(f, Swap(vx), Swap(vy), Swap(l), Swap(l2), best);
  if (ccc[0] < best) {
    best = ccc[0];
    word = Word::kRLR;
  }
  if (ccc[1] < best) {
    best = ccc[1];
    word = Word::kLRL;
  }
  *best_word = word;
  return best;
}

// sin and cos of one angle, within 1 ulp of libm for |x| < 1e5 and ~3x faster (every call of
// the kernel on poses needs two): Cody-Waite reduction by pi/2 in two parts (the first 33 bits
// of pi/2 times the quadrant is exact), then Taylor polynomials on [-pi/4, pi/4] (the first
// omitted terms, r^17/17! and r^18/18!, are below half an ulp); the quadrant picks and signs
// the two by table lookup, not by branches.
inline void SinCos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;  // pi/2 to 33 bits
  constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
  constexpr double kShift = 6755399441055744.0;            // 1.5 * 2^52: rounds to an integer
  const double kd = (x * kTwoOverPi + kShift) - kShift;
  const int64_t q = static_cast<int64_t>(kd);
  const double r = (x - kd * kPio2Hi) - kd * kPio2Lo;
  const double r2 = r * r;
  const double sr =
      r + r * r2 *
              (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
              r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0)))))));
  const double cr =
      1.0 - 0.5 * r2 +
      r2 * r2 *
          (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800 +
          r2 * (1.0 / 479001600.0 + r2 * (-1.0 / 87178291200.0 + r2 * (1.0 / 20922789888000.0)))))));
  const double v[2] = {sr, cr};
  static constexpr double kSign[4] = {1.0, 1.0, -1.0, -1.0};
  const int qs = static_cast<int>(q & 3), qc = static_cast<int>((q + 1) & 3);
  s = v[qs & 1] * kSign[qs];
  c = v[qc & 1] * kSign[qc];
}

}  // namespace

const char* ToString(Word word) {
  static constexpr const char* kNames[] = {"LSL", "RSR", "LSR", "RSL", "RLR", "LRL"};
  return kNames[static_cast<int>(word)];
}

std::array<SegmentKind, 3> Kinds(Word word) {
  const char* name = ToString(word);
  std::array<SegmentKind, 3> k{};
  for (int i = 0; i < 3; ++i) k[i] = static_cast<SegmentKind>(name[i]);
  return k;
}

Path DubinsPath::ToPath(const Pose& start) const {
  Path path(start, rho);
  if (!feasible) return path;
  const auto kinds = Kinds(word);
  for (int i = 0; i < 3; ++i) path.Append(kinds[i], t[i] * rho);
  return path;
}

DubinsEndpoint::DubinsEndpoint(const Pose& pose) : DubinsEndpoint(pose.x, pose.y, pose.heading) {}

DubinsEndpoint::DubinsEndpoint(double px, double py, double heading_rad)
    : x(px), y(py), heading(heading_rad) {
  SinCos(heading_rad, s, c);
}

double DubinsShortestLength(const DubinsEndpoint& from, const DubinsEndpoint& to, double rho) {
  Word w;
  return rho * Shortest(MakeFrame(from, to, rho), &w);
}

double DubinsShortestLength(const Pose& from, const Pose& to, double rho) {
  return DubinsShortestLength(DubinsEndpoint(from), DubinsEndpoint(to), rho);
}

DubinsPath DubinsWord(Word word, const Pose& from, const Pose& to, double rho) {
  return Segments(word, MakeFrame(DubinsEndpoint(from), DubinsEndpoint(to), rho), rho);
}

std::array<DubinsPath, kWordCount> DubinsAllWords(const Pose& from, const Pose& to, double rho) {
  const Frame f = MakeFrame(DubinsEndpoint(from), DubinsEndpoint(to), rho);
  std::array<DubinsPath, kWordCount> all;
  for (int i = 0; i < kWordCount; ++i) all[i] = Segments(kAllWords[i], f, rho);
  return all;
}

DubinsPath DubinsShortest(const Pose& from, const Pose& to, double rho) {
  const Frame f = MakeFrame(DubinsEndpoint(from), DubinsEndpoint(to), rho);
  Word word;
  const double fast = Shortest(f, &word);
  DubinsPath path = Segments(word, f, rho);
  // The kernel and the exact segments share their formulas; they can differ only where the
  // kernel took a boundary case as "no loop" (kArcSlack) and the segments did not. Then the
  // arc that is nearly a full turn is the rounding of zero.
  if (path.normalized_length() > fast + 1.0) {
    double& loop = path.t[0] > path.t[2] ? path.t[0] : path.t[2];
    loop = 0.0;
  }
  return path;
}

}  // namespace sensepath::dubins
