// TKMath-lite: the batch kernels with AVX's four doubles, compiled for AVX2 by the pragmas below (no FMA: the
// target adds none, and the library is compiled without contraction). Called only where the CPU has AVX2
// (TKMathLite_Batch.cxx checks). Every header is included before the pragmas, so that no inline function of
// theirs is compiled here for AVX2; the kernels' own functions have internal linkage.
#include "Standard_Macro.hxx"

#include <cstddef>
#include <type_traits>

#if defined(__x86_64__) || defined(__i386__)
#include <emmintrin.h>
#include <immintrin.h>

#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2")
#endif

#include "TKMathLite_BatchKernels.hxx"

TKMATHLITE_NS_BEGIN

namespace TKMathLite_BatchKernels
{
namespace
{

//! AVX's four doubles: four rows of three, regrouped into x, y and z lanes.
struct Lane4
{
  static const std::size_t kWidth = 4;
  __m256d v;
};
inline Lane4 operator+(Lane4 a, Lane4 b) { return Lane4{_mm256_add_pd(a.v, b.v)}; }
inline Lane4 operator-(Lane4 a, Lane4 b) { return Lane4{_mm256_sub_pd(a.v, b.v)}; }
inline Lane4 operator*(Lane4 a, Lane4 b) { return Lane4{_mm256_mul_pd(a.v, b.v)}; }
inline Lane4 operator/(Lane4 a, Lane4 b) { return Lane4{_mm256_div_pd(a.v, b.v)}; }
inline Lane4 negated(Lane4 a) { return Lane4{_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))}; }
inline Lane4 squareRoot(Lane4 a) { return Lane4{_mm256_sqrt_pd(a.v)}; }
inline Lane4 splat(Lane4*, double a) { return Lane4{_mm256_set1_pd(a)}; }

// Rows 0..3 are the pairs [x0 y0] [z0 x1] [y1 z1] [x2 y2] [z2 x3] [y3 z3]; pairs k and k + 3 share a register
// (A = [x0 y0 | x2 y2], B = [z0 x1 | z2 x3], C = [y1 z1 | y3 z3]), and within each half the lanes regroup as
// two rows do with SSE2.
inline __m256d pairOf(const double* p, const double* q)
{
  return _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(p)), _mm_loadu_pd(q), 1);
}
inline void load3(const double* p, Lane4& x, Lane4& y, Lane4& z)
{
  const __m256d a = pairOf(p, p + 6);
  const __m256d b = pairOf(p + 2, p + 8);
  const __m256d c = pairOf(p + 4, p + 10);
  x.v = _mm256_shuffle_pd(a, b, 0xA);
  y.v = _mm256_shuffle_pd(a, c, 0x5);
  z.v = _mm256_shuffle_pd(b, c, 0xA);
}
inline void store3(double* p, Lane4 x, Lane4 y, Lane4 z)
{
  const __m256d a = _mm256_shuffle_pd(x.v, y.v, 0x0);
  const __m256d b = _mm256_shuffle_pd(z.v, x.v, 0xA);
  const __m256d c = _mm256_shuffle_pd(y.v, z.v, 0xF);
  _mm_storeu_pd(p, _mm256_castpd256_pd128(a));
  _mm_storeu_pd(p + 2, _mm256_castpd256_pd128(b));
  _mm_storeu_pd(p + 4, _mm256_castpd256_pd128(c));
  _mm_storeu_pd(p + 6, _mm256_extractf128_pd(a, 1));
  _mm_storeu_pd(p + 8, _mm256_extractf128_pd(b, 1));
  _mm_storeu_pd(p + 10, _mm256_extractf128_pd(c, 1));
}

} // namespace

void runRowsAvx2(const RowWork theWork, const Affine& theA, const Rotation& theR, const double* theIn, double* theOut,
                 const std::size_t theCount)
{
  runRows<Lane4>(theWork, theA, theR, theIn, theOut, theCount);
}

} // namespace TKMathLite_BatchKernels

TKMATHLITE_NS_END

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

#endif
