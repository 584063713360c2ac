// TKMath-lite: batch transforms, one gp_Trsf or gp_Quaternion applied to a whole array, beyond OCCT's API.
#ifndef TKMathLite_TKMathLite_Batch_hxx
#define TKMathLite_TKMathLite_Batch_hxx

#include "gp_Dir.hxx"
#include "gp_Mat.hxx"
#include "gp_Pnt.hxx"
#include "gp_Quaternion.hxx"
#include "gp_Trsf.hxx"
#include "gp_Vec.hxx"
#include "gp_XYZ.hxx"

#include <cstddef>

TKMATHLITE_NS_BEGIN

//! Batch forms of gp members: each element of the output gets, bit for bit, what the scalar member gives that
//! element (OCCT's compiled result; a header-inline member as compiled without contraction). The arrays are
//! contiguous; theCount may be 0 (no pointer is then read) and an array is otherwise never null (else
//! Standard_ProgramError). An output of the input's type may be the input itself or overlap it anywhere: the
//! result is as if every input were read before any output is written. The gp_Trsf or gp_Quaternion applied is read
//! once, before. Rows of three doubles (x, y, z) are gp_XYZ's coordinates. SSE2, AVX2 or AVX-512F (chosen at run
//! time) without FMA.
namespace TKMathLite
{

//! The instruction sets the batch functions can run with.
enum class BatchIsa
{
  Scalar, //!< one element at a time
  Sse2,   //!< two elements at a time
  Avx2,   //!< four elements at a time (where the CPU has AVX2)
  Avx512  //!< eight elements at a time (where the CPU has AVX-512F)
};

//! The instruction set in use: the best the CPU has, unless pinned by SetBatchIsa.
Standard_EXPORT BatchIsa BatchIsaInUse();

//! Pins the instruction set (for tests and measurements; the results are the same); one the CPU lacks gives
//! the best it has. Returns the one now in use.
Standard_EXPORT BatchIsa SetBatchIsa(BatchIsa theIsa);

//! thePoints[i].Transform(theT) for every i.
Standard_EXPORT void Transform(const gp_Trsf& theT, gp_Pnt* thePoints, std::size_t theCount);
//! theOut[i] = theIn[i].Transformed(theT).
Standard_EXPORT void Transform(const gp_Trsf& theT, const gp_Pnt* theIn, gp_Pnt* theOut, std::size_t theCount);
//! theVectors[i].Transform(theT) for every i.
Standard_EXPORT void Transform(const gp_Trsf& theT, gp_Vec* theVectors, std::size_t theCount);
//! theOut[i] = theIn[i].Transformed(theT).
Standard_EXPORT void Transform(const gp_Trsf& theT, const gp_Vec* theIn, gp_Vec* theOut, std::size_t theCount);
//! theDirections[i].Transform(theT) for every i (a degenerate matrix gives NaN, as the member does).
Standard_EXPORT void Transform(const gp_Trsf& theT, gp_Dir* theDirections, std::size_t theCount);
//! theOut[i] = theIn[i].Transformed(theT).
Standard_EXPORT void Transform(const gp_Trsf& theT, const gp_Dir* theIn, gp_Dir* theOut, std::size_t theCount);
//! theT.Transforms(theCoords[i]) for every i (matrix, scale unless 1, translation, whatever the form).
Standard_EXPORT void Transforms(const gp_Trsf& theT, gp_XYZ* theCoords, std::size_t theCount);
//! theOut[i] = theIn[i] after theT.Transforms.
Standard_EXPORT void Transforms(const gp_Trsf& theT, const gp_XYZ* theIn, gp_XYZ* theOut, std::size_t theCount);

//! Rows of three read as points: gp_Pnt::Transform of each.
Standard_EXPORT void TransformPoints(const gp_Trsf& theT, const double (*theIn)[3], double (*theOut)[3],
                                     std::size_t theCount);
//! Rows of three read as vectors: gp_Vec::Transform of each.
Standard_EXPORT void TransformVectors(const gp_Trsf& theT, const double (*theIn)[3], double (*theOut)[3],
                                      std::size_t theCount);
//! Rows of three read as directions: gp_Dir::Transform of each (the rows are not normalised first).
Standard_EXPORT void TransformDirections(const gp_Trsf& theT, const double (*theIn)[3], double (*theOut)[3],
                                         std::size_t theCount);
//! Rows of three read as coordinates: gp_Trsf::Transforms of each.
Standard_EXPORT void TransformCoords(const gp_Trsf& theT, const double (*theIn)[3], double (*theOut)[3],
                                     std::size_t theCount);

//! theVectors[i] = theQ.Multiply(theVectors[i]) (gp_Quaternion * gp_Vec) for every i.
Standard_EXPORT void Rotate(const gp_Quaternion& theQ, gp_Vec* theVectors, std::size_t theCount);
//! theOut[i] = theQ.Multiply(theIn[i]).
Standard_EXPORT void Rotate(const gp_Quaternion& theQ, const gp_Vec* theIn, gp_Vec* theOut, std::size_t theCount);
//! Rows of three read as vectors: theQ.Multiply(gp_Vec) of each.
Standard_EXPORT void RotateVectors(const gp_Quaternion& theQ, const double (*theIn)[3], double (*theOut)[3],
                                   std::size_t theCount);

//! theOut[i] = theIn[i] * theQ (gp_Quaternion::Multiply: theQ applied first).
Standard_EXPORT void Multiply(const gp_Quaternion& theQ, const gp_Quaternion* theIn, gp_Quaternion* theOut,
                              std::size_t theCount);
//! theOut[i] = theQ * theIn[i] (theQ applied last).
Standard_EXPORT void PreMultiply(const gp_Quaternion& theQ, const gp_Quaternion* theIn, gp_Quaternion* theOut,
                                 std::size_t theCount);
//! theOut[i] = theIn[i].GetMatrix().
Standard_EXPORT void GetMatrix(const gp_Quaternion* theIn, gp_Mat* theOut, std::size_t theCount);

//! theOut[i] = theIn[i] * theT (gp_Trsf::Multiply: theT applied first).
Standard_EXPORT void Multiply(const gp_Trsf& theT, const gp_Trsf* theIn, gp_Trsf* theOut, std::size_t theCount);
//! theOut[i] = theT * theIn[i] (gp_Trsf::PreMultiply: theT applied last).
Standard_EXPORT void PreMultiply(const gp_Trsf& theT, const gp_Trsf* theIn, gp_Trsf* theOut, std::size_t theCount);

} // namespace TKMathLite

TKMATHLITE_NS_END

#endif
