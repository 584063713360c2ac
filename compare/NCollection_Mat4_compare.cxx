// TKMath-lite comparison cases: NCollection_Mat4 against OCCT 7.6.3, every public member, for float and double
// elements (the two instantiations gp_Trsf::GetMat4 is used with).
#include "harness/Compare_BuildNCollection.hxx"

#include <NCollection_Mat4.hxx>

CMP_SIDE_BEGIN

#define CMP_NC_MAT NCollection_Mat4
#define CMP_NC_MAT_NAME "NCollection_Mat4"
#define CMP_NC_MAT_VEC NCollection_Vec4
#define CMP_NC_MAT_VEC_NAME "NCollection_Vec4"
#define CMP_NC_MAT_N 4
#include "harness/Compare_NCollectionMatCases.hxx"

CMP_CASE_FD(NCollection_Mat4, "Rows()", 20)
{
  (void)in;
  out.put(static_cast<double>(NCollection_Mat4<T>::Rows()));
}

CMP_CASE_FD(NCollection_Mat4, "Cols()", 20)
{
  (void)in;
  out.put(static_cast<double>(NCollection_Mat4<T>::Cols()));
}

CMP_CASE_FD(NCollection_Mat4, "SetRow(size_t, NCollection_Vec3<Element_t>)", kNCollectionCases)
{
  NCollection_Mat4<T> aMat = ncMat4<T>(in);
  const size_t aRow = ncIndex(in, 3);
  aMat.SetRow(aRow, ncVec3<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(NCollection_Mat4, "SetRow(size_t, NCollection_Vec4<Element_t>)", kNCollectionCases)
{
  NCollection_Mat4<T> aMat = ncMat4<T>(in);
  const size_t aRow = ncIndex(in, 3);
  aMat.SetRow(aRow, ncVec4<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(NCollection_Mat4, "SetColumn(size_t, NCollection_Vec3<Element_t>)", kNCollectionCases)
{
  NCollection_Mat4<T> aMat = ncMat4<T>(in);
  const size_t aCol = ncIndex(in, 3);
  aMat.SetColumn(aCol, ncVec3<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(NCollection_Mat4, "SetColumn(size_t, NCollection_Vec4<Element_t>)", kNCollectionCases)
{
  NCollection_Mat4<T> aMat = ncMat4<T>(in);
  const size_t aCol = ncIndex(in, 3);
  aMat.SetColumn(aCol, ncVec4<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(NCollection_Mat4, "SetDiagonal(NCollection_Vec3<Element_t>)", kNCollectionCases)
{
  NCollection_Mat4<T> aMat = ncMat4<T>(in);
  aMat.SetDiagonal(ncVec3<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(NCollection_Mat4, "SetDiagonal(NCollection_Vec4<Element_t>)", kNCollectionCases)
{
  NCollection_Mat4<T> aMat = ncMat4<T>(in);
  aMat.SetDiagonal(ncVec4<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(NCollection_Mat4, "GetMat3() const", kNCollectionCases)
{
  const NCollection_Mat4<T> aMat = ncMat4<T>(in);
  emit(out, aMat.GetMat3());
}

CMP_CASE_FD(NCollection_Mat4, "Translate(NCollection_Vec3<Element_t>)", kNCollectionCases)
{
  NCollection_Mat4<T> aMat = ncMat4<T>(in);
  aMat.Translate(ncVec3<T>(in));
  emit(out, aMat);
}

CMP_CASE_FD(NCollection_Mat4, "DeterminantMat3() const", kNCollectionCases)
{
  const NCollection_Mat4<T> aMat = ncMat4<T>(in);
  out.put(static_cast<double>(aMat.DeterminantMat3()));
}

CMP_CASE_FD(NCollection_Mat4, "Convert(NCollection_Mat4<Other_t>)", kNCollectionCases)
{
  typedef typename std::conditional<std::is_same<T, float>::value, double, float>::type TheOther;
  const NCollection_Mat4<TheOther> aSource = ncMat4<TheOther>(in);
  NCollection_Mat4<T> aMat = ncMat4<T>(in);
  aMat.Convert(aSource);
  emit(out, aMat);
}

// Inverse with its determinant: for a zero determinant the cofactors stay in the output; the output may be the
// matrix itself (each cofactor then reads what the earlier ones wrote).
CMP_CASE_FD(NCollection_Mat4, "Inverted(NCollection_Mat4<Element_t>, Element_t) const", kNCollectionCases)
{
  NCollection_Mat4<T> aMat = ncMat4<T>(in);
  T aDet = ncElem<T>(in);
  if (in.pick(4) == 0)
  {
    const bool isDone = aMat.Inverted(aMat, aDet);
    out.put(isDone);
  }
  else
  {
    NCollection_Mat4<T> anInverse = ncMat4<T>(in);
    const bool isDone = aMat.Inverted(anInverse, aDet);
    out.put(isDone);
    emit(out, anInverse);
  }
  out.put(static_cast<double>(aDet));
  emit(out, aMat);
}

CMP_CASE_FD(NCollection_Mat4, "Inverted(NCollection_Mat4<Element_t>) const", kNCollectionCases)
{
  const NCollection_Mat4<T> aMat = ncMat4<T>(in);
  NCollection_Mat4<T> anInverse = ncMat4<T>(in);
  out.put(aMat.Inverted(anInverse));
  emit(out, anInverse);
}

CMP_SIDE_END
