// TKMath-lite comparison cases: NCollection_Vec2 against OCCT 7.6.3, every public member, for float (gp_Vec2f)
// and double components.
#include "harness/Compare_BuildNCollection.hxx"

#include <NCollection_Vec2.hxx>
#include <gp_Vec2f.hxx>

CMP_SIDE_BEGIN

#define CMP_NC_VEC NCollection_Vec2
#define CMP_NC_VEC_NAME "NCollection_Vec2"
#include "harness/Compare_NCollectionVecCases.hxx"

CMP_CASE_FD(NCollection_Vec2, "NCollection_Vec2(Element_t, Element_t)", kNCollectionCases)
{
  const T aX = ncElem<T>(in);
  const T aY = ncElem<T>(in);
  emit(out, NCollection_Vec2<T>(aX, aY));
}

CMP_CASE_FD(NCollection_Vec2, "SetValues(Element_t, Element_t)", kNCollectionCases)
{
  NCollection_Vec2<T> aV = ncVec2<T>(in);
  const T aX = ncElem<T>(in);
  const T aY = ncElem<T>(in);
  aV.SetValues(aX, aY);
  emit(out, aV);
}

CMP_CASE_FD(NCollection_Vec2, "operator/(Element_t) const", kNCollectionCases)
{
  const NCollection_Vec2<T> aV = ncVec2<T>(in);
  emit(out, aV / ncScalar<T>(in));
}

CMP_CASE_FD(NCollection_Vec2, "Modulus() const", kNCollectionCases)
{
  const NCollection_Vec2<T> aV = ncVec2<T>(in);
  out.put(static_cast<double>(aV.Modulus()));
}

CMP_CASE_FD(NCollection_Vec2, "SquareModulus() const", kNCollectionCases)
{
  const NCollection_Vec2<T> aV = ncVec2<T>(in);
  out.put(static_cast<double>(aV.SquareModulus()));
}

CMP_CASE_FD(NCollection_Vec2, "DX()", 20)
{
  (void)in;
  emit(out, NCollection_Vec2<T>::DX());
}

CMP_CASE_FD(NCollection_Vec2, "DY()", 20)
{
  (void)in;
  emit(out, NCollection_Vec2<T>::DY());
}

// The float typedef is the float instantiation.
CMP_CASE_N(NCollection_Vec2, "Modulus() const", gp_Vec2f, 200)
{
  const float aX = static_cast<float>(in.real());
  const float aY = static_cast<float>(in.real());
  const gp_Vec2f aV(aX, aY);
  out.put(static_cast<double>(aV.Modulus()));
}

CMP_SIDE_END
