// TKMath-lite: gp_Dir2d, a unit vector of the plane (a direction).
#ifndef TKMathLite_gp_Dir2d_hxx
#define TKMathLite_gp_Dir2d_hxx

#include "gp_XY.hxx"
#include "Standard_ConstructionError.hxx"
#include "Standard_DomainError.hxx"
#include "Standard_OutOfRange.hxx"

TKMATHLITE_NS_BEGIN

class gp_Vec2d;
class gp_XY;
class gp_Ax2d;
class gp_Trsf2d;

//! A plane direction: the constructors and setters divide by the length, and throw
//! Standard_ConstructionError when it is at most gp::Resolution(). Mirror and Transform store what they
//! compute without renormalising.
class gp_Dir2d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The direction (1, 0).
  gp_Dir2d() : coord(1., 0.) {}

  //! The direction of theV; throws Standard_ConstructionError for a null vector.
  gp_Dir2d(const gp_Vec2d& theV);

  //! The direction of theCoord; throws Standard_ConstructionError for a null pair.
  gp_Dir2d(const gp_XY& theCoord);

  //! The direction of (theXv, theYv); throws Standard_ConstructionError for a null pair.
  gp_Dir2d(const Standard_Real theXv, const Standard_Real theYv);

  //! Replaces coordinate theIndex (1..2) and renormalises; throws Standard_OutOfRange for another index
  //! (No_Exception: Y) and Standard_ConstructionError when the result is null, this unchanged.
  void SetCoord(const Standard_Integer theIndex, const Standard_Real theXi);

  //! The direction of (theXv, theYv); throws Standard_ConstructionError for a null pair, this unchanged.
  void SetCoord(const Standard_Real theXv, const Standard_Real theYv);

  //! Replaces X and renormalises; throws Standard_ConstructionError when the result is null.
  void SetX(const Standard_Real theX);

  //! Replaces Y and renormalises; throws Standard_ConstructionError when the result is null.
  void SetY(const Standard_Real theY);

  //! The direction of theCoord; throws Standard_ConstructionError for a null pair, this unchanged.
  void SetXY(const gp_XY& theCoord);

  //! Coordinate theIndex (1..2); throws Standard_OutOfRange for any other index (No_Exception: Y).
  TKMATHLITE_CHECKED_INLINE Standard_Real Coord(const Standard_Integer theIndex) const { return coord.Coord(theIndex); }

  //! Copies both coordinates out.
  void Coord(Standard_Real& theXv, Standard_Real& theYv) const { coord.Coord(theXv, theYv); }

  Standard_Real X() const { return coord.X(); }
  Standard_Real Y() const { return coord.Y(); }

  //! The coordinates as a pair.
  const gp_XY& XY() const { return coord; }

  //! True when the unsigned angle to theOther is at most theAngularTolerance.
  Standard_Boolean IsEqual(const gp_Dir2d& theOther, const Standard_Real theAngularTolerance) const;

  //! True when the unsigned angle is within theAngularTolerance of pi/2.
  Standard_Boolean IsNormal(const gp_Dir2d& theOther, const Standard_Real theAngularTolerance) const;

  //! True when pi minus the unsigned angle is at most theAngularTolerance.
  Standard_Boolean IsOpposite(const gp_Dir2d& theOther, const Standard_Real theAngularTolerance) const;

  //! True when the unsigned angle is within theAngularTolerance of 0 or pi.
  Standard_Boolean IsParallel(const gp_Dir2d& theOther, const Standard_Real theAngularTolerance) const;

  //! The signed angle from this to theOther, in [-pi, pi], from the stored coordinates as they are;
  //! never throws.
  Standard_EXPORT Standard_Real Angle(const gp_Dir2d& theOther) const;

  //! The scalar cross product X*Y' - Y*X' (the sine of the angle for unit directions).
  Standard_NODISCARD Standard_Real Crossed(const gp_Dir2d& theRight) const { return coord.Crossed(theRight.coord); }

  Standard_NODISCARD Standard_Real operator^(const gp_Dir2d& theRight) const { return Crossed(theRight); }

  //! The scalar product (the cosine of the angle for unit directions).
  Standard_Real Dot(const gp_Dir2d& theOther) const { return coord.Dot(theOther.coord); }

  Standard_Real operator*(const gp_Dir2d& theOther) const { return Dot(theOther); }

  //! Turns this half a turn.
  void Reverse() { coord.Reverse(); }

  //! The opposite direction.
  Standard_NODISCARD gp_Dir2d Reversed() const
  {
    gp_Dir2d anOpposite = *this;
    anOpposite.coord.Reverse();
    return anOpposite;
  }

  Standard_NODISCARD gp_Dir2d operator-() const { return Reversed(); }

  //! Reflects this in the line of theV (its stored coordinates, unit or not); not renormalised.
  Standard_EXPORT void Mirror(const gp_Dir2d& theV);

  //! A copy reflected as Mirror(gp_Dir2d) does.
  Standard_NODISCARD Standard_EXPORT gp_Dir2d Mirrored(const gp_Dir2d& theV) const;

  //! Reflects this in the direction of theA; not renormalised.
  Standard_EXPORT void Mirror(const gp_Ax2d& theA);

  //! A copy reflected in the direction of theA.
  Standard_NODISCARD Standard_EXPORT gp_Dir2d Mirrored(const gp_Ax2d& theA) const;

  //! Turns this by theAng radians (counter-clockwise); not renormalised.
  void Rotate(const Standard_Real theAng);

  //! A copy turned by theAng radians.
  Standard_NODISCARD gp_Dir2d Rotated(const Standard_Real theAng) const
  {
    gp_Dir2d aTurned = *this;
    aTurned.Rotate(theAng);
    return aTurned;
  }

  //! Applies the linear part of theT and renormalises (no check: a null image gives NaN); a negative scale
  //! factor flips the result.
  Standard_EXPORT void Transform(const gp_Trsf2d& theT);

  //! A copy transformed as Transform does.
  Standard_NODISCARD gp_Dir2d Transformed(const gp_Trsf2d& theT) const
  {
    gp_Dir2d aMoved = *this;
    aMoved.Transform(theT);
    return aMoved;
  }

  //! Writes the record "gp_Dir2d": [X, Y] with the stream's own number format, preceded by ", " when the
  //! stream already holds unread text; theDepth is ignored.
  Standard_EXPORT void DumpJson(Standard_OStream& theOStream, Standard_Integer theDepth = -1) const;

private:
  gp_XY coord;
};

TKMATHLITE_NS_END

#include "gp_Ax2d.hxx"
#include "gp_Trsf2d.hxx"

TKMATHLITE_NS_BEGIN

TKMATHLITE_CHECKED_INLINE gp_Dir2d::gp_Dir2d(const gp_Vec2d& theV)
{
  const gp_XY& aXY = theV.XY();
  const Standard_Real aX = aXY.X();
  const Standard_Real aY = aXY.Y();
  const Standard_Real aLength = __builtin_sqrt(aX * aX + aY * aY);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir2d: null vector");
  coord.SetX(aX / aLength);
  coord.SetY(aY / aLength);
}

TKMATHLITE_CHECKED_INLINE gp_Dir2d::gp_Dir2d(const gp_XY& theCoord)
{
  const Standard_Real aX = theCoord.X();
  const Standard_Real aY = theCoord.Y();
  const Standard_Real aLength = __builtin_sqrt(aX * aX + aY * aY);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir2d: null vector");
  coord.SetX(aX / aLength);
  coord.SetY(aY / aLength);
}

TKMATHLITE_CHECKED_INLINE gp_Dir2d::gp_Dir2d(const Standard_Real theXv, const Standard_Real theYv)
{
  const Standard_Real aLength = __builtin_sqrt(theXv * theXv + theYv * theYv);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir2d: null vector");
  coord.SetX(theXv / aLength);
  coord.SetY(theYv / aLength);
}

TKMATHLITE_CHECKED_INLINE void gp_Dir2d::SetCoord(const Standard_Integer theIndex, const Standard_Real theXi)
{
  Standard_Real aX = coord.X();
  Standard_Real aY = coord.Y();
  Standard_OutOfRange_Raise_if(theIndex < 1 || theIndex > 2, "gp_Dir2d::SetCoord: index outside 1..2");
  if (theIndex == 1)
  {
    aX = theXi;
  }
  else
  {
    aY = theXi;
  }
  const Standard_Real aLength = __builtin_sqrt(aX * aX + aY * aY);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir2d::SetCoord: null vector");
  coord.SetX(aX / aLength);
  coord.SetY(aY / aLength);
}

TKMATHLITE_CHECKED_INLINE void gp_Dir2d::SetCoord(const Standard_Real theXv, const Standard_Real theYv)
{
  const Standard_Real aLength = __builtin_sqrt(theXv * theXv + theYv * theYv);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir2d::SetCoord: null vector");
  coord.SetX(theXv / aLength);
  coord.SetY(theYv / aLength);
}

TKMATHLITE_CHECKED_INLINE void gp_Dir2d::SetX(const Standard_Real theX)
{
  const Standard_Real aY = coord.Y();
  const Standard_Real aLength = __builtin_sqrt(theX * theX + aY * aY);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir2d::SetX: null vector");
  coord.SetX(theX / aLength);
  coord.SetY(aY / aLength);
}

TKMATHLITE_CHECKED_INLINE void gp_Dir2d::SetY(const Standard_Real theY)
{
  const Standard_Real aX = coord.X();
  const Standard_Real aLength = __builtin_sqrt(aX * aX + theY * theY);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir2d::SetY: null vector");
  coord.SetX(aX / aLength);
  coord.SetY(theY / aLength);
}

TKMATHLITE_CHECKED_INLINE void gp_Dir2d::SetXY(const gp_XY& theCoord)
{
  const Standard_Real aX = theCoord.X();
  const Standard_Real aY = theCoord.Y();
  const Standard_Real aLength = __builtin_sqrt(aX * aX + aY * aY);
  Standard_ConstructionError_Raise_if(aLength <= gp::Resolution(), "gp_Dir2d::SetXY: null vector");
  coord.SetX(aX / aLength);
  coord.SetY(aY / aLength);
}

inline Standard_Boolean gp_Dir2d::IsEqual(const gp_Dir2d& theOther, const Standard_Real theAngularTolerance) const
{
  Standard_Real anAngle = Angle(theOther);
  if (anAngle < 0)
  {
    anAngle = -anAngle;
  }
  return anAngle <= theAngularTolerance;
}

inline Standard_Boolean gp_Dir2d::IsNormal(const gp_Dir2d& theOther, const Standard_Real theAngularTolerance) const
{
  Standard_Real anAngle = Angle(theOther);
  if (anAngle < 0)
  {
    anAngle = -anAngle;
  }
  anAngle = M_PI / 2.0 - anAngle;
  if (anAngle < 0)
  {
    anAngle = -anAngle;
  }
  return anAngle <= theAngularTolerance;
}

inline Standard_Boolean gp_Dir2d::IsOpposite(const gp_Dir2d& theOther, const Standard_Real theAngularTolerance) const
{
  Standard_Real anAngle = Angle(theOther);
  if (anAngle < 0)
  {
    anAngle = -anAngle;
  }
  return M_PI - anAngle <= theAngularTolerance;
}

inline Standard_Boolean gp_Dir2d::IsParallel(const gp_Dir2d& theOther, const Standard_Real theAngularTolerance) const
{
  Standard_Real anAngle = Angle(theOther);
  if (anAngle < 0)
  {
    anAngle = -anAngle;
  }
  return anAngle <= theAngularTolerance || M_PI - anAngle <= theAngularTolerance;
}

inline void gp_Dir2d::Rotate(const Standard_Real theAng)
{
  gp_Trsf2d aRotation;
  aRotation.SetRotation(gp_Pnt2d(0.0, 0.0), theAng);
  coord.Multiply(aRotation.HVectorialPart());
}

TKMATHLITE_NS_END

#endif
