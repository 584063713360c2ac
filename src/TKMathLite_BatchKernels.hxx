// TKMath-lite: the batch kernels of TKMathLite_Batch.hxx, written once over a lane type: one double (Lane1),
// SSE2's two (Lane2, here), AVX's four (Lane4, in TKMathLite_BatchAvx2.cxx) or AVX-512's eight (Lane8, in
// TKMathLite_BatchAvx512.cxx). Every lane runs the very
// operations of the scalar member, in its order, each rounded on its own (the library is compiled without
// contraction and no lane type has a fused multiply-add), so every element gets the scalar member's bits.
//
// The kernels see plain numbers only (no gp type), so that the AVX2 translation unit includes no gp header, and
// every function here has internal linkage: no inline function compiled with AVX2 code can then be emitted as a
// shared symbol and picked by the linker for a caller on a CPU without AVX2 (the parameter types are data only).
// Arrays are rows of three doubles (x, y, z) or four (x, y, z, w); a kernel reads a block of lanes before it
// writes that block, so the output may be the input itself or lie before it (TKMathLite_Batch.cxx takes the
// other overlaps element by element, backwards).
#ifndef TKMathLite_BatchKernels_hxx
#define TKMathLite_BatchKernels_hxx

#include "Standard_Macro.hxx"

#include <cstddef>
#include <cstdint>
#include <type_traits>

#if defined(__x86_64__) || defined(__i386__)
#include <emmintrin.h>
#define TKMATHLITE_BATCH_X86 1
#endif

TKMATHLITE_NS_BEGIN

namespace TKMathLite_BatchKernels
{

//! What a gp_Trsf applies, as plain numbers: its (vectorial) matrix row by row, translation and scale factor.
struct Affine
{
  double m[9];
  double t[3];
  double s;
  bool scaled;  //!< s != 1 (gp_Trsf::Transforms multiplies by s only then)
  bool flipped; //!< s < 0 (gp_Dir::Transform reverses the direction then)
};

//! What gp_Quaternion::Multiply(gp_Vec) uses of the quaternion: its components and 1 / SquareNorm().
struct Rotation
{
  double x, y, z, w, k;
};

//! The kinds of work one call does on rows of three; TKMathLite_Batch.cxx picks one from the form.
enum class RowWork
{
  Translate,    //!< c + t
  ScaleShift,   //!< c * s + t
  ReverseShift, //!< -c + t
  Affine,       //!< M c, times s if scaled, + t (gp_Trsf::Transforms)
  Reverse,      //!< -c
  Scale,        //!< c * s
  Linear,       //!< M c
  Direction,    //!< M c, divided by its modulus, reversed if flipped (gp_Dir::Transform)
  Rotate        //!< gp_Quaternion::Multiply(gp_Vec)
};

//! The kinds of work one call does on rows of four (quaternions x, y, z, w).
enum class QuadWork
{
  Multiply,    //!< e * q (gp_Quaternion::Multiplied, e the element)
  PreMultiply, //!< q * e
  Matrix       //!< the rotation matrix of e, nine doubles row by row (gp_Quaternion::GetMatrix)
};

namespace
{

//! One double: the element-by-element tail of every kernel, and the whole of it without SIMD.
struct Lane1
{
  static const std::size_t kWidth = 1;
  static const bool kCanStream = false; //!< no stores past the caches (stream3)
  double v;

  //! theValue in every lane.
  static Lane1 splat(const double theValue) { return Lane1{theValue}; }
};
inline Lane1 operator+(Lane1 a, Lane1 b) { return Lane1{a.v + b.v}; }
inline Lane1 operator-(Lane1 a, Lane1 b) { return Lane1{a.v - b.v}; }
inline Lane1 operator*(Lane1 a, Lane1 b) { return Lane1{a.v * b.v}; }
inline Lane1 operator/(Lane1 a, Lane1 b) { return Lane1{a.v / b.v}; }
inline Lane1 negated(Lane1 a) { return Lane1{-a.v}; }
inline Lane1 squareRoot(Lane1 a) { return Lane1{__builtin_sqrt(a.v)}; }
inline void load3(const double* p, Lane1& x, Lane1& y, Lane1& z)
{
  x.v = p[0];
  y.v = p[1];
  z.v = p[2];
}
inline void store3(double* p, Lane1 x, Lane1 y, Lane1 z)
{
  p[0] = x.v;
  p[1] = y.v;
  p[2] = z.v;
}
inline void load4(const double* p, Lane1& x, Lane1& y, Lane1& z, Lane1& w)
{
  x.v = p[0];
  y.v = p[1];
  z.v = p[2];
  w.v = p[3];
}
inline void store4(double* p, Lane1 x, Lane1 y, Lane1 z, Lane1 w)
{
  p[0] = x.v;
  p[1] = y.v;
  p[2] = z.v;
  p[3] = w.v;
}
//! The lanes in order, to p[0 .. kWidth - 1].
inline void storeLanes(double* p, Lane1 a) { p[0] = a.v; }

#if defined(TKMATHLITE_BATCH_X86)
//! SSE2's two doubles: two rows of three, regrouped into x, y and z lanes.
struct Lane2
{
  static const std::size_t kWidth = 2;
  static const bool kCanStream = false;
  __m128d v;

  //! theValue in every lane.
  static Lane2 splat(const double theValue) { return Lane2{_mm_set1_pd(theValue)}; }
};
inline Lane2 operator+(Lane2 a, Lane2 b) { return Lane2{_mm_add_pd(a.v, b.v)}; }
inline Lane2 operator-(Lane2 a, Lane2 b) { return Lane2{_mm_sub_pd(a.v, b.v)}; }
inline Lane2 operator*(Lane2 a, Lane2 b) { return Lane2{_mm_mul_pd(a.v, b.v)}; }
inline Lane2 operator/(Lane2 a, Lane2 b) { return Lane2{_mm_div_pd(a.v, b.v)}; }
inline Lane2 negated(Lane2 a) { return Lane2{_mm_xor_pd(a.v, _mm_set1_pd(-0.0))}; }
inline Lane2 squareRoot(Lane2 a) { return Lane2{_mm_sqrt_pd(a.v)}; }
// Rows (x0 y0 z0)(x1 y1 z1) are the pairs [x0 y0] [z0 x1] [y1 z1].
inline void load3(const double* p, Lane2& x, Lane2& y, Lane2& z)
{
  const __m128d a = _mm_loadu_pd(p);
  const __m128d b = _mm_loadu_pd(p + 2);
  const __m128d c = _mm_loadu_pd(p + 4);
  x.v = _mm_shuffle_pd(a, b, 2);
  y.v = _mm_shuffle_pd(a, c, 1);
  z.v = _mm_shuffle_pd(b, c, 2);
}
inline void store3(double* p, Lane2 x, Lane2 y, Lane2 z)
{
  _mm_storeu_pd(p, _mm_shuffle_pd(x.v, y.v, 0));
  _mm_storeu_pd(p + 2, _mm_shuffle_pd(z.v, x.v, 2));
  _mm_storeu_pd(p + 4, _mm_shuffle_pd(y.v, z.v, 3));
}
// Rows (x0 y0 z0 w0)(x1 y1 z1 w1): x and y from the first halves of the two rows, z and w from the second.
inline void load4(const double* p, Lane2& x, Lane2& y, Lane2& z, Lane2& w)
{
  const __m128d a = _mm_loadu_pd(p);
  const __m128d b = _mm_loadu_pd(p + 2);
  const __m128d c = _mm_loadu_pd(p + 4);
  const __m128d d = _mm_loadu_pd(p + 6);
  x.v = _mm_unpacklo_pd(a, c);
  y.v = _mm_unpackhi_pd(a, c);
  z.v = _mm_unpacklo_pd(b, d);
  w.v = _mm_unpackhi_pd(b, d);
}
inline void store4(double* p, Lane2 x, Lane2 y, Lane2 z, Lane2 w)
{
  _mm_storeu_pd(p, _mm_unpacklo_pd(x.v, y.v));
  _mm_storeu_pd(p + 2, _mm_unpacklo_pd(z.v, w.v));
  _mm_storeu_pd(p + 4, _mm_unpackhi_pd(x.v, y.v));
  _mm_storeu_pd(p + 6, _mm_unpackhi_pd(z.v, w.v));
}
inline void storeLanes(double* p, Lane2 a) { _mm_storeu_pd(p, a.v); }
#endif

//! Outputs of at least this many rows (8 MiB) are written past the caches where the lane type can (stream3): an
//! array that large evicts what the caches hold anyway, and a streaming store does not first read the line it
//! fills. Smaller outputs stay in the caches for whatever reads them next.
const std::size_t kStreamRows = (std::size_t(8) << 20) / (3 * sizeof(double));

//! theOp on the single row at theIn, written to theOut.
template <class Op> inline void oneRow(const Op& theOp, const double* theIn, double* theOut)
{
  Lane1 x, y, z;
  load3(theIn, x, y, z);
  theOp(x, y, z);
  store3(theOut, x, y, z);
}

//! Applies theOp to every row of three of theIn, writing theOut: blocks of L's width, then one by one. Each
//! block (each row) is read before it is written, in increasing order.
template <class L, class Op>
inline void forEachRow(const Op& theOp, const double* theIn, double* theOut, const std::size_t theCount)
{
  std::size_t anI = 0;
  if constexpr (L::kCanStream)
  {
    if (theCount >= kStreamRows && reinterpret_cast<std::uintptr_t>(theOut) % sizeof(double) == 0)
    {
      // Rows one by one up to a boundary of the output at the lane type's width in bytes (at most kWidth - 1
      // rows: 3 * 8 bytes and that width have 8 as their greatest common divisor), then whole blocks.
      for (; reinterpret_cast<std::uintptr_t>(theOut + 3 * anI) % (L::kWidth * sizeof(double)) != 0; ++anI)
      {
        oneRow(theOp, theIn + 3 * anI, theOut + 3 * anI);
      }
      for (; anI + L::kWidth <= theCount; anI += L::kWidth)
      {
        L x, y, z;
        load3(theIn + 3 * anI, x, y, z);
        theOp(x, y, z);
        stream3(theOut + 3 * anI, x, y, z);
      }
      L::fence();
    }
  }
  for (; anI + L::kWidth <= theCount; anI += L::kWidth)
  {
    L x, y, z;
    load3(theIn + 3 * anI, x, y, z);
    theOp(x, y, z);
    store3(theOut + 3 * anI, x, y, z);
  }
  for (; anI < theCount; ++anI)
  {
    oneRow(theOp, theIn + 3 * anI, theOut + 3 * anI);
  }
}

//! The matrix product of gp_XYZ::Multiply(gp_Mat): each row of M against (x, y, z), left to right.
template <class L> inline void multiplyMatrix(const double* theM, L& x, L& y, L& z)
{
  const L aX = L::splat(theM[0]) * x + L::splat(theM[1]) * y + L::splat(theM[2]) * z;
  const L aY = L::splat(theM[3]) * x + L::splat(theM[4]) * y + L::splat(theM[5]) * z;
  z = L::splat(theM[6]) * x + L::splat(theM[7]) * y + L::splat(theM[8]) * z;
  x = aX;
  y = aY;
}

//! (x, y, z) + theT, coordinate by coordinate (gp_XYZ::Add).
template <class L> inline void shift(const double* theT, L& x, L& y, L& z)
{
  x = x + L::splat(theT[0]);
  y = y + L::splat(theT[1]);
  z = z + L::splat(theT[2]);
}

//! (x, y, z) * theS (gp_XYZ::Multiply(Standard_Real)).
template <class L> inline void scale(const double theS, L& x, L& y, L& z)
{
  const L aS = L::splat(theS);
  x = x * aS;
  y = y * aS;
  z = z * aS;
}

//! -(x, y, z), the signs flipped (gp_XYZ::Reverse).
template <class L> inline void reverse(L& x, L& y, L& z)
{
  x = negated(x);
  y = negated(y);
  z = negated(z);
}

//! Runs one kind of work over theCount rows with lane type L.
template <class L>
inline void runRows(const RowWork theWork, const Affine& theAffine, const Rotation& theRotation, const double* theIn,
                    double* theOut, const std::size_t theCount)
{
  // Local copies: the output rows cannot alias them, so their numbers are loaded (and splatted) once, before
  // the loop, not once per block after every store.
  const Affine anA = theAffine;
  const Rotation aR = theRotation;
  switch (theWork)
  {
  case RowWork::Translate:
    forEachRow<L>([&anA](auto& x, auto& y, auto& z) { shift(anA.t, x, y, z); }, theIn, theOut, theCount);
    break;
  case RowWork::ScaleShift:
    forEachRow<L>(
        [&anA](auto& x, auto& y, auto& z)
        {
          scale(anA.s, x, y, z);
          shift(anA.t, x, y, z);
        },
        theIn, theOut, theCount);
    break;
  case RowWork::ReverseShift:
    forEachRow<L>(
        [&anA](auto& x, auto& y, auto& z)
        {
          reverse(x, y, z);
          shift(anA.t, x, y, z);
        },
        theIn, theOut, theCount);
    break;
  case RowWork::Affine:
    forEachRow<L>(
        [&anA](auto& x, auto& y, auto& z)
        {
          multiplyMatrix(anA.m, x, y, z);
          if (anA.scaled)
          {
            scale(anA.s, x, y, z);
          }
          shift(anA.t, x, y, z);
        },
        theIn, theOut, theCount);
    break;
  case RowWork::Reverse:
    forEachRow<L>([](auto& x, auto& y, auto& z) { reverse(x, y, z); }, theIn, theOut, theCount);
    break;
  case RowWork::Scale:
    forEachRow<L>([&anA](auto& x, auto& y, auto& z) { scale(anA.s, x, y, z); }, theIn, theOut, theCount);
    break;
  case RowWork::Linear:
    forEachRow<L>([&anA](auto& x, auto& y, auto& z) { multiplyMatrix(anA.m, x, y, z); }, theIn, theOut, theCount);
    break;
  case RowWork::Direction:
    forEachRow<L>(
        [&anA](auto& x, auto& y, auto& z)
        {
          multiplyMatrix(anA.m, x, y, z);
          const auto aLength = squareRoot(x * x + y * y + z * z);
          x = x / aLength;
          y = y / aLength;
          z = z / aLength;
          if (anA.flipped)
          {
            reverse(x, y, z);
          }
        },
        theIn, theOut, theCount);
    break;
  case RowWork::Rotate:
    forEachRow<L>(
        [&aR](auto& x, auto& y, auto& z)
        {
          using T = typename std::remove_reference<decltype(x)>::type;
          const T qx = T::splat(aR.x);
          const T qy = T::splat(aR.y);
          const T qz = T::splat(aR.z);
          const T qw = T::splat(aR.w);
          // The pure quaternion (x, y, z, 0) times q, then q times that, vector part only.
          const T px = x * qw + z * qy - y * qz;
          const T py = y * qw + x * qz - z * qx;
          const T pz = z * qw + y * qx - x * qy;
          const T pw = x * qx + y * qy + z * qz;
          x = qw * px + qx * pw + qy * pz - qz * py;
          y = qw * py + qy * pw + qz * px - qx * pz;
          z = qw * pz + qz * pw + qx * py - qy * px;
          scale(aR.k, x, y, z);
        },
        theIn, theOut, theCount);
    break;
  }
}

//! (ax, ay, az, aw) * (bx, by, bz, bw), as gp_Quaternion::Multiplied writes it: each component summed left to
//! right.
template <class L>
inline void quaternionProduct(const L ax, const L ay, const L az, const L aw, const L bx, const L by, const L bz,
                              const L bw, L& x, L& y, L& z, L& w)
{
  x = aw * bx + ax * bw + ay * bz - az * by;
  y = aw * by + ay * bw + az * bx - ax * bz;
  z = aw * bz + az * bw + ax * by - ay * bx;
  w = aw * bw - ax * bx - ay * by - az * bz;
}

//! The entries of gp_Quaternion::GetMatrix, row by row, into theM.
template <class L> inline void rotationMatrix(const L x, const L y, const L z, const L w, L theM[9])
{
  const L aS = L::splat(2.0) / (x * x + y * y + z * z + w * w);
  const L x2 = x * aS;
  const L y2 = y * aS;
  const L z2 = z * aS;
  const L xx = x * x2, xy = x * y2, xz = x * z2;
  const L yy = y * y2, yz = y * z2, zz = z * z2;
  const L wx = w * x2, wy = w * y2, wz = w * z2;
  const L aOne = L::splat(1.0);
  theM[0] = aOne - (yy + zz);
  theM[1] = xy - wz;
  theM[2] = xz + wy;
  theM[3] = xy + wz;
  theM[4] = aOne - (xx + zz);
  theM[5] = yz - wx;
  theM[6] = xz - wy;
  theM[7] = yz + wx;
  theM[8] = aOne - (xx + yy);
}

//! Runs one kind of work over theCount rows of four with lane type L: blocks of L's width, then one by one, each
//! block read before it is written (the output rows are of four doubles, or of nine for QuadWork::Matrix).
template <class L>
inline void runQuads(const QuadWork theWork, const double theQ[4], const double* theIn, double* theOut,
                     const std::size_t theCount)
{
  const double aQ[4] = {theQ[0], theQ[1], theQ[2], theQ[3]};
  std::size_t anI = 0;
  const auto aBlock = [&aQ, theWork](auto theLanes, const double* theRows, double* theResult)
  {
    using T = decltype(theLanes);
    T x, y, z, w;
    load4(theRows, x, y, z, w);
    if (theWork == QuadWork::Matrix)
    {
      T aM[9];
      rotationMatrix(x, y, z, w, aM);
      if constexpr (T::kWidth == 1)
      {
        for (int k = 0; k < 9; ++k)
        {
          storeLanes(theResult + k, aM[k]);
        }
      }
      else
      {
        double aLanes[9][T::kWidth];
        for (int k = 0; k < 9; ++k)
        {
          storeLanes(aLanes[k], aM[k]);
        }
        for (std::size_t aRow = 0; aRow < T::kWidth; ++aRow)
        {
          for (int k = 0; k < 9; ++k)
          {
            theResult[9 * aRow + k] = aLanes[k][aRow];
          }
        }
      }
      return;
    }
    const T qx = T::splat(aQ[0]), qy = T::splat(aQ[1]), qz = T::splat(aQ[2]), qw = T::splat(aQ[3]);
    T rx, ry, rz, rw;
    if (theWork == QuadWork::Multiply)
    {
      quaternionProduct(x, y, z, w, qx, qy, qz, qw, rx, ry, rz, rw);
    }
    else
    {
      quaternionProduct(qx, qy, qz, qw, x, y, z, w, rx, ry, rz, rw);
    }
    store4(theResult, rx, ry, rz, rw);
  };
  const std::size_t anOutRow = theWork == QuadWork::Matrix ? 9 : 4;
  for (; anI + L::kWidth <= theCount; anI += L::kWidth)
  {
    aBlock(L(), theIn + 4 * anI, theOut + anOutRow * anI);
  }
  for (; anI < theCount; ++anI)
  {
    aBlock(Lane1(), theIn + 4 * anI, theOut + anOutRow * anI);
  }
}

} // namespace

} // namespace TKMathLite_BatchKernels

TKMATHLITE_NS_END

#endif
