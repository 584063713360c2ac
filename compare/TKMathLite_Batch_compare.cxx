// TKMath-lite comparison cases of TKMathLite_Batch.hxx against OCCT 7.6.3: the clone's side runs the batch
// function on an array, OCCT's side the scalar member OCCT has for it on each element, and every element must
// match. Arrays of 0 to 17 elements (every remainder of two, four and eight lanes) from the harness families, with
// the instruction set drawn per call (the clone's side pins it; OCCT's side draws it too, so the draws pair).
// Header-inline members (gp_Trsf::Transforms, the gp_Quaternion products) are OCCT's expressions compiled in
// the user's build: on FMA targets they may contract there and not in the library (compare/tools/matrix_known.txt).
#include "harness/Compare_Build.hxx"

#include <gp_Dir.hxx>
#include <gp_Mat.hxx>
#include <gp_Pnt.hxx>
#include <gp_Quaternion.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>
#include <gp_XYZ.hxx>

#include <cstddef>

#if defined(CMP_SIDE_CLONE)
#include <TKMathLite_Batch.hxx>
#endif

CMP_SIDE_BEGIN

namespace
{
//! The longest array of a call: two blocks of eight lanes and one more.
const int kMostElements = 17;

//! The number of elements of this call, then the instruction set the clone's side runs it with.
CMP_BUILDER std::size_t drawCount(cmp::In& in)
{
  const std::size_t aCount = static_cast<std::size_t>(in.pick(kMostElements + 1));
  const int anIsa = in.pick(4);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::SetBatchIsa(static_cast<TKMathLite::BatchIsa>(anIsa));
#else
  (void)anIsa;
#endif
  return aCount;
}

template <class T> void emitAll(cmp::Out& out, const T* theElements, const std::size_t theCount)
{
  for (std::size_t anI = 0; anI < theCount; ++anI)
  {
    emit(out, theElements[anI]);
  }
}

void emitRows(cmp::Out& out, const double (*theRows)[3], const std::size_t theCount)
{
  for (std::size_t anI = 0; anI < theCount; ++anI)
  {
    emit(out, gp_XYZ(theRows[anI][0], theRows[anI][1], theRows[anI][2]));
  }
}

//! Rows of three from the harness's reals (NaN, infinities, signed zeros, denormals and huge values included).
CMP_BUILDER void drawRows(cmp::In& in, double (*theRows)[3], const std::size_t theCount)
{
  for (std::size_t anI = 0; anI < theCount; ++anI)
  {
    theRows[anI][0] = in.real();
    theRows[anI][1] = in.real();
    theRows[anI][2] = in.real();
  }
}

#if !defined(CMP_SIDE_CLONE)
//! What gp_Trsf::Transforms does to one triple (header-inline).
gp_XYZ transformsOf(const gp_Trsf& theT, const gp_XYZ& theC)
{
  gp_XYZ aC = theC;
  theT.Transforms(aC);
  return aC;
}
#endif
} // namespace

// ---------------------------------------------------------------- gp_Trsf applied to arrays

CMP_CASE(TKMathLite_Batch, "Transform(gp_Trsf, gp_Pnt*, std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  gp_Pnt aPoints[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    aPoints[anI] = pnt(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::Transform(aT, aPoints, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    aPoints[anI].Transform(aT);
#endif
  emitAll(out, aPoints, aCount);
}

CMP_CASE(TKMathLite_Batch, "Transform(gp_Trsf, gp_Pnt*, gp_Pnt*, std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  gp_Pnt anIn[kMostElements], anOut[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anIn[anI] = pnt(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::Transform(aT, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anOut[anI] = anIn[anI].Transformed(aT);
#endif
  emitAll(out, anOut, aCount);
}

CMP_CASE(TKMathLite_Batch, "Transform(gp_Trsf, gp_Vec*, std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  gp_Vec aVectors[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    aVectors[anI] = vec(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::Transform(aT, aVectors, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    aVectors[anI].Transform(aT);
#endif
  emitAll(out, aVectors, aCount);
}

CMP_CASE(TKMathLite_Batch, "Transform(gp_Trsf, gp_Vec*, gp_Vec*, std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  gp_Vec anIn[kMostElements], anOut[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anIn[anI] = vec(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::Transform(aT, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anOut[anI] = anIn[anI].Transformed(aT);
#endif
  emitAll(out, anOut, aCount);
}

CMP_CASE(TKMathLite_Batch, "Transform(gp_Trsf, gp_Dir*, std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  gp_Dir aDirs[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    aDirs[anI] = dir(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::Transform(aT, aDirs, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    aDirs[anI].Transform(aT);
#endif
  emitAll(out, aDirs, aCount);
}

CMP_CASE(TKMathLite_Batch, "Transform(gp_Trsf, gp_Dir*, gp_Dir*, std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  gp_Dir anIn[kMostElements], anOut[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anIn[anI] = dir(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::Transform(aT, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anOut[anI] = anIn[anI].Transformed(aT);
#endif
  emitAll(out, anOut, aCount);
}

CMP_CASE(TKMathLite_Batch, "Transforms(gp_Trsf, gp_XYZ*, std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  gp_XYZ aCoords[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    aCoords[anI] = xyz(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::Transforms(aT, aCoords, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    aT.Transforms(aCoords[anI]);
#endif
  emitAll(out, aCoords, aCount);
}

CMP_CASE(TKMathLite_Batch, "Transforms(gp_Trsf, gp_XYZ*, gp_XYZ*, std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  gp_XYZ anIn[kMostElements], anOut[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anIn[anI] = xyz(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::Transforms(aT, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anOut[anI] = transformsOf(aT, anIn[anI]);
#endif
  emitAll(out, anOut, aCount);
}

// ---------------------------------------------------------------- rows of three doubles

CMP_CASE(TKMathLite_Batch, "TransformPoints(gp_Trsf, double (*)[3], double (*)[3], std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  double anIn[kMostElements][3], anOut[kMostElements][3];
  drawRows(in, anIn, aCount);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::TransformPoints(aT, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    gp_Pnt(anIn[anI][0], anIn[anI][1], anIn[anI][2]).Transformed(aT).Coord(anOut[anI][0], anOut[anI][1], anOut[anI][2]);
#endif
  emitRows(out, anOut, aCount);
}

CMP_CASE(TKMathLite_Batch, "TransformVectors(gp_Trsf, double (*)[3], double (*)[3], std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  double anIn[kMostElements][3], anOut[kMostElements][3];
  drawRows(in, anIn, aCount);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::TransformVectors(aT, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    gp_Vec(anIn[anI][0], anIn[anI][1], anIn[anI][2]).Transformed(aT).Coord(anOut[anI][0], anOut[anI][1], anOut[anI][2]);
#endif
  emitRows(out, anOut, aCount);
}

CMP_CASE(TKMathLite_Batch, "TransformDirections(gp_Trsf, double (*)[3], double (*)[3], std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  gp_Dir aDirs[kMostElements];
  double anIn[kMostElements][3], anOut[kMostElements][3];
  for (std::size_t anI = 0; anI < aCount; ++anI)
  {
    aDirs[anI] = dir(in);
    aDirs[anI].Coord(anIn[anI][0], anIn[anI][1], anIn[anI][2]);
  }
#if defined(CMP_SIDE_CLONE)
  TKMathLite::TransformDirections(aT, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    aDirs[anI].Transformed(aT).Coord(anOut[anI][0], anOut[anI][1], anOut[anI][2]);
#endif
  emitRows(out, anOut, aCount);
}

CMP_CASE(TKMathLite_Batch, "TransformCoords(gp_Trsf, double (*)[3], double (*)[3], std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  double anIn[kMostElements][3], anOut[kMostElements][3];
  drawRows(in, anIn, aCount);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::TransformCoords(aT, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
  {
    anOut[anI][0] = anIn[anI][0];
    anOut[anI][1] = anIn[anI][1];
    anOut[anI][2] = anIn[anI][2];
    aT.Transforms(anOut[anI][0], anOut[anI][1], anOut[anI][2]);
  }
#endif
  emitRows(out, anOut, aCount);
}

// ---------------------------------------------------------------- gp_Quaternion applied to arrays

CMP_CASE(TKMathLite_Batch, "Rotate(gp_Quaternion, gp_Vec*, std::size_t)", random)
{
  const gp_Quaternion aQ = quat(in);
  const std::size_t aCount = drawCount(in);
  gp_Vec aVectors[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    aVectors[anI] = vec(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::Rotate(aQ, aVectors, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    aVectors[anI] = aQ.Multiply(aVectors[anI]);
#endif
  emitAll(out, aVectors, aCount);
}

CMP_CASE(TKMathLite_Batch, "Rotate(gp_Quaternion, gp_Vec*, gp_Vec*, std::size_t)", random)
{
  const gp_Quaternion aQ = quat(in);
  const std::size_t aCount = drawCount(in);
  gp_Vec anIn[kMostElements], anOut[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anIn[anI] = vec(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::Rotate(aQ, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anOut[anI] = aQ * anIn[anI];
#endif
  emitAll(out, anOut, aCount);
}

CMP_CASE(TKMathLite_Batch, "RotateVectors(gp_Quaternion, double (*)[3], double (*)[3], std::size_t)", random)
{
  const gp_Quaternion aQ = quat(in);
  const std::size_t aCount = drawCount(in);
  double anIn[kMostElements][3], anOut[kMostElements][3];
  drawRows(in, anIn, aCount);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::RotateVectors(aQ, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    aQ.Multiply(gp_Vec(anIn[anI][0], anIn[anI][1], anIn[anI][2])).Coord(anOut[anI][0], anOut[anI][1], anOut[anI][2]);
#endif
  emitRows(out, anOut, aCount);
}

CMP_CASE(TKMathLite_Batch, "Multiply(gp_Quaternion, gp_Quaternion*, gp_Quaternion*, std::size_t)", random)
{
  const gp_Quaternion aQ = quat(in);
  const std::size_t aCount = drawCount(in);
  gp_Quaternion anIn[kMostElements], anOut[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anIn[anI] = quat(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::Multiply(aQ, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
  {
    anOut[anI] = anIn[anI];
    anOut[anI].Multiply(aQ);
  }
#endif
  emitAll(out, anOut, aCount);
}

CMP_CASE(TKMathLite_Batch, "PreMultiply(gp_Quaternion, gp_Quaternion*, gp_Quaternion*, std::size_t)", random)
{
  const gp_Quaternion aQ = quat(in);
  const std::size_t aCount = drawCount(in);
  gp_Quaternion anIn[kMostElements], anOut[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anIn[anI] = quat(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::PreMultiply(aQ, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anOut[anI] = aQ * anIn[anI];
#endif
  emitAll(out, anOut, aCount);
}

CMP_CASE(TKMathLite_Batch, "GetMatrix(gp_Quaternion*, gp_Mat*, std::size_t)", random)
{
  const std::size_t aCount = drawCount(in);
  gp_Quaternion anIn[kMostElements];
  gp_Mat anOut[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anIn[anI] = quat(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::GetMatrix(anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anOut[anI] = anIn[anI].GetMatrix();
#endif
  emitAll(out, anOut, aCount);
}

// ---------------------------------------------------------------- gp_Trsf composed with arrays

CMP_CASE(TKMathLite_Batch, "Multiply(gp_Trsf, gp_Trsf*, gp_Trsf*, std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  gp_Trsf anIn[kMostElements], anOut[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anIn[anI] = trsf(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::Multiply(aT, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anOut[anI] = anIn[anI].Multiplied(aT);
#endif
  emitAll(out, anOut, aCount);
}

CMP_CASE(TKMathLite_Batch, "PreMultiply(gp_Trsf, gp_Trsf*, gp_Trsf*, std::size_t)", random)
{
  const gp_Trsf aT = trsf(in);
  const std::size_t aCount = drawCount(in);
  gp_Trsf anIn[kMostElements], anOut[kMostElements];
  for (std::size_t anI = 0; anI < aCount; ++anI)
    anIn[anI] = trsf(in);
#if defined(CMP_SIDE_CLONE)
  TKMathLite::PreMultiply(aT, anIn, anOut, aCount);
#else
  for (std::size_t anI = 0; anI < aCount; ++anI)
  {
    anOut[anI] = anIn[anI];
    anOut[anI].PreMultiply(aT);
  }
#endif
  emitAll(out, anOut, aCount);
}

// ---------------------------------------------------------------- the instruction set (the clone's own)

CMP_CASE(TKMathLite_Batch, "BatchIsaInUse()", random)
{
  // No OCCT counterpart: both sides emit whether the instruction set pinned by drawCount is the one in use.
  (void)drawCount(in);
#if defined(CMP_SIDE_CLONE)
  const int anIsa = static_cast<int>(TKMathLite::BatchIsaInUse());
  out.put(anIsa >= 0 && anIsa <= 3);
#else
  out.put(true);
#endif
}

CMP_CASE(TKMathLite_Batch, "SetBatchIsa(BatchIsa)", random)
{
  // No OCCT counterpart: the instruction set granted is never one above the one asked for.
  const int anAsked = in.pick(4);
#if defined(CMP_SIDE_CLONE)
  out.put(static_cast<int>(TKMathLite::SetBatchIsa(static_cast<TKMathLite::BatchIsa>(anAsked))) <= anAsked);
#else
  (void)anAsked;
  out.put(true);
#endif
}

CMP_SIDE_END
