// TKMath-lite comparison cases: NCollection_Mat3 against OCCT 7.6.3, every public member, for float and double
// elements.
#include "harness/Compare_BuildNCollection.hxx"

#include <NCollection_Mat3.hxx>

CMP_SIDE_BEGIN

#define CMP_NC_MAT NCollection_Mat3
#define CMP_NC_MAT_NAME "NCollection_Mat3"
#define CMP_NC_MAT_VEC NCollection_Vec3
#define CMP_NC_MAT_VEC_NAME "NCollection_Vec3"
#define CMP_NC_MAT_N 3
#include "harness/Compare_NCollectionMatCases.hxx"

CMP_CASE_FD(NCollection_Mat3, "SetRow(size_t, NCollection_Vec3<Element_t>)", kNCollectionCases)
{
  NCollection_Mat3<T> aMat = ncMat3<T>(in);
  const size_t aRow = ncIndex(in, 2);
  aMat.SetRow(aRow, ncVec3<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(NCollection_Mat3, "SetColumn(size_t, NCollection_Vec3<Element_t>)", kNCollectionCases)
{
  NCollection_Mat3<T> aMat = ncMat3<T>(in);
  const size_t aCol = ncIndex(in, 2);
  aMat.SetColumn(aCol, ncVec3<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(NCollection_Mat3, "SetDiagonal(NCollection_Vec3<Element_t>)", kNCollectionCases)
{
  NCollection_Mat3<T> aMat = ncMat3<T>(in);
  aMat.SetDiagonal(ncVec3<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(NCollection_Mat3, "Determinant() const", kNCollectionCases)
{
  const NCollection_Mat3<T> aMat = ncMat3<T>(in);
  out.put(static_cast<double>(aMat.Determinant()));
}

// Inverse with its determinant: the output matrix is left alone for a zero determinant; it may be the matrix
// itself.
CMP_CASE_FD(NCollection_Mat3, "Inverted(NCollection_Mat3, Element_t) const", kNCollectionCases)
{
  NCollection_Mat3<T> aMat = ncMat3<T>(in);
  T aDet = ncElem<T>(in);
  if (in.pick(4) == 0)
  {
    const bool isDone = aMat.Inverted(aMat, aDet);
    out.put(isDone);
  }
  else
  {
    NCollection_Mat3<T> anInverse = ncMat3<T>(in);
    const bool isDone = aMat.Inverted(anInverse, aDet);
    out.put(isDone);
    emit(out, anInverse);
  }
  out.put(static_cast<double>(aDet));
  emit(out, aMat);
}

CMP_CASE_FD(NCollection_Mat3, "Inverted(NCollection_Mat3) const", kNCollectionCases)
{
  const NCollection_Mat3<T> aMat = ncMat3<T>(in);
  NCollection_Mat3<T> anInverse = ncMat3<T>(in);
  out.put(aMat.Inverted(anInverse));
  emit(out, anInverse);
}

CMP_SIDE_END
