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

static inline V splat(double x) { return V{} + x; }  // every lane x

void squared_distances(const double* w, long stride, int dim, const double* z, int n, double* out) {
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

// exp(x) for x <= 0, lane by lane, to about 1 ulp: x = n ln2 + r with |r| <= ln2/2 (Cody &
// Waite's two-part ln2), exp(r) by its Taylor series to degree 13 (Horner), times 2^n built in
// the exponent bits. x below -708 is taken as -708 (exp = 3.3e-308 instead of a subnormal or
// 0: a stimulus that small changes no habituation). Only +, -, * and integer adds and shifts:
// every lane computes the same bits in either build.
using I = long long __attribute__((vector_size(sizeof(V))));

struct ExpConstants {
  V lowest, log2e, magic, ln2_hi, ln2_lo, coeff[14];
  I magic_bits;
  ExpConstants() {
    lowest = splat(-708.0);
    log2e = splat(1.4426950408889634);
    magic = splat(6755399441055744.0);  // 1.5 * 2^52: adding it rounds to an integer
    ln2_hi = splat(6.93145751953125e-1);
    ln2_lo = splat(1.42860682030941723212e-6);
    double factorial = 1.0;
    double inverse[14];
    for (int k = 0; k < 14; ++k) {
      if (k > 0) factorial *= k;
      inverse[k] = 1.0 / factorial;
    }
    for (int k = 0; k < 14; ++k) coeff[k] = splat(inverse[13 - k]);  // highest degree first
    __builtin_memcpy(&magic_bits, &magic, sizeof(V));
  }
};

static inline V exp_nonpositive(V x, const ExpConstants& c) {
  x = x < c.lowest ? c.lowest : x;
  const V shifted = x * c.log2e + c.magic;  // n in the low mantissa bits
  const V n = shifted - c.magic;
  const V r = (x - n * c.ln2_hi) - n * c.ln2_lo;
  V p = c.coeff[0];
  for (int k = 1; k < 14; ++k) p = p * r + c.coeff[k];
  I bits;
  __builtin_memcpy(&bits, &shifted, sizeof(V));
  bits = (bits - c.magic_bits + 1023) << 52;  // 2^n
  V scale;
  __builtin_memcpy(&scale, &bits, sizeof(V));
  return p * scale;
}

double exp_neg(double d) {
  static const ExpConstants c;
  return exp_nonpositive(splat(-d), c)[0];
}

// The literal reading's habituation of every unit (eqs. 2, 3): from squared distances q,
// S = exp(-sqrt(q)); h += tau (kappa (1 - h) - gamma h S); lowest = min(lowest, h). Arrays of
// at least n values; the last partial block is done on padded copies.
static inline void habituate_block(const double* q, double* h, double* lowest, const V& vt,
                                   const V& vk, const V& vg, const ExpConstants& c) {
  const V stim = exp_nonpositive(-sqrt_lanes(load(q)), c);
  V hv = load(h);
  hv = hv + vt * (vk * (splat(1.0) - hv) - vg * hv * stim);
  V lv = load(lowest);
  lv = hv < lv ? hv : lv;
  __builtin_memcpy(h, &hv, sizeof(V));
  __builtin_memcpy(lowest, &lv, sizeof(V));
}

void habituate_all(const double* q, int n, double tau, double kappa, double gamma, double* h,
                   double* lowest) {
  static const ExpConstants c;
  const V vt = splat(tau), vk = splat(kappa), vg = splat(gamma);
  int i0 = 0;
  for (; i0 + kWidth <= n; i0 += kWidth)
    habituate_block(q + i0, h + i0, lowest + i0, vt, vk, vg, c);
  if (i0 < n) {
    const int m = n - i0;
    double qb[kWidth] = {}, hb[kWidth] = {}, lb[kWidth] = {};
    for (int k = 0; k < m; ++k) qb[k] = q[i0 + k], hb[k] = h[i0 + k], lb[k] = lowest[i0 + k];
    habituate_block(qb, hb, lb, vt, vk, vg, c);
    for (int k = 0; k < m; ++k) h[i0 + k] = hb[k], lowest[i0 + k] = lb[k];
  }
}
