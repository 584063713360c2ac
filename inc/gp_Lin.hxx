// TKMath-lite: gp_Lin, an infinite oriented line in 3D space, carried by a gp_Ax1.
#ifndef TKMathLite_gp_Lin_hxx
#define TKMathLite_gp_Lin_hxx

#include "gp_Ax1.hxx"
#include "gp_Ax2.hxx"
#include "gp_Dir.hxx"
#include "gp_Pnt.hxx"
#include "gp_Trsf.hxx"
#include "gp_Vec.hxx"
#include "Standard_ConstructionError.hxx"

TKMATHLITE_NS_BEGIN

//! A line: the points Location + t * Direction for every real t. The axis that carries it gives the
//! line its origin and orientation; the default line is the Z axis through the origin.
class gp_Lin
{
public:
  DEFINE_STANDARD_ALLOC

  //! The Z axis through (0, 0, 0).
  TKMATHLITE_CHECKED_INLINE gp_Lin() {}

  //! The line carried by theA1.
  gp_Lin(const gp_Ax1& theA1) : pos(theA1) {}

  //! The line through theP along theV.
  gp_Lin(const gp_Pnt& theP, const gp_Dir& theV) : pos(theP, theV) {}

  //! Flips the direction; the location is kept.
  void Reverse() { pos.Reverse(); }

  //! A copy with the direction flipped.
  Standard_NODISCARD gp_Lin Reversed() const
  {
    gp_Lin aCopy = *this;
    aCopy.pos.Reverse();
    return aCopy;
  }

  //! Replaces the direction; the location is kept.
  void SetDirection(const gp_Dir& theV) { pos.SetDirection(theV); }

  //! Replaces the location (origin); the direction is kept.
  void SetLocation(const gp_Pnt& theP) { pos.SetLocation(theP); }

  //! Replaces the carrying axis: its location and direction become the line's.
  void SetPosition(const gp_Ax1& theA1) { pos = theA1; }

  //! The unit direction.
  const gp_Dir& Direction() const { return pos.Direction(); }

  //! The origin of the line.
  const gp_Pnt& Location() const { return pos.Location(); }

  //! The carrying axis.
  const gp_Ax1& Position() const { return pos; }

  //! The angle between the two directions, in [0, pi].
  Standard_Real Angle(const gp_Lin& theOther) const { return pos.Direction().Angle(theOther.pos.Direction()); }

  //! True when theP lies within theLinearTolerance of the line (false for NaN input).
  Standard_Boolean Contains(const gp_Pnt& theP, const Standard_Real theLinearTolerance) const
  {
    return Distance(theP) <= theLinearTolerance;
  }

  //! Distance from theP to the line: |(theP - Location) x Direction|.
  Standard_Real Distance(const gp_Pnt& theP) const;

  //! Distance between two lines: the distance of a point for parallel (or opposite) directions, else
  //! the length of the common perpendicular. Standard_ConstructionError for a null direction.
  Standard_EXPORT Standard_Real Distance(const gp_Lin& theOther) const;

  //! Square of the distance from theP to the line.
  Standard_Real SquareDistance(const gp_Pnt& theP) const;

  //! Square of Distance(theOther).
  Standard_Real SquareDistance(const gp_Lin& theOther) const
  {
    Standard_Real aDist = Distance(theOther);
    return aDist * aDist;
  }

  //! The line through theP normal to this one, pointing from it towards theP.
  //! Standard_ConstructionError when theP lies on this line (or coincides with its location).
  gp_Lin Normal(const gp_Pnt& theP) const;

  //! Point reflection through theP (the direction is flipped).
  Standard_EXPORT void Mirror(const gp_Pnt& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Lin Mirrored(const gp_Pnt& theP) const;

  //! Reflection about the axis theA1 (a half-turn around it).
  Standard_EXPORT void Mirror(const gp_Ax1& theA1);

  //! A copy reflected about the axis theA1.
  Standard_NODISCARD Standard_EXPORT gp_Lin Mirrored(const gp_Ax1& theA1) const;

  //! Reflection in the plane through theA2's location spanned by its X and Y directions.
  Standard_EXPORT void Mirror(const gp_Ax2& theA2);

  //! A copy reflected in the plane of theA2.
  Standard_NODISCARD Standard_EXPORT gp_Lin Mirrored(const gp_Ax2& theA2) const;

  //! Turns the line by theAng radians about theA1.
  void Rotate(const gp_Ax1& theA1, const Standard_Real theAng) { pos.Rotate(theA1, theAng); }

  //! A copy turned by theAng radians about theA1.
  Standard_NODISCARD gp_Lin Rotated(const gp_Ax1& theA1, const Standard_Real theAng) const
  {
    gp_Lin aCopy = *this;
    aCopy.pos.Rotate(theA1, theAng);
    return aCopy;
  }

  //! Scales the location about theP by theS; a negative factor also flips the direction.
  void Scale(const gp_Pnt& theP, const Standard_Real theS) { pos.Scale(theP, theS); }

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Lin Scaled(const gp_Pnt& theP, const Standard_Real theS) const
  {
    gp_Lin aCopy = *this;
    aCopy.pos.Scale(theP, theS);
    return aCopy;
  }

  //! Applies theT to the location and the direction.
  void Transform(const gp_Trsf& theT) { pos.Transform(theT); }

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Lin Transformed(const gp_Trsf& theT) const
  {
    gp_Lin aCopy = *this;
    aCopy.pos.Transform(theT);
    return aCopy;
  }

  //! Moves the line by theV.
  void Translate(const gp_Vec& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Lin Translated(const gp_Vec& theV) const
  {
    gp_Lin aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the line by the vector from theP1 to theP2.
  void Translate(const gp_Pnt& theP1, const gp_Pnt& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector from theP1 to theP2.
  Standard_NODISCARD gp_Lin Translated(const gp_Pnt& theP1, const gp_Pnt& theP2) const
  {
    gp_Lin aCopy = *this;
    aCopy.pos.Translate(gp_Vec(theP1, theP2));
    return aCopy;
  }

private:
  gp_Ax1 pos;
};

inline Standard_Real gp_Lin::Distance(const gp_Pnt& theP) const
{
  gp_XYZ anOffset = theP.XYZ();
  anOffset.Subtract((pos.Location()).XYZ());
  anOffset.Cross((pos.Direction()).XYZ());
  return anOffset.Modulus();
}

inline Standard_Real gp_Lin::SquareDistance(const gp_Pnt& theP) const
{
  const gp_Pnt& anOrigin = pos.Location();
  gp_Vec anOffset(theP.X() - anOrigin.X(), theP.Y() - anOrigin.Y(), theP.Z() - anOrigin.Z());
  anOffset.Cross(pos.Direction());
  return anOffset.SquareMagnitude();
}

TKMATHLITE_CHECKED_INLINE gp_Lin gp_Lin::Normal(const gp_Pnt& theP) const
{
  const gp_Pnt& anOrigin = pos.Location();
  gp_Dir aTowards(theP.X() - anOrigin.X(), theP.Y() - anOrigin.Y(), theP.Z() - anOrigin.Z());
  aTowards = pos.Direction().CrossCrossed(aTowards, pos.Direction());
  return gp_Lin(theP, aTowards);
}

TKMATHLITE_NS_END

#endif
