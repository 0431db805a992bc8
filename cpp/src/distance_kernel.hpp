#pragma once
// Internal: the per-step kernels (winner search, all-units habituation) in two builds, and the
// choice between them at run time.
namespace gtsom_nav::kernels {

using SquaredDistancesFn = void (*)(const double* w, long stride, int dim, const double* z, int n,
                                    double* out);
using HabituateAllFn = void (*)(const double* q, int n, double tau, double kappa, double gamma,
                                double* h, double* lowest);

namespace sse2 {
void squared_distances(const double* w, long stride, int dim, const double* z, int n, double* out);
void habituate_all(const double* q, int n, double tau, double kappa, double gamma, double* h,
                   double* lowest);
double exp_neg(double d);
}  // namespace sse2
namespace avx2 {
void squared_distances(const double* w, long stride, int dim, const double* z, int n, double* out);
void habituate_all(const double* q, int n, double tau, double kappa, double gamma, double* h,
                   double* lowest);
}  // namespace avx2

/// exp(-d) for d >= 0, as the habituation kernels compute it (one definition of the stimulus
/// of eq. 3 everywhere).
inline double exp_neg(double d) { return sse2::exp_neg(d); }

/// The AVX2 build where the CPU has it, else the SSE2 build (x86-64 baseline). Both give
/// bit-identical results; GTSOM_NAV_KERNEL=sse2 in the environment forces the baseline.
SquaredDistancesFn best_squared_distances();
/// Likewise for the all-units habituation kernel.
HabituateAllFn best_habituate_all();

}  // namespace gtsom_nav::kernels
