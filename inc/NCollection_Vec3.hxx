// TKMath-lite: NCollection_Vec3, a plain vector of three components of any arithmetic type (XYZ or RGB).
#ifndef TKMathLite_NCollection_Vec3_hxx
#define TKMathLite_NCollection_Vec3_hxx

#include <cstring>
#if !defined(TKMATHLITE_LIGHT_HEADERS)
#include <cmath>
#endif
#include "NCollection_Vec2.hxx"

//! Declares, inside a vector class, the six members returning the components theX, theY and theZ as a
//! NCollection_Vec3 in every order (GLSL-style swizzles: xyz(), xzy(), yxz(), yzx(), zyx(), zxy()).
#define NCOLLECTION_VEC_COMPONENTS_3D(theX, theY, theZ)                                                                \
  const NCollection_Vec3<Element_t> theX##theY##theZ() const                                                           \
  {                                                                                                                    \
    return NCollection_Vec3<Element_t>(theX(), theY(), theZ());                                                        \
  }                                                                                                                    \
  const NCollection_Vec3<Element_t> theX##theZ##theY() const                                                           \
  {                                                                                                                    \
    return NCollection_Vec3<Element_t>(theX(), theZ(), theY());                                                        \
  }                                                                                                                    \
  const NCollection_Vec3<Element_t> theY##theX##theZ() const                                                           \
  {                                                                                                                    \
    return NCollection_Vec3<Element_t>(theY(), theX(), theZ());                                                        \
  }                                                                                                                    \
  const NCollection_Vec3<Element_t> theY##theZ##theX() const                                                           \
  {                                                                                                                    \
    return NCollection_Vec3<Element_t>(theY(), theZ(), theX());                                                        \
  }                                                                                                                    \
  const NCollection_Vec3<Element_t> theZ##theY##theX() const                                                           \
  {                                                                                                                    \
    return NCollection_Vec3<Element_t>(theZ(), theY(), theX());                                                        \
  }                                                                                                                    \
  const NCollection_Vec3<Element_t> theZ##theX##theY() const                                                           \
  {                                                                                                                    \
    return NCollection_Vec3<Element_t>(theZ(), theX(), theY());                                                        \
  }

TKMATHLITE_NS_BEGIN

//! Three components stored as a plain array v[3] (x, y, z; also named r, g, b). Every operation works per
//! component in Element_t arithmetic; division by a scalar multiplies by its reciprocal for float and double.
template <typename Element_t> class NCollection_Vec3
{
public:
  //! Number of components: 3.
  static int Length() { return 3; }

  //! The zero vector (all bytes cleared).
  NCollection_Vec3() { std::memset(this, 0, sizeof(NCollection_Vec3)); }

  //! All three components equal to theValue.
  explicit NCollection_Vec3(Element_t theValue) { v[0] = v[1] = v[2] = theValue; }

  //! The vector (theX, theY, theZ).
  explicit NCollection_Vec3(const Element_t theX, const Element_t theY, const Element_t theZ)
  {
    v[0] = theX;
    v[1] = theY;
    v[2] = theZ;
  }

  //! theVec2's two components, then theZ.
  explicit NCollection_Vec3(const NCollection_Vec2<Element_t>& theVec2, Element_t theZ = Element_t(0))
  {
    v[0] = theVec2[0];
    v[1] = theVec2[1];
    v[2] = theZ;
  }

  //! Each component of theOtherVec3 converted with static_cast.
  template <typename OtherElement_t> explicit NCollection_Vec3(const NCollection_Vec3<OtherElement_t>& theOtherVec3)
  {
    v[0] = static_cast<Element_t>(theOtherVec3[0]);
    v[1] = static_cast<Element_t>(theOtherVec3[1]);
    v[2] = static_cast<Element_t>(theOtherVec3[2]);
  }

  //! Sets the three components.
  void SetValues(const Element_t theX, const Element_t theY, const Element_t theZ)
  {
    v[0] = theX;
    v[1] = theY;
    v[2] = theZ;
  }

  //! Sets x and y from theVec2, z to theZ.
  void SetValues(const NCollection_Vec2<Element_t>& theVec2, Element_t theZ)
  {
    v[0] = theVec2.x();
    v[1] = theVec2.y();
    v[2] = theZ;
  }

  //! First component.
  Element_t x() const { return v[0]; }
  //! First component (red).
  Element_t r() const { return v[0]; }
  //! Second component.
  Element_t y() const { return v[1]; }
  //! Second component (green).
  Element_t g() const { return v[1]; }
  //! Third component.
  Element_t z() const { return v[2]; }
  //! Third component (blue).
  Element_t b() const { return v[2]; }

  NCOLLECTION_VEC_COMPONENTS_2D(x, y)
  NCOLLECTION_VEC_COMPONENTS_2D(x, z)
  NCOLLECTION_VEC_COMPONENTS_2D(y, z)

  NCOLLECTION_VEC_COMPONENTS_3D(x, y, z)

  //! Writable components.
  Element_t& x() { return v[0]; }
  Element_t& r() { return v[0]; }
  Element_t& y() { return v[1]; }
  Element_t& g() { return v[1]; }
  Element_t& z() { return v[2]; }
  Element_t& b() { return v[2]; }

  //! Exact equality of the three components (operator==: -0 equals +0, NaN equals nothing).
  bool IsEqual(const NCollection_Vec3& theOther) const
  {
    return v[0] == theOther.v[0] && v[1] == theOther.v[1] && v[2] == theOther.v[2];
  }

  bool operator==(const NCollection_Vec3& theOther) const { return IsEqual(theOther); }

  bool operator!=(const NCollection_Vec3& theOther) const { return !IsEqual(theOther); }

  //! The three components as an array.
  const Element_t* GetData() const { return v; }
  Element_t* ChangeData() { return v; }
  operator const Element_t*() const { return v; }
  operator Element_t*() { return v; }

  //! Adds theAdd component by component.
  NCollection_Vec3& operator+=(const NCollection_Vec3& theAdd)
  {
    v[0] += theAdd.v[0];
    v[1] += theAdd.v[1];
    v[2] += theAdd.v[2];
    return *this;
  }

  //! Component-wise sum (a copy of theLeft, then +=).
  friend NCollection_Vec3 operator+(const NCollection_Vec3& theLeft, const NCollection_Vec3& theRight)
  {
    NCollection_Vec3 aSum = NCollection_Vec3(theLeft);
    return aSum += theRight;
  }

  //! The three components negated.
  NCollection_Vec3 operator-() const { return NCollection_Vec3(-x(), -y(), -z()); }

  //! Subtracts theDec component by component.
  NCollection_Vec3& operator-=(const NCollection_Vec3& theDec)
  {
    v[0] -= theDec.v[0];
    v[1] -= theDec.v[1];
    v[2] -= theDec.v[2];
    return *this;
  }

  //! Component-wise difference (a copy of theLeft, then -=).
  friend NCollection_Vec3 operator-(const NCollection_Vec3& theLeft, const NCollection_Vec3& theRight)
  {
    NCollection_Vec3 aDifference = NCollection_Vec3(theLeft);
    return aDifference -= theRight;
  }

  //! Multiplies the three components by theFactor.
  void Multiply(const Element_t theFactor)
  {
    v[0] *= theFactor;
    v[1] *= theFactor;
    v[2] *= theFactor;
  }

  //! Multiplies component by component.
  NCollection_Vec3& operator*=(const NCollection_Vec3& theRight)
  {
    v[0] *= theRight.v[0];
    v[1] *= theRight.v[1];
    v[2] *= theRight.v[2];
    return *this;
  }

  //! Component-wise product (a copy of theLeft, then *=).
  friend NCollection_Vec3 operator*(const NCollection_Vec3& theLeft, const NCollection_Vec3& theRight)
  {
    NCollection_Vec3 aProduct = NCollection_Vec3(theLeft);
    return aProduct *= theRight;
  }

  //! Multiplies the three components by theFactor.
  NCollection_Vec3& operator*=(const Element_t theFactor)
  {
    Multiply(theFactor);
    return *this;
  }

  //! The three components multiplied by theFactor.
  NCollection_Vec3 operator*(const Element_t theFactor) const { return Multiplied(theFactor); }

  //! The three components multiplied by theFactor.
  NCollection_Vec3 Multiplied(const Element_t theFactor) const
  {
    NCollection_Vec3 aCopy(*this);
    aCopy *= theFactor;
    return aCopy;
  }

  //! Per component, this one when it is less than theVec's, else theVec's.
  NCollection_Vec3 cwiseMin(const NCollection_Vec3& theVec) const
  {
    return NCollection_Vec3(v[0] < theVec.v[0] ? v[0] : theVec.v[0], v[1] < theVec.v[1] ? v[1] : theVec.v[1],
                            v[2] < theVec.v[2] ? v[2] : theVec.v[2]);
  }

  //! Per component, this one when it is greater than theVec's, else theVec's.
  NCollection_Vec3 cwiseMax(const NCollection_Vec3& theVec) const
  {
    return NCollection_Vec3(v[0] > theVec.v[0] ? v[0] : theVec.v[0], v[1] > theVec.v[1] ? v[1] : theVec.v[1],
                            v[2] > theVec.v[2] ? v[2] : theVec.v[2]);
  }

  //! Absolute value of each component.
  NCollection_Vec3 cwiseAbs() const
  {
    return NCollection_Vec3(TKMathLite_VecMath::Abs(v[0]), TKMathLite_VecMath::Abs(v[1]),
                            TKMathLite_VecMath::Abs(v[2]));
  }

  //! The largest component by pairwise > tests (x against y first; NaN loses every test).
  Element_t maxComp() const { return v[0] > v[1] ? (v[0] > v[2] ? v[0] : v[2]) : (v[1] > v[2] ? v[1] : v[2]); }

  //! The smallest component by pairwise < tests (x against y first; NaN loses every test).
  Element_t minComp() const { return v[0] < v[1] ? (v[0] < v[2] ? v[0] : v[2]) : (v[1] < v[2] ? v[1] : v[2]); }

  //! Divides the three components by theInvFactor (float and double: multiplies by 1 / theInvFactor).
  NCollection_Vec3& operator/=(const Element_t theInvFactor)
  {
    v[0] /= theInvFactor;
    v[1] /= theInvFactor;
    v[2] /= theInvFactor;
    return *this;
  }

  //! Divides component by component.
  NCollection_Vec3& operator/=(const NCollection_Vec3& theRight)
  {
    v[0] /= theRight.v[0];
    v[1] /= theRight.v[1];
    v[2] /= theRight.v[2];
    return *this;
  }

  //! A copy divided by theInvFactor as operator/= does.
  NCollection_Vec3 operator/(const Element_t theInvFactor) const
  {
    NCollection_Vec3 aQuotient(*this);
    return aQuotient /= theInvFactor;
  }

  //! Component-wise quotient (a copy of theLeft, then /=).
  friend NCollection_Vec3 operator/(const NCollection_Vec3& theLeft, const NCollection_Vec3& theRight)
  {
    NCollection_Vec3 aQuotient = NCollection_Vec3(theLeft);
    return aQuotient /= theRight;
  }

  //! x * x' + y * y' + z * z'.
  Element_t Dot(const NCollection_Vec3& theOther) const
  {
    return x() * theOther.x() + y() * theOther.y() + z() * theOther.z();
  }

  //! sqrt(x * x + y * y + z * z), no scaling.
  Element_t Modulus() const { return TKMathLite_VecMath::Sqrt(x() * x() + y() * y() + z() * z()); }

  //! x * x + y * y + z * z.
  Element_t SquareModulus() const { return x() * x() + y() * y() + z() * z(); }

  //! Divides each component by the modulus (a true division); the zero vector is left as it is, and a NaN or
  //! infinite modulus gives NaN or zero components.
  void Normalize()
  {
    const Element_t aModulus = Modulus();
    if (aModulus != Element_t(0))
    {
      x() = x() / aModulus;
      y() = y() / aModulus;
      z() = z() / aModulus;
    }
  }

  //! A normalized copy (see Normalize).
  NCollection_Vec3 Normalized() const
  {
    NCollection_Vec3 aCopy(*this);
    aCopy.Normalize();
    return aCopy;
  }

  //! The cross product theVec1 x theVec2.
  static NCollection_Vec3 Cross(const NCollection_Vec3& theVec1, const NCollection_Vec3& theVec2)
  {
    return NCollection_Vec3(theVec1.y() * theVec2.z() - theVec1.z() * theVec2.y(),
                            theVec1.z() * theVec2.x() - theVec1.x() * theVec2.z(),
                            theVec1.x() * theVec2.y() - theVec1.y() * theVec2.x());
  }

  //! theFrom * (1 - theT) + theTo * theT, for any theT (no clamping).
  static NCollection_Vec3 GetLERP(const NCollection_Vec3& theFrom, const NCollection_Vec3& theTo, const Element_t theT)
  {
    return theFrom * (Element_t(1) - theT) + theTo * theT;
  }

  //! (1, 0, 0).
  static NCollection_Vec3 DX() { return NCollection_Vec3(Element_t(1), Element_t(0), Element_t(0)); }

  //! (0, 1, 0).
  static NCollection_Vec3 DY() { return NCollection_Vec3(Element_t(0), Element_t(1), Element_t(0)); }

  //! (0, 0, 1).
  static NCollection_Vec3 DZ() { return NCollection_Vec3(Element_t(0), Element_t(0), Element_t(1)); }

  //! Writes `"Vec3": [x, y, z]` (components as doubles, the stream's number format); theDepth is ignored.
  void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const
  {
    (void)theDepth;
    const Standard_Real aValues[3] = {static_cast<Standard_Real>(v[0]), static_cast<Standard_Real>(v[1]),
                                      static_cast<Standard_Real>(v[2])};
    TKMathLite_Json::DumpRealValues(theOStream, "Vec3", aValues, 3);
  }

private:
  Element_t v[3];
};

//! For float, division by a scalar is a multiplication by its reciprocal.
template <> inline NCollection_Vec3<float>& NCollection_Vec3<float>::operator/=(const float theInvFactor)
{
  Multiply(1.0f / theInvFactor);
  return *this;
}

//! For double, division by a scalar is a multiplication by its reciprocal.
template <> inline NCollection_Vec3<double>& NCollection_Vec3<double>::operator/=(const double theInvFactor)
{
  Multiply(1.0 / theInvFactor);
  return *this;
}

TKMATHLITE_NS_END

#endif
