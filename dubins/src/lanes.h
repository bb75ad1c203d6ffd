#pragma once
// The Dubins kernel of dubins_path.h, private to dubins/src. Written once over SIMD vectors of
// doubles (GCC's vector extension), so that it serves two layouts:
//   * one pose pair at a time (DubinsShortestLength), with the six words in mirror pairs
//     (LSL/RSR, LSR/RSL, RLR/LRL) whose formulas differ only in signs, one word per lane of a
//     two-double vector: a pair of words costs about one word's latency, and the three pairs,
//     independent of each other, overlap;
//   * many pairs at a time (DubinsShortestLengths), four pairs per AVX2 vector, one word per
//     call.
// `sg` is the word's sign: +1 for the first word of a mirror pair, -1 for the second. The
// lengths (the fast kernels) and the segments (Segments() in dubins_path.cc) are built from the
// same geometry functions below, so that they take the same decision at every boundary; both
// kernels do the same operations per word in the same order (and the files are built without
// fused multiply-add contraction), so they give the same bits.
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

// ---- the tolerances of the boundary decisions ----
//
// Every word is a turn, a straight or turn and a turn; at the edge of its existence a piece is
// zero, two circles are tangent, a direction lies on the end of an arc. The inputs carry
// rounding (positions over rho, heading differences, sines and cosines), so each such decision
// is taken with a tolerance at the level of that rounding and resolved to the shorter side: an
// arc that comes out just below zero is kept as the small negative it is (so the length stays
// exact to first order), never taken as a full turn; circles that overlap by rounding are
// tangent. The Dubins length is lower semicontinuous in the poses (a limit of paths is a path),
// so the boundary's value is the shorter one. The tolerances hold for coordinates within about
// 1000 rho of the origin.
//
// An angle (a heading change, a turn) is known to kAngleRound rad.
constexpr double kAngleRound = 1e-9;
// A point, the end of the straight of LSL or RSR, is known to kArcSlack rho.
constexpr double kArcSlack = 1e-10;
// A squared distance between turn centres (rho^2) is known to FrameV::tangent, the rounding
// of the centres (positions over rho, sines and cosines) carried into it: circles closer to
// tangency than that are tangent. Near tangency the lengths that follow from the square root
// of the difference from 4 or 16 (the straight of LSR/RSL, the middle arc of RLR/LRL) are
// known only to its square root, and so are the end arcs that depend on them: their window is
// tangent / (d + sqrt(tangent)) rad, d the square-root quantity, on top of kAngleRound.
//
// ---- scalars ----

// Truncation is one instruction on every x86-64; std::floor is a call without SSE4.1.
SENSEPATH_LANES double Floor(double x) {
  if (!(std::abs(x) < 1e15)) return std::floor(x);
  const double k = static_cast<double>(static_cast<int64_t>(x));
  return k - static_cast<double>(k > x);  // branch-free: the sign of x is unpredictable
}

// [0, 2*pi), with values within kAngleRound of 2*pi (or rounding below 0) taken as 0.
SENSEPATH_LANES double Mod2Pi(double a) {
  constexpr double kInvTwoPi = 1.0 / kTwoPi;
  double r = a - kTwoPi * Floor(a * kInvTwoPi);
  if (r >= kTwoPi - kAngleRound || r < 0.0) r = 0.0;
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
// Whether any lane of a mask is set (the sign bits, in one instruction where the ISA has it).
template <class V>
SENSEPATH_LANES bool Any(Mask<V> m) {
  if constexpr (kLanes<V> == 2) {
#if defined(__SSE2__)
    return _mm_movemask_pd(__builtin_bit_cast(__m128d, m)) != 0;
#else
    return (m[0] | m[1]) != 0;
#endif
  } else {
#if defined(__AVX__)
    return _mm256_movemask_pd(__builtin_bit_cast(__m256d, m)) != 0;
#else
    return ((m[0] | m[1]) | (m[2] | m[3])) != 0;
#endif
  }
}
template <class V>
SENSEPATH_LANES V Abs(V x) {
  return x < 0.0 ? -x : x;
}
template <class V>
SENSEPATH_LANES V Min(V a, V b) {
  return a < b ? a : b;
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
template <class V>
SENSEPATH_LANES V Mod2Pi(V a) {
  constexpr double kInvTwoPi = 1.0 / kTwoPi, kShift = 6755399441055744.0;
  const V t = a * kInvTwoPi;
  if (Any<V>(Abs(t) >= 0x1p50)) return Lanewise<V>([&a](int i) { return Mod2Pi(a[i]); });
  const V nearest = (t + kShift) - kShift;
  const V floor = nearest > t ? nearest - 1.0 : nearest;
  const V r = a - kTwoPi * floor;
  return (r >= kTwoPi - kAngleRound) | (r < 0.0) ? 0.0 : r;
}

// True (per lane) when direction v lies on the counter-clockwise arc from unit u to unit w whose
// angle is m (in [0, 2*pi), or a little below 0). On the boundary (v within `slack` of the
// sector, in the unit of |v|) the answer is "inside", the shorter.
template <class V>
SENSEPATH_LANES Mask<V> InCcwArc(V ux, V uy, V wx, V wy, V vx, V vy, V m, V slack) {
  const Mask<V> after_u = ux * vy - uy * vx >= -slack;
  const Mask<V> before_w = vx * wy - vy * wx >= -slack;
  // An arc of at most pi: both half-planes, and not the opposite direction (m near 0); |u + w|
  // is up to 2.
  const Mask<V> ahead = vx * (ux + wx) + vy * (uy + wy) >= -2.0 * slack;
  const Mask<V> small = m <= kPi;
  return (small & after_u & before_w & ahead) | (~small & (after_u | before_w));
}

#if defined(__AVX2__)
// trunc(t) per lane as a double (t in [0, 17), clamped by the caller) and table[trunc(t)]: one
// conversion and one gather for the four lanes.
SENSEPATH_LANES void TableLookup(V4 t, const double* table, V4& k, V4& value) {
  const __m128i i = _mm256_cvttpd_epi32(__builtin_bit_cast(__m256d, t));
  k = __builtin_bit_cast(V4, _mm256_cvtepi32_pd(i));
  const __m256d all = _mm256_castsi256_pd(_mm256_set1_epi64x(-1));
  value = __builtin_bit_cast(V4, _mm256_mask_i32gather_pd(_mm256_setzero_pd(), table, i, all, 8));
}
#endif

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
  // The nearest k/16 to num/den (0 for a NaN lane): two lanes by scalar conversions, four by
  // one vector conversion and a gather (the faster on each; the same k).
  V t = num / den * 16.0 + 0.5;
  V c, table;
#if defined(__AVX2__)
  if constexpr (kLanes<V> == 4) {
    t = t > 0.0 ? t : 0.0;
    t = t < 16.5 ? t : 16.5;
    TableLookup(t, kAtanK16, c, table);
    c *= 1.0 / 16.0;
  } else
#endif
  {
    auto index = [&t](int i) { return t[i] >= 0.0 && t[i] < 17.0 ? static_cast<int>(t[i]) : 0; };
    c = Lanewise<V>([&](int i) { return index(i) * (1.0 / 16.0); });
    table = Lanewise<V>([&](int i) { return kAtanK16[index(i)]; });
  }
  const V u = (num - c * den) / (den + c * num);
  // The odd Taylor series to u^11, its inner polynomial in u^2 evaluated by Estrin's scheme
  // (a short dependency chain).
  const V u2 = u * u, u4 = u2 * u2;
  const V inner = ((-1.0 / 3 + u2 * (1.0 / 5)) + u4 * (-1.0 / 7 + u2 * (1.0 / 9))) +
                  (u4 * u4) * (-1.0 / 11);
  V r = table + (u + (u * u2) * inner);
  r = steep ? 0.5 * kPi - r : r;
  r = x < 0.0 ? kPi - r : r;
  return y < 0.0 ? -r : r;
}

// ---- sin and cos ----

// The polynomials of SinCos on [-pi/4, pi/4], for a double or a vector: Taylor terms to r^15
// and r^16 (the first omitted, r^17/17! and r^18/18!, are below half an ulp), the inner
// polynomials in r^2 evaluated by Estrin's scheme (a short dependency chain: every length
// waits on these).
template <class T>
SENSEPATH_LANES void SinCosPolynomials(T r, T& sr, T& cr) {
  const T r2 = r * r, r4 = r2 * r2, r8 = r4 * r4;
  const T ps = ((-1.0 / 6 + r2 * (1.0 / 120)) + r4 * (-1.0 / 5040 + r2 * (1.0 / 362880))) +
               r8 * ((-1.0 / 39916800 + r2 * (1.0 / 6227020800.0)) + r4 * (-1.0 / 1307674368000.0));
  const T pc = ((1.0 / 24 + r2 * (-1.0 / 720)) + r4 * (1.0 / 40320 + r2 * (-1.0 / 3628800))) +
               r8 * ((1.0 / 479001600.0 + r2 * (-1.0 / 87178291200.0)) + r4 * (1.0 / 20922789888000.0));
  sr = r + (r * r2) * ps;
  cr = (1.0 - 0.5 * r2) + r4 * pc;
}

// Cody-Waite reduction by pi/2 in two parts: the first 33 bits of pi/2 times the quadrant are
// exact for |x| < 1e5; kd is the quadrant rounded to nearest (by adding 1.5 * 2^52).
constexpr double kTwoOverPi = 0.63661977236758134308;
constexpr double kPio2Hi = 1.57079632673412561417e+00;  // pi/2 to 33 bits
constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
constexpr double kRoundShift = 6755399441055744.0;      // 1.5 * 2^52

// sin and cos per lane, within 2 ulp of libm for |x| < 1e5 and several times faster: the
// quadrant q is read from the low bits of the rounding sum, and picks and signs the two per
// lane with no branch. Lanes past 1e5 rad (where the two-part reduction loses bits) take libm.
template <class V>
SENSEPATH_LANES void SinCos(V x, V& s, V& c) {
  if (Any<V>(!(Abs(x) < 1e5))) {
    s = Lanewise<V>([&x](int i) { return std::sin(x[i]); });
    c = Lanewise<V>([&x](int i) { return std::cos(x[i]); });
    return;
  }
  const V shifted = x * kTwoOverPi + kRoundShift;
  const V kd = shifted - kRoundShift;
  // The rounded quadrant q is in the low bits of the rounding sum: odd quadrants swap sine
  // and cosine, quadrants 2 and 3 negate the sine, 1 and 2 the cosine. Integer lane
  // operations only (and, subtract, shift: SSE2 has no 64-bit compare).
  const Mask<V> q = __builtin_bit_cast(Mask<V>, shifted);
  const V r = (x - kd * kPio2Hi) - kd * kPio2Lo;
  V sr, cr;
  SinCosPolynomials(r, sr, cr);
  const Mask<V> odd = Mask<V>{} - (q & 1);  // all ones in odd quadrants
  const Mask<V> bs = __builtin_bit_cast(Mask<V>, sr), bc = __builtin_bit_cast(Mask<V>, cr);
  const Mask<V> s0 = (bc & odd) | (bs & ~odd), c0 = (bs & odd) | (bc & ~odd);
  s = __builtin_bit_cast(V, s0 ^ ((q & 2) << 62));
  c = __builtin_bit_cast(V, c0 ^ (((q + 1) & 2) << 62));
}

// ---- the words ----

// The geometry shared by every word, in units of rho, in the world frame (the thesis's
// rotation into the start frame, §1.2.2, is not needed: every formula is invariant).
template <class V>
struct FrameV {
  V X, Y;  // goal minus start, over rho
  V c0, s0, c1, s1;
  V tangent, tangent_sqrt;  // the rounding of a squared centre distance, and its square root
};

// The rounding of a squared distance between turn centres, from the pair's scale S (the sum of
// the magnitudes of the four coordinates, over rho), with u = 2^-53: a centre coordinate (a
// difference of positions over rho, plus a sine and a cosine) is rounded by at most
// u (5 S + 12), so the square of a distance l <= 4 by 2 l times two of them plus 3 u l^2,
// at most 40 u (S + 4).
template <class V>
SENSEPATH_LANES void SetTangent(FrameV<V>& f, V scale) {
  f.tangent = 40.0 * 0x1p-53 * (scale + 4.0);
  f.tangent_sqrt = Sqrt(f.tangent);
}

// LSL (sg = +1) or RSR (sg = -1): V = (vx, vy), |V| = l, joins the end circles (left centre of a
// pose is pos + (-s, c), right centre pos + (s, -c)); the straight is V itself. The two turns
// sum to the heading change m (LSL: counter-clockwise from the start heading to the goal's;
// RSR: clockwise) when V lies on the arc between the headings, else to m + 2*pi: only a square
// root is needed. When |V| is below kArcSlack every direction is on the arc.
template <class V>
struct SameSideGeometry {
  V vx, vy, l2, l;
  Mask<V> inside;  // the straight lies between the headings: t + q = m
};
template <class V>
SENSEPATH_LANES SameSideGeometry<V> SameSide(const FrameV<V>& f, V sg, V m) {
  SameSideGeometry<V> g;
  g.vx = (f.X - sg * f.s1) + sg * f.s0;
  g.vy = (f.Y + sg * f.c1) - sg * f.c0;
  g.l2 = g.vx * g.vx + g.vy * g.vy;
  g.l = Sqrt(g.l2);
  // LSL turns from the start heading u to the goal's w; RSR from the goal's to the start's.
  const Mask<V> left = sg > 0.0;
  const V ux = left ? f.c0 : f.c1, uy = left ? f.s0 : f.s1;
  const V wx = left ? f.c1 : f.c0, wy = left ? f.s1 : f.s0;
  g.inside = InCcwArc(ux, uy, wx, wy, g.vx, g.vy, m, Splat<V>(kArcSlack));
  return g;
}
template <class V>
SENSEPATH_LANES V SameSideLength(const SameSideGeometry<V>& g, V m) {
  return g.l + m + (g.inside ? 0.0 : kTwoPi);
}

// LSR (sg = +1) or RSL (sg = -1): V joins the start's and the goal's end circles of opposite
// sides; V = e (p - 2i) for LSR, e (p + 2i) for RSL, e the straight's unit direction, so
// p = sqrt(|V|^2 - 4) (circles that overlap by rounding are tangent: p = 0). The first turn t
// (from the start heading u to e) is the angle of z = (tc, ts), |z| = |V|^2; the last turn q
// (from e to the goal heading w) follows from t - q = m, the heading change in the sense of t
// (the counter-clockwise one for LSR, the clockwise one for RSL). Both are taken in
// [-window, 2*pi - window), the window wn / wd rad (p near 0 knows e's direction only to the
// square root of the rounding).
template <class V>
struct MixedCentres {
  V vx, vy, d2;  // d2 = |V|^2 - 4
};
template <class V>
SENSEPATH_LANES MixedCentres<V> MixedCircles(const FrameV<V>& f, V sg) {
  MixedCentres<V> g;
  g.vx = (f.X + sg * f.s1) + sg * f.s0;
  g.vy = (f.Y - sg * f.c1) - sg * f.c0;
  g.d2 = (g.vx * g.vx + g.vy * g.vy) - 4.0;
  return g;
}
template <class V>
SENSEPATH_LANES Mask<V> MixedFeasible(const FrameV<V>& f, const MixedCentres<V>& g) {
  return g.d2 >= -f.tangent;
}
template <class V>
struct MixedTurn {
  V tc, ts;  // the first turn's angle, as a vector
  V wn, wd;  // the end arcs' window, wn / wd rad
};
template <class V>
SENSEPATH_LANES MixedTurn<V> MixedFirstTurn(const FrameV<V>& f, V sg, const MixedCentres<V>& g,
                                            V p) {
  MixedTurn<V> a;
  // e |V|^2 = V (p +- 2i).
  const V ex = g.vx * p - 2.0 * sg * g.vy, ey = 2.0 * sg * g.vx + g.vy * p;
  a.tc = f.c0 * ex + f.s0 * ey;
  a.ts = sg * (f.c0 * ey - f.s0 * ex);
  // e turns by d(atan(p/2)) = dp/2 per unit of p: an error dp from rounding turns it by dp/2,
  // and dp is about tangent / (2 p), at most the square root of tangent.
  a.wd = p + f.tangent_sqrt;
  a.wn = kAngleRound * a.wd + f.tangent;
  return a;
}
// The end turns from the first turn's angle t_raw = atan2(ts, tc) in (-pi, pi]: t and q in
// [-window, 2*pi - window) (a turn a little below zero stays a small negative).
template <class V>
SENSEPATH_LANES void MixedTurns(const MixedTurn<V>& a, V t_raw, V m, V& t, V& q) {
  t = t_raw * a.wd < -a.wn ? t_raw + kTwoPi : t_raw;
  q = t - m;
  q = q * a.wd < -a.wn ? q + kTwoPi : q;
}

// The length of LSR / RSL, +infinity where the word does not exist. One atan2.
template <class V>
SENSEPATH_LANES V MixedLength(const FrameV<V>& f, V sg, V m) {
  const MixedCentres<V> g = MixedCircles(f, sg);
  const Mask<V> feasible = MixedFeasible(f, g);
  if (!Any<V>(feasible)) return Splat<V>(kInf);
  const V p = Sqrt(g.d2);
  MixedTurn<V> a = MixedFirstTurn(f, sg, g, p);
  // Lanes that do not exist get angle 0 inputs, so the atan2 sees no zero vector.
  a.tc = feasible ? a.tc : 1.0;
  a.ts = feasible ? a.ts : 0.0;
  V t, q;
  MixedTurns(a, Atan2(a.ts, a.tc), m, t, q);
  // End arcs that sum a little below zero are both zero (as Segments() makes them).
  const V ends = t + q;
  return feasible ? p + (ends > 0.0 ? ends : 0.0) : kInf;
}

// RLR (sg = +1, V = (vx, vy) of the right circles) or LRL (sg = -1, the left circles): the
// middle circle touches both end circles, a triangle of sides 2, 2, |V| = l (feasible while
// l <= 4, tangent circles included). Its angle mu at the middle centre has cos(mu) = x =
// 1 - l^2/8, sin(mu/2) = sh = l/4, cos(mu/2) = ch, and the middle arc is p = 2*pi - mu (Dubins:
// in a shortest CCC path it exceeds pi). The end arcs sum to `turn` (the heading change m of the
// end arcs' sense plus p, in [-window, 2*pi - window)) or turn + 2*pi, by whether the first arc
// t is at most `turn`, decided with no atan2 of t: RLR's t is the angle of z = (u / V) e(p/2),
// LRL's of (V / u) e(p/2), e(p/2) = (-ch, sh); `turn` is the angle of w = (u / w) e(p) (RLR)
// or (w / u) e(p) (LRL), e(p) = (x, -sin(mu)): an arc test. |z| = l wd, |w| = 1.
template <class V>
struct CccArcs {
  V p, turn, zx, zy, wx, wy;
  Mask<V> within;  // t <= turn: t + q = turn
};
template <class V>
SENSEPATH_LANES Mask<V> CccFeasible(const FrameV<V>& f, V l2) {
  return l2 <= 16.0 + f.tangent;
}
template <class V>
SENSEPATH_LANES CccArcs<V> Ccc(const FrameV<V>& f, V sg, V vx, V vy, V l, V l2, V m) {
  CccArcs<V> a;
  const V sh = 0.25 * l, ch = Sqrt((16.0 - l2) * (1.0 / 16.0));
  const V x = 1.0 - l2 / 8.0 > -1.0 ? 1.0 - l2 / 8.0 : -1.0;
  a.p = kTwoPi - 2.0 * Atan2(sh, ch);  // mu = 2 asin(l/4)
  // mu = 2 asin(l/4) moves by about tangent / (16 ch) per rounding of l^2, at most by the
  // square root of tangent near l = 4; t moves by half of it, turn by all of it.
  // The window is wn / wd rad; the tests below are multiplied by wd (no division).
  const V wd = 4.0 * ch + f.tangent_sqrt, wn = kAngleRound * wd + f.tangent;
  const V s = m + a.p;  // in [pi, 4*pi)
  a.turn = (s - 2.0 * kTwoPi) * wd >= -wn ? s - 2.0 * kTwoPi : (s - kTwoPi) * wd >= -wn ? s - kTwoPi : s;
  const V sm = 2.0 * sh * ch;
  // z0 = u / V (RLR) or V / u (LRL); a0 = u / w (RLR) or w / u (LRL).
  const V z0x = vx * f.c0 + vy * f.s0, z0y = sg * (vx * f.s0 - vy * f.c0);
  const V a0x = f.c0 * f.c1 + f.s0 * f.s1;
  const V a0y = sg * (f.c1 * f.s0 - f.s1 * f.c0);
  a.zx = (-z0x * ch - z0y * sh) * wd;  // z0 * (-ch, sh), times wd for the arc test
  a.zy = (z0x * sh - z0y * ch) * wd;
  a.wx = a0x * x + a0y * sm;  // a0 * (x, -sm)
  a.wy = a0y * x - a0x * sm;
  a.within = InCcwArc(Splat<V>(1.0), Splat<V>(0.0), a.wx, a.wy, a.zx, a.zy, a.turn, wn * l);
  return a;
}

// The length of RLR / LRL, +infinity where the word does not exist.
template <class V>
SENSEPATH_LANES V CccLength(const FrameV<V>& f, V sg, V vx, V vy, V l, V l2, V m) {
  const Mask<V> near = CccFeasible(f, l2);
  if (!Any<V>(near)) return Splat<V>(kInf);
  const CccArcs<V> c = Ccc(f, sg, vx, vy, l, l2, m);
  // End arcs that sum a little below zero are both zero (as Segments() makes them).
  const V ends = c.within ? (c.turn > 0.0 ? c.turn : 0.0) : c.turn + kTwoPi;
  return near ? c.p + ends : kInf;
}

// ---- one pair: the kernel of DubinsShortestLength ----

// One pose pair in units of rho (both lanes alike), with the counter-clockwise heading change m
// in [0, 2*pi). The endpoints' cosines and sines are given.
struct PairFrame {
  FrameV<V2> v;
  double m;
};
SENSEPATH_LANES PairFrame MakePairFrame(double ax, double ay, double ac, double as, double ah,
                                        double bx, double by, double bc, double bs, double bh,
                                        double rho) {
  const double inv = 1.0 / rho;
  PairFrame f;
  f.v.X = Splat<V2>((bx - ax) * inv);
  f.v.Y = Splat<V2>((by - ay) * inv);
  f.v.c0 = Splat<V2>(ac);
  f.v.s0 = Splat<V2>(as);
  f.v.c1 = Splat<V2>(bc);
  f.v.s1 = Splat<V2>(bs);
  SetTangent(f.v, Splat<V2>(((std::abs(ax) + std::abs(ay)) + (std::abs(bx) + std::abs(by))) * inv));
  f.m = Mod2Pi(bh - ah);
  return f;
}

// The heading change of the clockwise sense, from the counter-clockwise one.
SENSEPATH_LANES double Clockwise(double m) { return m > 0.0 ? kTwoPi - m : 0.0; }

// The six words' normalised lengths (+infinity where a word does not exist), in mirror pairs:
// {LSL, RSR}, {LSR, RSL}, {RLR, LRL}. The three pairs are independent, so that their square
// roots and inverse tangents overlap.
SENSEPATH_LANES void PairWordLengths(const PairFrame& f, V2& same, V2& mixed, V2& ccc) {
  const V2 sg = {1.0, -1.0};
  const V2 m = {f.m, Clockwise(f.m)};
  const SameSideGeometry<V2> g = SameSide(f.v, sg, m);
  same = SameSideLength(g, m);
  mixed = MixedLength(f.v, sg, m);
  // RLR joins the right circles (RSR's lane), LRL the left ones.
  auto swap = [](V2 a) { return V2{a[1], a[0]}; };
  ccc = CccLength(f.v, sg, swap(g.vx), swap(g.vy), swap(g.l), swap(g.l2), swap(m));
}

// The shortest normalised length of one pair.
SENSEPATH_LANES double PairShortest(const PairFrame& f) {
  V2 same, mixed, ccc;
  PairWordLengths(f, same, mixed, ccc);
  const V2 best = Min(Min(same, mixed), ccc);
  return best[1] < best[0] ? best[1] : best[0];
}

// The shortest length from (ax, ay, ah) to (bx, by, bh): both headings' sine and cosine in one
// vector.
SENSEPATH_LANES double PairShortestLength(double ax, double ay, double ah, double bx, double by,
                                          double bh, double rho) {
  V2 s, c;
  SinCos(V2{ah, bh}, s, c);
  return rho * PairShortest(MakePairFrame(ax, ay, c[0], s[0], ah, bx, by, c[1], s[1], bh, rho));
}

}  // namespace
}  // namespace sensepath::dubins
