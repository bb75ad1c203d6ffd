// DubinsShortestLengths' kernel for AVX2 (see batch_avx2.h): four pose pairs per vector, every
// word of lanes.h computed for all four without bounds or branches (in four lanes the chance
// that all of them skip a word is small), the shortest per lane.
#include "batch_avx2.h"

#include <cstring>

#include "lanes.h"

namespace sensepath::dubins::avx2 {
namespace {

// sin and cos of four headings: the reduction and polynomials of lanes.h; the quadrant q is
// read from the low bits of the rounding sum, and picks and signs the two per lane. Lanes past
// 1e5 rad (where the two-part reduction loses bits) take libm.
SENSEPATH_LANES void SinCos(V4 x, V4& s, V4& c) {
  if (Any<V4>(!(Abs(x) < 1e5))) {
    s = Lanewise<V4>([&x](int i) { return std::sin(x[i]); });
    c = Lanewise<V4>([&x](int i) { return std::cos(x[i]); });
    return;
  }
  const V4 shifted = x * kTwoOverPi + kRoundShift;
  const V4 kd = shifted - kRoundShift;
  const Mask<V4> q = __builtin_bit_cast(Mask<V4>, shifted);  // the rounded quadrant, low bits
  const V4 r = (x - kd * kPio2Hi) - kd * kPio2Lo;
  V4 sr, cr;
  SinCosPolynomials(r, sr, cr);
  const Mask<V4> odd = (q & 1) != 0;
  const V4 s0 = odd ? cr : sr, c0 = odd ? sr : cr;
  s = (q & 2) != 0 ? -s0 : s0;
  c = ((q + 1) & 2) != 0 ? -c0 : c0;
}

// The shortest normalised length of four pairs.
SENSEPATH_LANES V4 Shortest(const FrameV<V4>& f) {
  const V4 plus = Splat<V4>(1.0), minus = Splat<V4>(-1.0);
  const V4 m_left = Mod2Pi(f.h1 - f.h0);
  const V4 m_right = m_left > 0.0 ? kTwoPi - m_left : 0.0;
  V4 lx, ly, l, l2, rx, ry, r, r2;  // the left and the right end circles' vectors
  const V4 lsl = SameSideLength(f, plus, m_left, lx, ly, l, l2);
  const V4 rsr = SameSideLength(f, minus, m_right, rx, ry, r, r2);
  const V4 lsr = MixedLength(f, plus, 0.0, kInf), rsl = MixedLength(f, minus, 0.0, kInf);
  const V4 rlr = CccLength(f, plus, rx, ry, r, r2, kInf);
  const V4 lrl = CccLength(f, minus, lx, ly, l, l2, kInf);
  auto min = [](V4 a, V4 b) { return a < b ? a : b; };
  return min(min(min(lsl, rsr), min(lsr, rsl)), min(rlr, lrl));
}

template <class T>
SENSEPATH_LANES void Read4(const void* array, size_t i, T (&out)[4]) {
  std::memcpy(out, static_cast<const char*>(array) + i * sizeof(T), sizeof out);
}

}  // namespace

void ShortestLengths(const void* from, const void* to, size_t n, double rho, double* out) {
  const double inv = 1.0 / rho;
  for (size_t i = 0; i < n; i += 4) {
    Xyh a[4], b[4];
    Read4(from, i, a);
    Read4(to, i, b);
    FrameV<V4> f;
    f.X = V4{b[0].x - a[0].x, b[1].x - a[1].x, b[2].x - a[2].x, b[3].x - a[3].x} * inv;
    f.Y = V4{b[0].y - a[0].y, b[1].y - a[1].y, b[2].y - a[2].y, b[3].y - a[3].y} * inv;
    f.h0 = V4{a[0].heading, a[1].heading, a[2].heading, a[3].heading};
    f.h1 = V4{b[0].heading, b[1].heading, b[2].heading, b[3].heading};
    SinCos(f.h0, f.s0, f.c0);
    SinCos(f.h1, f.s1, f.c1);
    const V4 len = Shortest(f) * rho;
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
    f.h0 = Splat<V4>(from.heading);
    f.c1 = V4{b[0].c, b[1].c, b[2].c, b[3].c};
    f.s1 = V4{b[0].s, b[1].s, b[2].s, b[3].s};
    f.h1 = V4{b[0].heading, b[1].heading, b[2].heading, b[3].heading};
    const V4 len = Shortest(f) * rho;
    for (int k = 0; k < 4; ++k) out[i + k] = len[k];
  }
}

}  // namespace sensepath::dubins::avx2
