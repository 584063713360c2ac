// TKMath-lite: gp_Dir, a unit vector (direction) of 3D space.
#ifndef TKMathLite_gp_Dir_hxx
#define TKMathLite_gp_Dir_hxx

#include "gp_XYZ.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_DomainError.hxx"
#include "Standard_OutOfRange.hxx"

TKMATHLITE_NS_BEGIN

class gp_Trsf;
class gp_Vec;
class gp_Ax2;
class gp_Ax1;

//! A direction: coordinates divided by their length whenever they are set. Setting coordinates whose
//! length is <= gp::Resolution() throws Standard_ConstructionError.
class gp_Dir
{
public:
  DEFINE_STANDARD_ALLOC

  //! The direction (1, 0, 0).
  gp_Dir() : myXYZ(1.0, 0.0, 0.0) {}

  //! theV divided by its magnitude; throws Standard_ConstructionError if that is <= Resolution.
  gp_Dir(const gp_Vec& theV);

  //! theCoord divided by its length; throws Standard_ConstructionError if that is <= Resolution.
  gp_Dir(const gp_XYZ& theCoord);

  //! (theXv, theYv, theZv) divided by its length; throws Standard_ConstructionError if that is <= Resolution.
  gp_Dir(const Standard_Real theXv, const Standard_Real theYv, const Standard_Real theZv);

  //! Replaces coordinate theIndex (1..3, else Standard_OutOfRange; with No_Exception, Z) and renormalises;
  //! throws Standard_ConstructionError if the new length is <= Resolution.
  void SetCoord(const Standard_Integer theIndex, const Standard_Real theXi);

  //! Sets the direction of (theXv, theYv, theZv); throws Standard_ConstructionError for a null vector.
  void SetCoord(const Standard_Real theXv, const Standard_Real theYv, const Standard_Real theZv);

  //! Replaces one coordinate and renormalises; throws Standard_ConstructionError for a null result.
  void SetX(const Standard_Real theX);
  void SetY(const Standard_Real theY);
  void SetZ(const Standard_Real theZ);

  //! Sets the direction of theCoord; throws Standard_ConstructionError for a null vector.
  void SetXYZ(const gp_XYZ& theCoord);

  //! Coordinate theIndex (1..3); throws Standard_OutOfRange for any other index (No_Exception: Z).
  TKMATHLITE_CHECKED_INLINE Standard_Real Coord(const Standard_Integer theIndex) const { return myXYZ.Coord(theIndex); }

  //! Copies the three coordinates out.
  void Coord(Standard_Real& theXv, Standard_Real& theYv, Standard_Real& theZv) const
  {
    myXYZ.Coord(theXv, theYv, theZv);
  }

  //! One coordinate.
  Standard_Real X() const { return myXYZ.X(); }
  Standard_Real Y() const { return myXYZ.Y(); }
  Standard_Real Z() const { return myXYZ.Z(); }

  //! The coordinates as a gp_XYZ.
  const gp_XYZ& XYZ() const { return myXYZ; }

  //! True when the angle to theOther is at most theAngularTolerance.
  Standard_Boolean IsEqual(const gp_Dir& theOther, const Standard_Real theAngularTolerance) const
  {
    return Angle(theOther) <= theAngularTolerance;
  }

  //! True when |pi/2 - angle| <= theAngularTolerance.
  Standard_Boolean IsNormal(const gp_Dir& theOther, const Standard_Real theAngularTolerance) const
  {
    Standard_Real aGap = M_PI / 2.0 - Angle(theOther);
    if (aGap < 0)
    {
      aGap = -aGap;
    }
    return aGap <= theAngularTolerance;
  }

  //! True when pi - angle <= theAngularTolerance.
  Standard_Boolean IsOpposite(const gp_Dir& theOther, const Standard_Real theAngularTolerance) const
  {
    return M_PI - Angle(theOther) <= theAngularTolerance;
  }

  //! True when the angle is within theAngularTolerance of 0 or of pi.
  Standard_Boolean IsParallel(const gp_Dir& theOther, const Standard_Real theAngularTolerance) const
  {
    const Standard_Real anAngle = Angle(theOther);
    return anAngle <= theAngularTolerance || M_PI - anAngle <= theAngularTolerance;
  }

  //! The angle to theOther in [0, pi] (acos in the middle range, asin of the cross length near 0 and pi).
  Standard_EXPORT Standard_Real Angle(const gp_Dir& theOther) const;

  //! The angle to theOther in [-pi, pi]: negative when this ^ theOther points against theVRef.
  Standard_EXPORT Standard_Real AngleWithRef(const gp_Dir& theOther, const gp_Dir& theVRef) const;

  //! Replaces this by the unit this ^ theRight; throws Standard_ConstructionError for parallel directions.
  void Cross(const gp_Dir& theRight);
  TKMATHLITE_CHECKED_INLINE void operator^=(const gp_Dir& theRight) { Cross(theRight); }

  //! The unit this ^ theRight; throws Standard_ConstructionError for parallel directions.
  Standard_NODISCARD gp_Dir Crossed(const gp_Dir& theRight) const;
  Standard_NODISCARD TKMATHLITE_CHECKED_INLINE gp_Dir operator^(const gp_Dir& theRight) const
  {
    return Crossed(theRight);
  }

  //! Replaces this by the unit this ^ (theV1 ^ theV2); throws Standard_ConstructionError for a null result.
  void CrossCross(const gp_Dir& theV1, const gp_Dir& theV2);

  //! The unit this ^ (theV1 ^ theV2); throws Standard_ConstructionError for a null result.
  Standard_NODISCARD gp_Dir CrossCrossed(const gp_Dir& theV1, const gp_Dir& theV2) const;

  //! x*x' + y*y' + z*z', which for two unit vectors is cos(angle), in [-1, 1].
  Standard_Real Dot(const gp_Dir& theOther) const { return myXYZ.Dot(theOther.myXYZ); }
  Standard_Real operator*(const gp_Dir& theOther) const { return Dot(theOther); }

  //! this . (theV1 ^ theV2), the cross product taken unnormalised.
  Standard_Real DotCross(const gp_Dir& theV1, const gp_Dir& theV2) const
  {
    return myXYZ.Dot(theV1.myXYZ.Crossed(theV2.myXYZ));
  }

  //! Negates every coordinate.
  void Reverse() { myXYZ.Reverse(); }

  //! A copy with every coordinate negated.
  Standard_NODISCARD gp_Dir Reversed() const
  {
    gp_Dir anOpp = *this;
    anOpp.myXYZ.Reverse();
    return anOpp;
  }
  Standard_NODISCARD gp_Dir operator-() const { return Reversed(); }

  //! Reflects this through the line along theV; not renormalised afterwards.
  Standard_EXPORT void Mirror(const gp_Dir& theV);

  //! A copy reflected through the line along theV.
  Standard_NODISCARD Standard_EXPORT gp_Dir Mirrored(const gp_Dir& theV) const;

  //! Reflects this through the direction of theA1 as OCCT 7.6.3 does: its Y coordinate stands in for
  //! its Z one, so the result is generally not unit (kept as is).
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected through theA1 (same caveat as Mirror(gp_Ax1)).
  Standard_NODISCARD Standard_EXPORT gp_Dir Mirrored(const gp_Ax1& theA1) const;

  //! Reflects this in the plane of theA2 (normal: its main direction).
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Dir Mirrored(const gp_Ax2& theA2) const;

  //! Rotates this by theAng radians about the direction of theA1.
  void Rotate(const gp_Ax1& theA1, const Standard_Real theAng);

  //! A copy rotated by theAng radians about the direction of theA1.
  Standard_NODISCARD gp_Dir Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Dir aTurned = *this;
    aTurned.Rotate(theA1, theAng);
    return aTurned;
  }

  //! Applies the vectorial part of theT, renormalises (no check) and reverses for a negative scale.
  Standard_EXPORT void Transform(const gp_Trsf& theT);

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Dir Transformed(const gp_Trsf& theT) const
  {
    gp_Dir aMoved = *this;
    aMoved.Transform(theT);
    return aMoved;
  }

  //! Writes the JSON record "gp_Dir": [x, y, z] with the stream's own formatting; theDepth is ignored.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

  //! Reads a "gp_Dir" record at theStreamPos (1-based), storing the raw values (not normalised);
  //! false if none is there, Standard_OutOfRange on malformed text.
  Standard_EXPORT Standard_Boolean InitFromJson(const Standard_SStream& theSStream, Standard_Integer& theStreamPos);

private:
  gp_XYZ myXYZ;
};

TKMATHLITE_NS_END

#include "gp_Trsf.hxx"
#include "gp_Vec.hxx"

TKMATHLITE_NS_BEGIN

TKMATHLITE_CHECKED_INLINE gp_Dir::gp_Dir(const gp_Vec& theV)
{
  const gp_XYZ& aSrc = theV.XYZ();
  const Standard_Real aX = aSrc.X();
  const Standard_Real aY = aSrc.Y();
  const Standard_Real aZ = aSrc.Z();
  const Standard_Real aLength = __builtin_sqrt(aX * aX + aY * aY + aZ * aZ);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir() - null vector");
  myXYZ.SetX(aX / aLength);
  myXYZ.SetY(aY / aLength);
  myXYZ.SetZ(aZ / aLength);
}

TKMATHLITE_CHECKED_INLINE gp_Dir::gp_Dir(const gp_XYZ& theCoord)
{
  const Standard_Real aX = theCoord.X();
  const Standard_Real aY = theCoord.Y();
  const Standard_Real aZ = theCoord.Z();
  const Standard_Real aLength = __builtin_sqrt(aX * aX + aY * aY + aZ * aZ);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir() - null vector");
  myXYZ.SetX(aX / aLength);
  myXYZ.SetY(aY / aLength);
  myXYZ.SetZ(aZ / aLength);
}

TKMATHLITE_CHECKED_INLINE gp_Dir::gp_Dir(const Standard_Real theXv, const Standard_Real theYv,
                                         const Standard_Real theZv)
{
  const Standard_Real aLength = __builtin_sqrt(theXv * theXv + theYv * theYv + theZv * theZv);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir() - null vector");
  myXYZ.SetX(theXv / aLength);
  myXYZ.SetY(theYv / aLength);
  myXYZ.SetZ(theZv / aLength);
}

TKMATHLITE_CHECKED_INLINE void gp_Dir::SetCoord(const Standard_Integer theIndex, const Standard_Real theXi)
{
  Standard_Real aX = myXYZ.X();
  Standard_Real aY = myXYZ.Y();
  Standard_Real aZ = myXYZ.Z();
  Standard_OutOfRange_Raise_if(theIndex < 1 || theIndex > 3, "gp_Dir::SetCoord() - index out of [1, 3]");
  // With the range check compiled out, any index other than 1 and 2 replaces Z.
  if (theIndex == 1)
  {
    aX = theXi;
  }
  else if (theIndex == 2)
  {
    aY = theXi;
  }
  else
  {
    aZ = theXi;
  }
  const Standard_Real aLength = __builtin_sqrt(aX * aX + aY * aY + aZ * aZ);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir::SetCoord() - null result");
  myXYZ.SetX(aX / aLength);
  myXYZ.SetY(aY / aLength);
  myXYZ.SetZ(aZ / aLength);
}

TKMATHLITE_CHECKED_INLINE void gp_Dir::SetCoord(const Standard_Real theXv, const Standard_Real theYv,
                                                const Standard_Real theZv)
{
  const Standard_Real aLength = __builtin_sqrt(theXv * theXv + theYv * theYv + theZv * theZv);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir::SetCoord() - null vector");
  myXYZ.SetX(theXv / aLength);
  myXYZ.SetY(theYv / aLength);
  myXYZ.SetZ(theZv / aLength);
}

TKMATHLITE_CHECKED_INLINE void gp_Dir::SetX(const Standard_Real theX)
{
  const Standard_Real aY = myXYZ.Y();
  const Standard_Real aZ = myXYZ.Z();
  const Standard_Real aLength = __builtin_sqrt(theX * theX + aY * aY + aZ * aZ);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir::SetX() - null result");
  myXYZ.SetX(theX / aLength);
  myXYZ.SetY(aY / aLength);
  myXYZ.SetZ(aZ / aLength);
}

TKMATHLITE_CHECKED_INLINE void gp_Dir::SetY(const Standard_Real theY)
{
  const Standard_Real aX = myXYZ.X();
  const Standard_Real aZ = myXYZ.Z();
  const Standard_Real aLength = __builtin_sqrt(aX * aX + theY * theY + aZ * aZ);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir::SetY() - null result");
  myXYZ.SetX(aX / aLength);
  myXYZ.SetY(theY / aLength);
  myXYZ.SetZ(aZ / aLength);
}

TKMATHLITE_CHECKED_INLINE void gp_Dir::SetZ(const Standard_Real theZ)
{
  const Standard_Real aX = myXYZ.X();
  const Standard_Real aY = myXYZ.Y();
  const Standard_Real aLength = __builtin_sqrt(aX * aX + aY * aY + theZ * theZ);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir::SetZ() - null result");
  myXYZ.SetX(aX / aLength);
  myXYZ.SetY(aY / aLength);
  myXYZ.SetZ(theZ / aLength);
}

TKMATHLITE_CHECKED_INLINE void gp_Dir::SetXYZ(const gp_XYZ& theCoord)
{
  const Standard_Real aX = theCoord.X();
  const Standard_Real aY = theCoord.Y();
  const Standard_Real aZ = theCoord.Z();
  const Standard_Real aLength = __builtin_sqrt(aX * aX + aY * aY + aZ * aZ);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir::SetXYZ() - null vector");
  myXYZ.SetX(aX / aLength);
  myXYZ.SetY(aY / aLength);
  myXYZ.SetZ(aZ / aLength);
}

TKMATHLITE_CHECKED_INLINE void gp_Dir::Cross(const gp_Dir& theRight)
{
  myXYZ.Cross(theRight.myXYZ);
  const Standard_Real aLength = myXYZ.Modulus();
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir::Cross() - parallel directions");
  myXYZ.Divide(aLength);
}

TKMATHLITE_CHECKED_INLINE gp_Dir gp_Dir::Crossed(const gp_Dir& theRight) const
{
  gp_Dir aProd = *this;
  aProd.myXYZ.Cross(theRight.myXYZ);
  const Standard_Real aLength = aProd.myXYZ.Modulus();
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir::Crossed() - parallel directions");
  aProd.myXYZ.Divide(aLength);
  return aProd;
}

TKMATHLITE_CHECKED_INLINE void gp_Dir::CrossCross(const gp_Dir& theV1, const gp_Dir& theV2)
{
  myXYZ.CrossCross(theV1.myXYZ, theV2.myXYZ);
  const Standard_Real aLength = myXYZ.Modulus();
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir::CrossCross() - null result");
  myXYZ.Divide(aLength);
}

TKMATHLITE_CHECKED_INLINE gp_Dir gp_Dir::CrossCrossed(const gp_Dir& theV1, const gp_Dir& theV2) const
{
  gp_Dir aProd = *this;
  aProd.myXYZ.CrossCross(theV1.myXYZ, theV2.myXYZ);
  const Standard_Real aLength = aProd.myXYZ.Modulus();
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir::CrossCrossed() - null result");
  aProd.myXYZ.Divide(aLength);
  return aProd;
}

inline void gp_Dir::Rotate(const gp_Ax1& theA1, const Standard_Real theAng)
{
  gp_Trsf aRotation;
  aRotation.SetRotation(theA1, theAng);
  myXYZ.Multiply(aRotation.HVectorialPart());
}

TKMATHLITE_NS_END

#endif
