// Compiled with -mavx2 (cpp/CMakeLists.txt); called only where the CPU has AVX2.
#include <immintrin.h>

#include "distance_kernel.hpp"

namespace gtsom_nav::kernels::avx2 {
using V = double __attribute__((vector_size(4 * sizeof(double))));
constexpr int kWidth = 4;
static inline V sqrt_lanes(V v) { return (V)_mm256_sqrt_pd((__m256d)v); }  // correctly rounded
#include "distance_kernel.inc"
}  // namespace gtsom_nav::kernels::avx2
