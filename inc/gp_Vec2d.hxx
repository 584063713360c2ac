// TKMath-lite: gp_Vec2d, a vector of the plane with a magnitude (not necessarily unit).
#ifndef TKMathLite_gp_Vec2d_hxx
#define TKMathLite_gp_Vec2d_hxx

#include "gp_VectorWithNullMagnitude.hxx"
#include "gp_XY.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_OutOfRange.hxx"

TKMATHLITE_NS_BEGIN

class gp_Dir2d;
class gp_Pnt2d;
class gp_Ax2d;
class gp_Trsf2d;

//! A free plane vector (X, Y): the algebra of gp_XY plus angles, mirrors, rotations and transformations.
class gp_Vec2d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The null vector (0, 0).
  gp_Vec2d() {}

  //! A unit-length vector pointing along theV.
  gp_Vec2d(const gp_Dir2d& theV);

  //! Takes its X and Y from theCoord.
  gp_Vec2d(const gp_XY& theCoord) : coord(theCoord) {}

  //! The vector (theXv, theYv).
  gp_Vec2d(const Standard_Real theXv, const Standard_Real theYv) : coord(theXv, theYv) {}

  //! The vector from theP1 to theP2 (theP2 - theP1).
  gp_Vec2d(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2);

  //! Sets coordinate theIndex (1..2); throws Standard_OutOfRange for any other index (No_Exception: Y).
  TKMATHLITE_CHECKED_INLINE void SetCoord(const Standard_Integer theIndex, const Standard_Real theXi)
  {
    coord.SetCoord(theIndex, theXi);
  }

  //! Sets both coordinates.
  void SetCoord(const Standard_Real theXv, const Standard_Real theYv) { coord.SetCoord(theXv, theYv); }

  //! Sets one coordinate.
  void SetX(const Standard_Real theX) { coord.SetX(theX); }
  void SetY(const Standard_Real theY) { coord.SetY(theY); }

  //! Sets both coordinates from theCoord.
  void SetXY(const gp_XY& theCoord) { coord = theCoord; }

  //! Coordinate theIndex (1..2); throws Standard_OutOfRange for any other index (No_Exception: Y).
  TKMATHLITE_CHECKED_INLINE Standard_Real Coord(const Standard_Integer theIndex) const { return coord.Coord(theIndex); }

  //! Copies both coordinates out.
  void Coord(Standard_Real& theXv, Standard_Real& theYv) const { coord.Coord(theXv, theYv); }

  Standard_Real X() const { return coord.X(); }
  Standard_Real Y() const { return coord.Y(); }

  //! The coordinates as a pair.
  const gp_XY& XY() const { return coord; }

  //! True when the lengths differ by at most theLinearTolerance and, if both exceed it, the unsigned angle
  //! is at most theAngularTolerance; throws gp_VectorWithNullMagnitude when the angle is needed of a null vector.
  Standard_EXPORT Standard_Boolean IsEqual(const gp_Vec2d& theOther, const Standard_Real theLinearTolerance,
                                           const Standard_Real theAngularTolerance) const;

  //! True when the unsigned angle is within theAngularTolerance of pi/2 (NaN angle: true); throws as Angle.
  Standard_Boolean IsNormal(const gp_Vec2d& theOther, const Standard_Real theAngularTolerance) const
  {
    const Standard_Real aGap = Abs(M_PI_2 - Abs(Angle(theOther)));
    return !(aGap > theAngularTolerance);
  }

  //! True when pi minus the unsigned angle is at most theAngularTolerance; throws as Angle.
  Standard_Boolean IsOpposite(const gp_Vec2d& theOther, const Standard_Real theAngularTolerance) const;

  //! True when the unsigned angle is within theAngularTolerance of 0 or pi; throws as Angle.
  Standard_Boolean IsParallel(const gp_Vec2d& theOther, const Standard_Real theAngularTolerance) const;

  //! The signed angle from this to theOther, in [-pi, pi]; throws gp_VectorWithNullMagnitude when either
  //! length is at most gp::Resolution().
  Standard_EXPORT Standard_Real Angle(const gp_Vec2d& theOther) const;

  //! The length sqrt(X*X + Y*Y).
  Standard_Real Magnitude() const { return coord.Modulus(); }

  //! X*X + Y*Y.
  Standard_Real SquareMagnitude() const { return coord.SquareModulus(); }

  //! Adds theOther.
  void Add(const gp_Vec2d& theOther) { coord.Add(theOther.coord); }

  void operator+=(const gp_Vec2d& theOther) { Add(theOther); }

  //! The sum this + theOther.
  Standard_NODISCARD gp_Vec2d Added(const gp_Vec2d& theOther) const
  {
    gp_Vec2d aSum = *this;
    aSum.coord.Add(theOther.coord);
    return aSum;
  }

  Standard_NODISCARD gp_Vec2d operator+(const gp_Vec2d& theOther) const { return Added(theOther); }

  //! The scalar cross product X*Y' - Y*X'.
  Standard_NODISCARD Standard_Real Crossed(const gp_Vec2d& theRight) const { return coord.Crossed(theRight.coord); }

  Standard_NODISCARD Standard_Real operator^(const gp_Vec2d& theRight) const { return Crossed(theRight); }

  //! |X*Y' - Y*X'|.
  Standard_Real CrossMagnitude(const gp_Vec2d& theRight) const { return coord.CrossMagnitude(theRight.coord); }

  //! (X*Y' - Y*X') squared.
  Standard_Real CrossSquareMagnitude(const gp_Vec2d& theRight) const
  {
    return coord.CrossSquareMagnitude(theRight.coord);
  }

  //! Divides both coordinates by theScalar (no check).
  void Divide(const Standard_Real theScalar) { coord.Divide(theScalar); }

  void operator/=(const Standard_Real theScalar) { Divide(theScalar); }

  //! A copy divided by theScalar (no check).
  Standard_NODISCARD gp_Vec2d Divided(const Standard_Real theScalar) const
  {
    gp_Vec2d aQuotient = *this;
    aQuotient.coord.Divide(theScalar);
    return aQuotient;
  }

  Standard_NODISCARD gp_Vec2d operator/(const Standard_Real theScalar) const { return Divided(theScalar); }

  //! The scalar product.
  Standard_Real Dot(const gp_Vec2d& theOther) const { return coord.Dot(theOther.coord); }

  Standard_Real operator*(const gp_Vec2d& theOther) const { return Dot(theOther); }

  //! This turned a quarter turn clockwise: (Y, -X), with -X computed as (-1) * X.
  gp_Vec2d GetNormal() const { return gp_Vec2d(this->Y(), (-1) * this->X()); }

  //! Multiplies both coordinates by theScalar.
  void Multiply(const Standard_Real theScalar) { coord.Multiply(theScalar); }

  void operator*=(const Standard_Real theScalar) { Multiply(theScalar); }

  //! A copy times theScalar.
  Standard_NODISCARD gp_Vec2d Multiplied(const Standard_Real theScalar) const
  {
    gp_Vec2d aProduct = *this;
    aProduct.coord.Multiply(theScalar);
    return aProduct;
  }

  Standard_NODISCARD gp_Vec2d operator*(const Standard_Real theScalar) const { return Multiplied(theScalar); }

  //! Divides by the length; throws Standard_ConstructionError when it is at most gp::Resolution().
  TKMATHLITE_CHECKED_INLINE void Normalize()
  {
    const Standard_Real aLength = coord.Modulus();
    Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Vec2d::Normalize: null vector");
    coord.Divide(aLength);
  }

  //! A unit copy; throws as Normalize.
  Standard_NODISCARD gp_Vec2d Normalized() const;

  //! Negates both coordinates.
  void Reverse() { coord.Reverse(); }

  //! The negated copy.
  Standard_NODISCARD gp_Vec2d Reversed() const
  {
    gp_Vec2d aNegated = *this;
    aNegated.coord.Reverse();
    return aNegated;
  }

  Standard_NODISCARD gp_Vec2d operator-() const { return Reversed(); }

  //! Subtracts theRight.
  void Subtract(const gp_Vec2d& theRight) { coord.Subtract(theRight.coord); }

  void operator-=(const gp_Vec2d& theRight) { Subtract(theRight); }

  //! The difference this - theRight.
  Standard_NODISCARD gp_Vec2d Subtracted(const gp_Vec2d& theRight) const
  {
    gp_Vec2d aDiff = *this;
    aDiff.coord.Subtract(theRight.coord);
    return aDiff;
  }

  Standard_NODISCARD gp_Vec2d operator-(const gp_Vec2d& theRight) const { return Subtracted(theRight); }

  //! Sets this to theA1*theV1 + theA2*theV2 + theV3.
  void SetLinearForm(const Standard_Real theA1, const gp_Vec2d& theV1, const Standard_Real theA2, const gp_Vec2d& theV2,
                     const gp_Vec2d& theV3)
  {
    coord.SetLinearForm(theA1, theV1.coord, theA2, theV2.coord, theV3.coord);
  }

  //! Sets this to theA1*theV1 + theA2*theV2.
  void SetLinearForm(const Standard_Real theA1, const gp_Vec2d& theV1, const Standard_Real theA2, const gp_Vec2d& theV2)
  {
    coord.SetLinearForm(theA1, theV1.coord, theA2, theV2.coord);
  }

  //! Sets this to theA1*theV1 + theV2.
  void SetLinearForm(const Standard_Real theA1, const gp_Vec2d& theV1, const gp_Vec2d& theV2)
  {
    coord.SetLinearForm(theA1, theV1.coord, theV2.coord);
  }

  //! Sets this to theV1 + theV2.
  void SetLinearForm(const gp_Vec2d& theV1, const gp_Vec2d& theV2) { coord.SetLinearForm(theV1.coord, theV2.coord); }

  //! Replaces this by theV reflected in its own line (so about theV itself: the old coordinates are not used);
  //! unchanged when theV's length is at most gp::Resolution() or NaN.
  Standard_EXPORT void Mirror(const gp_Vec2d& theV);

  //! A copy mirrored as Mirror(gp_Vec2d) does.
  Standard_NODISCARD Standard_EXPORT gp_Vec2d Mirrored(const gp_Vec2d& theV) const;

  //! Reflects this in the direction of theA1 (its location does not matter for a vector).
  Standard_EXPORT void Mirror(const gp_Ax2d& theA1);

  //! A copy reflected in the direction of theA1.
  Standard_NODISCARD Standard_EXPORT gp_Vec2d Mirrored(const gp_Ax2d& theA1) const;

  //! Turns this by theAng radians (counter-clockwise).
  void Rotate(const Standard_Real theAng);

  //! A copy turned by theAng radians.
  Standard_NODISCARD gp_Vec2d Rotated(const Standard_Real theAng) const
  {
    gp_Vec2d aTurned = *this;
    aTurned.Rotate(theAng);
    return aTurned;
  }

  //! Stretches this by the factor theS (negative flips it, 0 nulls it).
  void Scale(const Standard_Real theS) { coord.Multiply(theS); }

  //! A copy multiplied by theS.
  Standard_NODISCARD gp_Vec2d Scaled(const Standard_Real theS) const
  {
    gp_Vec2d aScaled = *this;
    aScaled.coord.Multiply(theS);
    return aScaled;
  }

  //! Applies the vectorial part of theT (translations do not move a vector).
  Standard_EXPORT void Transform(const gp_Trsf2d& theT);

  //! A copy transformed by the vectorial part of theT.
  Standard_NODISCARD gp_Vec2d Transformed(const gp_Trsf2d& theT) const
  {
    gp_Vec2d aMoved = *this;
    aMoved.Transform(theT);
    return aMoved;
  }

private:
  gp_XY coord;
};

TKMATHLITE_NS_END

#include "gp_Dir2d.hxx"
#include "gp_Trsf2d.hxx"
#include "gp_Pnt2d.hxx"

TKMATHLITE_NS_BEGIN

inline gp_Vec2d::gp_Vec2d(const gp_Dir2d& theV) { coord = theV.XY(); }

inline gp_Vec2d::gp_Vec2d(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) { coord = theP2.XY().Subtracted(theP1.XY()); }

inline Standard_Boolean gp_Vec2d::IsOpposite(const gp_Vec2d& theOther, const Standard_Real theAngularTolerance) const
{
  Standard_Real anAngle = Angle(theOther);
  if (anAngle < 0)
  {
    anAngle = -anAngle;
  }
  return M_PI - anAngle <= theAngularTolerance;
}

inline Standard_Boolean gp_Vec2d::IsParallel(const gp_Vec2d& theOther, const Standard_Real theAngularTolerance) const
{
  Standard_Real anAngle = Angle(theOther);
  if (anAngle < 0)
  {
    anAngle = -anAngle;
  }
  return anAngle <= theAngularTolerance || M_PI - anAngle <= theAngularTolerance;
}

TKMATHLITE_CHECKED_INLINE gp_Vec2d gp_Vec2d::Normalized() const
{
  const Standard_Real aLength = coord.Modulus();
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Vec2d::Normalized: null vector");
  gp_Vec2d aUnit = *this;
  aUnit.coord.Divide(aLength);
  return aUnit;
}

inline void gp_Vec2d::Rotate(const Standard_Real theAng)
{
  gp_Trsf2d aRotation;
  aRotation.SetRotation(gp_Pnt2d(0.0, 0.0), theAng);
  coord.Multiply(aRotation.VectorialPart());
}

//! theScalar times theV.
inline gp_Vec2d operator*(const Standard_Real theScalar, const gp_Vec2d& theV) { return theV.Multiplied(theScalar); }

TKMATHLITE_NS_END

#endif
