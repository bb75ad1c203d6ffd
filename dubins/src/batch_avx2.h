#pragma once
// The entry points of dubins_batch_avx2.cc, the kernels of DubinsShortestLength (one pair) and
// DubinsShortestLengths (four pairs per vector) built for x86-64 CPUs with AVX2 (called only
// where the CPU has it). Plain data only: that
// translation unit is compiled with AVX2 enabled, so it includes no header with shared inline
// code, which the linker could keep in its AVX2 build for callers on any CPU. dubins_path.cc
// checks that these mirror Pose and DubinsEndpoint.

#include <cstddef>

namespace sensepath::dubins::avx2 {

struct Xyh {
  double x, y, heading;
};
struct Endpoint {
  double x, y, c, s, heading;
};

/// The shortest length of one pair (the one-pair kernel, the same bits as the portable build).
double ShortestLength(const Xyh& from, const Xyh& to, double rho);
double ShortestLength(const Endpoint& from, const Endpoint& to, double rho);
/// out[i] = the shortest length from from[i] to to[i], i < n, n % 4 == 0, for arrays of Pose
/// (read by memcpy into Xyh, so no object is accessed through another type).
void ShortestLengths(const void* from, const void* to, size_t n, double rho, double* out);
/// out[i] = the shortest length from `from` to to[i], for arrays of DubinsEndpoint likewise.
void ShortestLengthsFrom(const void* from, const void* to, size_t n, double rho, double* out);

}  // namespace sensepath::dubins::avx2
