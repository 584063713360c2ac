// TKMath-lite: NCollection_Vec2, a plain vector of two components of any arithmetic type.
#ifndef TKMathLite_NCollection_Vec2_hxx
#define TKMathLite_NCollection_Vec2_hxx

#if !defined(TKMATHLITE_LIGHT_HEADERS)
#include <cmath>
// What OCCT's dump header (not part of this library) brings along.
#include "Standard_Stream.hxx"
#include "Standard_SStream.hxx"
#include "Standard_IStream.hxx"
#include "Standard.hxx"
#include "Standard_DefineException.hxx"
#include "Standard_OutOfRange.hxx"
#include "Standard_Real.hxx"
#include "Standard_Integer.hxx"
#include "Standard_CString.hxx"
#include "NCollection_DefineAlloc.hxx"
#include "NCollection_StlIterator.hxx"
#endif
#include "Standard_OStream.hxx"
#include "Standard_TypeDef.hxx"

//! Declares, inside a vector class, the two members returning the components theX and theY as a
//! NCollection_Vec2, in both orders (GLSL-style swizzles: xy() and yx()).
#define NCOLLECTION_VEC_COMPONENTS_2D(theX, theY)                                                                      \
  const NCollection_Vec2<Element_t> theX##theY() const { return NCollection_Vec2<Element_t>(theX(), theY()); }         \
  const NCollection_Vec2<Element_t> theY##theX() const { return NCollection_Vec2<Element_t>(theY(), theX()); }

TKMATHLITE_NS_BEGIN

namespace TKMathLite_Json
{
//! Writes `"theName": [v1, ..., vN]` with the separator rule of every DumpJson (defined in the library).
Standard_EXPORT void DumpRealValues(Standard_OStream& theOStream, const char* theName, const Standard_Real* theValues,
                                    const Standard_Integer theCount);
} // namespace TKMathLite_Json

//! The square root and absolute value the NCollection vectors take of their components, with the overloads
//! std::sqrt and std::abs have (float, double, long double; integers through double for the root, through
//! int and wider for the absolute value), so that the headers need not include <cmath> in the light mode.
namespace TKMathLite_VecMath
{
inline float Sqrt(const float theValue) { return __builtin_sqrtf(theValue); }
inline double Sqrt(const double theValue) { return __builtin_sqrt(theValue); }
inline long double Sqrt(const long double theValue) { return __builtin_sqrtl(theValue); }
//! Integer components: the root of their value as a double, as std::sqrt gives it.
template <typename TheInteger> inline double Sqrt(const TheInteger theValue)
{
  return __builtin_sqrt(static_cast<double>(theValue));
}

inline float Abs(const float theValue) { return __builtin_fabsf(theValue); }
inline double Abs(const double theValue) { return __builtin_fabs(theValue); }
inline long double Abs(const long double theValue) { return __builtin_fabsl(theValue); }
inline int Abs(const int theValue) { return theValue < 0 ? -theValue : theValue; }
inline long Abs(const long theValue) { return theValue < 0 ? -theValue : theValue; }
inline long long Abs(const long long theValue) { return theValue < 0 ? -theValue : theValue; }
//! Narrow integer components (char, short and their unsigned forms): promoted to int first, as by std::abs.
template <typename TheInteger> inline int Abs(const TheInteger theValue) { return Abs(static_cast<int>(theValue)); }
} // namespace TKMathLite_VecMath

//! Two components stored as a plain array v[2] (x, y), for exchange with raw buffers. No invariant: every
//! operation works per component in Element_t arithmetic, with the rounding and the specials of that type.
template <typename Element_t> class NCollection_Vec2
{
public:
  //! Number of components: 2.
  static int Length() { return 2; }

  //! The zero vector.
  NCollection_Vec2() { v[0] = v[1] = Element_t(0); }

  //! Both components equal to theXY.
  explicit NCollection_Vec2(const Element_t theXY) { v[0] = v[1] = theXY; }

  //! The vector (theX, theY).
  explicit NCollection_Vec2(const Element_t theX, const Element_t theY)
  {
    v[0] = theX;
    v[1] = theY;
  }

  //! Each component of theOtherVec2 converted with static_cast (float <-> double rounds, NaN stays NaN).
  template <typename OtherElement_t> explicit NCollection_Vec2(const NCollection_Vec2<OtherElement_t>& theOtherVec2)
  {
    v[0] = static_cast<Element_t>(theOtherVec2[0]);
    v[1] = static_cast<Element_t>(theOtherVec2[1]);
  }

  //! Sets both components.
  void SetValues(const Element_t theX, const Element_t theY)
  {
    v[0] = theX;
    v[1] = theY;
  }

  //! First component.
  Element_t x() const { return v[0]; }

  //! Second component.
  Element_t y() const { return v[1]; }

  NCOLLECTION_VEC_COMPONENTS_2D(x, y)

  //! First component, writable.
  Element_t& x() { return v[0]; }

  //! Second component, writable.
  Element_t& y() { return v[1]; }

  //! Exact equality of both components (operator==: -0 equals +0, NaN equals nothing).
  bool IsEqual(const NCollection_Vec2& theOther) const { return v[0] == theOther.v[0] && v[1] == theOther.v[1]; }

  bool operator==(const NCollection_Vec2& theOther) const { return IsEqual(theOther); }

  bool operator!=(const NCollection_Vec2& theOther) const { return !IsEqual(theOther); }

  //! The two components as an array.
  const Element_t* GetData() const { return v; }
  Element_t* ChangeData() { return v; }
  operator const Element_t*() const { return v; }
  operator Element_t*() { return v; }

  //! Adds theAdd component by component.
  NCollection_Vec2& operator+=(const NCollection_Vec2& theAdd)
  {
    v[0] += theAdd.v[0];
    v[1] += theAdd.v[1];
    return *this;
  }

  //! Component-wise sum.
  friend NCollection_Vec2 operator+(const NCollection_Vec2& theLeft, const NCollection_Vec2& theRight)
  {
    return NCollection_Vec2(theLeft.v[0] + theRight.v[0], theLeft.v[1] + theRight.v[1]);
  }

  //! Subtracts theDec component by component.
  NCollection_Vec2& operator-=(const NCollection_Vec2& theDec)
  {
    v[0] -= theDec.v[0];
    v[1] -= theDec.v[1];
    return *this;
  }

  //! Component-wise difference.
  friend NCollection_Vec2 operator-(const NCollection_Vec2& theLeft, const NCollection_Vec2& theRight)
  {
    return NCollection_Vec2(theLeft.v[0] - theRight.v[0], theLeft.v[1] - theRight.v[1]);
  }

  //! Both components negated (signs of zeros and NaNs flip).
  NCollection_Vec2 operator-() const { return NCollection_Vec2(-x(), -y()); }

  //! Multiplies component by component.
  NCollection_Vec2& operator*=(const NCollection_Vec2& theRight)
  {
    v[0] *= theRight.v[0];
    v[1] *= theRight.v[1];
    return *this;
  }

  //! Component-wise product.
  friend NCollection_Vec2 operator*(const NCollection_Vec2& theLeft, const NCollection_Vec2& theRight)
  {
    return NCollection_Vec2(theLeft.v[0] * theRight.v[0], theLeft.v[1] * theRight.v[1]);
  }

  //! Multiplies both components by theFactor.
  void Multiply(const Element_t theFactor)
  {
    v[0] *= theFactor;
    v[1] *= theFactor;
  }

  //! Both components multiplied by theFactor.
  NCollection_Vec2 Multiplied(const Element_t theFactor) const
  {
    return NCollection_Vec2(v[0] * theFactor, v[1] * theFactor);
  }

  //! Per component, this one when it is less than theVec's, else theVec's (so theVec's when either is NaN).
  NCollection_Vec2 cwiseMin(const NCollection_Vec2& theVec) const
  {
    return NCollection_Vec2(v[0] < theVec.v[0] ? v[0] : theVec.v[0], v[1] < theVec.v[1] ? v[1] : theVec.v[1]);
  }

  //! Per component, this one when it is greater than theVec's, else theVec's (theVec's when either is NaN).
  NCollection_Vec2 cwiseMax(const NCollection_Vec2& theVec) const
  {
    return NCollection_Vec2(v[0] > theVec.v[0] ? v[0] : theVec.v[0], v[1] > theVec.v[1] ? v[1] : theVec.v[1]);
  }

  //! Absolute value of each component.
  NCollection_Vec2 cwiseAbs() const
  {
    return NCollection_Vec2(TKMathLite_VecMath::Abs(v[0]), TKMathLite_VecMath::Abs(v[1]));
  }

  //! x when x > y, else y (y when either is NaN).
  Element_t maxComp() const { return v[0] > v[1] ? v[0] : v[1]; }

  //! x when x < y, else y (y when either is NaN).
  Element_t minComp() const { return v[0] < v[1] ? v[0] : v[1]; }

  //! Multiplies both components by theFactor.
  NCollection_Vec2& operator*=(const Element_t theFactor)
  {
    Multiply(theFactor);
    return *this;
  }

  //! Divides both components by theInvFactor (a true division, no reciprocal).
  NCollection_Vec2& operator/=(const Element_t theInvFactor)
  {
    v[0] /= theInvFactor;
    v[1] /= theInvFactor;
    return *this;
  }

  //! Divides component by component.
  NCollection_Vec2& operator/=(const NCollection_Vec2& theRight)
  {
    v[0] /= theRight.v[0];
    v[1] /= theRight.v[1];
    return *this;
  }

  //! Both components multiplied by theFactor.
  NCollection_Vec2 operator*(const Element_t theFactor) const { return Multiplied(theFactor); }

  //! Both components divided by theInvFactor.
  NCollection_Vec2 operator/(const Element_t theInvFactor) const
  {
    return NCollection_Vec2(v[0] / theInvFactor, v[1] / theInvFactor);
  }

  //! Component-wise quotient.
  friend NCollection_Vec2 operator/(const NCollection_Vec2& theLeft, const NCollection_Vec2& theRight)
  {
    return NCollection_Vec2(theLeft.v[0] / theRight.v[0], theLeft.v[1] / theRight.v[1]);
  }

  //! x * x' + y * y'.
  Element_t Dot(const NCollection_Vec2& theOther) const { return x() * theOther.x() + y() * theOther.y(); }

  //! sqrt(x * x + y * y), no scaling (overflows beyond about the root of the type's largest value).
  Element_t Modulus() const { return TKMathLite_VecMath::Sqrt(x() * x() + y() * y()); }

  //! x * x + y * y.
  Element_t SquareModulus() const { return x() * x() + y() * y(); }

  //! (1, 0).
  static NCollection_Vec2 DX() { return NCollection_Vec2(Element_t(1), Element_t(0)); }

  //! (0, 1).
  static NCollection_Vec2 DY() { return NCollection_Vec2(Element_t(0), Element_t(1)); }

  //! Writes `"Vec2": [x, y]` (components as doubles, the stream's number format); theDepth is ignored.
  void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const
  {
    (void)theDepth;
    const Standard_Real aValues[2] = {static_cast<Standard_Real>(v[0]), static_cast<Standard_Real>(v[1])};
    TKMathLite_Json::DumpRealValues(theOStream, "Vec2", aValues, 2);
  }

private:
  Element_t v[2];
};

TKMATHLITE_NS_END

#endif
