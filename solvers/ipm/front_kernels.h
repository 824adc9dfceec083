#pragma once
/// The dense kernels of one condensed front as plain loops over its
/// column-major storage: the Cholesky factorization of its pivots with the
/// Schur complement it hands on, and the forward and backward solves. The
/// fronts are small (15 and 21 pivots on
/// the quadrupeds), where a general kernel spends more on blocking, packing
/// and dispatch than on the arithmetic; these loops run in place, with no
/// temporaries, and keep blocks of rows in registers. The widths of the
/// common fronts are compile-time constants (the loops unroll and
/// vectorize); any other width takes the same loops with its sizes given at
/// run time. On x86-64 processors with AVX2 the factorization and the
/// forward solve run as a copy of the same loops compiled for AVX2 (four
/// lanes instead of SSE2's two, chosen when the library loads; no FMA): the
/// same operations on each value in the same order, so the same results to
/// the bit, while the library itself is built for the baseline instruction
/// set.
///
/// A front K = [A; B] is (p + r) × p with leading dimension p + r (only A's
/// lower triangle is read); S is the r × r Schur complement, leading
/// dimension r, lower triangle.

#include <cmath>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <cpuid.h>
#endif

// GCC and Clang on x86-64 compile a function for AVX2 on request
// (target("avx2")), and tell at run time whether the processor has it.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define KLEG_FRONT_KERNELS_AVX2 1
#define KLEG_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define KLEG_FRONT_KERNELS_AVX2 0
#define KLEG_ALWAYS_INLINE inline
#endif

namespace kleg::front_kernels {

/// N when it is known at compile time (N > 0), else the n given.
template <int N>
constexpr int sized(int n) {
  return N > 0 ? N : n;
}

/// target[i] −= Σ_{k < count} c_k[row] c_k[i] for i in [begin, end), c_k
/// the k-th column of `columns` (leading dimension n): rows taken in blocks
/// held in registers across the k, each product subtracted in the order of
/// k, as a column-by-column update would.
template <int Block>
KLEG_ALWAYS_INLINE int subtractBlocks(double* target, const double* columns, int n, int row, int count, int begin, int end) {
  int i = begin;
  for (; i + Block <= end; i += Block) {
    double a[Block];
    for (int q = 0; q < Block; ++q) a[q] = target[i + q];
    for (int k = 0; k < count; ++k) {
      const double* c = columns + k * n;
      const double f = c[row];
      for (int q = 0; q < Block; ++q) a[q] -= f * c[i + q];
    }
    for (int q = 0; q < Block; ++q) target[i + q] = a[q];
  }
  return i;
}

KLEG_ALWAYS_INLINE void subtractProducts(double* target, const double* columns, int n, int row, int count, int begin, int end) {
  int i = subtractBlocks<8>(target, columns, n, row, count, begin, end);
  i = subtractBlocks<4>(target, columns, n, row, count, i, end);
  subtractBlocks<1>(target, columns, n, row, count, i, end);
}

/// K → [L; W] with A = L Lᵀ and W = B L⁻ᵀ, then S −= W Wᵀ (lower triangle).
/// False at the first pivot that is not positive: A is not positive definite.
template <int P, int R>
KLEG_ALWAYS_INLINE bool factorLoops(double* K, double* S, int pivots, int handed) {
  const int p = sized<P>(pivots), r = sized<R>(handed), n = p + r;
  // Left-looking: column j takes the updates of the columns before it, then
  // its pivot's root.
  for (int j = 0; j < p; ++j) {
    double* column = K + j * n;
    subtractProducts(column, K, n, j, j, j, n);
    const double pivot = column[j];
    if (pivot <= 0.0) return false;
    const double l = std::sqrt(pivot);
    column[j] = l;
    for (int i = j + 1; i < n; ++i) column[i] /= l;
  }
  // S −= W Wᵀ, column by column of S; W is K's rows from p on.
  for (int c = 0; c < r; ++c) subtractProducts(S + c * r, K + p, n, c, p, c, r);
  return true;
}

/// Forward: t[0, p) ← L⁻¹ t[0, p), and t[p, p + r) −= W (that result) in
/// the same pass over the columns.
template <int P, int R>
KLEG_ALWAYS_INLINE void forwardLoops(const double* K, double* t, int pivots, int handed) {
  const int p = sized<P>(pivots), n = p + sized<R>(handed);
  for (int j = 0; j < p; ++j) {
    const double* column = K + j * n;
    const double y = t[j] / column[j];
    t[j] = y;
    for (int i = j + 1; i < n; ++i) t[i] -= column[i] * y;
  }
}

/// Backward: t[0, p) ← L⁻ᵀ (t[0, p) − Wᵀ t[p, p + r)), a column's products
/// summed in its order.
template <int P, int R>
void solveBackward(const double* K, double* t, int pivots, int handed) {
  const int p = sized<P>(pivots), n = p + sized<R>(handed);
  for (int j = p - 1; j >= 0; --j) {
    const double* column = K + j * n;
    double sum = 0.0;
    for (int i = j + 1; i < n; ++i) sum += column[i] * t[i];
    t[j] = (t[j] - sum) / column[j];
  }
}

template <int P, int R>
bool factor(double* K, double* S, int pivots, int handed) {
  return factorLoops<P, R>(K, S, pivots, handed);
}
template <int P, int R>
void solveForward(const double* K, double* t, int pivots, int handed) {
  forwardLoops<P, R>(K, t, pivots, handed);
}

#if KLEG_FRONT_KERNELS_AVX2
/// The same loops compiled for AVX2. The backward solve's sums are one
/// chain each, which wider lanes do not shorten: it has no such copy.
template <int P, int R>
__attribute__((target("avx2"))) bool factorAvx2(double* K, double* S, int pivots, int handed) {
  return factorLoops<P, R>(K, S, pivots, handed);
}
template <int P, int R>
__attribute__((target("avx2"))) void solveForwardAvx2(const double* K, double* t, int pivots, int handed) {
  forwardLoops<P, R>(K, t, pivots, handed);
}
#endif

/// The instructions the factorization and the forward solve are compiled for.
enum class InstructionSet { kBaseline, kAvx2 };

#if KLEG_FRONT_KERNELS_AVX2
/// Whether the processor has AVX2 and the system saves its registers
/// (XCR0's SSE and AVX state), as __builtin_cpu_supports("avx2") tells; asked
/// with cpuid at the first solve, where that builtin has libgcc's cpuinfo
/// ask a dozen cpuid leaves in a constructor at every start of the program,
/// each a trap to the hypervisor on a virtual machine.
inline bool processorHasAvx2() {
  unsigned a = 0, b = 0, c = 0, d = 0;
  if (!__get_cpuid(1, &a, &b, &c, &d) || (c & bit_OSXSAVE) == 0) return false;
  unsigned xcr0 = 0, high = 0;
  __asm__("xgetbv" : "=a"(xcr0), "=d"(high) : "c"(0));
  if ((xcr0 & 0x6) != 0x6 || __get_cpuid_max(0, nullptr) < 7) return false;
  __cpuid_count(7, 0, a, b, c, d);
  return (b & bit_AVX2) != 0;
}
#endif

/// AVX2 where the library was built for x86-64 and the processor has it.
inline InstructionSet fastestInstructionSet() {
#if KLEG_FRONT_KERNELS_AVX2
  static const bool avx2 = processorHasAvx2();
  return avx2 ? InstructionSet::kAvx2 : InstructionSet::kBaseline;
#else
  return InstructionSet::kBaseline;
#endif
}

/// The three kernels for one front's widths.
struct Kernels {
  bool (*factor)(double* K, double* S, int pivots, int handed);
  void (*forward)(const double* K, double* t, int pivots, int handed);
  void (*backward)(const double* K, double* t, int pivots, int handed);
};

template <int P, int R>
constexpr Kernels kernelsOf(InstructionSet set = InstructionSet::kBaseline) {
#if KLEG_FRONT_KERNELS_AVX2
  if (set == InstructionSet::kAvx2) return {&factorAvx2<P, R>, &solveForwardAvx2<P, R>, &solveBackward<P, R>};
#endif
  (void)set;
  return {&factor<P, R>, &solveForward<P, R>, &solveBackward<P, R>};
}

/// The kernels for a front of p pivots handing r on: its widths at compile
/// time where a common front has them, given at run time otherwise.
inline Kernels kernelsFor(int p, int r, InstructionSet set = fastestInstructionSet()) {
  // The fronts of the quadrupeds' trot: two legs in stance, and four.
  if (p == 15 && r == 15) return kernelsOf<15, 15>(set);
  if (p == 21 && r == 21) return kernelsOf<21, 21>(set);
  // With optimized swings: two legs in stance, the other two's P handed on
  // over two knots (the second difference).
  if (p == 21 && r == 27) return kernelsOf<21, 27>(set);
  // Where a swing of the trot begins and ends: at 121 knots 40 of the 121
  // fronts and 36 % of the factorization's multiply-adds.
  if (p == 15 && r == 21) return kernelsOf<15, 21>(set);
  if (p == 15 && r == 27) return kernelsOf<15, 27>(set);
  if (p == 27 && r == 21) return kernelsOf<27, 21>(set);
  if (p == 27 && r == 33) return kernelsOf<27, 33>(set);
  return kernelsOf<0, 0>(set);
}

}  // namespace kleg::front_kernels
