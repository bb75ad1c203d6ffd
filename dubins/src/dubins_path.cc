#include "sensepath/dubins/dubins_path.h"

#include <cmath>
#include <cstdint>
#include <limits>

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

// True when direction v lies on the counter-clockwise arc from unit u to unit w whose angle is
// m in [0, 2*pi). Then a turn-straight-turn of the same turn sense turns m in total; otherwise
// it turns m + 2*pi. On the boundary (within kArcSlack) the answer is "inside", the smaller.
inline bool InCcwArc(double ux, double uy, double wx, double wy, double vx, double vy, double m) {
  // Bitwise, not short-circuit: these outcomes are unpredictable and a branch would mispredict.
  const bool after_u = Cross(ux, uy, vx, vy) >= -kArcSlack;
  const bool before_w = Cross(vx, vy, wx, wy) >= -kArcSlack;
  // An arc of at most pi: both half-planes, and not the opposite direction (m near 0).
  const bool ahead = vx * (ux + wx) + vy * (uy + wy) >= -kArcSlack;
  const bool small = m <= kPi;
  return (small & after_u & before_w & ahead) | ((!small) & (after_u | before_w));
}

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

// The half of the angle of z = (zc, zs), |z| = norm, as an unnormalised vector whose angle is
// in [0, pi) (the angle of z taken in [0, 2*pi), snapped as Mod2Pi). Half-angle identities:
// tan(a/2) = zs / (|z| + zc) = (|z| - zc) / zs; each is used where it is well conditioned.
inline void HalfAngle(double zc, double zs, double norm, double& hx, double& hy) {
  if (zc >= 0.0) {
    if (zs >= -kLoopSnap * norm) {
      hx = norm + zc;
      hy = zs > 0.0 ? zs : 0.0;
    } else {
      hx = -(norm + zc);
      hy = -zs;
    }
  } else {
    hx = zs;
    hy = norm - zc;
  }
}

// A lower bound on the angle of z = (zc, zs) in [0, 2*pi) (snapped as Mod2Pi), times |z| = norm,
// with no inverse trigonometry and no division: for x = zc / norm, acos(x) >= (pi/2)(1 - x) on
// [0, 1] (concave, above its chord) and acos(x) >= pi/2 - x on [-1, 0] (convex, above its
// tangent); an angle past pi is at least pi.
inline double ScaledAngleLowerBound(double zc, double zs, double norm) {
  const double chord = 0.5 * kPi * (norm - zc), tangent = 0.5 * kPi * norm - zc;
  const double upper = zc >= 0.0 ? chord : tangent;
  return zs >= -kLoopSnap * norm ? upper : kPi * norm;
}

// t + q for a mixed CSC word with straight direction e (|e| = norm): t is the angle from a to e
// (sense sa) and q from b to e (sense sb), each in [0, 2*pi). One atan2 for both: the two half
// angles are multiplied as complex numbers, their sum is in [0, 2*pi).
inline double TurnSum(double zt_c, double zt_s, double zq_c, double zq_s, double norm) {
  double ax, ay, bx, by;
  HalfAngle(zt_c, zt_s, norm, ax, ay);
  HalfAngle(zq_c, zq_s, norm, bx, by);
  double half = std::atan2(ax * by + ay * bx, ax * bx - ay * by);
  if (half < 0.0) half += kTwoPi;
  return 2.0 * half;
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

// A mixed CSC word (LSR or RSL) before its one atan2: the straight p, the direction e of the
// straight and the two vectors whose angles are the turns, and a lower bound on its length.
struct Mixed {
  bool candidate = false;
  double p = 0.0, norm = 0.0;
  double tc = 0.0, ts = 0.0, qc = 0.0, qs = 0.0;
  double Length() const { return p + TurnSum(tc, ts, qc, qs, norm); }
  /// The cheap bounds say the word may still beat `best`.
  bool MayBeat(double best, double min_turn) const {
    const double room = best - p;
    return candidate & (room > min_turn) &
           (ScaledAngleLowerBound(tc, ts, norm) + ScaledAngleLowerBound(qc, qs, norm) < room * norm);
  }
};

// LSR: V = e (p - 2i); t from the start heading to e, q from the goal heading to e (both turns
// measured toward e). RSL: V = e (p + 2i); the turns measured from e. `min_turn` is a lower
// bound on t + q from the heading change alone (t - q is the heading change).
inline Mixed MakeMixed(const Frame& f, bool lsr, double min_turn, double best) {
  Mixed m;
  double vx, vy;
  if (lsr) {
    CentresLR(f, vx, vy);
  } else {
    CentresRL(f, vx, vy);
  }
  const double l2 = vx * vx + vy * vy;
  // Infeasible, or p + min_turn >= best already (tested on squares, before the square root).
  const double slack = best - min_turn;
  if (l2 < 4.0 || slack <= 0.0 || l2 - 4.0 >= slack * slack) return m;
  m.candidate = true;
  m.p = std::sqrt(l2 - 4.0);
  m.norm = l2;  // |e| = |V| |p +- 2i| = |V|^2
  double ex, ey;
  if (lsr) {
    ex = vx * m.p - 2.0 * vy;
    ey = 2.0 * vx + vy * m.p;
    m.tc = f.c0 * ex + f.s0 * ey;
    m.ts = Cross(f.c0, f.s0, ex, ey);
    m.qc = f.c1 * ex + f.s1 * ey;
    m.qs = Cross(f.c1, f.s1, ex, ey);
  } else {
    ex = vx * m.p + 2.0 * vy;
    ey = -2.0 * vx + vy * m.p;
    m.tc = f.c0 * ex + f.s0 * ey;
    m.ts = Cross(ex, ey, f.c0, f.s0);
    m.qc = f.c1 * ex + f.s1 * ey;
    m.qs = Cross(ex, ey, f.c1, f.s1);
  }
  return m;
}

// Lower bound on p + t + q of a CCC word with end-circle distance l <= 4, where t + q is
// congruent to `turn` + p modulo 2*pi (no inverse trigonometry; see Shortest()).
inline double CccBound(double l, double turn) {
  const double y = 0.25 * l, y3 = y * y * y;
  const double p_lo = kTwoPi - 2.0 * (y + (0.5 * kPi - 1.0) * y3);
  const double p_hi = kTwoPi - 2.0 * (y + y3 / 6.0);
  const double a = Mod2Pi(turn + p_lo);
  return p_lo + (a + (p_hi - p_lo) < kTwoPi ? a : 0.0);
}

// For a CCC word, whether its first arc t is at most `turn` (then t + q = turn, else
// turn + 2*pi), without the atan2 of t. With V the vector between the end circles (length l),
// cos(mu) = x = 1 - l^2/8 the middle circle's angle and p = 2*pi - mu: RLR's t is the angle of
// (u / V) e(p/2), LRL's of (V / u) e(p/2); e(p/2) = (-cos(mu/2), sin(mu/2)) with
// sin(mu/2) = l/4, and `turn` is the angle of (u / w) e(p) (RLR) or (w / u) e(p) (LRL),
// e(p) = (x, -sin(mu)). Both vectors come from products, the comparison is an arc test.
inline bool CccFirstArcWithin(double vx, double vy, double c0, double s0, double c1, double s1,
                              double l, double x, double turn, bool rlr) {
  const double sh = 0.25 * l, ch = std::sqrt(std::max(0.0, 1.0 - sh * sh));
  const double sm = 2.0 * sh * ch;
  // z0 = u / V (RLR) or V / u (LRL); a0 = u / w (RLR) or w / u (LRL).
  const double z0x = vx * c0 + vy * s0;
  const double z0y = rlr ? Cross(vx, vy, c0, s0) : Cross(c0, s0, vx, vy);
  const double a0x = c0 * c1 + s0 * s1;
  const double a0y = rlr ? Cross(c1, s1, c0, s0) : Cross(c0, s0, c1, s1);
  const double zx = -z0x * ch - z0y * sh, zy = z0y * -ch + z0x * sh;  // z0 * (-ch, sh)
  const double ax = a0x * x + a0y * sm, ay = a0y * x - a0x * sm;      // a0 * (x, -sm)
  return InCcwArc(1.0, 0.0, ax, ay, zx, zy, turn);
}

// The fast kernel: the shortest normalised length and its word. Words are bounded from below
// by cheap quantities first and their inverse trigonometry is computed only if they can win.
inline double Shortest(const Frame& f, Word* best_word) {
  double best;
  Word word;
  // Same-side CSC: the two turns sum to the heading change m (or m + 2*pi when the straight is
  // not between the headings), so only a square root is needed.
  const double m_left = Mod2Pi(f.h1 - f.h0);
  const double m_right = m_left > 0.0 ? kTwoPi - m_left : 0.0;  // Mod2Pi(h0 - h1)
  double llx, lly, rrx, rry;
  CentresLL(f, llx, lly);
  CentresRR(f, rrx, rry);
  const double ll2 = llx * llx + lly * lly, rr2 = rrx * rrx + rry * rry;
  const double ll = std::sqrt(ll2), rr = std::sqrt(rr2);
  {
    const double lsl = ll + m_left +
                       kTwoPi * static_cast<double>(!InCcwArc(f.c0, f.s0, f.c1, f.s1, llx, lly, m_left));
    const double rsr = rr + m_right +
                       kTwoPi * static_cast<double>(!InCcwArc(f.c1, f.s1, f.c0, f.s0, rrx, rry, m_right));
    best = rsr < lsl ? rsr : lsl;
    word = rsr < lsl ? Word::kRSR : Word::kLSL;
  }
  // Mixed CSC: each only if its bounds leave room.
  const double min_turn = std::min(m_left, m_right);
  const Mixed lsr = MakeMixed(f, true, min_turn, best);
  if (lsr.MayBeat(best, min_turn)) {
    const double len = lsr.Length();
    if (len < best) {
      best = len;
      word = Word::kLSR;
    }
  }
  const Mixed rsl = MakeMixed(f, false, min_turn, best);
  if (rsl.MayBeat(best, min_turn)) {
    const double len = rsl.Length();
    if (len < best) {
      best = len;
      word = Word::kRSL;
    }
  }
  // CCC: only when the end circles are within 4 rho (centre distance L). The middle arc is
  // p = 2*pi - 2 asin(L/4), and y + y^3/6 <= asin(y) <= y + (pi/2 - 1) y^3 on [0, 1] bounds it
  // without the inverse trigonometry; the end arcs turn at least the heading change left over.
  if (rr2 <= 16.0 && CccBound(rr, f.h0 - f.h1) < best) {
    const double x = std::max(-1.0, 1.0 - rr2 / 8.0);
    const double p = kTwoPi - std::acos(x);
    const double turn = Mod2Pi(f.h0 - f.h1 + p);  // t + q, or t + q - 2*pi
    if (p + turn < best) {
      const double len = p + turn + (CccFirstArcWithin(rrx, rry, f.c0, f.s0, f.c1, f.s1, rr, x,
                                                       turn, true) ? 0.0 : kTwoPi);
      if (len < best) {
        best = len;
        word = Word::kRLR;
      }
    }
  }
  if (ll2 <= 16.0 && CccBound(ll, f.h1 - f.h0) < best) {
    const double x = std::max(-1.0, 1.0 - ll2 / 8.0);
    const double p = kTwoPi - std::acos(x);
    const double turn = Mod2Pi(f.h1 - f.h0 + p);
    if (p + turn < best) {
      const double len = p + turn + (CccFirstArcWithin(llx, lly, f.c0, f.s0, f.c1, f.s1, ll, x,
                                                       turn, false) ? 0.0 : kTwoPi);
      if (len < best) {
        best = len;
        word = Word::kLRL;
      }
    }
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
