// TKMath-lite comparison suite: builders and emitters for the NCollection vector and matrix templates
// (NCollection_Vec2/3/4, NCollection_Mat3/4), and a case macro that runs one body for float and for double.
//
// Compiled once per side like Compare_Build.hxx: the names resolve to OCCT's templates or to the clone's.
#ifndef TKMathLite_Compare_BuildNCollection_hxx
#define TKMathLite_Compare_BuildNCollection_hxx

#include "harness/Compare_Build.hxx"

#include <cfloat>
#include <cmath>
#include <limits>
#include <sstream>
#include <type_traits>

#include <NCollection_Mat3.hxx>
#include <NCollection_Mat4.hxx>
#include <NCollection_Vec2.hxx>
#include <NCollection_Vec3.hxx>
#include <NCollection_Vec4.hxx>

#define CMP_STR_(theText) #theText
//! theText after macro expansion, as a string literal.
#define CMP_STR(theText) CMP_STR_(theText)

//! A case run twice, as the families "float" and "double": the body is a template on the element type T.
//! theClass may be a macro naming the class (a shared case file included for several classes).
#define CMP_CASE_FD(theClass, theMember, theCases) CMP_CASE_FD_(theClass, theMember, theCases, __COUNTER__)
#define CMP_CASE_FD_(theClass, theMember, theCases, theId)                                                             \
  template <typename T> static void CMP_CAT(cmpTyped_, theId)(::cmp::In & in, ::cmp::Out & out);                       \
  static void CMP_CAT(cmpFloat_, theId)(::cmp::In & in, ::cmp::Out & out)                                              \
  {                                                                                                                    \
    CMP_CAT(cmpTyped_, theId)<float>(in, out);                                                                         \
  }                                                                                                                    \
  static void CMP_CAT(cmpDouble_, theId)(::cmp::In & in, ::cmp::Out & out)                                             \
  {                                                                                                                    \
    CMP_CAT(cmpTyped_, theId)<double>(in, out);                                                                        \
  }                                                                                                                    \
  static const ::cmp::Registrar CMP_CAT(cmpRegistrarFloat_, theId)(CMP_SIDE_INDEX, CMP_STR(theClass), theMember,       \
                                                                   "float", theCases, 0, &CMP_CAT(cmpFloat_, theId),   \
                                                                   &::CMP_SIDE_NS::runOnThisSide, __FILE__, __LINE__); \
  static const ::cmp::Registrar CMP_CAT(cmpRegistrarDouble_, theId)(                                                   \
      CMP_SIDE_INDEX, CMP_STR(theClass), theMember, "double", theCases, 0, &CMP_CAT(cmpDouble_, theId),                \
      &::CMP_SIDE_NS::runOnThisSide, __FILE__, __LINE__);                                                              \
  template <typename T> static void CMP_CAT(cmpTyped_, theId)(::cmp::In & in, ::cmp::Out & out)

//! CMP_CASE_N for use inside a macro that declares several cases on one line (names from __COUNTER__).
#define CMP_CASE_COUNTED(theClass, theMember, theFamily, theCases)                                                     \
  CMP_CASE_COUNTED_(theClass, theMember, theFamily, theCases, __COUNTER__)
#define CMP_CASE_COUNTED_(theClass, theMember, theFamily, theCases, theId)                                             \
  static void CMP_CAT(cmpCounted_, theId)(::cmp::In & in, ::cmp::Out & out);                                           \
  static const ::cmp::Registrar CMP_CAT(cmpCountedRegistrar_, theId)(                                                  \
      CMP_SIDE_INDEX, CMP_STR(theClass), theMember, #theFamily, theCases, 0, &CMP_CAT(cmpCounted_, theId),             \
      &::CMP_SIDE_NS::runOnThisSide, __FILE__, __LINE__);                                                              \
  static void CMP_CAT(cmpCounted_, theId)(::cmp::In & in, ::cmp::Out & out)

//! Calls each typed case of the templates makes (cheap members need fewer than the default).
static const int kNCollectionCases = 600;

namespace CMP_SIDE_NS
{

//! A component of type T: the case family's draw, converted (a float draw rounds, and overflows to inf or
//! underflows to 0 or a denormal for wide and special draws); float specials besides, in the special families.
template <typename T> inline T ncElem(cmp::In& in);

template <> CMP_BUILDER inline double ncElem<double>(cmp::In& in) { return in.real(); }

template <> CMP_BUILDER inline float ncElem<float>(cmp::In& in)
{
  if ((in.mode() == cmp::Mode::Special || in.mode() == cmp::Mode::Mixed) && in.pick(3) == 0)
  {
    static const float kFloatSpecials[] = {
        FLT_MIN, -FLT_MIN, FLT_MAX, -FLT_MAX, 1.4e-45f, -1e-40f, FLT_EPSILON, 1.0f + FLT_EPSILON,
        3.4e38f, 1e-20f,   1e19f,   -0.0f,    0.0f,     1.0f};
    return kFloatSpecials[in.pick(static_cast<int>(sizeof(kFloatSpecials) / sizeof(kFloatSpecials[0])))];
  }
  return static_cast<float>(in.real());
}

//! A scalar factor or divisor: the draws, and the values that divide or multiply specially (0, -0, 1, -1, NaN,
//! infinities, tiny and huge values).
template <typename T> CMP_BUILDER inline T ncScalar(cmp::In& in)
{
  static const double kSpecial[] = {0.0, -0.0, 1.0, -1.0, 2.0, 0.5, 1e-30, 1e30, 3.0};
  switch (in.pick(5))
  {
  case 0:
    return static_cast<T>(kSpecial[in.pick(static_cast<int>(sizeof(kSpecial) / sizeof(kSpecial[0])))]);
  default:
    return ncElem<T>(in);
  }
}

template <typename T> CMP_BUILDER inline NCollection_Vec2<T> ncVec2(cmp::In& in)
{
  const T aX = ncElem<T>(in);
  const T aY = ncElem<T>(in);
  return NCollection_Vec2<T>(aX, aY);
}

template <typename T> CMP_BUILDER inline NCollection_Vec3<T> ncVec3(cmp::In& in)
{
  if (in.pick(8) == 0)
  {
    return NCollection_Vec3<T>(); // the zero vector
  }
  const T aX = ncElem<T>(in);
  const T aY = ncElem<T>(in);
  const T aZ = ncElem<T>(in);
  return NCollection_Vec3<T>(aX, aY, aZ);
}

template <typename T> CMP_BUILDER inline NCollection_Vec4<T> ncVec4(cmp::In& in)
{
  if (in.pick(8) == 0)
  {
    return NCollection_Vec4<T>();
  }
  const T aX = ncElem<T>(in);
  const T aY = ncElem<T>(in);
  const T aZ = ncElem<T>(in);
  const T aW = in.pick(4) == 0 ? T(1) : ncElem<T>(in);
  return NCollection_Vec4<T>(aX, aY, aZ, aW);
}

//! 3x3 matrices: the identity, zero, free draws, singular ones (a row a multiple of another), diagonal ones,
//! rotations (the harness's rotation matrices, rounded to T), and ones with signed zeros.
template <typename T> CMP_BUILDER inline NCollection_Mat3<T> ncMat3(cmp::In& in)
{
  NCollection_Mat3<T> aMat;
  switch (in.pick(8))
  {
  case 0:
    return aMat;
  case 1:
    aMat.InitZero();
    return aMat;
  case 2:
  {
    const gp_Mat aRot = rotmat(in);
    for (size_t i = 0; i < 3; ++i)
    {
      for (size_t j = 0; j < 3; ++j)
      {
        aMat.SetValue(i, j, static_cast<T>(aRot.Value(static_cast<int>(i) + 1, static_cast<int>(j) + 1)));
      }
    }
    return aMat;
  }
  case 3:
  {
    for (size_t j = 0; j < 3; ++j)
    {
      const T aValue = ncElem<T>(in);
      aMat.SetValue(0, j, aValue);
      aMat.SetValue(1, j, T(2) * aValue);
      aMat.SetValue(2, j, ncElem<T>(in));
    }
    return aMat;
  }
  case 4:
  {
    for (size_t i = 0; i < 3; ++i)
    {
      aMat.SetValue(i, i, ncElem<T>(in));
    }
    if (in.flag())
    {
      aMat.SetValue(0, 1, T(-0.0));
    }
    return aMat;
  }
  default:
    for (size_t i = 0; i < 9; ++i)
    {
      aMat.ChangeData()[i] = ncElem<T>(in);
    }
    return aMat;
  }
}

//! 4x4 matrices: the identity, zero, free draws, affine ones (a rotation or any 3x3 block, a translation, the
//! last row 0 0 0 1), perspective-like ones, singular ones (two equal rows), and ones with signed zeros.
template <typename T> CMP_BUILDER inline NCollection_Mat4<T> ncMat4(cmp::In& in)
{
  NCollection_Mat4<T> aMat;
  switch (in.pick(9))
  {
  case 0:
    return aMat;
  case 1:
    aMat.InitZero();
    return aMat;
  case 2:
  case 3:
  {
    const gp_Mat aBlock = in.flag() ? rotmat(in) : mat(in);
    for (size_t i = 0; i < 3; ++i)
    {
      for (size_t j = 0; j < 3; ++j)
      {
        aMat.SetValue(i, j, static_cast<T>(aBlock.Value(static_cast<int>(i) + 1, static_cast<int>(j) + 1)));
      }
      aMat.SetValue(i, 3, ncElem<T>(in));
    }
    return aMat;
  }
  case 4:
  {
    // a perspective projection's pattern: diagonal scales, the w row (0, 0, -1, 0)
    aMat.SetValue(0, 0, ncElem<T>(in));
    aMat.SetValue(1, 1, ncElem<T>(in));
    aMat.SetValue(2, 2, ncElem<T>(in));
    aMat.SetValue(2, 3, ncElem<T>(in));
    aMat.SetValue(3, 2, T(-1));
    aMat.SetValue(3, 3, T(0));
    return aMat;
  }
  case 5:
  {
    for (size_t i = 0; i < 16; ++i)
    {
      aMat.ChangeData()[i] = ncElem<T>(in);
    }
    for (size_t j = 0; j < 4; ++j)
    {
      aMat.SetValue(2, j, aMat.GetValue(0, j));
    }
    return aMat;
  }
  case 6:
  {
    aMat.SetValue(0, 1, T(-0.0));
    aMat.SetValue(3, 0, T(-0.0));
    aMat.SetValue(1, 3, ncElem<T>(in));
    return aMat;
  }
  default:
    for (size_t i = 0; i < 16; ++i)
    {
      aMat.ChangeData()[i] = ncElem<T>(in);
    }
    return aMat;
  }
}

template <typename T> inline void emit(cmp::Out& out, const NCollection_Vec2<T>& theV)
{
  out.put(static_cast<double>(theV.x()));
  out.put(static_cast<double>(theV.y()));
}
template <typename T> inline void emit(cmp::Out& out, const NCollection_Vec3<T>& theV)
{
  out.put(static_cast<double>(theV.x()));
  out.put(static_cast<double>(theV.y()));
  out.put(static_cast<double>(theV.z()));
}
template <typename T> inline void emit(cmp::Out& out, const NCollection_Vec4<T>& theV)
{
  out.put(static_cast<double>(theV.x()));
  out.put(static_cast<double>(theV.y()));
  out.put(static_cast<double>(theV.z()));
  out.put(static_cast<double>(theV.w()));
}
template <typename T> inline void emit(cmp::Out& out, const NCollection_Mat3<T>& theM)
{
  for (size_t i = 0; i < 9; ++i)
  {
    out.put(static_cast<double>(theM.GetData()[i]));
  }
}
template <typename T> inline void emit(cmp::Out& out, const NCollection_Mat4<T>& theM)
{
  for (size_t i = 0; i < 16; ++i)
  {
    out.put(static_cast<double>(theM.GetData()[i]));
  }
}
inline void emit(cmp::Out& out, float theValue) { out.put(static_cast<double>(theValue)); }

//! The builder of the type theTag points to (overloads on a null pointer of that type).
template <typename T> CMP_BUILDER inline NCollection_Vec2<T> ncMake(cmp::In& in, const NCollection_Vec2<T>*)
{
  return ncVec2<T>(in);
}
template <typename T> CMP_BUILDER inline NCollection_Vec3<T> ncMake(cmp::In& in, const NCollection_Vec3<T>*)
{
  return ncVec3<T>(in);
}
template <typename T> CMP_BUILDER inline NCollection_Vec4<T> ncMake(cmp::In& in, const NCollection_Vec4<T>*)
{
  return ncVec4<T>(in);
}
template <typename T> CMP_BUILDER inline NCollection_Mat3<T> ncMake(cmp::In& in, const NCollection_Mat3<T>*)
{
  return ncMat3<T>(in);
}
template <typename T> CMP_BUILDER inline NCollection_Mat4<T> ncMake(cmp::In& in, const NCollection_Mat4<T>*)
{
  return ncMat4<T>(in);
}
//! A value of type TheType from its builder.
template <typename TheType> CMP_BUILDER inline TheType ncMake(cmp::In& in)
{
  return ncMake(in, static_cast<const TheType*>(nullptr));
}

//! A second operand for a binary member: a fresh draw mostly, theFirst itself, or theFirst with one element
//! changed (a sign flip of a zero included).
template <typename TheType> CMP_BUILDER inline TheType ncPartner(cmp::In& in, const TheType& theFirst)
{
  switch (in.pick(6))
  {
  case 0:
    return theFirst;
  case 1:
  {
    TheType aCopy(theFirst);
    const int aCount = static_cast<int>(sizeof(TheType) / sizeof(theFirst.GetData()[0]));
    const int anIndex = in.pick(aCount);
    aCopy.ChangeData()[anIndex] =
        in.flag() ? -aCopy.ChangeData()[anIndex]
                  : ncElem<typename std::remove_reference<decltype(aCopy.ChangeData()[0])>::type>(in);
    return aCopy;
  }
  default:
    return ncMake<TheType>(in);
  }
}

//! DumpJson into a std::stringstream and a std::ostringstream set up from the draws (precision, text already
//! there), both texts emitted.
template <typename TheType> inline void ncDumpJson(cmp::In& in, cmp::Out& out, const TheType& theValue)
{
  std::stringstream aStream;
  std::ostringstream anOStream;
  switch (in.pick(4))
  {
  case 0:
    aStream.precision(17);
    anOStream.precision(17);
    break;
  case 1:
    aStream << "{";
    break;
  case 2:
    aStream << "\"before\": 1";
    anOStream << "x";
    break;
  default:
    break;
  }
  const int aDepth = in.pick(3) - 1;
  theValue.DumpJson(aStream, aDepth);
  theValue.DumpJson(anOStream, aDepth);
  out.text(aStream.str());
  out.text(anOStream.str());
}

//! A row or column index 0..2 (or 0..3 when theLast is 3): accessors do not check them.
CMP_BUILDER inline size_t ncIndex(cmp::In& in, size_t theLast)
{
  return static_cast<size_t>(in.pick(static_cast<int>(theLast) + 1));
}

} // namespace CMP_SIDE_NS

#endif
