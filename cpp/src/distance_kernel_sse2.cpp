#include <emmintrin.h>

#include <cstdlib>
#include <cstring>

#include "distance_kernel.hpp"

namespace gtsom_nav::kernels {
namespace sse2 {
using V = double __attribute__((vector_size(2 * sizeof(double))));
constexpr int kWidth = 2;
static inline V sqrt_lanes(V v) { return (V)_mm_sqrt_pd((__m128d)v); }  // correctly rounded
#include "distance_kernel.inc"
}  // namespace sse2

namespace {
bool use_avx2() {
  const char* forced = std::getenv("GTSOM_NAV_KERNEL");
  if (forced != nullptr && std::strcmp(forced, "sse2") == 0) return false;
  return __builtin_cpu_supports("avx2");
}
}  // namespace

SquaredDistancesFn best_squared_distances() {
  return use_avx2() ? &avx2::squared_distances : &sse2::squared_distances;
}

HabituateAllFn best_habituate_all() {
  return use_avx2() ? &avx2::habituate_all : &sse2::habituate_all;
}

}  // namespace gtsom_nav::kernels
