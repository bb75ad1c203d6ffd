#include "sensepath/dubins/dubins_path.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "batch_avx2.h"
#include "sensepath/core/angle.h"
// Last: it defines the kernel's inlining macro.
#include "lanes.h"

namespace sensepath::dubins {

namespace {

inline PairFrame MakeFrame(const DubinsEndpoint& a, const DubinsEndpoint& b, double rho) {
  return MakePairFrame(a.x, a.y, a.c, a.s, a.heading, b.x, b.y, b.c, b.s, b.heading, rho);
}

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
DubinsPath Segments(Word word, const PairFrame& f, double rho) {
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
      const MixedTurn<V2> a = MixedFirstTurn(f.v, sg, g, p);
      V2 tv, qv;
      MixedTurns(a, Atan2(a.ts, a.tc), Splat<V2>(word == Word::kLSR ? m_ccw : m_cw), tv, qv);
      double t = tv[0], q = qv[0];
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

// The word the kernel picks: the first of the shortest, in kAllWords order.
Word ShortestWord(const PairFrame& f) {
  V2 same, mixed, ccc;
  PairWordLengths(f, same, mixed, ccc);
  const double lengths[kWordCount] = {same[0], same[1], mixed[0], mixed[1], ccc[0], ccc[1]};
  int k = 0;
  for (int i = 1; i < kWordCount; ++i)
    if (lengths[i] < lengths[k]) k = i;
  return kAllWords[k];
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

namespace {

#if defined(SENSEPATH_DUBINS_AVX2)
// The AVX2 build of the kernels (dubins_batch_avx2.cc) was compiled; does this CPU run it?
// SENSEPATH_DUBINS_PORTABLE=1 in the environment makes every call use the portable build
// (the same lengths, to the last bit), so that its tests also run on CPUs with AVX2.
bool HaveAvx2Kernel() {
  static const bool have = [] {
    const char* portable = std::getenv("SENSEPATH_DUBINS_PORTABLE");
    return __builtin_cpu_supports("avx2") && !(portable && std::string(portable) == "1");
  }();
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
static_assert(static_cast<int>(Word::kLSL) == 0 && static_cast<int>(Word::kRSR) == 1 &&
              static_cast<int>(Word::kLSR) == 2 && static_cast<int>(Word::kRSL) == 3 &&
              static_cast<int>(Word::kRLR) == 4 && static_cast<int>(Word::kLRL) == 5,
              "PairWordLengths' lanes are in kAllWords order");

void CheckSizes(size_t from, size_t to, size_t out) {
  if (from != to || to != out)
    throw std::invalid_argument("DubinsShortestLengths: from, to and out differ in size");
}

}  // namespace

double DubinsShortestLength(const DubinsEndpoint& from, const DubinsEndpoint& to, double rho) {
#if defined(SENSEPATH_DUBINS_AVX2)
  if (HaveAvx2Kernel()) {
    avx2::Endpoint a, b;
    std::memcpy(&a, &from, sizeof a);
    std::memcpy(&b, &to, sizeof b);
    return avx2::ShortestLength(a, b, rho);
  }
#endif
  return rho * PairShortest(MakeFrame(from, to, rho));
}

double DubinsShortestLength(const Pose& from, const Pose& to, double rho) {
#if defined(SENSEPATH_DUBINS_AVX2)
  if (HaveAvx2Kernel()) {
    avx2::Xyh a, b;
    std::memcpy(&a, &from, sizeof a);
    std::memcpy(&b, &to, sizeof b);
    return avx2::ShortestLength(a, b, rho);
  }
#endif
  return PairShortestLength(from.x, from.y, from.heading, to.x, to.y, to.heading, rho);
}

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
  const PairFrame f = MakeFrame(DubinsEndpoint(from), DubinsEndpoint(to), rho);
  std::array<DubinsPath, kWordCount> all;
  for (int i = 0; i < kWordCount; ++i) all[i] = Segments(kAllWords[i], f, rho);
  return all;
}

DubinsPath DubinsShortest(const Pose& from, const Pose& to, double rho) {
  const PairFrame f = MakeFrame(DubinsEndpoint(from), DubinsEndpoint(to), rho);
  return Segments(ShortestWord(f), f, rho);
}

}  // namespace sensepath::dubins
