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
  static const bool kCanStream = true;
  __m256d v;

  //! theValue in every lane.
  static Lane4 splat(const double theValue) { return Lane4{_mm256_set1_pd(theValue)}; }

  //! Orders the streaming stores before every later store, as ordinary stores are (after stream3).
  static void fence() { _mm_sfence(); }
};
inline Lane4 operator+(Lane4 a, Lane4 b) { return Lane4{_mm256_add_pd(a.v, b.v)}; }
inline Lane4 operator-(Lane4 a, Lane4 b) { return Lane4{_mm256_sub_pd(a.v, b.v)}; }
inline Lane4 operator*(Lane4 a, Lane4 b) { return Lane4{_mm256_mul_pd(a.v, b.v)}; }
inline Lane4 operator/(Lane4 a, Lane4 b) { return Lane4{_mm256_div_pd(a.v, b.v)}; }
inline Lane4 negated(Lane4 a) { return Lane4{_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))}; }
inline Lane4 squareRoot(Lane4 a) { return Lane4{_mm256_sqrt_pd(a.v)}; }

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
// The twelve doubles of four rows in memory order: [x0 y0 z0 x1] = (A.lo, B.lo), [y1 z1 x2 y2] = (C.lo, A.hi),
// [z2 x3 y3 z3] = (B.hi, C.hi).
inline void regroup3(Lane4 x, Lane4 y, Lane4 z, __m256d& theFirst, __m256d& theSecond, __m256d& theThird)
{
  const __m256d a = _mm256_shuffle_pd(x.v, y.v, 0x0);
  const __m256d b = _mm256_shuffle_pd(z.v, x.v, 0xA);
  const __m256d c = _mm256_shuffle_pd(y.v, z.v, 0xF);
  theFirst = _mm256_permute2f128_pd(a, b, 0x20);
  theSecond = _mm256_permute2f128_pd(c, a, 0x30);
  theThird = _mm256_permute2f128_pd(b, c, 0x31);
}
inline void store3(double* p, Lane4 x, Lane4 y, Lane4 z)
{
  __m256d aFirst, aSecond, aThird;
  regroup3(x, y, z, aFirst, aSecond, aThird);
  _mm256_storeu_pd(p, aFirst);
  _mm256_storeu_pd(p + 4, aSecond);
  _mm256_storeu_pd(p + 8, aThird);
}
//! store3 past the caches; p is 32-byte aligned.
inline void stream3(double* p, Lane4 x, Lane4 y, Lane4 z)
{
  __m256d aFirst, aSecond, aThird;
  regroup3(x, y, z, aFirst, aSecond, aThird);
  _mm256_stream_pd(p, aFirst);
  _mm256_stream_pd(p + 4, aSecond);
  _mm256_stream_pd(p + 8, aThird);
}

// Four rows of four are a 4 x 4 transposition: pairs of rows interleaved, then their 128-bit halves regrouped. The
// same steps turn the x, y, z and w lanes back into rows.
inline void transpose4(__m256d a, __m256d b, __m256d c, __m256d d, __m256d& theA, __m256d& theB, __m256d& theC,
                       __m256d& theD)
{
  const __m256d aLowAB = _mm256_unpacklo_pd(a, b);  // a0 b0 a2 b2
  const __m256d aHighAB = _mm256_unpackhi_pd(a, b); // a1 b1 a3 b3
  const __m256d aLowCD = _mm256_unpacklo_pd(c, d);
  const __m256d aHighCD = _mm256_unpackhi_pd(c, d);
  theA = _mm256_permute2f128_pd(aLowAB, aLowCD, 0x20);
  theB = _mm256_permute2f128_pd(aHighAB, aHighCD, 0x20);
  theC = _mm256_permute2f128_pd(aLowAB, aLowCD, 0x31);
  theD = _mm256_permute2f128_pd(aHighAB, aHighCD, 0x31);
}
inline void load4(const double* p, Lane4& x, Lane4& y, Lane4& z, Lane4& w)
{
  transpose4(_mm256_loadu_pd(p), _mm256_loadu_pd(p + 4), _mm256_loadu_pd(p + 8), _mm256_loadu_pd(p + 12), x.v, y.v, z.v,
             w.v);
}
inline void store4(double* p, Lane4 x, Lane4 y, Lane4 z, Lane4 w)
{
  __m256d a, b, c, d;
  transpose4(x.v, y.v, z.v, w.v, a, b, c, d);
  _mm256_storeu_pd(p, a);
  _mm256_storeu_pd(p + 4, b);
  _mm256_storeu_pd(p + 8, c);
  _mm256_storeu_pd(p + 12, d);
}
inline void storeLanes(double* p, Lane4 a) { _mm256_storeu_pd(p, a.v); }

} // namespace

void runQuadsAvx2(const QuadWork theWork, const double theQ[4], const double* theIn, double* theOut,
                  const std::size_t theCount)
{
  runQuads<Lane4>(theWork, theQ, theIn, theOut, theCount);
}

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
