// TKMath-lite: the batch kernels with AVX-512's eight doubles, compiled for AVX-512F by the pragmas below (no FMA:
// the kernels use none, and the library is compiled without contraction). Called only where the CPU has
// AVX-512F (TKMathLite_Batch.cxx checks). As in TKMathLite_BatchAvx2.cxx, every header comes before the pragmas
// and the kernels' functions have internal linkage, so no code for AVX-512 leaks into a shared symbol.
#include "Standard_Macro.hxx"

#include <cstddef>
#include <cstdint>
#include <type_traits>

#if defined(__x86_64__) || defined(__i386__)
#include <emmintrin.h>
#include <immintrin.h>

#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx512f"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx512f")
#endif

#include "TKMathLite_BatchKernels.hxx"

TKMATHLITE_NS_BEGIN

namespace TKMathLite_BatchKernels
{
namespace
{

//! AVX-512's eight doubles: eight rows of three, regrouped into x, y and z lanes.
struct Lane8
{
  static const std::size_t kWidth = 8;
  static const bool kCanStream = true;
  __m512d v;

  //! theValue in every lane.
  static Lane8 splat(const double theValue) { return Lane8{_mm512_set1_pd(theValue)}; }

  //! Orders the streaming stores before every later store, as ordinary stores are (after stream3).
  static void fence() { _mm_sfence(); }
};
inline Lane8 operator+(Lane8 a, Lane8 b) { return Lane8{_mm512_add_pd(a.v, b.v)}; }
inline Lane8 operator-(Lane8 a, Lane8 b) { return Lane8{_mm512_sub_pd(a.v, b.v)}; }
inline Lane8 operator*(Lane8 a, Lane8 b) { return Lane8{_mm512_mul_pd(a.v, b.v)}; }
inline Lane8 operator/(Lane8 a, Lane8 b) { return Lane8{_mm512_div_pd(a.v, b.v)}; }
//! The sign bit flipped (an exclusive or of the bits: -x, also for zeros and NaN).
inline Lane8 negated(Lane8 a)
{
  const __m512i aSign = _mm512_set1_epi64(static_cast<long long>(UINT64_C(0x8000000000000000)));
  return Lane8{_mm512_castsi512_pd(_mm512_xor_si512(_mm512_castpd_si512(a.v), aSign))};
}
//! Every lane's square root (the zero-masking form with every lane selected: GCC 12's plain form reads an
//! undefined vector and warns).
inline Lane8 squareRoot(Lane8 a) { return Lane8{_mm512_maskz_sqrt_pd(static_cast<__mmask8>(0xFF), a.v)}; }

//! The lane selector of _mm512_permutex2var_pd, lane 0 first: 0..7 pick from the first source, 8..15 from the
//! second.
inline __m512i pick(int a0, int a1, int a2, int a3, int a4, int a5, int a6, int a7)
{
  return _mm512_set_epi64(a7, a6, a5, a4, a3, a2, a1, a0);
}

// Eight rows are the 24 doubles A = [x0 y0 z0 x1 y1 z1 x2 y2], B = [z2 x3 y3 z3 x4 y4 z4 x5],
// C = [y5 z5 x6 y6 z6 x7 y7 z7]; each coordinate takes its lanes from A and B first, then the rest from C.
inline void load3(const double* p, Lane8& x, Lane8& y, Lane8& z)
{
  const __m512d a = _mm512_loadu_pd(p);
  const __m512d b = _mm512_loadu_pd(p + 8);
  const __m512d c = _mm512_loadu_pd(p + 16);
  x.v = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, pick(0, 3, 6, 9, 12, 15, 0, 0), b),
                               pick(0, 1, 2, 3, 4, 5, 10, 13), c);
  y.v = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, pick(1, 4, 7, 10, 13, 0, 0, 0), b),
                               pick(0, 1, 2, 3, 4, 8, 11, 14), c);
  z.v = _mm512_permutex2var_pd(_mm512_permutex2var_pd(a, pick(2, 5, 8, 11, 14, 0, 0, 0), b),
                               pick(0, 1, 2, 3, 4, 9, 12, 15), c);
}
// The reverse: each of A, B and C takes its x and y lanes first, then its z lanes.
inline void regroup3(Lane8 x, Lane8 y, Lane8 z, __m512d& theFirst, __m512d& theSecond, __m512d& theThird)
{
  theFirst = _mm512_permutex2var_pd(_mm512_permutex2var_pd(x.v, pick(0, 8, 0, 1, 9, 0, 2, 10), y.v),
                                    pick(0, 1, 8, 3, 4, 9, 6, 7), z.v);
  theSecond = _mm512_permutex2var_pd(_mm512_permutex2var_pd(x.v, pick(0, 3, 11, 0, 4, 12, 0, 5), y.v),
                                     pick(10, 1, 2, 11, 4, 5, 12, 7), z.v);
  theThird = _mm512_permutex2var_pd(_mm512_permutex2var_pd(x.v, pick(13, 0, 6, 14, 0, 7, 15, 0), y.v),
                                    pick(0, 13, 2, 3, 14, 5, 6, 15), z.v);
}
inline void store3(double* p, Lane8 x, Lane8 y, Lane8 z)
{
  __m512d aFirst, aSecond, aThird;
  regroup3(x, y, z, aFirst, aSecond, aThird);
  _mm512_storeu_pd(p, aFirst);
  _mm512_storeu_pd(p + 8, aSecond);
  _mm512_storeu_pd(p + 16, aThird);
}
//! store3 past the caches; p is 64-byte aligned.
inline void stream3(double* p, Lane8 x, Lane8 y, Lane8 z)
{
  __m512d aFirst, aSecond, aThird;
  regroup3(x, y, z, aFirst, aSecond, aThird);
  _mm512_stream_pd(p, aFirst);
  _mm512_stream_pd(p + 8, aSecond);
  _mm512_stream_pd(p + 16, aThird);
}

// Eight rows of four are the 32 doubles A = [q0 q1], B = [q2 q3], C = [q4 q5], D = [q6 q7]: A and B give
// [x0..x3 y0..y3] and [z0..z3 w0..w3], C and D the same for rows 4 to 7, and their halves make the lanes.
inline void load4(const double* p, Lane8& x, Lane8& y, Lane8& z, Lane8& w)
{
  const __m512d a = _mm512_loadu_pd(p);
  const __m512d b = _mm512_loadu_pd(p + 8);
  const __m512d c = _mm512_loadu_pd(p + 16);
  const __m512d d = _mm512_loadu_pd(p + 24);
  const __m512i aFirstPair = pick(0, 4, 8, 12, 1, 5, 9, 13);
  const __m512i aSecondPair = pick(2, 6, 10, 14, 3, 7, 11, 15);
  const __m512d aXYLow = _mm512_permutex2var_pd(a, aFirstPair, b);
  const __m512d aZWLow = _mm512_permutex2var_pd(a, aSecondPair, b);
  const __m512d aXYHigh = _mm512_permutex2var_pd(c, aFirstPair, d);
  const __m512d aZWHigh = _mm512_permutex2var_pd(c, aSecondPair, d);
  const __m512i aLowHalves = pick(0, 1, 2, 3, 8, 9, 10, 11);
  const __m512i aHighHalves = pick(4, 5, 6, 7, 12, 13, 14, 15);
  x.v = _mm512_permutex2var_pd(aXYLow, aLowHalves, aXYHigh);
  y.v = _mm512_permutex2var_pd(aXYLow, aHighHalves, aXYHigh);
  z.v = _mm512_permutex2var_pd(aZWLow, aLowHalves, aZWHigh);
  w.v = _mm512_permutex2var_pd(aZWLow, aHighHalves, aZWHigh);
}
// The reverse of load4: the halves regrouped, then the rows interleaved.
inline void store4(double* p, Lane8 x, Lane8 y, Lane8 z, Lane8 w)
{
  const __m512i aLowHalves = pick(0, 1, 2, 3, 8, 9, 10, 11);
  const __m512i aHighHalves = pick(4, 5, 6, 7, 12, 13, 14, 15);
  const __m512d aXYLow = _mm512_permutex2var_pd(x.v, aLowHalves, y.v);
  const __m512d aXYHigh = _mm512_permutex2var_pd(x.v, aHighHalves, y.v);
  const __m512d aZWLow = _mm512_permutex2var_pd(z.v, aLowHalves, w.v);
  const __m512d aZWHigh = _mm512_permutex2var_pd(z.v, aHighHalves, w.v);
  const __m512i aFirstPair = pick(0, 4, 8, 12, 1, 5, 9, 13);
  const __m512i aSecondPair = pick(2, 6, 10, 14, 3, 7, 11, 15);
  _mm512_storeu_pd(p, _mm512_permutex2var_pd(aXYLow, aFirstPair, aZWLow));
  _mm512_storeu_pd(p + 8, _mm512_permutex2var_pd(aXYLow, aSecondPair, aZWLow));
  _mm512_storeu_pd(p + 16, _mm512_permutex2var_pd(aXYHigh, aFirstPair, aZWHigh));
  _mm512_storeu_pd(p + 24, _mm512_permutex2var_pd(aXYHigh, aSecondPair, aZWHigh));
}
inline void storeLanes(double* p, Lane8 a) { _mm512_storeu_pd(p, a.v); }

} // namespace

void runQuadsAvx512(const QuadWork theWork, const double theQ[4], const double* theIn, double* theOut,
                    const std::size_t theCount)
{
  runQuads<Lane8>(theWork, theQ, theIn, theOut, theCount);
}

void runRowsAvx512(const RowWork theWork, const Affine& theA, const Rotation& theR, const double* theIn, double* theOut,
                   const std::size_t theCount)
{
  runRows<Lane8>(theWork, theA, theR, theIn, theOut, theCount);
}

} // namespace TKMathLite_BatchKernels

TKMATHLITE_NS_END

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif

#endif
