// TKMath-lite: the batch functions of TKMathLite_Batch.hxx: what each gp_Trsf form does to each kind of element,
// the instruction set in use, and the overlaps of input and output.
#include "TKMathLite_Batch.hxx"

#include "Standard_ProgramError.hxx"
#include "TKMathLite_BatchKernels.hxx"

#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>

TKMATHLITE_NS_BEGIN

namespace TKMathLite_BatchKernels
{
// TKMathLite_BatchAvx2.cxx and TKMathLite_BatchAvx512.cxx.
void runRowsAvx2(RowWork theWork, const Affine& theA, const Rotation& theR, const double* theIn, double* theOut,
                 std::size_t theCount);
void runRowsAvx512(RowWork theWork, const Affine& theA, const Rotation& theR, const double* theIn, double* theOut,
                   std::size_t theCount);
void runQuadsAvx2(QuadWork theWork, const double theQ[4], const double* theIn, double* theOut, std::size_t theCount);
void runQuadsAvx512(QuadWork theWork, const double theQ[4], const double* theIn, double* theOut, std::size_t theCount);
} // namespace TKMathLite_BatchKernels

namespace
{
using namespace TKMathLite_BatchKernels;
using TKMathLite::BatchIsa;

// The element types are read and written as rows of doubles: they hold exactly their coordinates.
static_assert(sizeof(gp_XYZ) == 3 * sizeof(double) && std::is_standard_layout<gp_XYZ>::value, "gp_XYZ layout");
static_assert(sizeof(gp_Pnt) == sizeof(gp_XYZ) && std::is_standard_layout<gp_Pnt>::value, "gp_Pnt layout");
static_assert(sizeof(gp_Vec) == sizeof(gp_XYZ) && std::is_standard_layout<gp_Vec>::value, "gp_Vec layout");
static_assert(sizeof(gp_Dir) == sizeof(gp_XYZ) && std::is_standard_layout<gp_Dir>::value, "gp_Dir layout");
static_assert(sizeof(gp_Quaternion) == 4 * sizeof(double) && std::is_standard_layout<gp_Quaternion>::value,
              "gp_Quaternion layout");
static_assert(sizeof(gp_Mat) == 9 * sizeof(double) && std::is_standard_layout<gp_Mat>::value, "gp_Mat layout");

//! The best instruction set of this CPU.
BatchIsa bestIsa()
{
#if defined(TKMATHLITE_BATCH_X86)
  if (__builtin_cpu_supports("avx512f"))
  {
    return BatchIsa::Avx512;
  }
  return __builtin_cpu_supports("avx2") ? BatchIsa::Avx2 : BatchIsa::Sse2;
#else
  return BatchIsa::Scalar;
#endif
}

//! The instruction set in use (an int of BatchIsa), chosen on first use.
std::atomic<int>& isaInUse()
{
  static std::atomic<int> anIsa(static_cast<int>(bestIsa()));
  return anIsa;
}

void checkArrays(const void* theIn, const void* theOut, const std::size_t theCount)
{
  if (theCount != 0 && (theIn == nullptr || theOut == nullptr))
  {
    throw Standard_ProgramError("TKMathLite batch: null array with a non-zero count");
  }
}

//! True when theOut starts inside theIn's theBytes, after its start: a forward pass would overwrite
//! inputs not yet read.
bool outputAhead(const void* theIn, const void* theOut, const std::size_t theBytes)
{
  const std::uintptr_t anIn = reinterpret_cast<std::uintptr_t>(theIn);
  const std::uintptr_t anOut = reinterpret_cast<std::uintptr_t>(theOut);
  return anOut > anIn && anOut - anIn < theBytes;
}

//! Runs theWork over theCount rows of three with the instruction set in use.
void runRows(const RowWork theWork, const Affine& theA, const Rotation& theR, const double* theIn, double* theOut,
             const std::size_t theCount)
{
  checkArrays(theIn, theOut, theCount);
  if (theCount == 0)
  {
    return;
  }
  if (outputAhead(theIn, theOut, 3 * sizeof(double) * theCount))
  {
    // Backwards, one row at a time: each row is read before it is written, and what a row's output
    // overwrites is input of rows already done.
    for (std::size_t anI = theCount; anI-- > 0;)
    {
      TKMathLite_BatchKernels::runRows<Lane1>(theWork, theA, theR, theIn + 3 * anI, theOut + 3 * anI, 1);
    }
    return;
  }
  switch (static_cast<BatchIsa>(isaInUse().load(std::memory_order_relaxed)))
  {
#if defined(TKMATHLITE_BATCH_X86)
  case BatchIsa::Avx512:
    runRowsAvx512(theWork, theA, theR, theIn, theOut, theCount);
    return;
  case BatchIsa::Avx2:
    runRowsAvx2(theWork, theA, theR, theIn, theOut, theCount);
    return;
  case BatchIsa::Sse2:
    TKMathLite_BatchKernels::runRows<Lane2>(theWork, theA, theR, theIn, theOut, theCount);
    return;
#endif
  default:
    TKMathLite_BatchKernels::runRows<Lane1>(theWork, theA, theR, theIn, theOut, theCount);
    return;
  }
}

//! Runs theWork over theCount quaternions (rows of four) with the instruction set in use; theQ is the quaternion
//! of the products (x, y, z, w).
void runQuads(const QuadWork theWork, const double theQ[4], const double* theIn, double* theOut,
              const std::size_t theCount)
{
  checkArrays(theIn, theOut, theCount);
  if (theCount == 0)
  {
    return;
  }
  if (theWork != QuadWork::Matrix && outputAhead(theIn, theOut, 4 * sizeof(double) * theCount))
  {
    // Backwards, one quaternion at a time, as runRows does.
    for (std::size_t anI = theCount; anI-- > 0;)
    {
      TKMathLite_BatchKernels::runQuads<Lane1>(theWork, theQ, theIn + 4 * anI, theOut + 4 * anI, 1);
    }
    return;
  }
  switch (static_cast<BatchIsa>(isaInUse().load(std::memory_order_relaxed)))
  {
#if defined(TKMATHLITE_BATCH_X86)
  case BatchIsa::Avx512:
    runQuadsAvx512(theWork, theQ, theIn, theOut, theCount);
    return;
  case BatchIsa::Avx2:
    runQuadsAvx2(theWork, theQ, theIn, theOut, theCount);
    return;
  case BatchIsa::Sse2:
    TKMathLite_BatchKernels::runQuads<Lane2>(theWork, theQ, theIn, theOut, theCount);
    return;
#endif
  default:
    TKMathLite_BatchKernels::runQuads<Lane1>(theWork, theQ, theIn, theOut, theCount);
    return;
  }
}

//! Rows copied unchanged (the forms that leave an element as it is).
void copyRows(const double* theIn, double* theOut, const std::size_t theCount)
{
  checkArrays(theIn, theOut, theCount);
  if (theCount != 0 && theIn != theOut)
  {
    std::memmove(theOut, theIn, 3 * sizeof(double) * theCount);
  }
}

//! The numbers of theT that the kernels use, with theMatrix as its matrix.
Affine affineOf(const gp_Trsf& theT, const gp_Mat& theMatrix)
{
  Affine anA;
  for (int aRow = 1; aRow <= 3; ++aRow)
  {
    for (int aCol = 1; aCol <= 3; ++aCol)
    {
      anA.m[3 * (aRow - 1) + aCol - 1] = theMatrix.Value(aRow, aCol);
    }
  }
  anA.t[0] = theT.TranslationPart().X();
  anA.t[1] = theT.TranslationPart().Y();
  anA.t[2] = theT.TranslationPart().Z();
  anA.s = theT.ScaleFactor();
  anA.scaled = anA.s != 1.0;
  anA.flipped = anA.s < 0.0;
  return anA;
}

const Rotation kNoRotation = {0.0, 0.0, 0.0, 1.0, 1.0};

// gp_Pnt::Transform, by form.
void pointRows(const gp_Trsf& theT, const double* theIn, double* theOut, const std::size_t theCount)
{
  const Affine anA = affineOf(theT, theT.HVectorialPart());
  switch (theT.Form())
  {
  case gp_Identity:
    copyRows(theIn, theOut, theCount);
    return;
  case gp_Translation:
    runRows(RowWork::Translate, anA, kNoRotation, theIn, theOut, theCount);
    return;
  case gp_Scale:
    runRows(RowWork::ScaleShift, anA, kNoRotation, theIn, theOut, theCount);
    return;
  case gp_PntMirror:
    runRows(RowWork::ReverseShift, anA, kNoRotation, theIn, theOut, theCount);
    return;
  default:
    runRows(RowWork::Affine, anA, kNoRotation, theIn, theOut, theCount);
    return;
  }
}

// gp_Vec::Transform, by form (the other forms multiply by VectorialPart(), scale included).
void vectorRows(const gp_Trsf& theT, const double* theIn, double* theOut, const std::size_t theCount)
{
  switch (theT.Form())
  {
  case gp_Identity:
  case gp_Translation:
    copyRows(theIn, theOut, theCount);
    return;
  case gp_PntMirror:
    runRows(RowWork::Reverse, affineOf(theT, theT.HVectorialPart()), kNoRotation, theIn, theOut, theCount);
    return;
  case gp_Scale:
    runRows(RowWork::Scale, affineOf(theT, theT.HVectorialPart()), kNoRotation, theIn, theOut, theCount);
    return;
  default:
    runRows(RowWork::Linear, affineOf(theT, theT.VectorialPart()), kNoRotation, theIn, theOut, theCount);
    return;
  }
}

// gp_Dir::Transform, by form.
void directionRows(const gp_Trsf& theT, const double* theIn, double* theOut, const std::size_t theCount)
{
  const Affine anA = affineOf(theT, theT.HVectorialPart());
  switch (theT.Form())
  {
  case gp_Identity:
  case gp_Translation:
    copyRows(theIn, theOut, theCount);
    return;
  case gp_PntMirror:
    runRows(RowWork::Reverse, anA, kNoRotation, theIn, theOut, theCount);
    return;
  case gp_Scale:
    if (anA.flipped)
    {
      runRows(RowWork::Reverse, anA, kNoRotation, theIn, theOut, theCount);
    }
    else
    {
      copyRows(theIn, theOut, theCount);
    }
    return;
  default:
    runRows(RowWork::Direction, anA, kNoRotation, theIn, theOut, theCount);
    return;
  }
}

// gp_Trsf::Transforms, whatever the form.
void coordRows(const gp_Trsf& theT, const double* theIn, double* theOut, const std::size_t theCount)
{
  runRows(RowWork::Affine, affineOf(theT, theT.HVectorialPart()), kNoRotation, theIn, theOut, theCount);
}

// gp_Quaternion::Multiply(gp_Vec).
void rotateRows(const gp_Quaternion& theQ, const double* theIn, double* theOut, const std::size_t theCount)
{
  const Rotation aR = {theQ.X(), theQ.Y(), theQ.Z(), theQ.W(), 1.0 / theQ.SquareNorm()};
  runRows(RowWork::Rotate, Affine(), aR, theIn, theOut, theCount);
}

template <class T> const double* rowsOf(const T* theArray) { return reinterpret_cast<const double*>(theArray); }
template <class T> double* rowsOf(T* theArray) { return reinterpret_cast<double*>(theArray); }
const double* rowsOf(const double (*theRows)[3]) { return theRows == nullptr ? nullptr : theRows[0]; }
double* rowsOf(double (*theRows)[3]) { return theRows == nullptr ? nullptr : theRows[0]; }

//! theOut[i] = theStep(theIn[i]) one element at a time, in the order that keeps overlaps right.
template <class T, class Step>
void eachElement(const T* theIn, T* theOut, const std::size_t theCount, const Step& theStep)
{
  checkArrays(theIn, theOut, theCount);
  if (theCount == 0)
  {
    return;
  }
  if (outputAhead(theIn, theOut, sizeof(T) * theCount))
  {
    for (std::size_t anI = theCount; anI-- > 0;)
    {
      const T anElement = theIn[anI];
      theOut[anI] = theStep(anElement);
    }
    return;
  }
  for (std::size_t anI = 0; anI < theCount; ++anI)
  {
    const T anElement = theIn[anI];
    theOut[anI] = theStep(anElement);
  }
}

} // namespace

namespace TKMathLite
{

BatchIsa BatchIsaInUse() { return static_cast<BatchIsa>(isaInUse().load(std::memory_order_relaxed)); }

BatchIsa SetBatchIsa(const BatchIsa theIsa)
{
  const BatchIsa aBest = bestIsa();
  const BatchIsa anIsa = static_cast<int>(theIsa) > static_cast<int>(aBest) ? aBest : theIsa;
  isaInUse().store(static_cast<int>(anIsa), std::memory_order_relaxed);
  return anIsa;
}

void Transform(const gp_Trsf& theT, gp_Pnt* thePoints, const std::size_t theCount)
{
  pointRows(theT, rowsOf(thePoints), rowsOf(thePoints), theCount);
}
void Transform(const gp_Trsf& theT, const gp_Pnt* theIn, gp_Pnt* theOut, const std::size_t theCount)
{
  pointRows(theT, rowsOf(theIn), rowsOf(theOut), theCount);
}
void Transform(const gp_Trsf& theT, gp_Vec* theVectors, const std::size_t theCount)
{
  vectorRows(theT, rowsOf(theVectors), rowsOf(theVectors), theCount);
}
void Transform(const gp_Trsf& theT, const gp_Vec* theIn, gp_Vec* theOut, const std::size_t theCount)
{
  vectorRows(theT, rowsOf(theIn), rowsOf(theOut), theCount);
}
void Transform(const gp_Trsf& theT, gp_Dir* theDirections, const std::size_t theCount)
{
  directionRows(theT, rowsOf(theDirections), rowsOf(theDirections), theCount);
}
void Transform(const gp_Trsf& theT, const gp_Dir* theIn, gp_Dir* theOut, const std::size_t theCount)
{
  directionRows(theT, rowsOf(theIn), rowsOf(theOut), theCount);
}
void Transforms(const gp_Trsf& theT, gp_XYZ* theCoords, const std::size_t theCount)
{
  coordRows(theT, rowsOf(theCoords), rowsOf(theCoords), theCount);
}
void Transforms(const gp_Trsf& theT, const gp_XYZ* theIn, gp_XYZ* theOut, const std::size_t theCount)
{
  coordRows(theT, rowsOf(theIn), rowsOf(theOut), theCount);
}

void TransformPoints(const gp_Trsf& theT, const double (*theIn)[3], double (*theOut)[3], const std::size_t theCount)
{
  pointRows(theT, rowsOf(theIn), rowsOf(theOut), theCount);
}
void TransformVectors(const gp_Trsf& theT, const double (*theIn)[3], double (*theOut)[3], const std::size_t theCount)
{
  vectorRows(theT, rowsOf(theIn), rowsOf(theOut), theCount);
}
void TransformDirections(const gp_Trsf& theT, const double (*theIn)[3], double (*theOut)[3], const std::size_t theCount)
{
  directionRows(theT, rowsOf(theIn), rowsOf(theOut), theCount);
}
void TransformCoords(const gp_Trsf& theT, const double (*theIn)[3], double (*theOut)[3], const std::size_t theCount)
{
  coordRows(theT, rowsOf(theIn), rowsOf(theOut), theCount);
}

void Rotate(const gp_Quaternion& theQ, gp_Vec* theVectors, const std::size_t theCount)
{
  rotateRows(theQ, rowsOf(theVectors), rowsOf(theVectors), theCount);
}
void Rotate(const gp_Quaternion& theQ, const gp_Vec* theIn, gp_Vec* theOut, const std::size_t theCount)
{
  rotateRows(theQ, rowsOf(theIn), rowsOf(theOut), theCount);
}
void RotateVectors(const gp_Quaternion& theQ, const double (*theIn)[3], double (*theOut)[3], const std::size_t theCount)
{
  rotateRows(theQ, rowsOf(theIn), rowsOf(theOut), theCount);
}

void Multiply(const gp_Quaternion& theQ, const gp_Quaternion* theIn, gp_Quaternion* theOut, const std::size_t theCount)
{
  const double aQ[4] = {theQ.X(), theQ.Y(), theQ.Z(), theQ.W()};
  runQuads(QuadWork::Multiply, aQ, reinterpret_cast<const double*>(theIn), reinterpret_cast<double*>(theOut), theCount);
}
void PreMultiply(const gp_Quaternion& theQ, const gp_Quaternion* theIn, gp_Quaternion* theOut,
                 const std::size_t theCount)
{
  const double aQ[4] = {theQ.X(), theQ.Y(), theQ.Z(), theQ.W()};
  runQuads(QuadWork::PreMultiply, aQ, reinterpret_cast<const double*>(theIn), reinterpret_cast<double*>(theOut),
           theCount);
}
void GetMatrix(const gp_Quaternion* theIn, gp_Mat* theOut, const std::size_t theCount)
{
  const double aNone[4] = {0.0, 0.0, 0.0, 1.0};
  runQuads(QuadWork::Matrix, aNone, reinterpret_cast<const double*>(theIn), reinterpret_cast<double*>(theOut),
           theCount);
}

void Multiply(const gp_Trsf& theT, const gp_Trsf* theIn, gp_Trsf* theOut, const std::size_t theCount)
{
  const gp_Trsf aT = theT;
  eachElement(theIn, theOut, theCount,
              [&aT](const gp_Trsf& theE)
              {
                gp_Trsf aResult = theE;
                aResult.Multiply(aT);
                return aResult;
              });
}
void PreMultiply(const gp_Trsf& theT, const gp_Trsf* theIn, gp_Trsf* theOut, const std::size_t theCount)
{
  const gp_Trsf aT = theT;
  eachElement(theIn, theOut, theCount,
              [&aT](const gp_Trsf& theE)
              {
                gp_Trsf aResult = theE;
                aResult.PreMultiply(aT);
                return aResult;
              });
}

} // namespace TKMathLite

TKMATHLITE_NS_END
