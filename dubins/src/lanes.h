#pragma once
// The fast shortest-length kernel of dubins_path.h, private to dubins/src. Written once over
// SIMD vectors of doubles (GCC's vector extension), so that it serves two layouts:
//   * one pose pair at a time (dubins_path.cc), with the six words in mirror pairs (LSL/RSR,
//     LSR/RSL, RLR/LRL) whose formulas differ only in signs, one word per lane of a two-double
//     vector: a pair of words costs about one word's latency and no branch picks between
//     unpredictable outcomes; cheap lower bounds skip the inverse trigonometry of words that
//     cannot win;
//   * many pairs at a time (dubins_batch_avx2.cc, DubinsShortestLengths), four pairs per
//     AVX2 vector, every word computed branch-free, one word per call.
// `sg` is the word's sign: +1 for the first word of a mirror pair, -1 for the second.
//
// Everything here has internal linkage (the anonymous namespace): this header is compiled
// both for the baseline ISA and, in dubins_batch_avx2.cc, with AVX2 enabled. Shared inline
// functions with external linkage would let the linker keep the AVX2 copy for baseline callers.

#include <cmath>
#include <cstdint>
#include <limits>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "sensepath/core/angle.h"

namespace sensepath::dubins {
namespace {  // NOLINT: internal linkage on purpose, see above

// The kernel is one function after inlining: a call would pass its vectors through memory.
// (Defined for the two kernels' files, which include this header last.)
#define SENSEPATH_LANES [[gnu::always_inline]] inline

constexpr double kInf = std::numeric_limits<double>::infinity();
// A shortest path never turns a full circle: an angle this close to 2*pi is a rounding of 0.
constexpr double kLoopSnap = 1e-9;
// Tolerance of the "is the straight between the two headings" test, in units of rho.
constexpr double kArcSlack = 1e-10;

// ---- scalars ----

// [0, 2*pi) with values within kLoopSnap of 2*pi (or rounding below 0) taken as 0.
SENSEPATH_LANES double Floor(double x) {
  // Truncation is one instruction on every x86-64; std::floor is a call without SSE4.1.
  if (!(std::abs(x) < 1e15)) return std::floor(x);
  const double k = static_cast<double>(static_cast<int64_t>(x));
  return k - static_cast<double>(k > x);  // branch-free: the sign of x is unpredictable
}

SENSEPATH_LANES double Mod2Pi(double a) {
  constexpr double kInvTwoPi = 1.0 / kTwoPi;
  double r = a - kTwoPi * Floor(a * kInvTwoPi);
  if (r >= kTwoPi - kLoopSnap || r < 0.0) r = 0.0;
  return r;
}

// ---- vectors ----

typedef double V2 __attribute__((vector_size(16)));
#if defined(__AVX__)
typedef double V4 __attribute__((vector_size(32)));  // only where AVX is on (no ABI change)
#endif

template <class V>
constexpr int kLanes = static_cast<int>(sizeof(V) / sizeof(double));

// The lane mask type of V (-1 true, 0 false), as its comparisons return it.
template <class V>
using Mask = decltype(V{} < V{});

// The vector {f(0), f(1), ...}, built in registers (writing lanes one by one goes through
// memory and stalls the load that follows).
template <class V, class F>
SENSEPATH_LANES V Lanewise(F f) {
  if constexpr (kLanes<V> == 2) {
    return V{f(0), f(1)};
  } else {
    static_assert(kLanes<V> == 4);
    return V{f(0), f(1), f(2), f(3)};
  }
}
template <class V>
SENSEPATH_LANES V Splat(double a) {
  return Lanewise<V>([a](int) { return a; });
}
template <class V>
SENSEPATH_LANES bool Any(Mask<V> m) {
  if constexpr (kLanes<V> == 2) {
    return (m[0] | m[1]) != 0;
  } else {
    return ((m[0] | m[1]) | (m[2] | m[3])) != 0;
  }
}
template <class V>
SENSEPATH_LANES V Abs(V x) {
  return x < 0.0 ? -x : x;
}
// Square root per lane, of max(x, 0) (callers clamp rounding below zero), by the vector
// instruction where the ISA has it.
SENSEPATH_LANES V2 Sqrt(V2 x) {
  x = x > 0.0 ? x : 0.0;
#if defined(__SSE2__)
  return _mm_sqrt_pd(x);
#else
  return V2{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}
#if defined(__AVX__)
SENSEPATH_LANES V4 Sqrt(V4 x) {
  x = x > 0.0 ? x : 0.0;
  return _mm256_sqrt_pd(x);
}
#endif

// Mod2Pi per lane. The floor is the round-to-nearest of adding 1.5 * 2^52, exact below 2^50;
// larger lanes (headings of 1e15 rad) take the scalar path.
SENSEPATH_LANES V2 Mod2Pi(V2 a) { return V2{Mod2Pi(a[0]), Mod2Pi(a[1])}; }
template <class V>
SENSEPATH_LANES V Mod2Pi(V a) {
  constexpr double kInvTwoPi = 1.0 / kTwoPi, kShift = 6755399441055744.0;
  const V t = a * kInvTwoPi;
  if (Any<V>(Abs(t) >= 0x1p50)) return Lanewise<V>([&a](int i) { return Mod2Pi(a[i]); });
  const V nearest = (t + kShift) - kShift;
  const V floor = nearest > t ? nearest - 1.0 : nearest;
  const V r = a - kTwoPi * floor;
  return (r >= kTwoPi - kLoopSnap) | (r < 0.0) ? 0.0 : r;
}

// True (per lane) when direction v lies on the counter-clockwise arc from unit u to unit w whose
// angle is m in [0, 2*pi). Then a turn-straight-turn of the same turn sense turns m in total;
// otherwise it turns m + 2*pi. On the boundary (within kArcSlack) the answer is "inside", the
// smaller.
template <class V>
SENSEPATH_LANES Mask<V> InCcwArc(V ux, V uy, V wx, V wy, V vx, V vy, V m) {
  const Mask<V> after_u = ux * vy - uy * vx >= -kArcSlack;
  const Mask<V> before_w = vx * wy - vy * wx >= -kArcSlack;
  // An arc of at most pi: both half-planes, and not the opposite direction (m near 0).
  const Mask<V> ahead = vx * (ux + wx) + vy * (uy + wy) >= -kArcSlack;
  const Mask<V> small = m <= kPi;
  return (small & after_u & before_w & ahead) | (~small & (after_u | before_w));
}

// atan2(y, x) in (-pi, pi] per lane to within about 1 ulp, without libm's call and branches:
// the ratio t = min/max of |x|, |y| is reduced by the nearest c = k/16 with
// atan(t) = atan(c) + atan((t - c) / (1 + t c)), done as one division of the unreduced
// numbers; |u| <= 1/32, so Taylor terms to u^11 leave a truncation below 1e-19 relative.
// Lanes with (x, y) = 0 or non-finite give garbage, never undefined behaviour (the index is
// clamped); callers mask them.
template <class V>
SENSEPATH_LANES V Atan2(V y, V x) {
  static constexpr double kAtanK16[17] = {
      0.0, 0.06241880999595735, 0.12435499454676144, 0.18534794999569476, 0.24497866312686414,
      0.30288486837497142, 0.35877067027057225, 0.41241044159738732, 0.46364760900080609,
      0.51238946031073773, 0.55859931534356244, 0.60228734613496415, 0.64350110879328437,
      0.68231655487474807, 0.71882999962162453, 0.75315128096219441, 0.78539816339744828};
  const V ax = Abs(x), ay = Abs(y);
  const Mask<V> steep = ay > ax;
  const V num = steep ? ax : ay, den = steep ? ay : ax;
  const V t = num / den * 16.0 + 0.5;
  auto index = [&t](int i) { return t[i] >= 0.0 && t[i] < 17.0 ? static_cast<int>(t[i]) : 0; };
  const V c = Lanewise<V>([&](int i) { return index(i) * (1.0 / 16.0); });
  const V table = Lanewise<V>([&](int i) { return kAtanK16[index(i)]; });
  const V u = (num - c * den) / (den + c * num);
  const V u2 = u * u;
  V r = table + (u + u * u2 * (-1.0 / 3 + u2 * (1.0 / 5 + u2 * (-1.0 / 7 + u2 * (1.0 / 9 +
                                                                             u2 * (-1.0 / 11))))));
  r = steep ? 0.5 * kPi - r : r;
  r = x < 0.0 ? kPi - r : r;
  return y < 0.0 ? -r : r;
}

// The half of the angle of z = (zc, zs), |z| = norm, as an unnormalised vector whose angle is
// in [0, pi) (the angle of z taken in [0, 2*pi), snapped as Mod2Pi). Half-angle identities:
// tan(a/2) = zs / (|z| + zc) = (|z| - zc) / zs; each is used where it is well conditioned.
template <class V>
SENSEPATH_LANES void HalfAngle(V zc, V zs, V norm, V& hx, V& hy) {
  const Mask<V> right = zc >= 0.0, upper = zs >= -kLoopSnap * norm;
  hx = right ? (upper ? norm + zc : -(norm + zc)) : zs;
  hy = right ? (upper ? (zs > 0.0 ? zs : 0.0) : -zs) : norm - zc;
}

// A lower bound on the angle of z = (zc, zs) in [0, 2*pi) (snapped as Mod2Pi), times |z| = norm,
// with no inverse trigonometry and no division: for x = zc / norm, acos(x) >= (pi/2)(1 - x) on
// [0, 1] (concave, above its chord) and acos(x) >= pi/2 - x on [-1, 0] (convex, above its
// tangent); an angle past pi is at least pi.
template <class V>
SENSEPATH_LANES V ScaledAngleLowerBound(V zc, V zs, V norm) {
  const V chord = 0.5 * kPi * (norm - zc), tangent = 0.5 * kPi * norm - zc;
  const V upper = zc >= 0.0 ? chord : tangent;
  return zs >= -kLoopSnap * norm ? upper : kPi * norm;
}

// ---- the words ----

// The geometry shared by every word, in units of rho, in the world frame (the thesis's
// rotation into the start frame, §1.2.2, is not needed: every formula is invariant).
template <class V>
struct FrameV {
  V X, Y;  // goal minus start, over rho
  V c0, s0, c1, s1;
  V h0, h1;  // headings, any value (only differences are used)
};

// LSL (sg = +1) or RSR (sg = -1): the two turns sum to the heading change m (or m + 2*pi when
// the straight is not between the headings), so only a square root is needed. Left centre of a
// pose is pos + (-s, c), right centre pos + (s, -c); vx, vy (length l) join the end circles,
// summed in the order of dubins_path.cc's Centres*, so that the rounding is Segments()' own.
template <class V>
SENSEPATH_LANES V SameSideLength(const FrameV<V>& f, V sg, V m, V& vx, V& vy, V& l, V& l2) {
  vx = (f.X - sg * f.s1) + sg * f.s0;
  vy = (f.Y + sg * f.c1) - sg * f.c0;
  l2 = vx * vx + vy * vy;
  l = Sqrt(l2);
  // LSL turns from the start heading u to the goal's w; RSR from the goal's to the start's.
  const Mask<V> left = sg > 0.0;
  const V ux = left ? f.c0 : f.c1, uy = left ? f.s0 : f.s1;
  const V wx = left ? f.c1 : f.c0, wy = left ? f.s1 : f.s0;
  const Mask<V> inside = InCcwArc(ux, uy, wx, wy, vx, vy, m);
  return l + m + (inside ? 0.0 : kTwoPi);
}

// LSR (sg = +1) or RSL (sg = -1), +infinity where the word cannot beat `best`. LSR:
// V = e (p - 2i) with e the straight's direction, t from the start heading to e and q from the
// goal heading to e; RSL: V = e (p + 2i), both turns measured from e. `min_turn` is a lower
// bound on t + q from the heading change alone (t - q is the heading change). The turns are
// bounded without inverse trigonometry first; t + q takes one atan2: the two half angles
// multiplied as complex numbers, their sum in [0, 2*pi). With best = +infinity and
// min_turn = 0 every feasible lane is computed.
template <class V>
SENSEPATH_LANES V MixedLength(const FrameV<V>& f, V sg, double min_turn, double best) {
  const V vx = (f.X + sg * f.s1) + sg * f.s0, vy = (f.Y - sg * f.c1) - sg * f.c0;
  const V l2 = vx * vx + vy * vy;
  // Infeasible, or p + min_turn >= best already (tested on squares, before the square root).
  const double slack = best - min_turn;
  const Mask<V> candidate = (l2 >= 4.0) & (l2 - 4.0 < slack * slack);
  if (!(slack > 0.0) || !Any<V>(candidate)) return Splat<V>(kInf);
  const V p = Sqrt(l2 - 4.0);
  const V ex = vx * p - 2.0 * sg * vy, ey = 2.0 * sg * vx + vy * p;
  // |e| = |V| |p -+ 2i| = |V|^2
  V tc = f.c0 * ex + f.s0 * ey, ts = sg * (f.c0 * ey - f.s0 * ex);
  V qc = f.c1 * ex + f.s1 * ey, qs = sg * (f.c1 * ey - f.s1 * ex);
  const V room = best - p;
  const Mask<V> may = candidate & (room > min_turn) &
                      (ScaledAngleLowerBound(tc, ts, l2) + ScaledAngleLowerBound(qc, qs, l2) <
                       room * l2);
  if (!Any<V>(may)) return Splat<V>(kInf);
  // Lanes that cannot win get angle 0 inputs, so the atan2 sees no zero vector.
  const V norm = may ? l2 : 1.0;
  tc = may ? tc : 1.0;
  ts = may ? ts : 0.0;
  qc = may ? qc : 1.0;
  qs = may ? qs : 0.0;
  V ax, ay, bx, by;
  HalfAngle(tc, ts, norm, ax, ay);
  HalfAngle(qc, qs, norm, bx, by);
  V half = Atan2(ax * by + ay * bx, ax * bx - ay * by);
  half = half < 0.0 ? half + kTwoPi : half;
  return may ? p + 2.0 * half : kInf;
}

// RLR (sg = +1, vx, vy of the right circles) or LRL (sg = -1, the left circles), +infinity where
// the word cannot beat `best` or the end circles are over 4 rho apart. V (length l) joins the
// end circles; the middle circle's angle mu has cos(mu) = x = 1 - l^2/8, sin(mu/2) = sh = l/4,
// and the middle arc is p = 2*pi - mu (Dubins: in a shortest CCC path it exceeds pi). First a
// bound with no inverse trigonometry: with y + y^3/6 <= asin(y) <= y + (pi/2 - 1) y^3 on
// [0, 1], p lies in [p_lo, p_hi], and the end arcs turn at least the heading change left over.
// Then t + q is `turn` or turn + 2*pi, by whether the first arc t is at most `turn`, decided with
// no atan2 of t: RLR's t is the angle of (u / V) e(p/2), LRL's of (V / u) e(p/2),
// e(p/2) = (-cos(mu/2), sin(mu/2)); `turn` is the angle of (u / w) e(p) (RLR) or (w / u) e(p)
// (LRL), e(p) = (x, -sin(mu)): an arc test.
template <class V>
SENSEPATH_LANES V CccLength(const FrameV<V>& f, V sg, V vx, V vy, V l, V l2, double best) {
  const Mask<V> near = l2 <= 16.0;
  if (!Any<V>(near)) return Splat<V>(kInf);
  const V dh = sg * (f.h0 - f.h1);  // t + q is congruent to dh + p modulo 2*pi
  const V y = 0.25 * l, y3 = y * y * y;
  const V p_lo = kTwoPi - 2.0 * (y + (0.5 * kPi - 1.0) * y3);
  const V p_hi = kTwoPi - 2.0 * (y + y3 / 6.0);
  const V a = Mod2Pi(dh + p_lo);
  const V bound = p_lo + (a + (p_hi - p_lo) < kTwoPi ? a : 0.0);
  const Mask<V> may = near & (bound < best);
  if (!Any<V>(may)) return Splat<V>(kInf);
  const V sh = y, ch = Sqrt(1.0 - sh * sh);
  const V x = 1.0 - l2 / 8.0 > -1.0 ? 1.0 - l2 / 8.0 : -1.0;
  const V p = kTwoPi - 2.0 * Atan2(sh, ch);  // mu = 2 asin(l/4)
  const V turn = Mod2Pi(dh + p);             // t + q, or t + q - 2*pi
  const V sm = 2.0 * sh * ch;
  // z0 = u / V (RLR) or V / u (LRL); a0 = u / w (RLR) or w / u (LRL).
  const V z0x = vx * f.c0 + vy * f.s0, z0y = sg * (vx * f.s0 - vy * f.c0);
  const V a0x = f.c0 * f.c1 + f.s0 * f.s1;
  const V a0y = sg * (f.c1 * f.s0 - f.s1 * f.c0);
  const V zx = -z0x * ch - z0y * sh, zy = z0x * sh - z0y * ch;  // z0 * (-ch, sh)
  const V wx = a0x * x + a0y * sm, wy = a0y * x - a0x * sm;      // a0 * (x, -sm)
  const Mask<V> within = InCcwArc(Splat<V>(1.0), Splat<V>(0.0), wx, wy, zx, zy, turn);
  return may ? p + turn + (within ? 0.0 : kTwoPi) : kInf;
}

// ---- sin and cos ----

// The polynomials of SinCos (dubins_path.cc) on [-pi/4, pi/4], for a double or a vector: Taylor
// terms to r^15 and r^16 (the first omitted, r^17/17! and r^18/18!, are below half an ulp).
template <class T>
SENSEPATH_LANES void SinCosPolynomials(T r, T& sr, T& cr) {
  const T r2 = r * r;
  sr = r + r * r2 *
               (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
               r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0)))))));
  cr = 1.0 - 0.5 * r2 +
       r2 * r2 *
           (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800 +
           r2 * (1.0 / 479001600.0 + r2 * (-1.0 / 87178291200.0 + r2 * (1.0 / 20922789888000.0)))))));
}

// Cody-Waite reduction by pi/2 in two parts: the first 33 bits of pi/2 times the quadrant are
// exact for |x| < 1e5; kd is the quadrant rounded to nearest (by adding 1.5 * 2^52).
constexpr double kTwoOverPi = 0.63661977236758134308;
constexpr double kPio2Hi = 1.57079632673412561417e+00;  // pi/2 to 33 bits
constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
constexpr double kRoundShift = 6755399441055744.0;      // 1.5 * 2^52

}  // namespace
}  // namespace sensepath::dubins
