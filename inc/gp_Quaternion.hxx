// TKMath-lite: gp_Quaternion, a rotation of 3D space held as a quaternion (x, y, z, w).
#ifndef TKMathLite_gp_Quaternion_hxx
#define TKMathLite_gp_Quaternion_hxx

#include "gp_EulerSequence.hxx"
#include "gp_Mat.hxx"
#include "gp_Vec.hxx"

TKMATHLITE_NS_BEGIN

//! A quaternion x*i + y*j + z*k + w used as a rotation operator, with conversions to and from a
//! rotation matrix, an axis and angle, and the 26 Euler angle conventions. Nothing forces unit length:
//! the conversions that need it say so.
class gp_Quaternion
{
public:
  DEFINE_STANDARD_ALLOC

  //! The identity rotation (0, 0, 0, 1).
  gp_Quaternion() : myX(0.0), myY(0.0), myZ(0.0), myW(1.0) {}

  //! The quaternion with exactly these four components, not normalized.
  gp_Quaternion(const Standard_Real theX, const Standard_Real theY, const Standard_Real theZ, const Standard_Real theW)
      : myX(theX), myY(theY), myZ(theZ), myW(theW)
  {
  }

  //! The shortest-arc rotation that turns theVecFrom onto theVecTo (see SetRotation).
  gp_Quaternion(const gp_Vec& theVecFrom, const gp_Vec& theVecTo) { SetRotation(theVecFrom, theVecTo); }

  //! The shortest-arc rotation that turns theVecFrom onto theVecTo; theHelpCrossVec picks the
  //! half-turn axis for opposite vectors (see SetRotation).
  gp_Quaternion(const gp_Vec& theVecFrom, const gp_Vec& theVecTo, const gp_Vec& theHelpCrossVec)
  {
    SetRotation(theVecFrom, theVecTo, theHelpCrossVec);
  }

  //! The unit rotation by theAngle radians about theAxis; throws Standard_ConstructionError for a null axis.
  gp_Quaternion(const gp_Vec& theAxis, const Standard_Real theAngle) { SetVectorAndAngle(theAxis, theAngle); }

  //! The rotation held by the rotation matrix theMat (see SetMatrix).
  gp_Quaternion(const gp_Mat& theMat) { SetMatrix(theMat); }

  //! Exact equality within gp::Resolution() per component; an object always equals itself, even with NaN.
  Standard_EXPORT Standard_Boolean IsEqual(const gp_Quaternion& theOther) const;

  //! Makes this the unit shortest-arc rotation turning theVecFrom onto theVecTo. For opposite
  //! vectors the axis is theVecFrom ^ X or theVecFrom ^ Z, whichever is better conditioned.
  Standard_EXPORT void SetRotation(const gp_Vec& theVecFrom, const gp_Vec& theVecTo);

  //! As SetRotation(theVecFrom, theVecTo); only when the two point opposite ways is the
  //! half-turn axis taken from theHelpCrossVec (crossed with theVecFrom) instead of guessed.
  Standard_EXPORT void SetRotation(const gp_Vec& theVecFrom, const gp_Vec& theVecTo, const gp_Vec& theHelpCrossVec);

  //! Makes this the unit rotation by theAngle radians about theAxis; throws
  //! Standard_ConstructionError for a null axis.
  Standard_EXPORT void SetVectorAndAngle(const gp_Vec& theAxis, const Standard_Real theAngle);

  //! The unit axis and the angle in [-pi, pi] (sign following the axis) of this rotation; for a
  //! rotation by zero (null vector part) the axis is Z and the angle 0.
  Standard_EXPORT void GetVectorAndAngle(gp_Vec& theAxis, Standard_Real& theAngle) const;

  //! Makes this the rotation of the orthonormal matrix theMat, starting from its largest component;
  //! a matrix with scale or shear gives a meaningless result or throws Standard_NumericError.
  Standard_EXPORT void SetMatrix(const gp_Mat& theMat);

  //! The 3x3 rotation matrix of this quaternion (scaled back by its norm); NaN for the zero quaternion.
  Standard_EXPORT gp_Mat GetMatrix() const;

  //! Makes this the unit rotation given by three angles (radians) in the convention theOrder; a
  //! value outside the enumeration is read as gp_EulerAngles.
  Standard_EXPORT void SetEulerAngles(const gp_EulerSequence theOrder, const Standard_Real theAlpha,
                                      const Standard_Real theBeta, const Standard_Real theGamma);

  //! The three angles of this rotation in the convention theOrder. At gimbal lock one angle is set
  //! to 0; the zero quaternion gives NaN angles (its matrix is NaN).
  Standard_EXPORT void GetEulerAngles(const gp_EulerSequence theOrder, Standard_Real& theAlpha, Standard_Real& theBeta,
                                      Standard_Real& theGamma) const;

  //! Replaces the four components.
  void Set(const Standard_Real theX, const Standard_Real theY, const Standard_Real theZ, const Standard_Real theW);

  //! Copies the four components of theQuaternion.
  void Set(const gp_Quaternion& theQuaternion);

  //! The component along i.
  Standard_Real X() const { return myX; }

  //! The component along j.
  Standard_Real Y() const { return myY; }

  //! The component along k.
  Standard_Real Z() const { return myZ; }

  //! The scalar component.
  Standard_Real W() const { return myW; }

  //! Makes this the identity rotation (0, 0, 0, 1).
  void SetIdent()
  {
    myX = 0.0;
    myY = 0.0;
    myZ = 0.0;
    myW = 1.0;
  }

  //! Conjugates this: the vector part changes sign, so the rotation turns the other way.
  void Reverse()
  {
    myX = -myX;
    myY = -myY;
    myZ = -myZ;
  }

  //! The conjugate (-x, -y, -z, w): the opposite rotation.
  Standard_NODISCARD gp_Quaternion Reversed() const { return gp_Quaternion(-myX, -myY, -myZ, myW); }

  //! Makes this its inverse, the conjugate divided by the square norm; inf or NaN for the zero quaternion.
  void Invert()
  {
    const Standard_Real anInvSquare = 1.0 / SquareNorm();
    Set(-myX * anInvSquare, -myY * anInvSquare, -myZ * anInvSquare, myW * anInvSquare);
  }

  //! The inverse q^-1, the conjugate divided by the square norm; inf or NaN for the zero quaternion.
  Standard_NODISCARD gp_Quaternion Inverted() const
  {
    const Standard_Real anInvSquare = 1.0 / SquareNorm();
    return gp_Quaternion(-myX * anInvSquare, -myY * anInvSquare, -myZ * anInvSquare, myW * anInvSquare);
  }

  //! x^2 + y^2 + z^2 + w^2, summed in that order.
  Standard_Real SquareNorm() const { return myX * myX + myY * myY + myZ * myZ + myW * myW; }

  //! The Euclidean norm, through the checked Sqrt.
  Standard_Real Norm() const { return Sqrt(SquareNorm()); }

  //! Multiplies every component by theScale; the rotation is unchanged unless theScale is 0.
  void Scale(const Standard_Real theScale);

  //! Same as Scale(theScale).
  void operator*=(const Standard_Real theScale) { Scale(theScale); }

  //! A copy with every component multiplied by theScale.
  Standard_NODISCARD gp_Quaternion Scaled(const Standard_Real theScale) const
  {
    return gp_Quaternion(myX * theScale, myY * theScale, myZ * theScale, myW * theScale);
  }

  //! Same as Scaled(theScale).
  Standard_NODISCARD gp_Quaternion operator*(const Standard_Real theScale) const { return Scaled(theScale); }

  //! Divides by |x| + |y| + |z| + |w| so the norm lands in [1/2, 1] cheaply; the zero
  //! quaternion becomes the identity.
  Standard_EXPORT void StabilizeLength();

  //! Scales this to unit norm; a norm below gp::Resolution() is first stabilized, so the zero
  //! quaternion becomes the identity.
  Standard_EXPORT void Normalize();

  //! A unit-norm copy (see Normalize).
  Standard_NODISCARD gp_Quaternion Normalized() const
  {
    gp_Quaternion aCopy(*this);
    aCopy.Normalize();
    return aCopy;
  }

  //! All four components negated: the same rotation, the same norm.
  Standard_NODISCARD gp_Quaternion Negated() const { return gp_Quaternion(-myX, -myY, -myZ, -myW); }

  //! Same as Negated().
  Standard_NODISCARD gp_Quaternion operator-() const { return Negated(); }

  //! The component-wise sum (a blend of rotations, not a composition).
  Standard_NODISCARD gp_Quaternion Added(const gp_Quaternion& theOther) const
  {
    return gp_Quaternion(myX + theOther.myX, myY + theOther.myY, myZ + theOther.myZ, myW + theOther.myW);
  }

  //! Same as Added(theOther).
  Standard_NODISCARD gp_Quaternion operator+(const gp_Quaternion& theOther) const { return Added(theOther); }

  //! The component-wise difference (a blend of rotations, not a composition).
  Standard_NODISCARD gp_Quaternion Subtracted(const gp_Quaternion& theOther) const
  {
    return gp_Quaternion(myX - theOther.myX, myY - theOther.myY, myZ - theOther.myZ, myW - theOther.myW);
  }

  //! Same as Subtracted(theOther).
  Standard_NODISCARD gp_Quaternion operator-(const gp_Quaternion& theOther) const { return Subtracted(theOther); }

  //! The Hamilton product this * theOther: the rotation theOther followed by this one.
  //! Not commutative.
  Standard_NODISCARD gp_Quaternion Multiplied(const gp_Quaternion& theOther) const;

  //! Same as Multiplied(theOther).
  Standard_NODISCARD gp_Quaternion operator*(const gp_Quaternion& theOther) const { return Multiplied(theOther); }

  //! Adds theOther component by component.
  void Add(const gp_Quaternion& theOther);

  //! Same as Add(theOther).
  void operator+=(const gp_Quaternion& theOther) { Add(theOther); }

  //! Subtracts theOther component by component.
  void Subtract(const gp_Quaternion& theOther);

  //! Same as Subtract(theOther).
  void operator-=(const gp_Quaternion& theOther) { Subtract(theOther); }

  //! Replaces this by the product this * theOther.
  void Multiply(const gp_Quaternion& theOther) { *this = Multiplied(theOther); }

  //! Same as Multiply(theOther).
  void operator*=(const gp_Quaternion& theOther) { Multiply(theOther); }

  //! The four-component dot product, summed x, y, z, w in that order.
  Standard_Real Dot(const gp_Quaternion& theOther) const
  {
    return myX * theOther.myX + myY * theOther.myY + myZ * theOther.myZ + myW * theOther.myW;
  }

  //! The rotation angle in [-pi, pi], through the checked ATan2: the zero quaternion throws
  //! Standard_NullValue.
  Standard_EXPORT Standard_Real GetRotationAngle() const;

  //! theVec turned by this rotation, q v q* divided by the square norm (so q need not be unit).
  Standard_EXPORT gp_Vec Multiply(const gp_Vec& theVec) const;

  //! Same as Multiply(theVec).
  gp_Vec operator*(const gp_Vec& theVec) const { return Multiply(theVec); }

private:
  Standard_Real myX;
  Standard_Real myY;
  Standard_Real myZ;
  Standard_Real myW;
};

inline void gp_Quaternion::Set(const Standard_Real theX, const Standard_Real theY, const Standard_Real theZ,
                               const Standard_Real theW)
{
  myX = theX;
  myY = theY;
  myZ = theZ;
  myW = theW;
}

inline void gp_Quaternion::Set(const gp_Quaternion& theQuaternion)
{
  myX = theQuaternion.myX;
  myY = theQuaternion.myY;
  myZ = theQuaternion.myZ;
  myW = theQuaternion.myW;
}

inline void gp_Quaternion::Scale(const Standard_Real theScale)
{
  myX *= theScale;
  myY *= theScale;
  myZ *= theScale;
  myW *= theScale;
}

inline gp_Quaternion gp_Quaternion::Multiplied(const gp_Quaternion& theOther) const
{
  // Vector part w*v' + w'*v + v x v', scalar part ww' - v.v', each summed left to right; the four components are
  // the constructor's arguments (no temporaries), as in OCCT's inline body, so that FMA contraction is alike.
  return gp_Quaternion(myW * theOther.myX + myX * theOther.myW + myY * theOther.myZ - myZ * theOther.myY,
                       myW * theOther.myY + myY * theOther.myW + myZ * theOther.myX - myX * theOther.myZ,
                       myW * theOther.myZ + myZ * theOther.myW + myX * theOther.myY - myY * theOther.myX,
                       myW * theOther.myW - myX * theOther.myX - myY * theOther.myY - myZ * theOther.myZ);
}

inline void gp_Quaternion::Add(const gp_Quaternion& theOther)
{
  myX += theOther.myX;
  myY += theOther.myY;
  myZ += theOther.myZ;
  myW += theOther.myW;
}

inline void gp_Quaternion::Subtract(const gp_Quaternion& theOther)
{
  myX -= theOther.myX;
  myY -= theOther.myY;
  myZ -= theOther.myZ;
  myW -= theOther.myW;
}

TKMATHLITE_NS_END

#endif
