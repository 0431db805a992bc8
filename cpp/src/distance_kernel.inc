// The winner-search kernel, written once and compiled twice (distance_kernel_sse2.cpp,
// distance_kernel_avx2.cpp with -mavx2) for a vector type V of kWidth doubles. Squared
// distances ||z - w_i||^2 of the first n units; weights unit-major (column j = component j
// of every unit, column stride `stride`), in blocks of 8 units. Components are taken two at
// a time into two accumulator sets (even j, odd j) so that independent add chains hide the
// adder's latency. Every lane does the same operations in the same order whatever kWidth is,
// so both builds give bit-identical results. No standard-library inline functions here: the
// AVX2 build must not emit copies of them that the linker could pick for SSE2 callers.
//
// Requires: V, kWidth (2 or 4), and the enclosing namespace set by the including file.

static_assert(kWidth == 2 || kWidth == 4, "kernel blocks are 8 units");
constexpr int kBlock = 8;
constexpr int kVectors = kBlock / kWidth;

static inline V load(const double* p) {
  V v;
  __builtin_memcpy(&v, p, sizeof(V));  // unaligned-safe load
  return v;
}

static inline V splat(double x) {
  V v;
  for (int k = 0; k < kWidth; ++k) v[k] = x;
  return v;
}

void squared_distances(const double* w, long stride, int dim, const double* z, int n,
                       double* out) {
  for (int i0 = 0; i0 < n; i0 += kBlock) {
    V even[kVectors] = {}, odd[kVectors] = {};
    const double* col = w + i0;
    int j = 0;
    for (; j + 1 < dim; j += 2, col += 2 * stride) {
      const V za = splat(z[j]), zb = splat(z[j + 1]);
      for (int k = 0; k < kVectors; ++k) {
        const V a = load(col + k * kWidth) - za;
        const V b = load(col + stride + k * kWidth) - zb;
        even[k] += a * a;
        odd[k] += b * b;
      }
    }
    if (j < dim) {  // odd dimension: the last component
      const V za = splat(z[j]);
      for (int k = 0; k < kVectors; ++k) {
        const V a = load(col + k * kWidth) - za;
        even[k] += a * a;
      }
    }
    double block[kBlock];
    for (int k = 0; k < kVectors; ++k) {
      const V sum = even[k] + odd[k];
      __builtin_memcpy(block + k * kWidth, &sum, sizeof(V));
    }
    const int m = n - i0 < kBlock ? n - i0 : kBlock;
    for (int k = 0; k < m; ++k) out[i0 + k] = block[k];
  }
}
