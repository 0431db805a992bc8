#include <cstdlib>
#include <cstring>

#include "distance_kernel.hpp"

namespace gtsom_nav::kernels {
namespace sse2 {
using V = double __attribute__((vector_size(2 * sizeof(double))));
constexpr int kWidth = 2;
#include "distance_kernel.inc"
}  // namespace sse2

SquaredDistancesFn best_squared_distances() {
  const char* forced = std::getenv("GTSOM_NAV_KERNEL");
  if (forced != nullptr && std::strcmp(forced, "sse2") == 0) return &sse2::squared_distances;
#if defined(__x86_64__) || defined(__i386__)
  if (__builtin_cpu_supports("avx2")) return &avx2::squared_distances;
#endif
  return &sse2::squared_distances;
}

}  // namespace gtsom_nav::kernels
