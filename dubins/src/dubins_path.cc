#include "sensepath/dubins/dubins_path.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <type_traits>

#include "batch_avx2.h"
#include "sensepath/core/angle.h"
// Last: it defines the kernel's inlining macro.
#include "lanes.h"

namespace sensepath::dubins {

namespace {

// One pose pair in units of rho (the world frame: every formula is invariant under rotation),
// with the counter-clockwise heading change m in [0, 2*pi).
struct Frame {
  FrameV<V2> v;  // both lanes alike
  double m;
};

inline Frame MakeFrame(const DubinsEndpoint& a, const DubinsEndpoint& b, double rho) {
  const double inv = 1.0 / rho;
  const double X = (b.x - a.x) * inv, Y = (b.y - a.y) * inv;
  Frame f;
  f.v.X = Splat<V2>(X);
  f.v.Y = Splat<V2>(Y);
  f.v.c0 = Splat<V2>(a.c);
  f.v.s0 = Splat<V2>(a.s);
  f.v.c1 = Splat<V2>(b.c);
  f.v.s1 = Splat<V2>(b.s);
  SetTangent(f.v, Splat<V2>(((std::abs(a.x) + std::abs(a.y)) + (std::abs(b.x) + std::abs(b.y))) * inv));
  f.m = Mod2Pi(b.heading - a.heading);
  return f;
}

// The heading changes of the two turn senses: counter-clockwise m, clockwise 2*pi - m.
inline double Clockwise(double m) { return m > 0.0 ? kTwoPi - m : 0.0; }

DubinsPath Infeasible(Word w, double rho) {
  DubinsPath p;
  p.word = w;
  p.rho = rho;
  p.feasible = false;
  p.t = {kInf, kInf, kInf};
  return p;
}

// The angle of (y, x) in (-pi, pi] (libm: the segments are not the hot path).
inline double Angle(double y, double x) { return std::atan2(y, x); }

// Exact segments of one word, taking every boundary decision of the length kernel from the
// same geometry (lanes.h), so that the two agree: lane 0 of a V2 holds the word.
DubinsPath Segments(Word word, const Frame& f, double rho) {
  DubinsPath out;
  out.word = word;
  out.rho = rho;
  out.feasible = true;
  const int w = static_cast<int>(word);
  const V2 sg = Splat<V2>(w % 2 == 0 ? 1.0 : -1.0);  // LSL, LSR, RLR first of their pairs
  const double m_ccw = f.m, m_cw = Clockwise(f.m);
  switch (word) {
    case Word::kLSL:
    case Word::kRSR: {
      // t from the start heading to the straight, in the word's turn sense; inside the arc of
      // the heading change m it is folded into [0, m] (the straight of a zero-length V has
      // any direction), and q = m - t; outside, t + q = m + 2*pi.
      const double m = word == Word::kLSL ? m_ccw : m_cw;
      const SameSideGeometry<V2> g = SameSide(f.v, sg, Splat<V2>(m));
      const double vx = g.vx[0], vy = g.vy[0], c0 = f.v.c0[0], s0 = f.v.s0[0];
      double t = Angle(sg[0] * (c0 * vy - s0 * vx), c0 * vx + s0 * vy);
      if (t < 0.0) t += kTwoPi;
      double q;
      if (g.inside[0]) {
        if (t > m) t = t - m < kTwoPi - t ? m : 0.0;
        q = m - t;
      } else {
        t = std::max(t, m);
        q = m + kTwoPi - t;
      }
      out.t = {t, g.l[0], q};
      return out;
    }
    case Word::kLSR:
    case Word::kRSL: {
      const MixedCentres<V2> g = MixedCircles(f.v, sg);
      if (!MixedFeasible(f.v, g)[0]) return Infeasible(word, rho);
      const V2 p = Sqrt(g.d2);
      const MixedTurns<V2> a = MixedArcs(f.v, sg, g, p);
      const V2 low = a.window * a.norm;
      V2 ax, ay, bx, by;
      HalfAngle(a.tc, a.ts, a.norm, low, ax, ay);
      HalfAngle(a.qc, a.qs, a.norm, low, bx, by);
      double t = 2.0 * Angle(ay[0], ax[0]), q = 2.0 * Angle(by[0], bx[0]);
      // An end arc a little below zero (within its window: the rounding of a tangency) goes
      // into the other end arc, so that the length is the kernel's; the heading then moves by
      // twice that arc, within the rounding the window stands for.
      if (t < 0.0) {
        q = std::max(0.0, q + t);
        t = 0.0;
      } else if (q < 0.0) {
        t = std::max(0.0, t + q);
        q = 0.0;
      }
      const double straight = p[0];
      out.t = {t, straight, q};
      return out;
    }
    case Word::kRLR:
    case Word::kLRL: {
      // RLR joins the right circles (RSR's V), LRL the left ones; t is the angle of z taken on
      // the side of the arc test: within [0, turn] (the nearer end) or past it.
      const V2 m = Splat<V2>(word == Word::kRLR ? m_cw : m_ccw);
      const SameSideGeometry<V2> g = SameSide(f.v, -sg, m);
      if (!CccFeasible(f.v, g.l2)[0]) return Infeasible(word, rho);
      const CccArcs<V2> c = Ccc(f.v, sg, g.vx, g.vy, g.l, g.l2, m);
      const double turn = c.turn[0];
      double t = Angle(c.zy[0], c.zx[0]), q;
      if (c.within[0]) {
        if (t < 0.0 && t + kTwoPi - turn < -t) t += kTwoPi;
        q = turn - t;
      } else {
        if (t < 0.0) t += kTwoPi;
        t = std::max(t, turn);
        q = turn + kTwoPi - t;
      }
      // An end arc a little below zero goes into the other end arc (same turn sense): the
      // length and the heading change are kept.
      if (t < 0.0) {
        q += t;
        t = 0.0;
      }
      if (q < 0.0) {
        t = std::max(0.0, t + q);
        q = 0.0;
      }
      out.t = {t, c.p[0], q};
      return out;
    }
  }
  return Infeasible(word, rho);
}

// The fast kernel (lanes.h): the shortest normalised length and its word, the mirror words of
// each pair in the two lanes of a V2, words bounded from below first so that their inverse
// trigonometry is computed only if they can win.
[[gnu::always_inline]] inline double Shortest(const Frame& f, Word* best_word) {
  const V2 sg = {1.0, -1.0};
  const double m_ccw = f.m, m_cw = Clockwise(f.m);
  const V2 m = {m_ccw, m_cw};
  const SameSideGeometry<V2> same = SameSide(f.v, sg, m);  // LSL's and RSR's end circles
  const V2 csc = SameSideLength(same, m);
  double best = csc[1] < csc[0] ? csc[1] : csc[0];
  Word word = csc[1] < csc[0] ? Word::kRSR : Word::kLSL;
  // t + q >= |t - q|, the heading change either way, less the end arcs' windows.
  const double min_turn = std::max(0.0, std::min(m_ccw, m_cw) - 2.0 * WindowMax(f.v)[0]);
  const V2 mixed = MixedLength(f.v, sg, Splat<V2>(min_turn), Splat<V2>(best));
  if (mixed[0] < best) {
    best = mixed[0];
    word = Word::kLSR;
  }
  if (mixed[1] < best) {
    best = mixed[1];
    word = Word::kRSL;
  }
  // CCC over the same-side centres: RLR joins the right circles (RSR's lane), LRL the left.
  auto swap = [](V2 a) { return V2{a[1], a[0]}; };
  const V2 ccc = CccLength(f.v, sg, swap(same.vx), swap(same.vy), swap(same.l), swap(same.l2),
                           swap(m), Splat<V2>(best));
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
  V2 sv, cv;
  SinCos(Splat<V2>(heading_rad), sv, cv);
  s = sv[0];
  c = cv[0];
}

double DubinsShortestLength(const DubinsEndpoint& from, const DubinsEndpoint& to, double rho) {
  Word w;
  return rho * Shortest(MakeFrame(from, to, rho), &w);
}

double DubinsShortestLength(const Pose& from, const Pose& to, double rho) {
  // Both headings' sine and cosine in one vector.
  V2 s, c;
  SinCos(V2{from.heading, to.heading}, s, c);
  DubinsEndpoint a, b;
  a.x = from.x;
  a.y = from.y;
  a.c = c[0];
  a.s = s[0];
  a.heading = from.heading;
  b.x = to.x;
  b.y = to.y;
  b.c = c[1];
  b.s = s[1];
  b.heading = to.heading;
  return DubinsShortestLength(a, b, rho);
}

namespace {

#if defined(SENSEPATH_DUBINS_AVX2)
// The AVX2 kernel (dubins_batch_avx2.cc) was built; does this CPU run it? The pairs past the
// last multiple of four go one by one.
bool HaveAvx2Kernel() {
  static const bool have = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return have;
}
#endif
static_assert(std::is_trivially_copyable_v<Pose> && std::is_trivially_copyable_v<DubinsEndpoint>);
static_assert(sizeof(Pose) == sizeof(avx2::Xyh) && offsetof(Pose, x) == offsetof(avx2::Xyh, x) &&
              offsetof(Pose, y) == offsetof(avx2::Xyh, y) &&
              offsetof(Pose, heading) == offsetof(avx2::Xyh, heading));
static_assert(sizeof(DubinsEndpoint) == sizeof(avx2::Endpoint) &&
              offsetof(DubinsEndpoint, x) == offsetof(avx2::Endpoint, x) &&
              offsetof(DubinsEndpoint, y) == offsetof(avx2::Endpoint, y) &&
              offsetof(DubinsEndpoint, c) == offsetof(avx2::Endpoint, c) &&
              offsetof(DubinsEndpoint, s) == offsetof(avx2::Endpoint, s) &&
              offsetof(DubinsEndpoint, heading) == offsetof(avx2::Endpoint, heading));

void CheckSizes(size_t from, size_t to, size_t out) {
  if (from != to || to != out)
    throw std::invalid_argument("DubinsShortestLengths: from, to and out differ in size");
}

}  // namespace

void DubinsShortestLengths(std::span<const Pose> from, std::span<const Pose> to, double rho,
                           std::span<double> out) {
  CheckSizes(from.size(), to.size(), out.size());
  size_t i = 0;
#if defined(SENSEPATH_DUBINS_AVX2)
  if (HaveAvx2Kernel()) {
    i = from.size() / 4 * 4;
    avx2::ShortestLengths(from.data(), to.data(), i, rho, out.data());
  }
#endif
  for (; i < from.size(); ++i) out[i] = DubinsShortestLength(from[i], to[i], rho);
}

void DubinsShortestLengths(const DubinsEndpoint& from, std::span<const DubinsEndpoint> to,
                           double rho, std::span<double> out) {
  CheckSizes(to.size(), to.size(), out.size());
  size_t i = 0;
#if defined(SENSEPATH_DUBINS_AVX2)
  if (HaveAvx2Kernel()) {
    i = to.size() / 4 * 4;
    avx2::ShortestLengthsFrom(&from, to.data(), i, rho, out.data());
  }
#endif
  for (; i < to.size(); ++i) out[i] = DubinsShortestLength(from, to[i], rho);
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
  Shortest(f, &word);
  return Segments(word, f, rho);
}

}  // namespace sensepath::dubins
