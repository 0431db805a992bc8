#pragma once
// Internal: the winner-search kernel in two builds, and the choice between them at run time.
namespace gtsom_nav::kernels {

using SquaredDistancesFn = void (*)(const double* w, long stride, int dim, const double* z, int n,
                                    double* out);

namespace sse2 {
void squared_distances(const double* w, long stride, int dim, const double* z, int n, double* out);
}
namespace avx2 {
void squared_distances(const double* w, long stride, int dim, const double* z, int n, double* out);
}

/// The AVX2 build where the CPU has it, else the SSE2 build (x86-64 baseline). Both give
/// bit-identical results; GTSOM_NAV_KERNEL=sse2 in the environment forces the baseline.
SquaredDistancesFn best_squared_distances();

}  // namespace gtsom_nav::kernels
