// TKMath-lite comparison cases: NCollection_Vec3 against OCCT 7.6.3, every public member, for float (gp_Vec3f)
// and double (NCollection_Vec3<Standard_Real>) components.
#include "harness/Compare_BuildNCollection.hxx"

#include <NCollection_Vec3.hxx>
#include <gp_Vec3f.hxx>

CMP_SIDE_BEGIN

#define CMP_NC_VEC NCollection_Vec3
#define CMP_NC_VEC_NAME "NCollection_Vec3"
#include "harness/Compare_NCollectionVecCases.hxx"

//! A swizzle: the components in another order, as a new vector.
#define CMP_VEC3_SWIZZLE(theName)                                                                                      \
  CMP_CASE_FD(NCollection_Vec3, #theName "() const", kNCollectionCases)                                                \
  {                                                                                                                    \
    const NCollection_Vec3<T> aV = ncVec3<T>(in);                                                                      \
    emit(out, aV.theName());                                                                                           \
  }

CMP_VEC3_SWIZZLE(xz)
CMP_VEC3_SWIZZLE(zx)
CMP_VEC3_SWIZZLE(yz)
CMP_VEC3_SWIZZLE(zy)
CMP_VEC3_SWIZZLE(xyz)
CMP_VEC3_SWIZZLE(xzy)
CMP_VEC3_SWIZZLE(yxz)
CMP_VEC3_SWIZZLE(yzx)
CMP_VEC3_SWIZZLE(zyx)
CMP_VEC3_SWIZZLE(zxy)

//! A read accessor and the writable one of the same name.
#define CMP_VEC3_ACCESSOR(theName)                                                                                     \
  CMP_CASE_FD(NCollection_Vec3, #theName "() const", kNCollectionCases)                                                \
  {                                                                                                                    \
    const NCollection_Vec3<T> aV = ncVec3<T>(in);                                                                      \
    out.put(static_cast<double>(aV.theName()));                                                                        \
  }                                                                                                                    \
  CMP_CASE_FD(NCollection_Vec3, #theName "()", kNCollectionCases)                                                      \
  {                                                                                                                    \
    NCollection_Vec3<T> aV = ncVec3<T>(in);                                                                            \
    aV.theName() = ncElem<T>(in);                                                                                      \
    aV.theName() -= T(0.5);                                                                                            \
    emit(out, aV);                                                                                                     \
  }

CMP_VEC3_ACCESSOR(r)
CMP_VEC3_ACCESSOR(g)
CMP_VEC3_ACCESSOR(z)
CMP_VEC3_ACCESSOR(b)

CMP_CASE_FD(NCollection_Vec3, "NCollection_Vec3(Element_t, Element_t, Element_t)", kNCollectionCases)
{
  const T aX = ncElem<T>(in);
  const T aY = ncElem<T>(in);
  const T aZ = ncElem<T>(in);
  emit(out, NCollection_Vec3<T>(aX, aY, aZ));
}

CMP_CASE_FD(NCollection_Vec3, "NCollection_Vec3(NCollection_Vec2<Element_t>, Element_t)", kNCollectionCases)
{
  const NCollection_Vec2<T> aXY = ncVec2<T>(in);
  if (in.flag())
  {
    emit(out, NCollection_Vec3<T>(aXY));
  }
  else
  {
    emit(out, NCollection_Vec3<T>(aXY, ncElem<T>(in)));
  }
}

CMP_CASE_FD(NCollection_Vec3, "SetValues(Element_t, Element_t, Element_t)", kNCollectionCases)
{
  NCollection_Vec3<T> aV = ncVec3<T>(in);
  const T aX = ncElem<T>(in);
  const T aY = ncElem<T>(in);
  const T aZ = ncElem<T>(in);
  aV.SetValues(aX, aY, aZ);
  emit(out, aV);
}

CMP_CASE_FD(NCollection_Vec3, "SetValues(NCollection_Vec2<Element_t>, Element_t)", kNCollectionCases)
{
  NCollection_Vec3<T> aV = ncVec3<T>(in);
  const NCollection_Vec2<T> aXY = ncVec2<T>(in);
  aV.SetValues(aXY, ncElem<T>(in));
  emit(out, aV);
}

CMP_CASE_FD(NCollection_Vec3, "operator/(Element_t) const", kNCollectionCases)
{
  const NCollection_Vec3<T> aV = ncVec3<T>(in);
  emit(out, aV / ncScalar<T>(in));
}

CMP_CASE_FD(NCollection_Vec3, "Modulus() const", kNCollectionCases)
{
  const NCollection_Vec3<T> aV = ncVec3<T>(in);
  out.put(static_cast<double>(aV.Modulus()));
}

CMP_CASE_FD(NCollection_Vec3, "SquareModulus() const", kNCollectionCases)
{
  const NCollection_Vec3<T> aV = ncVec3<T>(in);
  out.put(static_cast<double>(aV.SquareModulus()));
}

CMP_CASE_FD(NCollection_Vec3, "Normalize()", kNCollectionCases)
{
  NCollection_Vec3<T> aV = ncVec3<T>(in);
  aV.Normalize();
  emit(out, aV);
}

CMP_CASE_FD(NCollection_Vec3, "Normalized() const", kNCollectionCases)
{
  const NCollection_Vec3<T> aV = ncVec3<T>(in);
  emit(out, aV.Normalized());
}

CMP_CASE_FD(NCollection_Vec3, "Cross(NCollection_Vec3, NCollection_Vec3)", kNCollectionCases)
{
  const NCollection_Vec3<T> aV = ncVec3<T>(in);
  const NCollection_Vec3<T> aW = ncPartner(in, aV);
  emit(out, NCollection_Vec3<T>::Cross(aV, aW));
}

//! Interpolation parameters: 0, 1, inside, outside [0, 1], NaN and infinities.
template <typename T> CMP_BUILDER static T lerpParameter(cmp::In& in)
{
  static const double kParams[] = {0.0, 1.0, 0.5, -0.0, 2.0, -1.0, 1e-30, 1.0 - 1e-7};
  switch (in.pick(4))
  {
  case 0:
    return static_cast<T>(kParams[in.pick(static_cast<int>(sizeof(kParams) / sizeof(kParams[0])))]);
  case 1:
    return ncElem<T>(in);
  default:
    return static_cast<T>(in.unitInterval());
  }
}

CMP_CASE_FD(NCollection_Vec3, "GetLERP(NCollection_Vec3, NCollection_Vec3, Element_t)", kNCollectionCases)
{
  const NCollection_Vec3<T> aFrom = ncVec3<T>(in);
  const NCollection_Vec3<T> aTo = ncPartner(in, aFrom);
  emit(out, NCollection_Vec3<T>::GetLERP(aFrom, aTo, lerpParameter<T>(in)));
}

CMP_CASE_FD(NCollection_Vec3, "DX()", 20)
{
  (void)in;
  emit(out, NCollection_Vec3<T>::DX());
}

CMP_CASE_FD(NCollection_Vec3, "DY()", 20)
{
  (void)in;
  emit(out, NCollection_Vec3<T>::DY());
}

CMP_CASE_FD(NCollection_Vec3, "DZ()", 20)
{
  (void)in;
  emit(out, NCollection_Vec3<T>::DZ());
}

// The float typedef is the float instantiation; the double one is what OCCT code names NCollection_Vec3<Standard_Real>.
CMP_CASE_N(NCollection_Vec3, "Normalized() const", gp_Vec3f, 200)
{
  gp_Vec3f aV;
  for (int i = 0; i < 3; ++i)
  {
    aV[i] = static_cast<float>(in.real());
  }
  emit(out, aV.Normalized());
}

CMP_CASE_N(NCollection_Vec3, "operator/=(Element_t)", Standard_Real, 200)
{
  NCollection_Vec3<Standard_Real> aV;
  for (int i = 0; i < 3; ++i)
  {
    aV[i] = in.real();
  }
  aV /= in.real();
  emit(out, aV);
}

CMP_SIDE_END
