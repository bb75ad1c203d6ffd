// The kernels of lanes.h built for AVX2 (see batch_avx2.h): one pair (DubinsShortestLength),
// and four pose pairs per vector (DubinsShortestLengths), the shortest per lane.
#include "batch_avx2.h"

#include <cmath>
#include <cstring>

#include "lanes.h"

namespace sensepath::dubins::avx2 {
namespace {

// The shortest normalised length of four pairs, m the counter-clockwise heading changes: the
// one-pair kernel's words and their order (so the same bits), one pair per lane.
SENSEPATH_LANES V4 Shortest(const FrameV<V4>& f, V4 m_ccw) {
  const V4 plus = Splat<V4>(1.0), minus = Splat<V4>(-1.0);
  const V4 m_cw = m_ccw > 0.0 ? kTwoPi - m_ccw : 0.0;
  const SameSideGeometry<V4> left = SameSide(f, plus, m_ccw), right = SameSide(f, minus, m_cw);
  const V4 same = Min(SameSideLength(left, m_ccw), SameSideLength(right, m_cw));
  const V4 mixed = Min(MixedLength(f, plus, m_ccw), MixedLength(f, minus, m_cw));
  const V4 ccc = Min(CccLength(f, plus, right.vx, right.vy, right.l, right.l2, m_cw),
                     CccLength(f, minus, left.vx, left.vy, left.l, left.l2, m_ccw));
  return Min(Min(same, mixed), ccc);
}

template <class T>
SENSEPATH_LANES void Read4(const void* array, size_t i, T (&out)[4]) {
  std::memcpy(out, static_cast<const char*>(array) + i * sizeof(T), sizeof out);
}

}  // namespace

double ShortestLength(const Xyh& from, const Xyh& to, double rho) {
  return PairShortestLength(from.x, from.y, from.heading, to.x, to.y, to.heading, rho);
}

double ShortestLength(const Endpoint& from, const Endpoint& to, double rho) {
  return rho * PairShortest(MakePairFrame(from.x, from.y, from.c, from.s, from.heading, to.x, to.y,
                                          to.c, to.s, to.heading, rho));
}

void ShortestLengths(const void* from, const void* to, size_t n, double rho, double* out) {
  const double inv = 1.0 / rho;
  for (size_t i = 0; i < n; i += 4) {
    Xyh a[4], b[4];
    Read4(from, i, a);
    Read4(to, i, b);
    FrameV<V4> f;
    f.X = V4{b[0].x - a[0].x, b[1].x - a[1].x, b[2].x - a[2].x, b[3].x - a[3].x} * inv;
    f.Y = V4{b[0].y - a[0].y, b[1].y - a[1].y, b[2].y - a[2].y, b[3].y - a[3].y} * inv;
    const V4 h0 = V4{a[0].heading, a[1].heading, a[2].heading, a[3].heading};
    const V4 h1 = V4{b[0].heading, b[1].heading, b[2].heading, b[3].heading};
    SinCos(h0, f.s0, f.c0);
    SinCos(h1, f.s1, f.c1);
    const V4 scale = ((Abs(V4{a[0].x, a[1].x, a[2].x, a[3].x}) + Abs(V4{a[0].y, a[1].y, a[2].y, a[3].y})) +
                      (Abs(V4{b[0].x, b[1].x, b[2].x, b[3].x}) + Abs(V4{b[0].y, b[1].y, b[2].y, b[3].y}))) *
                     inv;
    SetTangent(f, scale);
    const V4 len = Shortest(f, Mod2Pi(h1 - h0)) * rho;
    for (int k = 0; k < 4; ++k) out[i + k] = len[k];
  }
}

void ShortestLengthsFrom(const void* from_endpoint, const void* to, size_t n, double rho,
                         double* out) {
  Endpoint from;
  std::memcpy(&from, from_endpoint, sizeof from);
  const double inv = 1.0 / rho;
  for (size_t i = 0; i < n; i += 4) {
    Endpoint b[4];
    Read4(to, i, b);
    FrameV<V4> f;
    f.X = (V4{b[0].x, b[1].x, b[2].x, b[3].x} - from.x) * inv;
    f.Y = (V4{b[0].y, b[1].y, b[2].y, b[3].y} - from.y) * inv;
    f.c0 = Splat<V4>(from.c);
    f.s0 = Splat<V4>(from.s);
    f.c1 = V4{b[0].c, b[1].c, b[2].c, b[3].c};
    f.s1 = V4{b[0].s, b[1].s, b[2].s, b[3].s};
    const V4 h1 = V4{b[0].heading, b[1].heading, b[2].heading, b[3].heading};
    const V4 scale = ((std::abs(from.x) + std::abs(from.y)) +
                      (Abs(V4{b[0].x, b[1].x, b[2].x, b[3].x}) + Abs(V4{b[0].y, b[1].y, b[2].y, b[3].y}))) *
                     inv;
    SetTangent(f, scale);
    const V4 len = Shortest(f, Mod2Pi(h1 - from.heading)) * rho;
    for (int k = 0; k < 4; ++k) out[i + k] = len[k];
  }
}

}  // namespace sensepath::dubins::avx2
