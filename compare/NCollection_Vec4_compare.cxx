// TKMath-lite comparison cases: NCollection_Vec4 against OCCT 7.6.3, every public member, for float and double
// components.
#include "harness/Compare_BuildNCollection.hxx"

#include <NCollection_Vec4.hxx>

CMP_SIDE_BEGIN

#define CMP_NC_VEC NCollection_Vec4
#define CMP_NC_VEC_NAME "NCollection_Vec4"
#include "harness/Compare_NCollectionVecCases.hxx"

//! A swizzle: some of the components in some order, as a new vector.
#define CMP_VEC4_SWIZZLE(theName)                                                                                      \
  CMP_CASE_FD(NCollection_Vec4, #theName "() const", kNCollectionCases)                                                \
  {                                                                                                                    \
    const NCollection_Vec4<T> aV = ncVec4<T>(in);                                                                      \
    emit(out, aV.theName());                                                                                           \
  }

CMP_VEC4_SWIZZLE(xz)
CMP_VEC4_SWIZZLE(zx)
CMP_VEC4_SWIZZLE(xw)
CMP_VEC4_SWIZZLE(wx)
CMP_VEC4_SWIZZLE(yz)
CMP_VEC4_SWIZZLE(zy)
CMP_VEC4_SWIZZLE(yw)
CMP_VEC4_SWIZZLE(wy)
CMP_VEC4_SWIZZLE(zw)
CMP_VEC4_SWIZZLE(wz)
CMP_VEC4_SWIZZLE(xyz)
CMP_VEC4_SWIZZLE(xzy)
CMP_VEC4_SWIZZLE(yxz)
CMP_VEC4_SWIZZLE(yzx)
CMP_VEC4_SWIZZLE(zyx)
CMP_VEC4_SWIZZLE(zxy)
CMP_VEC4_SWIZZLE(xyw)
CMP_VEC4_SWIZZLE(xwy)
CMP_VEC4_SWIZZLE(yxw)
CMP_VEC4_SWIZZLE(ywx)
CMP_VEC4_SWIZZLE(wyx)
CMP_VEC4_SWIZZLE(wxy)
CMP_VEC4_SWIZZLE(xzw)
CMP_VEC4_SWIZZLE(xwz)
CMP_VEC4_SWIZZLE(zxw)
CMP_VEC4_SWIZZLE(zwx)
CMP_VEC4_SWIZZLE(wzx)
CMP_VEC4_SWIZZLE(wxz)
CMP_VEC4_SWIZZLE(yzw)
CMP_VEC4_SWIZZLE(ywz)
CMP_VEC4_SWIZZLE(zyw)
CMP_VEC4_SWIZZLE(zwy)
CMP_VEC4_SWIZZLE(wzy)
CMP_VEC4_SWIZZLE(wyz)
CMP_VEC4_SWIZZLE(rgb)
CMP_VEC4_SWIZZLE(rbg)
CMP_VEC4_SWIZZLE(grb)
CMP_VEC4_SWIZZLE(gbr)
CMP_VEC4_SWIZZLE(bgr)
CMP_VEC4_SWIZZLE(brg)

//! A read accessor and the writable one of the same name.
#define CMP_VEC4_ACCESSOR(theName)                                                                                     \
  CMP_CASE_FD(NCollection_Vec4, #theName "() const", kNCollectionCases)                                                \
  {                                                                                                                    \
    const NCollection_Vec4<T> aV = ncVec4<T>(in);                                                                      \
    out.put(static_cast<double>(aV.theName()));                                                                        \
  }                                                                                                                    \
  CMP_CASE_FD(NCollection_Vec4, #theName "()", kNCollectionCases)                                                      \
  {                                                                                                                    \
    NCollection_Vec4<T> aV = ncVec4<T>(in);                                                                            \
    aV.theName() = ncElem<T>(in);                                                                                      \
    aV.theName() -= T(0.5);                                                                                            \
    emit(out, aV);                                                                                                     \
  }

CMP_VEC4_ACCESSOR(r)
CMP_VEC4_ACCESSOR(g)
CMP_VEC4_ACCESSOR(z)
CMP_VEC4_ACCESSOR(b)
CMP_VEC4_ACCESSOR(w)
CMP_VEC4_ACCESSOR(a)

CMP_CASE_FD(NCollection_Vec4, "NCollection_Vec4(Element_t, Element_t, Element_t, Element_t)", kNCollectionCases)
{
  const T aX = ncElem<T>(in);
  const T aY = ncElem<T>(in);
  const T aZ = ncElem<T>(in);
  const T aW = ncElem<T>(in);
  emit(out, NCollection_Vec4<T>(aX, aY, aZ, aW));
}

CMP_CASE_FD(NCollection_Vec4, "NCollection_Vec4(NCollection_Vec2<Element_t>)", kNCollectionCases)
{
  emit(out, NCollection_Vec4<T>(ncVec2<T>(in)));
}

CMP_CASE_FD(NCollection_Vec4, "NCollection_Vec4(NCollection_Vec3<Element_t>, Element_t)", kNCollectionCases)
{
  const NCollection_Vec3<T> aXYZ = ncVec3<T>(in);
  if (in.flag())
  {
    emit(out, NCollection_Vec4<T>(aXYZ));
  }
  else
  {
    emit(out, NCollection_Vec4<T>(aXYZ, ncElem<T>(in)));
  }
}

CMP_CASE_FD(NCollection_Vec4, "SetValues(Element_t, Element_t, Element_t, Element_t)", kNCollectionCases)
{
  NCollection_Vec4<T> aV = ncVec4<T>(in);
  const T aX = ncElem<T>(in);
  const T aY = ncElem<T>(in);
  const T aZ = ncElem<T>(in);
  const T aW = ncElem<T>(in);
  aV.SetValues(aX, aY, aZ, aW);
  emit(out, aV);
}

CMP_CASE_FD(NCollection_Vec4, "SetValues(NCollection_Vec3<Element_t>, Element_t)", kNCollectionCases)
{
  NCollection_Vec4<T> aV = ncVec4<T>(in);
  const NCollection_Vec3<T> aXYZ = ncVec3<T>(in);
  aV.SetValues(aXYZ, ncElem<T>(in));
  emit(out, aV);
}

CMP_CASE_FD(NCollection_Vec4, "operator/(Element_t)", kNCollectionCases)
{
  NCollection_Vec4<T> aV = ncVec4<T>(in);
  emit(out, aV / ncScalar<T>(in));
  emit(out, aV);
}

CMP_SIDE_END
