// TKMath-lite: gp_Lin2d, an infinite oriented line of the plane, carried by a gp_Ax2d.
#ifndef TKMathLite_gp_Lin2d_hxx
#define TKMathLite_gp_Lin2d_hxx

#include "gp_Ax2d.hxx"

TKMATHLITE_NS_BEGIN

//! A line of the plane: the points Location + t * Direction for every real t. The default line is the X
//! axis through the origin.
class gp_Lin2d
{
public:
  DEFINE_STANDARD_ALLOC

  //! The X axis through (0, 0).
  gp_Lin2d() {}

  //! The line carried by theA.
  gp_Lin2d(const gp_Ax2d& theA) : pos(theA) {}

  //! The line through theP along theV.
  gp_Lin2d(const gp_Pnt2d& theP, const gp_Dir2d& theV) : pos(theP, theV) {}

  //! The line theA * x + theB * y + theC = 0, through the foot of the origin's normal, along (-theB, theA).
  //! Standard_ConstructionError when theA * theA + theB * theB <= gp::Resolution() (NaN passes).
  Standard_EXPORT gp_Lin2d(const Standard_Real theA, const Standard_Real theB, const Standard_Real theC);

  //! Flips the direction; the location is kept.
  void Reverse() { pos.Reverse(); }

  //! A copy with the direction flipped.
  Standard_NODISCARD gp_Lin2d Reversed() const
  {
    gp_Lin2d aCopy = *this;
    aCopy.pos.Reverse();
    return aCopy;
  }

  //! Replaces the direction; the location is kept.
  void SetDirection(const gp_Dir2d& theV) { pos.SetDirection(theV); }

  //! Replaces the location; the direction is kept.
  void SetLocation(const gp_Pnt2d& theP) { pos.SetLocation(theP); }

  //! Replaces the carrying axis.
  void SetPosition(const gp_Ax2d& theA) { pos = theA; }

  //! The implicit equation theA * x + theB * y + theC = 0 with (theA, theB) the unit normal (dy, -dx).
  void Coefficients(Standard_Real& theA, Standard_Real& theB, Standard_Real& theC) const
  {
    theA = pos.Direction().Y();
    theB = -pos.Direction().X();
    theC = -(theA * pos.Location().X() + theB * pos.Location().Y());
  }

  //! The unit direction.
  const gp_Dir2d& Direction() const { return pos.Direction(); }

  //! The origin of the line.
  const gp_Pnt2d& Location() const { return pos.Location(); }

  //! The carrying axis.
  const gp_Ax2d& Position() const { return pos; }

  //! The signed angle from this direction to theOther's, in [-pi, pi].
  Standard_Real Angle(const gp_Lin2d& theOther) const { return pos.Direction().Angle(theOther.pos.Direction()); }

  //! True when theP lies within theLinearTolerance of the line.
  Standard_Boolean Contains(const gp_Pnt2d& theP, const Standard_Real theLinearTolerance) const
  {
    return Distance(theP) <= theLinearTolerance;
  }

  //! The distance from theP to the line, |(P - Location) ^ Direction|.
  Standard_Real Distance(const gp_Pnt2d& theP) const;

  //! The distance between parallel lines (within gp::Resolution()); 0 for lines that cross.
  Standard_Real Distance(const gp_Lin2d& theOther) const;

  //! The square of Distance(theP).
  Standard_Real SquareDistance(const gp_Pnt2d& theP) const;

  //! The square of the distance between parallel lines; 0 for lines that cross.
  Standard_Real SquareDistance(const gp_Lin2d& theOther) const;

  //! The line through theP normal to this one (this direction turned a quarter counter-clockwise).
  //! Standard_ConstructionError when this direction is the null vector a gp_Dir2d can hold.
  TKMATHLITE_CHECKED_INLINE gp_Lin2d Normal(const gp_Pnt2d& theP) const
  {
    return gp_Lin2d(gp_Ax2d(theP, gp_Dir2d(-(pos.Direction().Y()), pos.Direction().X())));
  }

  //! Point reflection through theP.
  Standard_EXPORT void Mirror(const gp_Pnt2d& theP);

  //! A copy reflected through the point theP.
  Standard_NODISCARD Standard_EXPORT gp_Lin2d Mirrored(const gp_Pnt2d& theP) const;

  //! Reflection in the line theA.
  Standard_EXPORT void Mirror(const gp_Ax2d& theA);

  //! A copy reflected in the line theA.
  Standard_NODISCARD Standard_EXPORT gp_Lin2d Mirrored(const gp_Ax2d& theA) const;

  //! Turns the line about theP by theAng radians.
  void Rotate(const gp_Pnt2d& theP, const Standard_Real theAng) { pos.Rotate(theP, theAng); }

  //! A copy turned about theP by theAng radians.
  Standard_NODISCARD gp_Lin2d Rotated(const gp_Pnt2d& theP, const Standard_Real theAng) const
  {
    gp_Lin2d aCopy = *this;
    aCopy.pos.Rotate(theP, theAng);
    return aCopy;
  }

  //! Scales the location about theP by theS; a negative theS flips the direction.
  void Scale(const gp_Pnt2d& theP, const Standard_Real theS) { pos.Scale(theP, theS); }

  //! A copy scaled about theP by theS.
  Standard_NODISCARD gp_Lin2d Scaled(const gp_Pnt2d& theP, const Standard_Real theS) const
  {
    gp_Lin2d aCopy = *this;
    aCopy.pos.Scale(theP, theS);
    return aCopy;
  }

  //! Applies theT to the location and the direction.
  void Transform(const gp_Trsf2d& theT) { pos.Transform(theT); }

  //! A copy transformed by theT.
  Standard_NODISCARD gp_Lin2d Transformed(const gp_Trsf2d& theT) const
  {
    gp_Lin2d aCopy = *this;
    aCopy.pos.Transform(theT);
    return aCopy;
  }

  //! Moves the line by theV.
  void Translate(const gp_Vec2d& theV) { pos.Translate(theV); }

  //! A copy moved by theV.
  Standard_NODISCARD gp_Lin2d Translated(const gp_Vec2d& theV) const
  {
    gp_Lin2d aCopy = *this;
    aCopy.pos.Translate(theV);
    return aCopy;
  }

  //! Moves the line by the vector from theP1 to theP2 (adds theP2, then subtracts theP1).
  void Translate(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) { pos.Translate(theP1, theP2); }

  //! A copy moved by the vector theP2 - theP1 (computed first, then added).
  Standard_NODISCARD gp_Lin2d Translated(const gp_Pnt2d& theP1, const gp_Pnt2d& theP2) const
  {
    gp_Lin2d aCopy = *this;
    aCopy.pos.Translate(gp_Vec2d(theP1, theP2));
    return aCopy;
  }

private:
  gp_Ax2d pos;
};

inline Standard_Real gp_Lin2d::Distance(const gp_Pnt2d& theP) const
{
  gp_XY anOffset = theP.XY();
  anOffset.Subtract((pos.Location()).XY());
  Standard_Real aDist = anOffset.Crossed(pos.Direction().XY());
  if (aDist < 0)
  {
    aDist = -aDist;
  }
  return aDist;
}

inline Standard_Real gp_Lin2d::Distance(const gp_Lin2d& theOther) const
{
  Standard_Real aDist = 0.0;
  if (pos.IsParallel(theOther.pos, gp::Resolution()))
  {
    aDist = theOther.Distance(pos.Location());
  }
  return aDist;
}

inline Standard_Real gp_Lin2d::SquareDistance(const gp_Pnt2d& theP) const
{
  gp_XY anOffset = theP.XY();
  anOffset.Subtract((pos.Location()).XY());
  Standard_Real aCross = anOffset.Crossed(pos.Direction().XY());
  return aCross * aCross;
}

inline Standard_Real gp_Lin2d::SquareDistance(const gp_Lin2d& theOther) const
{
  Standard_Real aDist = 0.0;
  if (pos.IsParallel(theOther.pos, gp::Resolution()))
  {
    aDist = theOther.SquareDistance(pos.Location());
  }
  return aDist;
}

TKMATHLITE_NS_END

#endif
