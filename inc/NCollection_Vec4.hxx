// TKMath-lite: NCollection_Vec4, a plain vector of four components of any arithmetic type (XYZW or RGBA).
#ifndef TKMathLite_NCollection_Vec4_hxx
#define TKMathLite_NCollection_Vec4_hxx

#include "NCollection_Vec3.hxx"

TKMATHLITE_NS_BEGIN

//! Four components stored as a plain array v[4] (x, y, z, w; also named r, g, b, a), for homogeneous points
//! and colours. Every operation works per component; division by a scalar multiplies by its reciprocal for
//! float and double.
template <typename Element_t> class NCollection_Vec4
{
public:
  //! Number of components: 4.
  static int Length() { return 4; }

  //! The zero vector (all bytes cleared).
  NCollection_Vec4() { std::memset(this, 0, sizeof(NCollection_Vec4)); }

  //! All four components equal to theValue.
  explicit NCollection_Vec4(const Element_t theValue) { v[0] = v[1] = v[2] = v[3] = theValue; }

  //! The vector (theX, theY, theZ, theW).
  explicit NCollection_Vec4(const Element_t theX, const Element_t theY, const Element_t theZ, const Element_t theW)
  {
    v[0] = theX;
    v[1] = theY;
    v[2] = theZ;
    v[3] = theW;
  }

  //! theVec2's two components, then z = w = 0.
  explicit NCollection_Vec4(const NCollection_Vec2<Element_t>& theVec2)
  {
    v[0] = theVec2[0];
    v[1] = theVec2[1];
    v[2] = v[3] = Element_t(0);
  }

  //! theVec3's three components (copied as bytes), then theW.
  explicit NCollection_Vec4(const NCollection_Vec3<Element_t>& theVec3, const Element_t theW = Element_t(0))
  {
    std::memcpy(this, &theVec3, sizeof(NCollection_Vec3<Element_t>));
    v[3] = theW;
  }

  //! Each component of theOtherVec4 converted with static_cast.
  template <typename OtherElement_t> explicit NCollection_Vec4(const NCollection_Vec4<OtherElement_t>& theOtherVec4)
  {
    v[0] = static_cast<Element_t>(theOtherVec4[0]);
    v[1] = static_cast<Element_t>(theOtherVec4[1]);
    v[2] = static_cast<Element_t>(theOtherVec4[2]);
    v[3] = static_cast<Element_t>(theOtherVec4[3]);
  }

  //! Sets the four components.
  void SetValues(const Element_t theX, const Element_t theY, const Element_t theZ, const Element_t theW)
  {
    v[0] = theX;
    v[1] = theY;
    v[2] = theZ;
    v[3] = theW;
  }

  //! Sets x, y, z from theVec3 and w to theW.
  void SetValues(const NCollection_Vec3<Element_t>& theVec3, const Element_t theW)
  {
    v[0] = theVec3.x();
    v[1] = theVec3.y();
    v[2] = theVec3.z();
    v[3] = theW;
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
  //! Fourth component.
  Element_t w() const { return v[3]; }
  //! Fourth component (alpha).
  Element_t a() const { return v[3]; }

  NCOLLECTION_VEC_COMPONENTS_2D(x, y)
  NCOLLECTION_VEC_COMPONENTS_2D(x, z)
  NCOLLECTION_VEC_COMPONENTS_2D(x, w)
  NCOLLECTION_VEC_COMPONENTS_2D(y, z)
  NCOLLECTION_VEC_COMPONENTS_2D(y, w)
  NCOLLECTION_VEC_COMPONENTS_2D(z, w)

  NCOLLECTION_VEC_COMPONENTS_3D(x, y, z)
  NCOLLECTION_VEC_COMPONENTS_3D(x, y, w)
  NCOLLECTION_VEC_COMPONENTS_3D(x, z, w)
  NCOLLECTION_VEC_COMPONENTS_3D(y, z, w)

  NCOLLECTION_VEC_COMPONENTS_3D(r, g, b)

  //! Writable components.
  Element_t& x() { return v[0]; }
  Element_t& r() { return v[0]; }
  Element_t& y() { return v[1]; }
  Element_t& g() { return v[1]; }
  Element_t& z() { return v[2]; }
  Element_t& b() { return v[2]; }
  Element_t& w() { return v[3]; }
  Element_t& a() { return v[3]; }

  //! Exact equality of the four components (operator==: -0 equals +0, NaN equals nothing).
  bool IsEqual(const NCollection_Vec4& theOther) const
  {
    return v[0] == theOther.v[0] && v[1] == theOther.v[1] && v[2] == theOther.v[2] && v[3] == theOther.v[3];
  }

  bool operator==(const NCollection_Vec4& theOther) const { return IsEqual(theOther); }

  bool operator!=(const NCollection_Vec4& theOther) const { return !IsEqual(theOther); }

  //! The four components as an array.
  const Element_t* GetData() const { return v; }
  Element_t* ChangeData() { return v; }
  operator const Element_t*() const { return v; }
  operator Element_t*() { return v; }

  //! Adds theAdd component by component.
  NCollection_Vec4& operator+=(const NCollection_Vec4& theAdd)
  {
    v[0] += theAdd.v[0];
    v[1] += theAdd.v[1];
    v[2] += theAdd.v[2];
    v[3] += theAdd.v[3];
    return *this;
  }

  //! Component-wise sum (a copy of theLeft, then +=).
  friend NCollection_Vec4 operator+(const NCollection_Vec4& theLeft, const NCollection_Vec4& theRight)
  {
    NCollection_Vec4 aSum = NCollection_Vec4(theLeft);
    return aSum += theRight;
  }

  //! The four components negated.
  NCollection_Vec4 operator-() const { return NCollection_Vec4(-x(), -y(), -z(), -w()); }

  //! Subtracts theDec component by component.
  NCollection_Vec4& operator-=(const NCollection_Vec4& theDec)
  {
    v[0] -= theDec.v[0];
    v[1] -= theDec.v[1];
    v[2] -= theDec.v[2];
    v[3] -= theDec.v[3];
    return *this;
  }

  //! Component-wise difference (a copy of theLeft, then -=).
  friend NCollection_Vec4 operator-(const NCollection_Vec4& theLeft, const NCollection_Vec4& theRight)
  {
    NCollection_Vec4 aDifference = NCollection_Vec4(theLeft);
    return aDifference -= theRight;
  }

  //! Multiplies component by component.
  NCollection_Vec4& operator*=(const NCollection_Vec4& theRight)
  {
    v[0] *= theRight.v[0];
    v[1] *= theRight.v[1];
    v[2] *= theRight.v[2];
    v[3] *= theRight.v[3];
    return *this;
  }

  //! Component-wise product (a copy of theLeft, then *=).
  friend NCollection_Vec4 operator*(const NCollection_Vec4& theLeft, const NCollection_Vec4& theRight)
  {
    NCollection_Vec4 aProduct = NCollection_Vec4(theLeft);
    return aProduct *= theRight;
  }

  //! Multiplies the four components by theFactor.
  void Multiply(const Element_t theFactor)
  {
    v[0] *= theFactor;
    v[1] *= theFactor;
    v[2] *= theFactor;
    v[3] *= theFactor;
  }

  //! Multiplies the four components by theFactor.
  NCollection_Vec4& operator*=(const Element_t theFactor)
  {
    Multiply(theFactor);
    return *this;
  }

  //! The four components multiplied by theFactor.
  NCollection_Vec4 operator*(const Element_t theFactor) const { return Multiplied(theFactor); }

  //! The four components multiplied by theFactor.
  NCollection_Vec4 Multiplied(const Element_t theFactor) const
  {
    NCollection_Vec4 aCopy(*this);
    aCopy *= theFactor;
    return aCopy;
  }

  //! Per component, this one when it is less than theVec's, else theVec's.
  NCollection_Vec4 cwiseMin(const NCollection_Vec4& theVec) const
  {
    return NCollection_Vec4(v[0] < theVec.v[0] ? v[0] : theVec.v[0], v[1] < theVec.v[1] ? v[1] : theVec.v[1],
                            v[2] < theVec.v[2] ? v[2] : theVec.v[2], v[3] < theVec.v[3] ? v[3] : theVec.v[3]);
  }

  //! Per component, this one when it is greater than theVec's, else theVec's.
  NCollection_Vec4 cwiseMax(const NCollection_Vec4& theVec) const
  {
    return NCollection_Vec4(v[0] > theVec.v[0] ? v[0] : theVec.v[0], v[1] > theVec.v[1] ? v[1] : theVec.v[1],
                            v[2] > theVec.v[2] ? v[2] : theVec.v[2], v[3] > theVec.v[3] ? v[3] : theVec.v[3]);
  }

  //! Absolute value of each component.
  NCollection_Vec4 cwiseAbs() const
  {
    return NCollection_Vec4(TKMathLite_VecMath::Abs(v[0]), TKMathLite_VecMath::Abs(v[1]), TKMathLite_VecMath::Abs(v[2]),
                            TKMathLite_VecMath::Abs(v[3]));
  }

  //! The larger of max(x, y) and max(z, w), each by a > test (NaN loses every test).
  Element_t maxComp() const
  {
    const Element_t aMaxXY = v[0] > v[1] ? v[0] : v[1];
    const Element_t aMaxZW = v[2] > v[3] ? v[2] : v[3];
    return aMaxXY > aMaxZW ? aMaxXY : aMaxZW;
  }

  //! The smaller of min(x, y) and min(z, w), each by a < test (NaN loses every test).
  Element_t minComp() const
  {
    const Element_t aMinXY = v[0] < v[1] ? v[0] : v[1];
    const Element_t aMinZW = v[2] < v[3] ? v[2] : v[3];
    return aMinXY < aMinZW ? aMinXY : aMinZW;
  }

  //! x * x' + y * y' + z * z' + w * w'.
  Element_t Dot(const NCollection_Vec4& theOther) const
  {
    return x() * theOther.x() + y() * theOther.y() + z() * theOther.z() + w() * theOther.w();
  }

  //! Divides the four components by theInvFactor (float and double: multiplies by 1 / theInvFactor).
  NCollection_Vec4& operator/=(const Element_t theInvFactor)
  {
    v[0] /= theInvFactor;
    v[1] /= theInvFactor;
    v[2] /= theInvFactor;
    v[3] /= theInvFactor;
    return *this;
  }

  //! Divides component by component.
  NCollection_Vec4& operator/=(const NCollection_Vec4& theRight)
  {
    v[0] /= theRight.v[0];
    v[1] /= theRight.v[1];
    v[2] /= theRight.v[2];
    v[3] /= theRight.v[3];
    return *this;
  }

  //! A copy divided by theInvFactor as operator/= does (not a const member, as in OCCT).
  NCollection_Vec4 operator/(const Element_t theInvFactor)
  {
    NCollection_Vec4 aQuotient(*this);
    return aQuotient /= theInvFactor;
  }

  //! Component-wise quotient (a copy of theLeft, then /=).
  friend NCollection_Vec4 operator/(const NCollection_Vec4& theLeft, const NCollection_Vec4& theRight)
  {
    NCollection_Vec4 aQuotient = NCollection_Vec4(theLeft);
    return aQuotient /= theRight;
  }

  //! Writes `"Vec4": [x, y, z, w]` (components as doubles, the stream's number format); theDepth is ignored.
  void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const
  {
    (void)theDepth;
    const Standard_Real aValues[4] = {static_cast<Standard_Real>(v[0]), static_cast<Standard_Real>(v[1]),
                                      static_cast<Standard_Real>(v[2]), static_cast<Standard_Real>(v[3])};
    TKMathLite_Json::DumpRealValues(theOStream, "Vec4", aValues, 4);
  }

private:
  Element_t v[4];
};

//! For float, division by a scalar is a multiplication by its reciprocal.
template <> inline NCollection_Vec4<float>& NCollection_Vec4<float>::operator/=(const float theInvFactor)
{
  Multiply(1.0f / theInvFactor);
  return *this;
}

//! For double, division by a scalar is a multiplication by its reciprocal.
template <> inline NCollection_Vec4<double>& NCollection_Vec4<double>::operator/=(const double theInvFactor)
{
  Multiply(1.0 / theInvFactor);
  return *this;
}

TKMATHLITE_NS_END

#endif
