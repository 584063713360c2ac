// TKMath-lite: gp_Vec, a vector of 3D space with a magnitude (not necessarily unit).
#ifndef TKMathLite_gp_Vec_hxx
#define TKMathLite_gp_Vec_hxx

#include "gp_VectorWithNullMagnitude.hxx"
#include "gp_XYZ.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_DomainError.hxx"
#include "Standard_OutOfRange.hxx"

TKMATHLITE_NS_BEGIN

class gp_Trsf;
class gp_Ax2;
class gp_Ax1;
class gp_Pnt;
class gp_Dir;

//! A free vector (X, Y, Z): the algebra of gp_XYZ plus angles, mirrors, rotations and transformations.
class gp_Vec
{
public:
  DEFINE_STANDARD_ALLOC

  //! The null vector (0, 0, 0).
  gp_Vec() {}

  //! A unit-length vector pointing along theV.
  gp_Vec(const gp_Dir& theV);

  //! Takes its X, Y, Z from theCoord.
  gp_Vec(const gp_XYZ& theCoord) : myXYZ(theCoord) {}

  //! The vector (theXv, theYv, theZv).
  gp_Vec(const Standard_Real theXv, const Standard_Real theYv, const Standard_Real theZv) : myXYZ(theXv, theYv, theZv)
  {
  }

  //! The vector from theP1 to theP2 (theP2 - theP1).
  gp_Vec(const gp_Pnt& theP1, const gp_Pnt& theP2);

  //! Sets coordinate theIndex (1..3); throws Standard_OutOfRange for any other index (No_Exception: Z).
  TKMATHLITE_CHECKED_INLINE void SetCoord(const Standard_Integer theIndex, const Standard_Real theXi)
  {
    myXYZ.SetCoord(theIndex, theXi);
  }

  //! Sets the three coordinates.
  void SetCoord(const Standard_Real theXv, const Standard_Real theYv, const Standard_Real theZv)
  {
    myXYZ.SetX(theXv);
    myXYZ.SetY(theYv);
    myXYZ.SetZ(theZv);
  }

  //! Sets one coordinate.
  void SetX(const Standard_Real theX) { myXYZ.SetX(theX); }
  void SetY(const Standard_Real theY) { myXYZ.SetY(theY); }
  void SetZ(const Standard_Real theZ) { myXYZ.SetZ(theZ); }

  //! Overwrites X, Y and Z from theCoord.
  void SetXYZ(const gp_XYZ& theCoord) { myXYZ = theCoord; }

  //! Coordinate theIndex (1..3); throws Standard_OutOfRange for any other index (No_Exception: Z).
  TKMATHLITE_CHECKED_INLINE Standard_Real Coord(const Standard_Integer theIndex) const { return myXYZ.Coord(theIndex); }

  //! Writes X, Y and Z into theXv, theYv, theZv.
  void Coord(Standard_Real& theXv, Standard_Real& theYv, Standard_Real& theZv) const
  {
    theXv = myXYZ.X();
    theYv = myXYZ.Y();
    theZv = myXYZ.Z();
  }

  //! One coordinate.
  Standard_Real X() const { return myXYZ.X(); }
  Standard_Real Y() const { return myXYZ.Y(); }
  Standard_Real Z() const { return myXYZ.Z(); }

  //! Read access to the stored gp_XYZ triple.
  const gp_XYZ& XYZ() const { return myXYZ; }

  //! True when the magnitudes differ by at most theLinearTolerance and, for two vectors both longer than
  //! it, the angle between them is at most theAngularTolerance.
  Standard_EXPORT Standard_Boolean IsEqual(const gp_Vec& theOther, const Standard_Real theLinearTolerance,
                                           const Standard_Real theAngularTolerance) const;

  //! True when |pi/2 - angle| <= theAngularTolerance; throws gp_VectorWithNullMagnitude for a null vector.
  Standard_Boolean IsNormal(const gp_Vec& theOther, const Standard_Real theAngularTolerance) const;

  //! True when pi - angle <= theAngularTolerance; throws gp_VectorWithNullMagnitude for a null vector.
  TKMATHLITE_CHECKED_INLINE Standard_Boolean IsOpposite(const gp_Vec& theOther,
                                                        const Standard_Real theAngularTolerance) const
  {
    const Standard_Real aGap = M_PI - Angle(theOther);
    return aGap <= theAngularTolerance;
  }

  //! True when the angle is within theAngularTolerance of 0 or of pi; throws for a null vector.
  TKMATHLITE_CHECKED_INLINE Standard_Boolean IsParallel(const gp_Vec& theOther,
                                                        const Standard_Real theAngularTolerance) const
  {
    const Standard_Real anAngle = Angle(theOther);
    return anAngle <= theAngularTolerance || M_PI - anAngle <= theAngularTolerance;
  }

  //! Unsigned angle to theOther, within [0, pi]; gp_VectorWithNullMagnitude when either length is <= Resolution.
  Standard_Real Angle(const gp_Vec& theOther) const;

  //! The angle to theOther in [-pi, pi], positive when this ^ theOther points along theVRef;
  //! this, theOther or theVRef no longer than Resolution: gp_VectorWithNullMagnitude.
  Standard_Real AngleWithRef(const gp_Vec& theOther, const gp_Vec& theVRef) const;

  //! The Euclidean length.
  Standard_Real Magnitude() const { return myXYZ.Modulus(); }

  //! The squared Euclidean length.
  Standard_Real SquareMagnitude() const { return myXYZ.SquareModulus(); }

  //! Adds theOther to this.
  void Add(const gp_Vec& theOther) { myXYZ.Add(theOther.myXYZ); }
  void operator+=(const gp_Vec& theOther) { Add(theOther); }

  //! This plus theOther.
  Standard_NODISCARD gp_Vec Added(const gp_Vec& theOther) const
  {
    gp_Vec aSum = *this;
    aSum.myXYZ.Add(theOther.myXYZ);
    return aSum;
  }
  Standard_NODISCARD gp_Vec operator+(const gp_Vec& theOther) const { return Added(theOther); }

  //! Subtracts theRight from this.
  void Subtract(const gp_Vec& theRight) { myXYZ.Subtract(theRight.myXYZ); }
  void operator-=(const gp_Vec& theRight) { Subtract(theRight); }

  //! This minus theRight.
  Standard_NODISCARD gp_Vec Subtracted(const gp_Vec& theRight) const
  {
    gp_Vec aDiff = *this;
    aDiff.myXYZ.Subtract(theRight.myXYZ);
    return aDiff;
  }
  Standard_NODISCARD gp_Vec operator-(const gp_Vec& theRight) const { return Subtracted(theRight); }

  //! Scales every coordinate by theScalar.
  void Multiply(const Standard_Real theScalar) { myXYZ.Multiply(theScalar); }
  void operator*=(const Standard_Real theScalar) { Multiply(theScalar); }

  //! This scaled by theScalar.
  Standard_NODISCARD gp_Vec Multiplied(const Standard_Real theScalar) const
  {
    gp_Vec aScaled = *this;
    aScaled.myXYZ.Multiply(theScalar);
    return aScaled;
  }
  Standard_NODISCARD gp_Vec operator*(const Standard_Real theScalar) const { return Multiplied(theScalar); }

  //! Divides every coordinate by theScalar (no check: 0 gives inf or NaN).
  void Divide(const Standard_Real theScalar) { myXYZ.Divide(theScalar); }
  void operator/=(const Standard_Real theScalar) { Divide(theScalar); }

  //! This divided by theScalar (no check).
  Standard_NODISCARD gp_Vec Divided(const Standard_Real theScalar) const
  {
    gp_Vec aQuot = *this;
    aQuot.myXYZ.Divide(theScalar);
    return aQuot;
  }
  Standard_NODISCARD gp_Vec operator/(const Standard_Real theScalar) const { return Divided(theScalar); }

  //! Replaces this by this ^ theRight.
  void Cross(const gp_Vec& theRight) { myXYZ.Cross(theRight.myXYZ); }
  void operator^=(const gp_Vec& theRight) { Cross(theRight); }

  //! A new vector normal to both operands, |this| |theRight| sin(angle) long (right-hand rule).
  Standard_NODISCARD gp_Vec Crossed(const gp_Vec& theRight) const
  {
    gp_Vec aProd = *this;
    aProd.myXYZ.Cross(theRight.myXYZ);
    return aProd;
  }
  Standard_NODISCARD gp_Vec operator^(const gp_Vec& theRight) const { return Crossed(theRight); }

  //! |this ^ theRight|.
  Standard_Real CrossMagnitude(const gp_Vec& theRight) const { return myXYZ.CrossMagnitude(theRight.myXYZ); }

  //! |this ^ theRight| squared.
  Standard_Real CrossSquareMagnitude(const gp_Vec& theRight) const
  {
    return myXYZ.CrossSquareMagnitude(theRight.myXYZ);
  }

  //! In place: this becomes this ^ (theV1 ^ theV2), i.e. the double cross with theV1 ^ theV2 first.
  void CrossCross(const gp_Vec& theV1, const gp_Vec& theV2) { myXYZ.CrossCross(theV1.myXYZ, theV2.myXYZ); }

  //! Returns the double cross this ^ (theV1 ^ theV2) as a new vector; this is unchanged.
  Standard_NODISCARD gp_Vec CrossCrossed(const gp_Vec& theV1, const gp_Vec& theV2) const
  {
    gp_Vec aProd = *this;
    aProd.myXYZ.CrossCross(theV1.myXYZ, theV2.myXYZ);
    return aProd;
  }

  //! Sum of coordinate-wise products, |this| |theOther| cos(angle); no normalization.
  Standard_Real Dot(const gp_Vec& theOther) const { return myXYZ.Dot(theOther.myXYZ); }
  Standard_Real operator*(const gp_Vec& theOther) const { return Dot(theOther); }

  //! Mixed (box) product: this dotted with theV1 ^ theV2, the signed volume they span.
  Standard_Real DotCross(const gp_Vec& theV1, const gp_Vec& theV2) const
  {
    return myXYZ.DotCross(theV1.myXYZ, theV2.myXYZ);
  }

  //! Divides by the magnitude; throws Standard_ConstructionError if it is <= Resolution.
  TKMATHLITE_CHECKED_INLINE void Normalize()
  {
    const Standard_Real aLength = myXYZ.Modulus();
    Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Vec::Normalize() - null vector");
    myXYZ.Divide(aLength);
  }

  //! A unit copy; throws Standard_ConstructionError if the magnitude is <= Resolution.
  Standard_NODISCARD gp_Vec Normalized() const;

  //! Negates every coordinate.
  void Reverse() { myXYZ.Reverse(); }

  //! The opposite vector.
  Standard_NODISCARD gp_Vec Reversed() const
  {
    gp_Vec anOpp = *this;
    anOpp.myXYZ.Reverse();
    return anOpp;
  }
  Standard_NODISCARD gp_Vec operator-() const { return Reversed(); }

  //! Overwrites this with a weighted sum of three vectors, theV4 added unweighted.
  void SetLinearForm(const Standard_Real theA1, const gp_Vec& theV1, const Standard_Real theA2, const gp_Vec& theV2,
                     const Standard_Real theA3, const gp_Vec& theV3, const gp_Vec& theV4)
  {
    myXYZ.SetLinearForm(theA1, theV1.myXYZ, theA2, theV2.myXYZ, theA3, theV3.myXYZ, theV4.myXYZ);
  }

  //! Overwrites this with the three-term weighted sum (weights theA1..theA3 on theV1..theV3).
  void SetLinearForm(const Standard_Real theA1, const gp_Vec& theV1, const Standard_Real theA2, const gp_Vec& theV2,
                     const Standard_Real theA3, const gp_Vec& theV3)
  {
    myXYZ.SetLinearForm(theA1, theV1.myXYZ, theA2, theV2.myXYZ, theA3, theV3.myXYZ);
  }

  //! Overwrites this with two weighted vectors plus theV3 unweighted.
  void SetLinearForm(const Standard_Real theA1, const gp_Vec& theV1, const Standard_Real theA2, const gp_Vec& theV2,
                     const gp_Vec& theV3)
  {
    myXYZ.SetLinearForm(theA1, theV1.myXYZ, theA2, theV2.myXYZ, theV3.myXYZ);
  }

  //! Overwrites this with the two-term weighted sum (weights theA1, theA2).
  void SetLinearForm(const Standard_Real theA1, const gp_Vec& theV1, const Standard_Real theA2, const gp_Vec& theV2)
  {
    myXYZ.SetLinearForm(theA1, theV1.myXYZ, theA2, theV2.myXYZ);
  }

  //! Overwrites this with theV1 scaled by theA1, offset by theV2.
  void SetLinearForm(const Standard_Real theA1, const gp_Vec& theV1, const gp_Vec& theV2)
  {
    myXYZ.SetLinearForm(theA1, theV1.myXYZ, theV2.myXYZ);
  }

  //! Overwrites this with the plain sum of theV1 and theV2.
  void SetLinearForm(const gp_Vec& theV1, const gp_Vec& theV2) { myXYZ.SetLinearForm(theV1.myXYZ, theV2.myXYZ); }

  //! Reflects this through the line along theV (unchanged when |theV| <= Resolution or NaN).
  Standard_EXPORT void Mirror(const gp_Vec& theV);

  //! A copy reflected through the line along theV.
  Standard_NODISCARD Standard_EXPORT gp_Vec Mirrored(const gp_Vec& theV) const;

  //! Reflects this through the direction of theA1 (its location does not matter for a vector).
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected through the direction of theA1.
  Standard_NODISCARD Standard_EXPORT gp_Vec Mirrored(const gp_Ax1& theA1) const;

  //! Reflects this in the plane of theA2 (normal: its main direction).
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Vec Mirrored(const gp_Ax2& theA2) const;

  //! Rotates this by theAng radians about the direction of theA1.
  void Rotate(const gp_Ax1& theA1, const Standard_Real theAng);

  //! A copy rotated by theAng radians about the direction of theA1.
  Standard_NODISCARD gp_Vec Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Vec aTurned = *this;
    aTurned.Rotate(theA1, theAng);
    return aTurned;
  }

  //! Stretches this by the factor theS (negative flips it, 0 nulls it).
  void Scale(const Standard_Real theS) { myXYZ.Multiply(theS); }

  //! A copy multiplied by theS.
  Standard_NODISCARD gp_Vec Scaled(const Standard_Real theS) const
  {
    gp_Vec aScaled = *this;
    aScaled.myXYZ.Multiply(theS);
    return aScaled;
  }

  //! Applies the vectorial part of theT (translations do not move a vector).
  Standard_EXPORT void Transform(const gp_Trsf& theT);

  //! A copy transformed by the vectorial part of theT.
  Standard_NODISCARD gp_Vec Transformed(const gp_Trsf& theT) const
  {
    gp_Vec aMoved = *this;
    aMoved.Transform(theT);
    return aMoved;
  }

  //! Writes the JSON record "gp_Vec": [x, y, z] with the stream's own formatting; theDepth is ignored.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

private:
  gp_XYZ myXYZ;
};

TKMATHLITE_NS_END

#include "gp.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_Trsf.hxx"

TKMATHLITE_NS_BEGIN

inline gp_Vec::gp_Vec(const gp_Dir& theV) { myXYZ = theV.XYZ(); }

inline gp_Vec::gp_Vec(const gp_Pnt& theP1, const gp_Pnt& theP2) { myXYZ = theP2.XYZ().Subtracted(theP1.XYZ()); }

TKMATHLITE_CHECKED_INLINE Standard_Boolean gp_Vec::IsNormal(const gp_Vec& theOther,
                                                            const Standard_Real theAngularTolerance) const
{
  Standard_Real aGap = M_PI / 2.0 - Angle(theOther);
  if (aGap < 0)
  {
    aGap = -aGap;
  }
  return aGap <= theAngularTolerance;
}

TKMATHLITE_CHECKED_INLINE Standard_Real gp_Vec::Angle(const gp_Vec& theOther) const
{
  gp_VectorWithNullMagnitude_Raise_if(
      myXYZ.Modulus() <= gp::Resolution() || theOther.myXYZ.Modulus() <= gp::Resolution(), " ");
  return gp_Dir(myXYZ).Angle(gp_Dir(theOther));
}

TKMATHLITE_CHECKED_INLINE Standard_Real gp_Vec::AngleWithRef(const gp_Vec& theOther, const gp_Vec& theVRef) const
{
  gp_VectorWithNullMagnitude_Raise_if(myXYZ.Modulus() <= gp::Resolution() ||
                                          theVRef.myXYZ.Modulus() <= gp::Resolution() ||
                                          theOther.myXYZ.Modulus() <= gp::Resolution(),
                                      " ");
  return gp_Dir(myXYZ).AngleWithRef(gp_Dir(theOther), gp_Dir(theVRef));
}

TKMATHLITE_CHECKED_INLINE gp_Vec gp_Vec::Normalized() const
{
  const Standard_Real aLength = myXYZ.Modulus();
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Vec::Normalized() - null vector");
  gp_Vec aUnit = *this;
  aUnit.myXYZ.Divide(aLength);
  return aUnit;
}

inline void gp_Vec::Rotate(const gp_Ax1& theA1, const Standard_Real theAng)
{
  gp_Trsf aRotation;
  aRotation.SetRotation(theA1, theAng);
  myXYZ.Multiply(aRotation.VectorialPart());
}

//! theScalar times theV.
inline gp_Vec operator*(const Standard_Real theScalar, const gp_Vec& theV) { return theV.Multiplied(theScalar); }

TKMATHLITE_NS_END

#endif
