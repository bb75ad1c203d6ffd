#include "sensepath/dubins/dubins_path.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include <cstddef>
#include <stdexcept>
#include <type_traits>

#include "batch_avx2.h"
#include "sensepath/core/angle.h"
// Last: it defines the kernel's inlining macro.
#include "lanes.h"

namespace sensepath::dubins {

namespace {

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

// The fast kernel (lanes.h): the shortest normalised length and its word, the mirror words of
// each pair in the two lanes of a V2, words bounded from below first so that their inverse
// trigonometry is computed only if they can win.
[[gnu::always_inline]] inline double Shortest(const Frame& f, Word* best_word) {
  const FrameV<V2> fv{Splat<V2>(f.X),  Splat<V2>(f.Y),  Splat<V2>(f.c0), Splat<V2>(f.s0),
                      Splat<V2>(f.c1), Splat<V2>(f.s1), Splat<V2>(f.h0), Splat<V2>(f.h1)};
  const V2 sg = {1.0, -1.0};
  const double m_left = Mod2Pi(f.h1 - f.h0);
  const double m_right = m_left > 0.0 ? kTwoPi - m_left : 0.0;  // Mod2Pi(h0 - h1)
  V2 vx, vy, l, l2;  // LSL's and RSR's end-circle vectors
  const V2 same = SameSideLength(fv, sg, V2{m_left, m_right}, vx, vy, l, l2);
  double best = same[1] < same[0] ? same[1] : same[0];
  Word word = same[1] < same[0] ? Word::kRSR : Word::kLSL;
  const V2 mixed = MixedLength(fv, sg, std::min(m_left, m_right), best);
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
  const V2 ccc = CccLength(fv, sg, swap(vx), swap(vy), swap(l), swap(l2), best);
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
// the kernel on poses needs two): the reduction and polynomials of lanes.h; the quadrant picks
// and signs the two by table lookup, not by branches.
inline void SinCos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  const double kd = (x * kTwoOverPi + kRoundShift) - kRoundShift;
  const int64_t q = static_cast<int64_t>(kd);
  const double r = (x - kd * kPio2Hi) - kd * kPio2Lo;
  double sr, cr;
  SinCosPolynomials(r, sr, cr);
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
